// The assignment rules (core/assignment.cc) and the paper's synthetic
// evaluation (experiments/): invariants of each rule, optimality against brute
// force, the qualitative claims, and reproducibility.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "core/file_util.h"
#include "experiments/experiments.h"
#include "experiments/random.h"
#include "mtmr/assignment.h"
#include "mtmr/check.h"
#include "mtmr/incremental.h"
#include "mtmr/info.h"
#ifdef MTMR_HAVE_REALIZE
#include "mtmr/realize.h"
#endif

namespace mtmr {
namespace {

using experiments::ExperimentOptions;
using experiments::ExperimentTable;
using experiments::GenerateProblem;
using experiments::GenerationOptions;
using experiments::Method;
using experiments::Problem;
using experiments::Random;

AssignmentOptions Rule(AssignmentRule rule, SettingTest test = SettingTest::kExact) {
  AssignmentOptions options;
  options.rule = rule;
  options.test = test;
  return options;
}

// A random small problem: 3..max_vehicles robots, up to max_offers offers.
Problem RandomProblem(uint64_t seed, int max_vehicles, int max_offers) {
  Random random(seed);
  GenerationOptions g;
  g.vehicles = static_cast<int>(random.UniformInt(3, max_vehicles));
  const int offers = static_cast<int>(random.UniformInt(1, max_offers));
  g.monitoring_tasks = static_cast<int>(random.UniformInt(0, offers));
  g.centroid_tasks = offers - g.monitoring_tasks;
  g.centroid_first = random.Bernoulli(0.5);
  return GenerateProblem(g, &random);
}

bool CompatibleFromScratch(const Scenario& setting, CheckMethod method = CheckMethod::kExact) {
  CheckOptions options;
  options.method = method;
  return Check(setting, options).compatible();
}

// The largest number of offers any assignment takes with a compatible
// setting, by trying every assignment (each offer declined or given any
// coalition of its size), each partial setting checked from scratch.
int BruteForceOptimum(const Team& team, const std::vector<TaskOffer>& offers) {
  int best = 0;
  AssignmentResult partial;
  std::function<void(size_t)> visit = [&](size_t k) {
    if (k == offers.size()) {
      best = std::max(best, partial.assigned());
      return;
    }
    OfferDecision declined;
    declined.offer = static_cast<int>(k);
    partial.decisions.push_back(declined);
    visit(k + 1);
    partial.decisions.pop_back();
    const int n = team.size(), size = offers[k].coalition_size;
    int pinned = 0;  // the offer's own robots, when it names them
    for (const std::string& id : offers[k].robots)
      for (int r = 0; r < n; ++r)
        if (team.robots[r].id == id) pinned |= 1 << r;
    // A relay's robot is never one of its ends (M(a, b, a) is not a task).
    int ends = 0;
    if (offers[k].kind == OfferKind::kRelay)
      for (const std::string& id : offers[k].between)
        for (int r = 0; r < n; ++r)
          if (team.robots[r].id == id) ends |= 1 << r;
    for (int mask = 0; mask < (1 << n); ++mask) {
      if (__builtin_popcount(mask) != size) continue;
      if (pinned != 0 && mask != pinned) continue;
      if (mask & ends) continue;
      OfferDecision d;
      d.offer = static_cast<int>(k);
      d.accepted = true;
      for (int r = 0; r < n; ++r)
        if (mask & (1 << r)) d.coalition.push_back(r);
      partial.decisions.push_back(d);
      if (CompatibleFromScratch(MakeSetting(team, offers, partial))) visit(k + 1);
      partial.decisions.pop_back();
    }
  };
  visit(0);
  return best;
}

// ---------------------------------------------------------------------------
// Value types and options.

TEST(AssignmentTest, HeaderExample) {
  Team team = MakeTeam({"v1", "v2", "v3"});
  const std::vector<TaskOffer> offers = {CentroidOffer("c1", 3), MonitoringOffer("m1", "t1")};
  AddTargets(offers, &team);
  const AssignmentResult synergy = Assign(team, offers, AssignmentOptions{}, nullptr);
  EXPECT_EQ(synergy.assigned(), 2) << synergy;
  EXPECT_EQ(synergy.decisions[1].coalition, std::vector<int>{0});  // least loaded, lowest index
  const AssignmentResult baseline = Assign(team, offers, Rule(AssignmentRule::kBaseline), nullptr);
  EXPECT_EQ(baseline.assigned(), 1) << baseline;
  std::ostringstream os;
  os << synergy.decisions[0] << "; " << baseline.decisions[1] << "; " << offers[0];
  EXPECT_EQ(os.str(), "offer 0: accepted by {0, 1, 2}; offer 1: declined; c1: centroid C3");
}

TEST(AssignmentTest, ValidityChecks) {
  std::string error;
  TaskOffer bad = MonitoringOffer("m", "");
  EXPECT_FALSE(bad.IsValid(&error));
  EXPECT_NE(error.find("target"), std::string::npos);
  EXPECT_FALSE(CentroidOffer("c", 4).IsValid(&error));
  EXPECT_TRUE(CentroidOffer("c", 2).IsValid(&error));
  Team team = MakeTeam({"v1", "v1"});
  EXPECT_FALSE(team.IsValid(&error));
  EXPECT_FALSE(Team{}.IsValid(&error));
  AssignmentOptions options;
  options.test = SettingTest::kCustom;
  EXPECT_FALSE(options.IsValid(&error));
  options.custom_test = [](const Scenario&) { return true; };
  EXPECT_TRUE(options.IsValid(&error));
  options.max_candidates = -1;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_EQ(ParseAssignmentRule("optimal"), AssignmentRule::kOptimal);
  EXPECT_FALSE(ParseAssignmentRule("greedy").has_value());
  EXPECT_EQ(ParseCoalitionPreference("lowest-index"), CoalitionPreference::kLowestIndex);
}

TEST(AssignmentTest, MakeTaskBuildsThePaperInstances) {
  Team team = MakeTeam({"v1", "v2", "v3"});
  const std::vector<TaskOffer> offers = {MonitoringOffer("m", "t"), CentroidOffer("c", 2)};
  AddTargets(offers, &team);
  const Task monitor = MakeTask(offers[0], team, {2});
  ASSERT_EQ(monitor.constraints.size(), 2u);
  EXPECT_EQ(monitor.constraints[0].instance.ToString(), "G(t)");
  EXPECT_EQ(monitor.constraints[1].instance.ToString(), "R(v3, t)");
  const Task centroid = MakeTask(offers[1], team, {0, 2});
  ASSERT_EQ(centroid.constraints.size(), 1u);
  EXPECT_EQ(centroid.constraints[0].instance.ToString(), "C2(v1, v3)");
}

// ---------------------------------------------------------------------------
// The rules' invariants on random problems.

TEST(AssignmentTest, BaselineNeverGivesARobotTwoTasks) {
  for (uint64_t seed = 0; seed < 200; ++seed) {
    const Problem p = RandomProblem(seed, 7, 14);
    const AssignmentResult r = Assign(p.team, p.offers, Rule(AssignmentRule::kBaseline), nullptr);
    for (int load : r.Loads(p.team.size())) EXPECT_LE(load, 1) << p << "\n" << r;
  }
}

TEST(AssignmentTest, SynergyAcceptedSetIsCompatibleFromScratch) {
  for (uint64_t seed = 0; seed < 200; ++seed) {
    const Problem p = RandomProblem(seed, 7, 16);
    for (CoalitionPreference preference :
         {CoalitionPreference::kLeastLoaded, CoalitionPreference::kLowestIndex}) {
      AssignmentOptions options = Rule(AssignmentRule::kSynergy);
      options.preference = preference;
      const AssignmentResult r = Assign(p.team, p.offers, options, nullptr);
      const Scenario setting = MakeSetting(p.team, p.offers, r);
      EXPECT_TRUE(CompatibleFromScratch(setting)) << p << "\n" << r;
      // Every decline is forced: no coalition of the offer's size fits.
      // Checked against the final setting, a superset of the one the offer
      // met: a row dependent on the smaller span is dependent on the larger.
      for (const OfferDecision& d : r.decisions) {
        if (d.accepted) continue;
        const TaskOffer& offer = p.offers[d.offer];
        for (int mask = 0; mask < (1 << p.team.size()); ++mask) {
          if (__builtin_popcount(mask) != offer.coalition_size) continue;
          std::vector<int> c;
          for (int i = 0; i < p.team.size(); ++i)
            if (mask & (1 << i)) c.push_back(i);
          Scenario more = setting;
          more.tasks.push_back(MakeTask(offer, p.team, c));
          EXPECT_FALSE(CompatibleFromScratch(more)) << p << "\n" << r << "\noffer " << d.offer;
        }
      }
    }
  }
}

TEST(AssignmentTest, SynergyPrefersFreeRobotsThenLeastLoaded) {
  Team team = MakeTeam({"v1", "v2", "v3", "v4", "v5"});
  const std::vector<TaskOffer> offers = {
      MonitoringOffer("m1", "t1"), MonitoringOffer("m2", "t2"), CentroidOffer("c1", 2),
      CentroidOffer("c2", 3),      MonitoringOffer("m3", "t3"), MonitoringOffer("m4", "t4")};
  AddTargets(offers, &team);
  Assigner assigner(team, AssignmentOptions{});
  EXPECT_EQ(assigner.Offer(offers[0]).coalition, std::vector<int>({0}));
  EXPECT_EQ(assigner.Offer(offers[1]).coalition, std::vector<int>({1}));
  EXPECT_EQ(assigner.Offer(offers[2]).coalition, std::vector<int>({2, 3}));  // both free
  // C3: only v5 is free; two busy robots of load 1, lowest indices.
  EXPECT_EQ(assigner.Offer(offers[3]).coalition, std::vector<int>({0, 1, 4}));
  // Loads 2, 2, 1, 1, 1: v3 is the first of the least loaded, and R(v3, t3)
  // is independent of e1, e2, e3 + e4, e1 + e2 + e5.
  EXPECT_EQ(assigner.Offer(offers[4]).coalition, std::vector<int>({2}));
  EXPECT_EQ(assigner.loads(), std::vector<int>({2, 2, 2, 1, 1}));
  // Five rows on five robots: the setting is full.
  EXPECT_FALSE(assigner.Offer(offers[5]).accepted);
  EXPECT_EQ(assigner.result().assigned(), 5);
  // The baseline takes m1, m2, c1 and declines c2 (one robot free), then m3.
  const AssignmentResult baseline =
      Assign(team, offers, Rule(AssignmentRule::kBaseline), nullptr);
  EXPECT_EQ(baseline.assigned(), 4) << baseline;
  EXPECT_EQ(baseline.decisions[4].coalition, std::vector<int>({4}));
}

TEST(AssignmentTest, OptimalAtLeastSynergyAtLeastBaseline) {
  for (uint64_t seed = 0; seed < 300; ++seed) {
    const Problem p = RandomProblem(1000 + seed, 7, 18);
    const int baseline = Assign(p.team, p.offers, Rule(AssignmentRule::kBaseline), nullptr).assigned();
    const int synergy = Assign(p.team, p.offers, Rule(AssignmentRule::kSynergy), nullptr).assigned();
    AssignmentSummary summary;
    const AssignmentResult optimal =
        Assign(p.team, p.offers, Rule(AssignmentRule::kOptimal), &summary);
    EXPECT_TRUE(summary.proven_optimal);
    EXPECT_GE(optimal.assigned(), synergy) << p;
    EXPECT_GE(synergy, baseline) << p;
    EXPECT_TRUE(CompatibleFromScratch(MakeSetting(p.team, p.offers, optimal))) << p << optimal;
    ASSERT_EQ(optimal.decisions.size(), p.offers.size());
  }
}

// ---------------------------------------------------------------------------
// Optimal against brute force.

struct HandCase {
  int robots;
  std::vector<TaskOffer> offers;
  int optimum;  // known by hand
};

TEST(AssignmentTest, OptimalIsOptimalOnHandCases) {
  const std::vector<HandCase> cases = {
      // Three C3 offers on three robots: one row (1,1,1) only.
      {3, {CentroidOffer("a", 3), CentroidOffer("b", 3), CentroidOffer("c", 3)}, 1},
      // C3 + three monitors on three robots: rank 3.
      {3,
       {CentroidOffer("a", 3), MonitoringOffer("b", "t1"), MonitoringOffer("c", "t2"),
        MonitoringOffer("d", "t3")},
       3},
      // Two robots can hold only one C2 row (1,1) plus one monitor.
      {2, {CentroidOffer("a", 2), CentroidOffer("b", 2), MonitoringOffer("c", "t1")}, 2},
      // Online synergy takes C2(v1,v2) and C2(v3,v4) ... all fit: rank 4.
      {4,
       {CentroidOffer("a", 2), CentroidOffer("b", 2), CentroidOffer("c", 2),
        CentroidOffer("d", 2), CentroidOffer("e", 2)},
       4},
      // Three C2 on three robots: the triangle's rows are independent.
      {3, {CentroidOffer("a", 2), CentroidOffer("b", 2), CentroidOffer("c", 2)}, 3},
      // One monitor: one task whatever the team.
      {4, {MonitoringOffer("a", "t1")}, 1},
  };
  for (const HandCase& c : cases) {
    std::vector<std::string> ids;
    for (int i = 0; i < c.robots; ++i) ids.push_back("v" + std::to_string(i + 1));
    Team team = MakeTeam(ids);
    AddTargets(c.offers, &team);
    const int optimal = Assign(team, c.offers, Rule(AssignmentRule::kOptimal), nullptr).assigned();
    EXPECT_EQ(optimal, c.optimum) << c.robots << " robots";
    EXPECT_EQ(BruteForceOptimum(team, c.offers), c.optimum) << c.robots << " robots";
  }
}

TEST(AssignmentTest, OptimalMatchesBruteForceOnRandomSmallCases) {
  for (uint64_t seed = 0; seed < 40; ++seed) {
    Problem p = RandomProblem(5000 + seed, 4, 5);
    const int optimal = Assign(p.team, p.offers, Rule(AssignmentRule::kOptimal), nullptr).assigned();
    EXPECT_EQ(optimal, BruteForceOptimum(p.team, p.offers)) << p;
  }
}

// ---------------------------------------------------------------------------
// The online assigner over time: tasks end, targets appear, offers name
// their robots, relays, an extra test.

TEST(Assigner, RemoveFreesTheRobotsForALaterOffer) {
  Assigner assigner(MakeTeam({"v1", "v2"}), AssignmentOptions{});
  EXPECT_TRUE(assigner.Offer(CentroidOffer("a", 2)).accepted);
  // C2(v1, v2) twice is a duplicate row: declined while "a" is held.
  EXPECT_FALSE(assigner.Offer(CentroidOffer("b", 2)).accepted);
  EXPECT_TRUE(assigner.Holds("a"));
  EXPECT_EQ(assigner.loads(), (std::vector<int>{1, 1}));
  assigner.Remove("a");
  EXPECT_FALSE(assigner.Holds("a"));
  EXPECT_EQ(assigner.loads(), (std::vector<int>{0, 0}));
  const OfferDecision& again = assigner.Offer(CentroidOffer("b", 2));
  EXPECT_TRUE(again.accepted) << again;
  EXPECT_TRUE(assigner.compatible());
  // The history keeps every decision, the removed one included.
  EXPECT_EQ(assigner.result().decisions.size(), 3u);
  EXPECT_EQ(assigner.summary().assigned, 2);
}

TEST(Assigner, RemovedTaskLeavesTheSettingOfTheGraphTest) {
  // The graph test sees the held tasks only: after Remove, the duplicate
  // centroid is no longer one.
  Assigner assigner(MakeTeam({"v1", "v2"}), Rule(AssignmentRule::kSynergy, SettingTest::kGraph));
  EXPECT_TRUE(assigner.Offer(CentroidOffer("a", 2)).accepted);
  EXPECT_FALSE(assigner.Offer(CentroidOffer("b", 2)).accepted);
  assigner.Remove("a");
  EXPECT_TRUE(assigner.Offer(CentroidOffer("b", 2)).accepted);
}

TEST(Assigner, AddTargetLetsLaterOffersNameIt) {
  Assigner assigner(MakeTeam({"v1", "v2"}), AssignmentOptions{});
  Target t1;
  t1.id = "t1";
  assigner.AddTarget(t1);
  ASSERT_EQ(assigner.team().targets.size(), 1u);
  const OfferDecision& d = assigner.Offer(MonitoringOffer("m1", "t1"));
  EXPECT_TRUE(d.accepted);
  EXPECT_EQ(d.coalition, std::vector<int>{0});
  // A relay between the new target and a robot: M(t1, v1, v2) is v2's row.
  const OfferDecision& relay = assigner.Offer(RelayOffer("r", "t1", "v1"));
  EXPECT_TRUE(relay.accepted) << relay;
  EXPECT_EQ(relay.coalition, std::vector<int>{1});
}

TEST(IncrementalChecker, AddTargetMakesTasksOnItCheckable) {
  IncrementalChecker checker(BuiltinUavDomain(), {"v1"}, {});
  checker.AddTarget("t9");
  Task task = MakeTask(MonitoringOffer("m", "t9"), MakeTeam({"v1"}), {0});
  EXPECT_TRUE(checker.CanAdd(task));
  checker.Add(task);
  EXPECT_FALSE(checker.CanAdd(task));  // R(v1, t9) twice
}

TEST(Assigner, OfferWithItsOwnRobotsTriesOnlyThem) {
  AssignmentOptions options;
  Assigner assigner(MakeTeam({"v1", "v2", "v3"}), options);
  TaskOffer c = CentroidOffer("c", 2);
  c.robots = {"v3", "v2"};
  const OfferDecision& d = assigner.Offer(c);
  EXPECT_TRUE(d.accepted);
  EXPECT_EQ(d.coalition, (std::vector<int>{1, 2}));
  TaskOffer same = CentroidOffer("d", 2);
  same.robots = {"v2", "v3"};
  EXPECT_FALSE(assigner.Offer(same).accepted);  // its only coalition is taken
  std::ostringstream os;
  os << c;
  EXPECT_EQ(os.str(), "c: centroid C2 by v3 v2");
}

TEST(Assigner, RelayOffersBuildMAndAreValidated) {
  Team team = MakeTeam({"v1", "v2"});
  TaskOffer relay = RelayOffer("r", "a", "b");
  relay.range = 30.0;
  const Task task = MakeTask(relay, team, {1});
  ASSERT_EQ(task.constraints.size(), 1u);
  EXPECT_EQ(task.constraints[0].instance.ToString(), "M(a, b, v2)");
  EXPECT_EQ(task.type, TaskType::kRelay);
  EXPECT_EQ(task.between, (std::vector<std::string>{"a", "b"}));
  std::string error;
  EXPECT_TRUE(relay.IsValid(&error)) << error;
  EXPECT_FALSE(RelayOffer("r", "a", "a").IsValid(&error));
  TaskOffer two = RelayOffer("r", "a", "b");
  two.coalition_size = 2;
  EXPECT_FALSE(two.IsValid(&error));
  TaskOffer both = CentroidOffer("c", 2);
  both.at_point = Vec2{0, 0};
  both.at_entity = "base";
  EXPECT_FALSE(both.IsValid(&error));
  EXPECT_NE(error.find("exclude"), std::string::npos) << error;
}

// M(v1, v2, v1) names v1 twice: no rule gives a relay offer to one of its
// ends, even when that is the only robot left (found by an independent
// brute-force judge, issue 26).
TEST(Assigner, RelayCoalitionNeverIncludesAnEnd) {
  for (AssignmentRule rule :
       {AssignmentRule::kBaseline, AssignmentRule::kSynergy, AssignmentRule::kOptimal}) {
    SCOPED_TRACE(AssignmentRuleName(rule));
    const std::vector<TaskOffer> between_the_two = {RelayOffer("r", "v1", "v2")};
    const AssignmentResult two =
        Assign(MakeTeam({"v1", "v2"}), between_the_two, Rule(rule), nullptr);
    ASSERT_EQ(two.decisions.size(), 1u);
    EXPECT_FALSE(two.decisions[0].accepted) << two;
    const AssignmentResult three =
        Assign(MakeTeam({"v1", "v2", "v3"}), between_the_two, Rule(rule), nullptr);
    ASSERT_EQ(three.decisions.size(), 1u);
    EXPECT_TRUE(three.decisions[0].accepted) << three;
    EXPECT_EQ(three.decisions[0].coalition, std::vector<int>{2}) << three;
  }
  std::string error;
  TaskOffer pinned_to_an_end = RelayOffer("r", "v1", "v2");
  pinned_to_an_end.robots = {"v2"};
  EXPECT_FALSE(pinned_to_an_end.IsValid(&error));
  EXPECT_NE(error.find("cannot be one of the ends"), std::string::npos) << error;
}

TEST(Assigner, ExtraTestMustAlsoAccept) {
  AssignmentOptions options;
  int asked = 0;
  // Refuses every setting in which v1 holds the candidate task.
  options.extra_test = [&asked](const Scenario& setting) {
    ++asked;
    const Task& candidate = setting.tasks.back();
    return std::find(candidate.robots.begin(), candidate.robots.end(), "v1") ==
           candidate.robots.end();
  };
  Assigner assigner(MakeTeam({"v1", "v2", "v3"}), options);
  const OfferDecision& d = assigner.Offer(CentroidOffer("c", 2));
  EXPECT_TRUE(d.accepted);
  EXPECT_EQ(d.coalition, (std::vector<int>{1, 2}));
  EXPECT_EQ(asked, 3);  // {v1, v2}, {v1, v3} refused, then {v2, v3}
  EXPECT_EQ(assigner.summary().setting_tests, 6);
}

TEST(AssignmentTest, OptimalMatchesBruteForceWithRelaysAndOwnRobots) {
  for (uint64_t seed = 0; seed < 30; ++seed) {
    Problem p = RandomProblem(7000 + seed, 4, 5);
    Random random(seed);
    for (TaskOffer& offer : p.offers) {
      if (offer.kind == OfferKind::kMonitoring && random.UniformInt(0, 2) == 0) {
        // A relay between the target and a robot.
        const std::string robot = p.team.robots[random.UniformInt(0, p.team.size() - 1)].id;
        offer = RelayOffer(offer.id, offer.target, robot);
      } else if (random.UniformInt(0, 3) == 0) {
        offer.robots.clear();
        for (int r = 0; r < offer.coalition_size; ++r) offer.robots.push_back(p.team.robots[r].id);
      }
    }
    const int optimal = Assign(p.team, p.offers, Rule(AssignmentRule::kOptimal), nullptr).assigned();
    EXPECT_EQ(optimal, BruteForceOptimum(p.team, p.offers)) << p;
  }
}

// ---------------------------------------------------------------------------
// The graph checker decides like the exact one.

TEST(AssignmentTest, GraphMethodGivesTheSameAssignments) {
  for (uint64_t seed = 0; seed < 25; ++seed) {
    const Problem p = RandomProblem(9000 + seed, 5, 8);
    AssignmentSummary summary;
    const AssignmentResult exact = Assign(p.team, p.offers, Rule(AssignmentRule::kSynergy), nullptr);
    const AssignmentResult graph =
        Assign(p.team, p.offers, Rule(AssignmentRule::kSynergy, SettingTest::kGraph), &summary);
    EXPECT_EQ(exact, graph) << p;
    EXPECT_EQ(summary.limit_reached, 0);
    EXPECT_TRUE(CompatibleFromScratch(MakeSetting(p.team, p.offers, graph), CheckMethod::kGraph));
  }
}

ExperimentOptions SmallRun(int iterations, uint64_t seed) {
  ExperimentOptions options;
  options.iterations = iterations;
  options.seed = seed;
  return options;
}

TEST(ExperimentsTest, GraphMethodGivesTheSameTableOnASmallRun) {
  ExperimentOptions options = SmallRun(6, 3);
  options.max_vehicles = 5;
  std::string error;
  const auto exact = experiments::RunExperiment("fig1-monitoring-heavy", options, &error);
  options.method = SettingTest::kGraph;
  const auto graph = experiments::RunExperiment("fig1-monitoring-heavy", options, &error);
  ASSERT_TRUE(exact && graph) << error;
  EXPECT_EQ(exact->ToCsv(), graph->ToCsv());
}

// ---------------------------------------------------------------------------
// The experiments.

TEST(ExperimentsTest, RandomIsReproducibleAndInRange) {
  Random a(7), b(7);
  for (int i = 0; i < 1000; ++i) {
    const int64_t x = a.UniformInt(3, 7);
    EXPECT_EQ(x, b.UniformInt(3, 7));
    EXPECT_GE(x, 3);
    EXPECT_LE(x, 7);
    const double u = a.Uniform01();
    EXPECT_EQ(u, b.Uniform01());
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
  // std::mt19937_64's sequence is fixed by the standard (10000th output).
  std::mt19937_64 engine;
  engine.discard(9999);
  EXPECT_EQ(engine(), 9981545732273789042ULL);
}

TEST(ExperimentsTest, GenerationAlternatesAndGivesEachMonitorItsOwnTarget) {
  GenerationOptions g;
  g.vehicles = 4;
  g.monitoring_tasks = 5;
  g.centroid_tasks = 2;
  Random random(11);
  const Problem p = GenerateProblem(g, &random);
  std::string kinds;
  for (const TaskOffer& o : p.offers) kinds += o.kind == OfferKind::kCentroid ? 'C' : 'M';
  EXPECT_EQ(kinds, "CMCMMMM");
  std::vector<std::string> targets;
  for (const TaskOffer& o : p.offers) {
    EXPECT_TRUE(o.IsValid(nullptr)) << o;
    if (o.kind == OfferKind::kMonitoring) targets.push_back(o.target);
  }
  std::sort(targets.begin(), targets.end());
  EXPECT_EQ(std::unique(targets.begin(), targets.end()), targets.end());
  EXPECT_EQ(p.team.targets.size(), 5u);
  EXPECT_TRUE(p.team.IsValid(nullptr));
  Random again(11);
  EXPECT_EQ(GenerateProblem(g, &again), p);
}

TEST(ExperimentsTest, UnknownNameAndBadOptionsAreErrors) {
  std::string error;
  EXPECT_FALSE(experiments::RunExperiment("fig3", SmallRun(1, 1), &error));
  EXPECT_NE(error.find("unknown experiment"), std::string::npos);
  ExperimentOptions options = SmallRun(0, 1);
  EXPECT_FALSE(experiments::RunExperiment("fig1-balanced", options, &error));
  EXPECT_NE(error.find("iterations"), std::string::npos);
}

double Column(const ExperimentTable& t, const ExperimentTable::Row& row, Method method, bool std) {
  const size_t m = std::find(t.methods.begin(), t.methods.end(), method) - t.methods.begin();
  EXPECT_LT(m, t.methods.size());
  return std ? row.std[m] : row.mean[m];
}

TEST(ExperimentsTest, FixedSeedKeepsTheQualitativeClaims) {
  std::string error;
  const ExperimentOptions options = SmallRun(40, 1);
  for (const std::string& name : experiments::ExperimentNames()) {
    const auto table = experiments::RunExperiment(name, options, &error);
    ASSERT_TRUE(table) << error;
    ASSERT_FALSE(table->rows.empty());
    for (const auto& row : table->rows) {
      // Synergy >= baseline everywhere; optimal >= synergy.
      EXPECT_GE(Column(*table, row, Method::kSynergy, false),
                Column(*table, row, Method::kBaseline, false))
          << name << " x=" << row.x;
      EXPECT_GE(Column(*table, row, Method::kOptimal, false),
                Column(*table, row, Method::kSynergy, false))
          << name << " x=" << row.x;
    }
    if (name == "fig1-monitoring-heavy") {
      // About 1.5x (ours: more) with near-zero deviation.
      for (const auto& row : table->rows) {
        EXPECT_GE(Column(*table, row, Method::kSynergy, false),
                  1.4 * Column(*table, row, Method::kBaseline, false))
            << "x=" << row.x;
        EXPECT_LE(Column(*table, row, Method::kSynergy, true), 0.1) << "x=" << row.x;
      }
    }
    if (name == "fig2-ratio") {
      // The gap grows as the monitoring share falls: 25:0 (first row)
      // against 0:25 (last row).
      const auto& first = table->rows.front();
      const auto& last = table->rows.back();
      EXPECT_EQ(first.x, 25);
      EXPECT_EQ(last.x, 0);
      const double gap_first = Column(*table, first, Method::kSynergy, false) -
                               Column(*table, first, Method::kBaseline, false);
      const double gap_last = Column(*table, last, Method::kSynergy, false) -
                              Column(*table, last, Method::kBaseline, false);
      EXPECT_GT(gap_last, gap_first + 2.0);
    }
    if (name == "fig2-growth") {
      // Equal at the first offers, synergy ahead later.
      const auto& first = table->rows.front();
      EXPECT_EQ(Column(*table, first, Method::kSynergy, false),
                Column(*table, first, Method::kBaseline, false));
      const auto& last = table->rows.back();
      EXPECT_GT(Column(*table, last, Method::kSynergy, false),
                Column(*table, last, Method::kBaseline, false) + 1.0);
    }
  }
}

TEST(ExperimentsTest, SameSeedSameCsvBytesDifferentSeedsDiffer) {
  std::string error;
  for (const std::string& name : experiments::ExperimentNames()) {
    const auto a = experiments::RunExperiment(name, SmallRun(8, 42), &error);
    const auto b = experiments::RunExperiment(name, SmallRun(8, 42), &error);
    const auto c = experiments::RunExperiment(name, SmallRun(8, 43), &error);
    ASSERT_TRUE(a && b && c) << error;
    EXPECT_EQ(a->ToCsv(), b->ToCsv()) << name;
    EXPECT_NE(a->ToCsv(), c->ToCsv()) << name;
  }
}

TEST(ExperimentsTest, CsvHasTheDocumentedColumns) {
  std::string error;
  const auto t = experiments::RunExperiment("fig1-balanced", SmallRun(30, 1), &error);
  ASSERT_TRUE(t) << error;
  const std::string csv = t->ToCsv();
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "vehicles,baseline_mean,baseline_std,synergy_mean,synergy_std,optimal_mean,"
            "optimal_std,samples");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + static_cast<long>(t->rows.size()));
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(ExperimentsTest, WritesAtomicallyAndPlotsReproducibly) {
  char dir_template[] = "/tmp/mtmr_experiments_test_XXXXXX";
  ASSERT_NE(::mkdtemp(dir_template), nullptr);
  const std::string dir = dir_template;
  std::string error;
  const auto t = experiments::RunExperiment("fig1-balanced", SmallRun(10, 1), &error);
  ASSERT_TRUE(t) << error;
  const std::string csv = dir + "/fig1-balanced.csv";
  ASSERT_TRUE(internal::WriteFileAtomically(csv, t->ToCsv(), &error)) << error;
  EXPECT_EQ(ReadAll(csv), t->ToCsv());
  EXPECT_FALSE(internal::WriteFileAtomically(dir + "/missing/x.csv", "x", &error));
  const experiments::PlotOptions plot = experiments::DefaultPlotOptions();
  std::string message;
  if (!experiments::PlotTable(*t, csv, dir + "/a", plot, &message)) {
    GTEST_SKIP() << message;
  }
  ASSERT_TRUE(experiments::PlotTable(*t, csv, dir + "/b", plot, &message)) << message;
  for (const char* ext : {".png", ".svg"}) {
    const std::string a = ReadAll(dir + "/a" + ext), b = ReadAll(dir + "/b" + ext);
    EXPECT_FALSE(a.empty()) << ext;
    EXPECT_EQ(a, b) << ext << ": same inputs must give the same bytes";
  }
  experiments::PlotOptions missing = plot;
  missing.python = dir + "/no-python";
  EXPECT_FALSE(experiments::PlotTable(*t, csv, dir + "/c", missing, &message));
  EXPECT_NE(message.find("plot skipped"), std::string::npos);
  for (const char* f : {"/fig1-balanced.csv", "/a.png", "/a.svg", "/b.png", "/b.svg"})
    std::remove((dir + f).c_str());
  ::rmdir(dir.c_str());
}

#ifdef MTMR_HAVE_REALIZE
// ---------------------------------------------------------------------------
// Numeric synergy: Realize decides, so slack admits what the symbolic check
// refuses.

TEST(NumericSynergyTest, SlackLetsOneRobotMonitorTwoNearbyTargets) {
  Team team = MakeTeam({"v1"});
  team.robots[0].start = Vec2{0.0, 0.0};
  std::vector<TaskOffer> offers = {MonitoringOffer("m1", "t1"), MonitoringOffer("m2", "t2")};
  for (TaskOffer& o : offers) o.range = 5.0;
  AddTargets(offers, &team);
  team.targets[0].position = Vec2{10.0, 0.0};
  team.targets[1].position = Vec2{14.0, 0.0};
  AssignmentOptions numeric;
  numeric.test = SettingTest::kCustom;
  numeric.custom_test = [](const Scenario& s) {
    RealizeOptions options;
    options.symbolic_cross_check = false;
    return Realize(s, options, nullptr).realized();
  };
  const AssignmentResult r = Assign(team, offers, numeric, nullptr);
  EXPECT_EQ(r.assigned(), 2) << r;
  // The symbolic rules take one: R(v1, t1) and R(v1, t2) are dependent.
  EXPECT_EQ(Assign(team, offers, AssignmentOptions{}, nullptr).assigned(), 1);
  // Far apart, Realize refuses too.
  team.targets[1].position = Vec2{40.0, 0.0};
  EXPECT_EQ(Assign(team, offers, numeric, nullptr).assigned(), 1);
}

TEST(NumericSynergyTest, ColumnIsReproducibleAndRealized) {
  ExperimentOptions options = SmallRun(4, 5);
  options.numeric = true;
  options.max_vehicles = 4;
  std::string error;
  const auto a = experiments::RunExperiment("fig1-balanced", options, &error);
  const auto b = experiments::RunExperiment("fig1-balanced", options, &error);
  ASSERT_TRUE(a && b) << error;
  EXPECT_EQ(a->ToCsv(), b->ToCsv());
  EXPECT_NE(a->ToCsv().find("numeric_mean"), std::string::npos);
}

TEST(NumericSynergyTest, TablesDoNotDependOnTheNumberOfThreads) {
  ExperimentOptions options = SmallRun(6, 3);
  options.numeric = true;
  options.fig2_tasks = 6;
  options.numeric_ratio_iterations = 2;
  std::string error;
  for (const char* name : {"fig1-saturated", "fig2-growth", "fig2-ratio"}) {
    options.threads = 1;
    const auto one = experiments::RunExperiment(name, options, &error);
    options.threads = 3;
    const auto three = experiments::RunExperiment(name, options, &error);
    ASSERT_TRUE(one && three) << error;
    EXPECT_EQ(one->ToCsv(), three->ToCsv()) << name;
  }
  options.threads = -1;
  EXPECT_FALSE(options.IsValid(&error));
}
#endif

}  // namespace
}  // namespace mtmr
