// An exact, sparse, incrementally built row-echelon basis over the rationals:
// the engine of the exact checker and of IncrementalChecker.
//
// Rows are inserted one at a time.  Basis row j has a pivot column p_j and is
// zero at the pivots of all earlier basis rows, so a new row is reduced by
// eliminating pivots in insertion order (a min-heap over basis indices), and
// the latest insertions can be undone in O(1) each (PopBack).
#ifndef MTMR_CORE_ROW_ECHELON_H_
#define MTMR_CORE_ROW_ECHELON_H_

#include <gmpxx.h>

#include <vector>

#include "core/semantics.h"

namespace mtmr {
namespace internal {

class RowEchelon {
 public:
  explicit RowEchelon(int columns);

  // Reduces `row` against the basis.  When it is independent, inserts it with
  // `origin` (a caller's tag) and returns true.  Otherwise leaves the basis
  // unchanged, returns false and, if origins/coefficients are not null, fills
  // them with a minimal dependent set: row = sum_k coefficients[k] *
  // original(origins[k]) over basis rows, every coefficient non-zero.
  bool Insert(const SparseRow& row, int origin, std::vector<int>* origins,
              std::vector<mpq_class>* coefficients);

  // Removes the most recently inserted basis row.
  void PopBack();

  int size() const { return static_cast<int>(basis_.size()); }
  int columns() const { return static_cast<int>(pivot_of_column_.size()); }
  // Total stored non-zeros (a fill-in measure for benchmarks).
  long stored_entries() const { return stored_entries_; }

 private:
  struct BasisRow {
    int pivot = -1;
    int origin = -1;
    SparseRow entries;  // Reduced row, sorted by column.
    // How it was reduced: reduced = original - sum factor * basis[index].
    std::vector<std::pair<int, mpq_class>> steps;
  };

  std::vector<BasisRow> basis_;
  std::vector<int> pivot_of_column_;  // basis index or -1
  std::vector<int> column_use_;       // basis rows with a non-zero in the column
  long stored_entries_ = 0;
  // Scratch, reused across calls.
  std::vector<mpq_class> dense_;
  std::vector<char> touched_;
  std::vector<int> touched_list_;
};

}  // namespace internal
}  // namespace mtmr

#endif  // MTMR_CORE_ROW_ECHELON_H_
