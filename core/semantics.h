// The linear semantics of information instances (NOTES.md): the coefficient
// row of an instance over the robots' positions.  Uncontrolled entities are
// fixed by the world and contribute nothing.
#ifndef MTMR_CORE_SEMANTICS_H_
#define MTMR_CORE_SEMANTICS_H_

#include <gmpxx.h>

#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "mtmr/info.h"
#include "mtmr/scenario.h"

namespace mtmr {
namespace internal {

// A sparse row: (column, value) sorted by column, no zero values.
using SparseRow = std::vector<std::pair<int, mpq_class>>;

// Robot ids to column numbers, in Scenario::robots order.
class RobotColumns {
 public:
  RobotColumns() = default;
  explicit RobotColumns(const std::vector<std::string>& robot_ids);
  explicit RobotColumns(const Scenario& scenario);
  // Column of `id`, or -1 when it is not a robot.
  int Find(const std::string& id) const {
    auto it = columns_.find(id);
    return it == columns_.end() ? -1 : it->second;
  }
  int size() const { return static_cast<int>(columns_.size()); }

 private:
  std::unordered_map<std::string, int> columns_;
};

// The row of `instance` over robot columns.  Asserts the type exists with the
// instance's arity.  An all-zero row means an environment fact.
SparseRow RobotRow(const Domain& domain, const RobotColumns& robots,
                   const Instance& instance);

}  // namespace internal
}  // namespace mtmr

#endif  // MTMR_CORE_SEMANTICS_H_
