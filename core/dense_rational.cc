#include "core/dense_rational.h"

#include <utility>

#include "core/expects.h"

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

std::vector<long> IntegerRow(const DenseRow& row) {
  mpz_class scale = 1;
  for (const mpq_class& x : row) scale = lcm(scale, mpz_class(x.get_den()));
  std::vector<mpz_class> scaled;
  mpz_class common = 0;
  for (const mpq_class& x : row) {
    scaled.push_back(mpz_class(x * scale));
    common = gcd(common, scaled.back());
  }
  std::vector<long> out;
  for (const mpz_class& x : scaled) {
    const mpz_class v = common == 0 ? mpz_class(0) : mpz_class(x / common);
    Expects(v.fits_slong_p(), "coefficient too large for an integer row");
    out.push_back(v.get_si());
  }
  return out;
}

std::vector<std::vector<long>> IntegerComplement(std::vector<DenseRow> rows, int columns) {
  // Reduced row echelon form, then one null-space vector per free column.
  std::vector<int> pivot_column;
  size_t rank = 0;
  for (int c = 0; c < columns && rank < rows.size(); ++c) {
    size_t pivot = rank;
    while (pivot < rows.size() && sgn(rows[pivot][c]) == 0) ++pivot;
    if (pivot == rows.size()) continue;
    std::swap(rows[rank], rows[pivot]);
    const mpq_class lead = rows[rank][c];
    for (int k = c; k < columns; ++k) rows[rank][k] /= lead;
    for (size_t i = 0; i < rows.size(); ++i) {
      if (i == rank || sgn(rows[i][c]) == 0) continue;
      const mpq_class factor = rows[i][c];
      for (int k = c; k < columns; ++k) rows[i][k] -= factor * rows[rank][k];
    }
    pivot_column.push_back(c);
    ++rank;
  }
  std::vector<bool> is_pivot(columns, false);
  for (int c : pivot_column) is_pivot[c] = true;
  std::vector<std::vector<long>> out;
  for (int free = 0; free < columns; ++free) {
    if (is_pivot[free]) continue;
    DenseRow v(columns);
    v[free] = 1;
    for (size_t r = 0; r < rank; ++r) v[pivot_column[r]] = -rows[r][free];
    out.push_back(IntegerRow(v));
  }
  return out;
}

}  // namespace internal
}  // namespace mtmr
