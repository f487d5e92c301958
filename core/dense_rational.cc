#include "core/dense_rational.h"

#include <utility>

namespace mtmr {
namespace internal {

int Rank(std::vector<DenseRow> rows) {
  if (rows.empty()) return 0;
  const size_t columns = rows[0].size();
  size_t rank = 0;
  for (size_t c = 0; c < columns && rank < rows.size(); ++c) {
    size_t pivot = rank;
    while (pivot < rows.size() && sgn(rows[pivot][c]) == 0) ++pivot;
    if (pivot == rows.size()) continue;
    std::swap(rows[rank], rows[pivot]);
    for (size_t i = rank + 1; i < rows.size(); ++i) {
      if (sgn(rows[i][c]) == 0) continue;
      const mpq_class factor = rows[i][c] / rows[rank][c];
      for (size_t k = c; k < columns; ++k) rows[i][k] -= factor * rows[rank][k];
    }
    ++rank;
  }
  return static_cast<int>(rank);
}

bool InSpan(const std::vector<DenseRow>& rows, const DenseRow& v) {
  std::vector<DenseRow> with = rows;
  const int base = Rank(rows);
  with.push_back(v);
  return Rank(std::move(with)) == base;
}

}  // namespace internal
}  // namespace mtmr
