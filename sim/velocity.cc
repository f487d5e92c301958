// Velocities from successive positions (velocity.h).
#include "sim/velocity.h"

#include <cassert>
#include <set>

namespace mtmr {
namespace sim {

VelocityEstimator::VelocityEstimator(double window, double max_speed)
    : window_(window), max_speed_(max_speed) {
  assert(window > 0.0 && max_speed > 0.0);
}

void VelocityEstimator::Observe(const WorldState& state) {
  std::set<std::string> seen;
  for (const EntityState& e : state.entities) {
    if (!e.present) continue;
    seen.insert(e.id);
    assert((!history_.count(e.id) || history_.at(e.id).empty() ||
            state.time >= history_.at(e.id).back().first) &&
           "observations must not go back in time");
    ObserveOne(e.id, state.time, e.position);
  }
  for (auto it = history_.begin(); it != history_.end();)
    it = seen.count(it->first) ? std::next(it) : history_.erase(it);
}

void VelocityEstimator::ObserveOne(const std::string& id, double time, Vec2 position) {
  auto& h = history_[id];
  if (!h.empty()) {
    const double dt = time - h.back().first;
    if (dt < 0.0) return;
    if (dt == 0.0) {
      h.back().second = position;
      return;
    }
    if (Norm(position - h.back().second) > max_speed_ * dt) h.clear();
  }
  h.emplace_back(time, position);
  while (h.size() > 2 && time - h.front().first > window_ + 1e-9) h.pop_front();
}

Vec2 VelocityEstimator::Velocity(const std::string& id) const {
  const auto it = history_.find(id);
  if (it == history_.end() || it->second.size() < 2) return {0.0, 0.0};
  const auto& h = it->second;
  // Least squares: slope of x(t) and y(t), times centred on their mean.
  double mean_t = 0.0;
  Vec2 mean_p{0.0, 0.0};
  for (const auto& [t, p] : h) {
    mean_t += t;
    mean_p = mean_p + p;
  }
  const double n = static_cast<double>(h.size());
  mean_t /= n;
  mean_p = (1.0 / n) * mean_p;
  double stt = 0.0;
  Vec2 stp{0.0, 0.0};
  for (const auto& [t, p] : h) {
    stt += (t - mean_t) * (t - mean_t);
    stp = stp + (t - mean_t) * (p - mean_p);
  }
  return stt > 0.0 ? (1.0 / stt) * stp : Vec2{0.0, 0.0};
}

bool VelocityEstimator::Known(const std::string& id) const {
  const auto it = history_.find(id);
  return it != history_.end() && it->second.size() >= 2;
}

}  // namespace sim
}  // namespace mtmr
