#include "realize/proofs.h"

#include "realize/regions.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <set>

namespace mtmr {
namespace realize_internal {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string TaskOf(const TaskConstraint& c) { return "task " + c.task_id; }

std::string ObstacleName(const Model& model, int obstacle) {
  return obstacle >= 0 ? model.obstacle_ids[obstacle] : std::string("?");
}

std::string Join(const std::vector<std::string>& items) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
  return out;
}

// A range disk of one robot around a fixed point.
struct Disk {
  Vec2 centre;
  double range;
  const TaskConstraint* constraint;
};

std::vector<std::vector<Disk>> RangeDisks(const Model& model) {
  std::vector<std::vector<Disk>> disks(model.ids.size());
  for (const TaskConstraint& c : model.constraints) {
    if ((c.kind == Kind::kRange || c.kind == Kind::kRelayRange) &&
        !c.other.is_robot()) {
      disks[c.robot].push_back({c.other.point, c.range, &c});
    }
  }
  return disks;
}

std::string DiskText(const Disk& d) {
  return "within " + FormatNumber(d.range) + " of " + d.constraint->other.id +
         " (" + TaskOf(*d.constraint) + ")";
}

// Step: a robot wider than the workspace.
Proof ProveWorkspaceFits(const Model& model) {
  if (!model.workspace) return {};
  const double tol = model.feasibility_tolerance;
  const Vec2 size = model.workspace->max - model.workspace->min;
  for (size_t i = 0; i < model.ids.size(); ++i) {
    if (2.0 * model.radius[i] > std::min(size.x, size.y) + 2.0 * tol) {
      return {"workspace_too_small",
              "robot " + model.ids[i] + " (radius " + FormatNumber(model.radius[i]) +
                  ") does not fit in the " + FormatNumber(size.x) + " x " +
                  FormatNumber(size.y) + " workspace"};
    }
  }
  return {};
}

// Step: a centroid or value whose every member is fixed, and that is off.
Proof ProveFixedConstraints(const Model& model) {
  const double tol = model.feasibility_tolerance;
  for (const TaskConstraint& c : model.constraints) {
    if ((c.kind != Kind::kCentroid && c.kind != Kind::kValue) || !c.terms.empty()) {
      continue;
    }
    const double error = Norm(c.constant);
    const double allowed = c.tolerance + (c.kind == Kind::kCentroid ? tol : 0.0);
    if (error > allowed) {
      return {"fixed_constraint_off",
              TaskOf(c) + ": " + c.what + " involves no robot and is off by " +
                  FormatNumber(error) + " (tolerance " + FormatNumber(c.tolerance) + ")"};
    }
  }
  return {};
}

// Step: a sight line to a fixed point inside an obstacle.
Proof ProveTargetsVisible(const Model& model, const geometry::ObstacleMap& map) {
  if (map.empty()) return {};
  for (const TaskConstraint& c : model.constraints) {
    if ((c.kind != Kind::kSight && c.kind != Kind::kRelaySight) || c.other.is_robot()) {
      continue;
    }
    int obstacle = -1;
    const double sd = map.SignedDistance(c.other.point, nullptr, &obstacle);
    if (sd < -model.feasibility_tolerance) {
      return {"target_inside_obstacle",
              TaskOf(c) + ": " + c.other.id + " lies inside obstacle " +
                  ObstacleName(model, obstacle) + ", so no sight line reaches it"};
    }
  }
  return {};
}

// Step: per robot, two range disks that do not meet, a disk outside the
// workspace, or a disk every point of which is closer than the robot's radius
// to an obstacle (signed distance is 1-Lipschitz: at most sd(centre) + range
// within the disk).
Proof ProveRangeDisks(const Model& model, const geometry::ObstacleMap& map) {
  const double tol = model.feasibility_tolerance;
  const std::vector<std::vector<Disk>> disks = RangeDisks(model);
  for (size_t i = 0; i < disks.size(); ++i) {
    const std::vector<Disk>& d = disks[i];
    const std::string robot = "robot " + model.ids[i];
    for (size_t a = 0; a < d.size(); ++a) {
      for (size_t b = a + 1; b < d.size(); ++b) {
        const double gap = Norm(d[a].centre - d[b].centre);
        if (gap > d[a].range + d[b].range + 2.0 * tol) {
          return {"disjoint_range_disks",
                  robot + " must be " + DiskText(d[a]) + " and " + DiskText(d[b]) +
                      ", but these are " + FormatNumber(gap) + " apart, more than " +
                      FormatNumber(d[a].range + d[b].range)};
        }
      }
      if (model.workspace) {
        const Vec2 r{model.radius[i], model.radius[i]};
        const Vec2 lo = model.workspace->min + r, hi = model.workspace->max - r;
        const Vec2 nearest{std::clamp(d[a].centre.x, lo.x, hi.x),
                           std::clamp(d[a].centre.y, lo.y, hi.y)};
        const double gap = Norm(nearest - d[a].centre);
        if (gap > d[a].range + 2.0 * tol) {
          return {"range_outside_workspace",
                  robot + " must be " + DiskText(d[a]) +
                      ", but every such place is outside the workspace (by " +
                      FormatNumber(gap - d[a].range) + ")"};
        }
      }
      if (!map.empty()) {
        int obstacle = -1;
        const double sd = map.SignedDistance(d[a].centre, nullptr, &obstacle);
        if (sd + d[a].range + 2.0 * tol < model.radius[i] - tol) {
          return {"range_inside_obstacle",
                  robot + " must be " + DiskText(d[a]) +
                      ", but every such place is closer than its radius " +
                      FormatNumber(model.radius[i]) + " to obstacle " +
                      ObstacleName(model, obstacle)};
        }
      }
    }
  }
  return {};
}

// Step: value constraints, a linear system per connected group of robots.
// If its least-squares error E (Frobenius, over r rows) has E / sqrt(r) above
// the value tolerance, some row misses its value by more than the tolerance
// for every choice of positions.
Proof ProveValuesConsistent(const Model& model) {
  const int n = static_cast<int>(model.ids.size());
  std::vector<const TaskConstraint*> values;
  for (const TaskConstraint& c : model.constraints) {
    if (c.kind == Kind::kValue && !c.terms.empty()) values.push_back(&c);
  }
  if (values.empty()) return {};
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> find = [&](int x) {
    return parent[x] == x ? x : parent[x] = find(parent[x]);
  };
  for (const TaskConstraint* c : values) {
    for (const auto& term : c->terms) {
      const int a = find(c->terms[0].first), b = find(term.first);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  }
  std::map<int, std::vector<const TaskConstraint*>> groups;
  for (const TaskConstraint* c : values) groups[find(c->terms[0].first)].push_back(c);
  for (const auto& [root, rows] : groups) {
    std::map<int, int> column;
    for (const TaskConstraint* c : rows) {
      for (const auto& term : c->terms) column.emplace(term.first, 0);
    }
    int next = 0;
    for (auto& entry : column) entry.second = next++;
    const int r = static_cast<int>(rows.size());
    if (static_cast<double>(r) * next > 1e6) continue;  // Too big to be cheap.
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(r, next);
    Eigen::MatrixXd b(r, 2);
    for (int k = 0; k < r; ++k) {
      for (const auto& term : rows[k]->terms) a(k, column[term.first]) = term.second;
      b(k, 0) = -rows[k]->constant.x;
      b(k, 1) = -rows[k]->constant.y;
    }
    const Eigen::MatrixXd x = a.colPivHouseholderQr().solve(b);
    const Eigen::MatrixXd residual = a * x - b;
    const double rms = residual.norm() / std::sqrt(static_cast<double>(r));
    if (rms > model.value_tolerance) {
      std::vector<std::string> names;
      for (int k = 0; k < r; ++k) {
        if (residual.row(k).norm() > model.value_tolerance) {
          names.push_back(rows[k]->task_id + " (" + rows[k]->what + ")");
        }
      }
      return {"inconsistent_values",
              "the values " + Join(names) + " cannot all hold: the best positions miss them by " +
                  FormatNumber(rms) + " (root mean square)"};
    }
  }
  return {};
}

// The boxes every position that passes the re-check lies in, per robot:
// the workspace (shrunk by the radius, grown by the tolerance), intersected
// with what each row implies once all but one of its robots are boxed:
// |c_j p_j + sum_k c_k p_k + d| <= r puts p_j in the box of
// (-d - sum_k c_k p_k) / c_j grown by r / |c_j| (interval arithmetic),
// repeated until no new robot gets a bounded box.  `rows` names the rows
// (indices into the ConvexRows) that made a box smaller, with the rows
// behind the boxes they used: a proof that uses the box rests on them too.
struct Box {
  Vec2 lo{-kInf, -kInf};
  Vec2 hi{kInf, kInf};
  std::set<int> rows;
  bool bounded() const {
    return std::isfinite(lo.x) && std::isfinite(lo.y) && std::isfinite(hi.x) &&
           std::isfinite(hi.y);
  }
};

// `use` (when not null) says which rows may bound the boxes; the others are
// left out (boxes from fewer rows are larger, so still sound).
std::vector<Box> RobotBoxes(const Model& model, const std::vector<ConvexRow>& rows,
                            const std::vector<bool>* use = nullptr) {
  const int n = static_cast<int>(model.ids.size());
  std::vector<Box> boxes(n);
  if (model.workspace) {
    for (int i = 0; i < n; ++i) {
      const double r = model.radius[i] - model.feasibility_tolerance;
      boxes[i].lo = model.workspace->min + Vec2{r, r};
      boxes[i].hi = model.workspace->max - Vec2{r, r};
    }
  }
  for (int pass = 0; pass <= n; ++pass) {
    bool changed = false;
    for (size_t r = 0; r < rows.size(); ++r) {
      if (use != nullptr && !(*use)[r]) continue;
      const ConvexRow& row = rows[r];
      for (const auto& [j, cj] : row.terms) {
        if (cj == 0.0) continue;
        // Interval of -(d + sum_{k != j} c_k p_k), per axis.
        double lx = -row.constant.x, hx = -row.constant.x;
        double ly = -row.constant.y, hy = -row.constant.y;
        bool ok = true;
        for (const auto& [k, ck] : row.terms) {
          if (k == j) continue;
          const Box& b = boxes[k];
          if (!b.bounded()) {
            ok = false;
            break;
          }
          const double x1 = -ck * b.lo.x, x2 = -ck * b.hi.x;
          const double y1 = -ck * b.lo.y, y2 = -ck * b.hi.y;
          lx += std::min(x1, x2);
          hx += std::max(x1, x2);
          ly += std::min(y1, y2);
          hy += std::max(y1, y2);
        }
        if (!ok) continue;
        const double reach = row.radius / std::abs(cj);
        double ax = lx / cj, bx = hx / cj, ay = ly / cj, by = hy / cj;
        if (ax > bx) std::swap(ax, bx);
        if (ay > by) std::swap(ay, by);
        Box& box = boxes[j];
        const bool was_bounded = box.bounded();
        const Box before = box;
        box.lo = {std::max(box.lo.x, ax - reach), std::max(box.lo.y, ay - reach)};
        box.hi = {std::min(box.hi.x, bx + reach), std::min(box.hi.y, by + reach)};
        if (box.lo.x > before.lo.x || box.lo.y > before.lo.y || box.hi.x < before.hi.x ||
            box.hi.y < before.hi.y) {
          box.rows.insert(static_cast<int>(r));
          for (const auto& [k, ck] : row.terms) {
            if (k != j) box.rows.insert(boxes[k].rows.begin(), boxes[k].rows.end());
          }
        }
        changed = changed || (!was_bounded && box.bounded());
      }
    }
    if (!changed) break;
  }
  return boxes;
}

// min over lo <= x <= hi of g x (g != 0 needs a finite side).
double MinLinear(double g, double lo, double hi) {
  if (g == 0.0) return 0.0;
  return g > 0.0 ? g * lo : g * hi;
}

}  // namespace

Proof ProveInfeasible(const Model& model, const geometry::ObstacleMap& map) {
  for (const Proof& proof :
       {ProveWorkspaceFits(model), ProveFixedConstraints(model),
        ProveTargetsVisible(model, map), ProveRangeDisks(model, map),
        ProveValuesConsistent(model)}) {
    if (proof.proven()) return proof;
  }
  // The geometric certificates cost more: only when the cheap ones fail.
  if (Proof proof = ProvePacking(model); proof.proven()) return proof;
  if (Proof proof = ProveRegionPacking(model, map); proof.proven()) return proof;
  if (Proof proof = ProveEmptyRegions(model, map); proof.proven()) return proof;
  return ProveSightSeparation(model, map);
}

std::vector<ConvexRow> ConvexRows(const Model& model) {
  std::vector<ConvexRow> rows;
  const double tol = model.feasibility_tolerance;
  for (size_t k = 0; k < model.constraints.size(); ++k) {
    const TaskConstraint& c = model.constraints[k];
    ConvexRow row;
    row.constraint = static_cast<int>(k);
    switch (c.kind) {
      case Kind::kRange:
      case Kind::kRelayRange:
        row.terms.push_back({c.robot, 1.0});
        if (c.other.is_robot()) {
          row.terms.push_back({c.other.robot, -1.0});
          if (row.terms[1].first < row.terms[0].first) std::swap(row.terms[0], row.terms[1]);
        } else {
          row.constant = -1.0 * c.other.point;
        }
        row.radius = c.range + tol;
        break;
      case Kind::kCentroid:
        row.terms = c.terms;
        row.constant = c.constant;
        row.radius = c.tolerance + tol;
        break;
      case Kind::kValue:
        row.terms = c.terms;
        row.constant = c.constant;
        row.radius = c.tolerance;
        break;
      case Kind::kSight:
      case Kind::kRelaySight:
        continue;  // Not convex.
    }
    if (row.terms.empty()) continue;  // Fixed: ProveFixedConstraints' case.
    rows.push_back(std::move(row));
  }
  return rows;
}

namespace {

// The Farkas sum of `certificate` over `boxes`: true when it proves
// infeasibility; *named gets the Model::constraints the proof rests on (the
// rows with a non-zero multiplier, and the rows behind the boxes it uses),
// *multipliers their count, *gap the violation.  False on a malformed
// certificate.
bool FarkasHolds(const Model& model, const std::vector<ConvexRow>& rows,
                 const FarkasCertificate& certificate, const std::vector<Box>& boxes,
                 std::vector<int>* named, int* multipliers, long double* gap,
                 std::set<int>* box_rows = nullptr) {
  const int n = static_cast<int>(model.ids.size());
  std::vector<long double> gx(n, 0.0L), gy(n, 0.0L);
  long double right = 0.0L;  // sum lambda (r - u . d)
  long double scale = 0.0L;  // sum lambda (|d| + r): the size of the terms
  named->clear();
  *multipliers = 0;
  for (const FarkasCertificate::Term& t : certificate.terms) {
    if (t.row < 0 || t.row >= static_cast<int>(rows.size())) return false;
    if (!(t.lambda >= 0.0) || !std::isfinite(t.lambda)) return false;
    const double norm = Norm(t.u);
    if (!(norm > 0.0) || !std::isfinite(norm)) return false;
    if (t.lambda == 0.0) continue;
    // Any |u| <= 1 keeps u . v <= |v| <= r; normalise to be sure.
    const Vec2 u = (1.0 / std::max(1.0, norm)) * t.u;
    const ConvexRow& row = rows[t.row];
    for (const auto& [robot, c] : row.terms) {
      gx[robot] += static_cast<long double>(t.lambda) * c * u.x;
      gy[robot] += static_cast<long double>(t.lambda) * c * u.y;
    }
    right += static_cast<long double>(t.lambda) * (row.radius - Dot(u, row.constant));
    scale += static_cast<long double>(t.lambda) * (Norm(row.constant) + row.radius);
    named->push_back(row.constraint);
    ++*multipliers;
  }
  long double left = 0.0L;  // >= sum_i min over the box of g_i . p_i
  for (int i = 0; i < n; ++i) {
    if (gx[i] == 0.0L && gy[i] == 0.0L) continue;
    const Vec2 lo = boxes[i].lo, hi = boxes[i].hi;
    for (int r : boxes[i].rows) named->push_back(rows[r].constraint);  // Bound its box.
    if (box_rows != nullptr) box_rows->insert(boxes[i].rows.begin(), boxes[i].rows.end());
    const double mx = MinLinear(static_cast<double>(gx[i]), lo.x, hi.x);
    const double my = MinLinear(static_cast<double>(gy[i]), lo.y, hi.y);
    if (!std::isfinite(mx) || !std::isfinite(my)) return false;  // Unbounded robot.
    left += mx + my;
    scale += std::abs(gx[i]) * (std::abs(lo.x) + std::abs(hi.x)) +
             std::abs(gy[i]) * (std::abs(lo.y) + std::abs(hi.y));
  }
  // Rounding: every term above is a product of doubles; 1e-12 of their total
  // size is far above the accumulated error in long double.
  *gap = left - right;
  return *gap > 1e-12L * scale;
}

}  // namespace

bool VerifyFarkas(const Model& model, const std::vector<ConvexRow>& rows,
                  const FarkasCertificate& certificate, std::string* reason) {
  // First with boxes from the workspace and the certificate's own rows (those
  // with a non-zero multiplier) only: the reason then names exactly those
  // rows.  When the proof needs tighter boxes, with boxes from every row; for
  // the reason (only), the rows behind the boxes are then dropped one by one
  // while the proof still holds, so that only the rows it rests on are named.
  std::vector<bool> use(rows.size(), false);
  for (const FarkasCertificate::Term& t : certificate.terms) {
    if (t.row >= 0 && t.row < static_cast<int>(rows.size()) && t.lambda > 0.0) use[t.row] = true;
  }
  std::vector<int> named;
  int multipliers = 0;
  long double gap = 0.0L;
  auto holds = [&](const std::vector<bool>* rows_used, std::set<int>* box_rows) {
    return FarkasHolds(model, rows, certificate, RobotBoxes(model, rows, rows_used), &named,
                       &multipliers, &gap, box_rows);
  };
  if (!holds(&use, nullptr)) {
    std::set<int> box_rows;
    if (!holds(nullptr, &box_rows)) return false;
    if (reason != nullptr) {
      const std::vector<bool> own = use;
      for (int r : box_rows) use[r] = true;
      for (int r : box_rows) {
        if (own[r]) continue;
        use[r] = false;
        if (!holds(&use, nullptr)) use[r] = true;
      }
      if (!holds(&use, nullptr)) holds(nullptr, nullptr);  // Every row (it held above).
    }
  }
  std::vector<std::string> names;
  for (int k : named) {
    names.push_back(model.constraints[k].task_id + "/" + KindName(model.constraints[k].kind));
  }
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  if (reason != nullptr) {
    *reason = "the convex constraints " + Join(names) +
              " cannot all hold (with the workspace): a Farkas combination of them "
              "with " + std::to_string(multipliers) +
              (multipliers == 1 ? " multiplier" : " multipliers") + ", over the boxes they and the workspace confine the robots to, "
              "is violated by " + FormatNumber(static_cast<double>(gap)) +
              " for every choice of positions";
  }
  return true;
}

}  // namespace realize_internal
}  // namespace mtmr
