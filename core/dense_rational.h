// Small dense exact linear algebra (rule validation and derivation, witness
// checks).  Not for the checkers' large systems: see core/row_echelon.h.
#ifndef MTMR_CORE_DENSE_RATIONAL_H_
#define MTMR_CORE_DENSE_RATIONAL_H_

#include <gmpxx.h>

#include <vector>

namespace mtmr {
namespace internal {

using DenseRow = std::vector<mpq_class>;

// Rank of `rows` (all of one length).
int Rank(std::vector<DenseRow> rows);

// True when v lies in the span of rows (v and rows of one length).
bool InSpan(const std::vector<DenseRow>& rows, const DenseRow& v);

// A basis of the vectors orthogonal to every row (the null space of the
// matrix whose rows are `rows`), each scaled to coprime integers.  `columns`
// is the rows' length (needed when rows is empty).  v lies in the span of
// rows exactly when v is orthogonal to every vector returned.
std::vector<std::vector<long>> IntegerComplement(std::vector<DenseRow> rows, int columns);

// `row` scaled to coprime integers (same span).
std::vector<long> IntegerRow(const DenseRow& row);

}  // namespace internal
}  // namespace mtmr

#endif  // MTMR_CORE_DENSE_RATIONAL_H_
