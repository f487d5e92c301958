#include "core/row_echelon.h"

#include <algorithm>
#include <functional>
#include <queue>

#include "core/expects.h"

namespace mtmr {
namespace internal {

RowEchelon::RowEchelon(int columns)
    : pivot_of_column_(columns, -1),
      column_use_(columns, 0),
      dense_(columns),
      touched_(columns, 0) {}

bool RowEchelon::Insert(const SparseRow& row, int origin, std::vector<int>* origins,
                        std::vector<mpq_class>* coefficients) {
  touched_list_.clear();
  std::priority_queue<int, std::vector<int>, std::greater<int>> pending;
  auto touch = [&](int column) {
    if (!touched_[column]) {
      touched_[column] = 1;
      touched_list_.push_back(column);
      const int p = pivot_of_column_[column];
      if (p >= 0) pending.push(p);
    }
  };
  for (const auto& [column, value] : row) {
    Expects(column >= 0 && column < columns(), "row column out of range");
    touch(column);
    dense_[column] = value;
  }
  std::vector<std::pair<int, mpq_class>> steps;
  int last = -1;
  while (!pending.empty()) {
    const int j = pending.top();
    pending.pop();
    if (j == last) continue;  // Pushed twice.
    last = j;
    const BasisRow& b = basis_[j];
    if (sgn(dense_[b.pivot]) == 0) continue;
    mpq_class factor = dense_[b.pivot] / b.entries.front().second;
    // entries.front() is not necessarily the pivot; find it.
    for (const auto& [column, value] : b.entries)
      if (column == b.pivot) factor = dense_[b.pivot] / value;
    for (const auto& [column, value] : b.entries) {
      touch(column);
      dense_[column] -= factor * value;
    }
    dense_[b.pivot] = 0;  // Exactly zero by construction.
    steps.emplace_back(j, std::move(factor));
  }
  SparseRow reduced;
  for (int column : touched_list_) {
    if (sgn(dense_[column]) != 0) reduced.emplace_back(column, dense_[column]);
    dense_[column] = 0;
    touched_[column] = 0;
  }
  if (reduced.empty()) {
    if (origins && coefficients) {
      // row = sum_steps factor * basis[j] and basis[j] = original_j -
      // sum_{its steps} factor' * basis[k], k < j: expand from the top down.
      std::vector<std::pair<int, mpq_class>> weight;  // sparse over basis indices
      std::vector<mpq_class> coef(basis_.size());
      std::vector<char> seen(basis_.size(), 0);
      std::priority_queue<int> order;
      for (auto& [j, f] : steps) {
        coef[j] += f;
        if (!seen[j]) { seen[j] = 1; order.push(j); }
      }
      origins->clear();
      coefficients->clear();
      while (!order.empty()) {
        const int j = order.top();
        order.pop();
        if (sgn(coef[j]) == 0) continue;
        for (const auto& [k, f] : basis_[j].steps) {
          coef[k] -= coef[j] * f;
          if (!seen[k]) { seen[k] = 1; order.push(k); }
        }
        origins->push_back(basis_[j].origin);
        coefficients->push_back(coef[j]);
      }
    }
    return false;
  }
  std::sort(reduced.begin(), reduced.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  // Pivot: the column used by the fewest basis rows (less fill-in later).
  int pivot = reduced.front().first;
  for (const auto& [column, value] : reduced)
    if (column_use_[column] < column_use_[pivot]) pivot = column;
  BasisRow b;
  b.pivot = pivot;
  b.origin = origin;
  b.entries = std::move(reduced);
  b.steps = std::move(steps);
  for (const auto& [column, value] : b.entries) ++column_use_[column];
  stored_entries_ += static_cast<long>(b.entries.size());
  pivot_of_column_[pivot] = static_cast<int>(basis_.size());
  basis_.push_back(std::move(b));
  return true;
}

void RowEchelon::PopBack() {
  Expects(!basis_.empty(), "PopBack on an empty basis");
  const BasisRow& b = basis_.back();
  for (const auto& [column, value] : b.entries) --column_use_[column];
  stored_entries_ -= static_cast<long>(b.entries.size());
  pivot_of_column_[b.pivot] = -1;
  basis_.pop_back();
}

}  // namespace internal
}  // namespace mtmr
