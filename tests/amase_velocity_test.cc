// Velocities from successive positions (sim/velocity.h) on OpenAMASE's
// traffic (issue 28): AMASE fills Groundspeed only for aircraft, so the
// velocity of the convoy and the intruders has to come from their positions.
// Checked on (a) the recorded OpenAMASE capture of ../shared/lmcp, whose
// aircraft carry AMASE's own Groundspeed and Heading, and (b) the exported
// convoy mission's routes sampled at the capture's instants, whose velocity
// is known from the file (the route speed along the current leg).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "amase/export.h"
#include "lmcp/cmasi.h"
#include "lmcp_test_util.h"
#include "mtmr/simulation.h"
#include "sim/velocity.h"

namespace mtmr {
namespace {

constexpr double kPi = 3.14159265358979323846;
const std::string kConvoy = std::string(MTMR_SOURCE_DIR) + "/data/scenarios/convoy.yaml";

// Sorted copy's q-quantile (nearest rank).
double Quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const size_t i = std::min(values.size() - 1, static_cast<size_t>(q * values.size()));
  return values[i];
}

struct CaptureState {
  int64_t id = 0;
  double time = 0.0;  // s
  lmcp::Location3D location;
  double heading = 0.0;      // AMASE degrees clockwise from north
  double groundspeed = 0.0;  // m/s
};

std::vector<CaptureState> CaptureStates(const std::string& bytes) {
  std::vector<CaptureState> states;
  for (const lmcp::ReadResult& r : lmcp::testing::ReadAll(bytes)) {
    if (!r.ok()) continue;
    const std::optional<lmcp::AirVehicleState> s = lmcp::As<lmcp::AirVehicleState>(r.message->object);
    if (!s || !s->location) continue;
    states.push_back({s->id, s->time / 1000.0, *s->location, s->heading, s->groundspeed});
  }
  return states;
}

// The instants of the capture: its SessionStatus times, seconds.
std::vector<double> CaptureInstants(const std::string& bytes) {
  std::vector<double> times;
  for (const lmcp::ReadResult& r : lmcp::testing::ReadAll(bytes)) {
    if (!r.ok()) continue;
    const std::optional<lmcp::SessionStatus> s = lmcp::As<lmcp::SessionStatus>(r.message->object);
    if (s) times.push_back(s->scenario_time / 1000.0);
  }
  return times;
}

// The largest difference between `now` and the velocities of `window`'s
// samples no older than `seconds` before `time`: an estimate fitted over that
// window can lag by this much (the least-squares slope is a weighted mean of
// the chords between successive samples, each a mean of the velocity along
// it).
double Spread(const std::vector<std::pair<double, Vec2>>& samples, double time, double seconds,
              Vec2 now) {
  double spread = 0.0;
  for (const auto& [t, v] : samples)
    if (time - t <= seconds + 1e-9) spread = std::max(spread, Norm(v - now));
  return spread;
}

constexpr double kWindow = 2.0;  // VelocityEstimator's default window, s.

// (a) AMASE's aircraft: the estimate from their positions against the
// velocity AMASE reports (Groundspeed along Heading; no wind in the capture).
// They accelerate from 40 to 50 m/s in the first 6 s, which the 2 s window
// follows with a lag; with a steady velocity the two agree within 0.3 m/s
// (about 0.25 % of the speed: the bridge's spherical mapping and AMASE's
// own geodesy differ by that much).
TEST(VelocityOnAmaseTraffic, AircraftPositionsGiveTheirReportedVelocity) {
  MTMR_REQUIRE_SHARED(capture, "amase-TeamSearches-20s.bin");
  const std::vector<CaptureState> states = CaptureStates(*capture);
  ASSERT_GT(states.size(), 100u);
  amase::GeoFrame frame;  // Origin at the first state: a local tangent plane.
  frame.origin_latitude = states[0].location.latitude;
  frame.origin_longitude = states[0].location.longitude;
  sim::VelocityEstimator velocities;
  std::map<int64_t, std::vector<std::pair<double, Vec2>>> reported;
  std::vector<double> errors;
  std::vector<double> steady;
  for (const CaptureState& s : states) {
    const std::string id = "uav" + std::to_string(s.id);
    velocities.ObserveOne(id, s.time, frame.FromGeo({s.location.latitude, s.location.longitude}));
    const double h = s.heading * kPi / 180.0;
    const Vec2 v{s.groundspeed * std::sin(h), s.groundspeed * std::cos(h)};
    reported[s.id].emplace_back(s.time, v);
    if (!velocities.Known(id)) continue;
    const double error = Norm(velocities.Velocity(id) - v);
    const double spread = Spread(reported[s.id], s.time, kWindow, v);
    EXPECT_LE(error, spread + 0.3) << id << " at t = " << s.time;
    errors.push_back(error);
    if (spread < 0.05) {
      steady.push_back(error);
      EXPECT_LT(error, 0.3) << id << " at t = " << s.time;
    }
  }
  ASSERT_EQ(reported.size(), 3u);
  EXPECT_GE(errors.size(), 100u);
  EXPECT_GE(steady.size(), errors.size() / 2);
  std::printf(
      "aircraft: %zu estimates, error median %.2f, 95%% %.2f, max %.2f m/s; steady velocity "
      "(%zu): median %.2f, max %.2f m/s\n",
      errors.size(), Quantile(errors, 0.5), Quantile(errors, 0.95), Quantile(errors, 1.0),
      steady.size(), Quantile(steady, 0.5), Quantile(steady, 1.0));
}

// (b) The convoy and the intruders as AMASE moves them (the exported routes;
// AMASE reports them at Groundspeed 0), sampled at the capture's instant
// spacing (0.50 or 0.53 s) and passed through the geographic mapping both
// ways, as the bridge sees them.  On a straight leg the estimate is the
// route velocity; after a corner it lags by at most the change of velocity,
// for at most the window.
TEST(VelocityOnAmaseTraffic, ScriptedRoutesGiveTheRouteVelocity) {
  MTMR_REQUIRE_SHARED(capture, "amase-TeamSearches-20s.bin");
  Error error;
  const std::optional<sim::SimulationConfig> config = sim::LoadSimulationConfig(kConvoy, &error);
  ASSERT_TRUE(config.has_value()) << error;
  const std::vector<double> instants = CaptureInstants(*capture);
  ASSERT_GT(instants.size(), 30u);
  std::vector<double> steps;
  for (size_t i = 1; i < instants.size(); ++i) steps.push_back(instants[i] - instants[i - 1]);
  sim::KinematicWorld world(*config);
  const amase::GeoFrame frame;
  sim::VelocityEstimator velocities;
  double t = instants[0];
  world.Advance({}, t);
  std::map<std::string, std::vector<std::pair<double, Vec2>>> truths;
  std::vector<double> errors;
  std::vector<double> lags;  // Errors within a window after a corner.
  for (size_t k = 0; t < config->duration; ++k) {
    sim::WorldState seen = world.State();
    for (sim::EntityState& e : seen.entities) e.position = frame.FromGeo(frame.ToGeo(e.position));
    velocities.Observe(seen);
    for (const sim::EntityState& e : seen.entities) {
      const sim::VehicleSpec& spec = config->vehicles[config->FindVehicle(e.id)];
      if (spec.controlled || !spec.route || !e.present) continue;
      const Vec2 truth{e.speed * std::cos(e.heading), e.speed * std::sin(e.heading)};
      truths[e.id].emplace_back(seen.time, truth);
      if (!velocities.Known(e.id)) continue;
      const double err = Norm(velocities.Velocity(e.id) - truth);
      const double spread = Spread(truths[e.id], seen.time, kWindow, truth);
      EXPECT_LE(err, spread + 1e-3) << e.id << " at t = " << seen.time;
      if (spread == 0.0) {
        EXPECT_LT(err, 1e-3) << e.id << " at t = " << seen.time;
      } else {
        lags.push_back(err);
      }
      errors.push_back(err);
    }
    world.Advance({}, steps[k % steps.size()]);
    t += steps[k % steps.size()];
  }
  EXPECT_EQ(truths.size(), 3u);  // v1, v5, v6
  EXPECT_GT(errors.size(), 800u);
  EXPECT_LT(lags.size(), errors.size() / 20);
  std::printf(
      "routes: %zu estimates, %zu within a window after a corner (error median %.2f, max %.2f "
      "m/s), the others exact within 0.001 m/s\n",
      errors.size(), lags.size(), Quantile(lags, 0.5), Quantile(lags, 1.0));
}

TEST(VelocityEstimator, ObserveOneSkipsEarlierTimesAndRestartsAfterAJump) {
  sim::VelocityEstimator velocities(2.0, 100.0);
  EXPECT_FALSE(velocities.Known("a"));
  velocities.ObserveOne("a", 0.0, {0, 0});
  EXPECT_EQ(velocities.Velocity("a"), (Vec2{0, 0}));
  velocities.ObserveOne("a", 0.5, {5, 0});
  velocities.ObserveOne("a", 1.0, {10, 0});
  EXPECT_NEAR(velocities.Velocity("a").x, 10.0, 1e-12);
  velocities.ObserveOne("a", 0.7, {1000, 0});  // Earlier: ignored.
  EXPECT_NEAR(velocities.Velocity("a").x, 10.0, 1e-12);
  velocities.ObserveOne("b", 3.0, {0, 0});  // Another entity: "a" is kept.
  EXPECT_TRUE(velocities.Known("a"));
  velocities.ObserveOne("a", 1.5, {1000, 0});  // 990 m in 0.5 s: a new track.
  EXPECT_FALSE(velocities.Known("a"));
  velocities.ObserveOne("a", 2.0, {1000, 3});
  EXPECT_NEAR(velocities.Velocity("a").y, 6.0, 1e-12);
  EXPECT_NEAR(velocities.Velocity("a").x, 0.0, 1e-12);
}

}  // namespace
}  // namespace mtmr
