#include "core/semantics.h"

#include <algorithm>

#include "core/expects.h"
#include "core/rational.h"

namespace mtmr {
namespace internal {

RobotColumns::RobotColumns(const std::vector<std::string>& robot_ids) {
  for (const std::string& id : robot_ids)
    columns_.emplace(id, static_cast<int>(columns_.size()));
}

RobotColumns::RobotColumns(const Scenario& scenario) {
  for (const Robot& robot : scenario.robots)
    columns_.emplace(robot.id, static_cast<int>(columns_.size()));
}

SparseRow RobotRow(const Domain& domain, const RobotColumns& robots,
                   const Instance& instance) {
  const int t = domain.FindType(instance.type);
  Expects(t >= 0, "instance of an unknown type reached the checker");
  const InfoType& type = domain.types[t];
  Expects(type.arity() == static_cast<int>(instance.referents.size()),
          "instance with the wrong arity reached the checker");
  SparseRow row;
  for (int i = 0; i < type.arity(); ++i) {
    const int column = robots.Find(instance.referents[i]);
    if (column < 0) continue;
    row.emplace_back(column, ToMpq(type.coefficients[i]));
  }
  std::sort(row.begin(), row.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  // Referents are distinct, so columns are too; coefficients are non-zero.
  return row;
}

}  // namespace internal
}  // namespace mtmr
