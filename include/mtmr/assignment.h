// Task assignment: tasks are offered one at a time to a team, and a rule
// decides for each whether to take it and with which coalition (issue 4,
// docs/experiments.md).
//
//   baseline  single-tasking: a robot that has a task takes no other;
//   synergy   a robot may take further tasks while the whole setting stays
//             compatible (IncrementalChecker, the graph checker, or a custom
//             test such as Realize), preferring free robots, then the
//             least-loaded ones, ties broken by robot index;
//   optimal   the largest number of the offers any compatible assignment
//             could take (exact branch and bound with IncrementalChecker).
//
// An offer is a requirement (kind and coalition size, plus its own target for
// monitoring); the rule chooses the robots.
//
// Example:
//   mtmr::Team team = mtmr::MakeTeam({"v1", "v2", "v3"});
//   std::vector<mtmr::TaskOffer> offers = {mtmr::CentroidOffer("c1", 3),
//                                          mtmr::MonitoringOffer("m1", "t1")};
//   mtmr::AddTargets(offers, &team);          // t1 becomes an uncontrolled entity
//   mtmr::AssignmentOptions options;          // synergy, exact checker
//   mtmr::AssignmentResult result = mtmr::Assign(team, offers, options, nullptr);
//   std::cout << result.assigned() << "\n";   // 2: v1 monitors t1 and joins C3
#ifndef MTMR_ASSIGNMENT_H_
#define MTMR_ASSIGNMENT_H_

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "mtmr/check.h"
#include "mtmr/scenario.h"
#include "mtmr/vec2.h"

namespace mtmr {

enum class OfferKind {
  kMonitoring,  // {G(t), R(v, t)}: one robot v near its own target t.
  kCentroid,    // {C2(a, b)} or {C3(a, b, c)}: a coalition holds its centroid.
  kRelay,       // {M(a, b, v)}: one robot v keeps a link between entities a and b.
};
const char* OfferKindName(OfferKind kind);  // "monitoring", "centroid", "relay"
std::ostream& operator<<(std::ostream& os, OfferKind kind);

// A task offered to the team: what it needs, and who may do it.
struct TaskOffer {
  // Unique among the offers an Assigner currently holds: "o3".  An id whose
  // offer was declined or removed may be offered again.
  std::string id;
  OfferKind kind = OfferKind::kMonitoring;
  // Monitoring and relay: 1.  Centroid: 2 or 3 (C2 / C3).
  int coalition_size = 1;
  // Monitoring: the id of the monitored target, an uncontrolled entity of the
  // Team.  Empty for the other kinds.
  std::string target;
  // Relay: the two entities (robots or targets of the Team) the robot links.
  // Empty for the other kinds.
  std::vector<std::string> between;
  // When not empty: the coalition, by robot id, coalition_size of them; the
  // rules try only it.  Default empty: the rule chooses.
  std::vector<std::string> robots;
  // Physical data, read only by custom and extra setting tests (numeric
  // synergy via Realize); the symbolic tests ignore them.
  std::optional<double> range;         // Monitoring, relay: metres; unset = none.
  bool line_of_sight = false;          // Monitoring, relay.
  std::optional<Vec2> at_point;        // Centroid: the point to hold.
  std::string at_entity;               // Centroid: or the entity whose position to hold.
  std::optional<double> tolerance;     // Centroid: metres.
  // Where the offer was written (a scenario file's task), copied into the
  // Task for messages.  Default: no location.
  Location location;

  // True when the fields fit the kind (size 1 and a target for monitoring,
  // size 2 or 3 and no target for a centroid, size 1 and two distinct
  // `between` ids for a relay, positive range/tolerance, at most one of
  // at_point/at_entity, `robots` empty or coalition_size distinct ids);
  // otherwise false and *error (if not null) says why.
  bool IsValid(std::string* error) const;
};
bool operator==(const TaskOffer& a, const TaskOffer& b);
bool operator!=(const TaskOffer& a, const TaskOffer& b);
// "o3: centroid C3" / "o4: monitoring t4".
std::ostream& operator<<(std::ostream& os, const TaskOffer& offer);

// Shorthands for offers without physical data.
TaskOffer MonitoringOffer(const std::string& id, const std::string& target);
TaskOffer CentroidOffer(const std::string& id, int coalition_size);
TaskOffer RelayOffer(const std::string& id, const std::string& a, const std::string& b);

// The team and the world it works in: the robots the offers go to, and the
// uncontrolled entities (targets), obstacles and workspace the tasks refer
// to.  Robot and target ids are distinct.
struct Team {
  std::vector<Robot> robots;
  std::vector<Target> targets;
  std::vector<Obstacle> obstacles;     // Read by custom tests only.
  std::optional<Workspace> workspace;  // Read by custom tests only.

  int size() const { return static_cast<int>(robots.size()); }
  // True when there is at least one robot and every id is distinct and
  // non-empty; otherwise false and *error (if not null) says why.
  bool IsValid(std::string* error) const;
};
// A team of robots with these ids, no starts, and no targets.
Team MakeTeam(const std::vector<std::string>& robot_ids);
// Adds every monitoring offer's target that the team does not list yet
// (without a position).
void AddTargets(const std::vector<TaskOffer>& offers, Team* team);

enum class AssignmentRule { kBaseline, kSynergy, kOptimal };
const char* AssignmentRuleName(AssignmentRule rule);  // "baseline", ...
std::optional<AssignmentRule> ParseAssignmentRule(const std::string& name);

// How the synergy rule decides that a candidate setting is acceptable.
enum class SettingTest {
  kExact,   // IncrementalChecker: the exact rank condition, incrementally.
  kGraph,   // Check(setting, {method = kGraph}) from scratch on each candidate.
  kCustom,  // AssignmentOptions::custom_test (e.g. Realize: numeric synergy).
};
const char* SettingTestName(SettingTest test);  // "exact", "graph", "custom"

// The order in which the synergy (and baseline) rule tries the coalitions of
// the required size.
enum class CoalitionPreference {
  // Fewest robots that already have a task, then the smallest total load,
  // then the smallest largest load, then the lexicographically smallest robot
  // indices.  The "free robots first, then the least loaded".
  kLeastLoaded,
  // Lexicographic order of robot indices only ("first fit").
  kLowestIndex,
};
const char* CoalitionPreferenceName(CoalitionPreference preference);
std::optional<CoalitionPreference> ParseCoalitionPreference(const std::string& name);

// A candidate setting test: true when `setting` (the team, every task taken so
// far, and the candidate task last) is acceptable.
using CustomSettingTest = std::function<bool(const Scenario& setting)>;

struct AssignmentOptions {
  // Which rule decides.  Default kSynergy.
  AssignmentRule rule = AssignmentRule::kSynergy;
  // Synergy only: how a candidate setting is tested.  Default kExact.
  SettingTest test = SettingTest::kExact;
  // Synergy with test == kCustom: the test.  Must be set then.  Default empty.
  CustomSettingTest custom_test;
  // Synergy: when set, a candidate the setting test accepts must pass this
  // test too (e.g. the simulation's numeric test at the robots' current
  // positions after the exact test).  Default empty: none.
  CustomSettingTest extra_test;
  // Baseline and synergy: the order in which coalitions are tried.  Default
  // kLeastLoaded.  (For the baseline every free coalition is alike, so this
  // only chooses which free robots take the task.)
  CoalitionPreference preference = CoalitionPreference::kLeastLoaded;
  // Synergy: try at most this many coalitions per offer, in preference order,
  // before declining it; 0 = all.  Default 0.  Useful with expensive custom
  // tests.  Must be >= 0.
  int max_candidates = 0;
  // Synergy with test == kGraph: the options of each graph check (its method
  // is forced to kGraph).  A check that hits a limit counts as incompatible
  // and is counted in AssignmentSummary::limit_reached.
  CheckOptions graph_options;
  // Optimal: stop the search after this many nodes; the result is then the
  // best found and AssignmentSummary::proven_optimal is false.  Default
  // 20,000,000, far beyond what the experiments need.  Must be >= 1.
  int64_t max_optimal_nodes = 20000000;

  // True when every field is within its documented range; otherwise false
  // and *error (if not null) says which field.
  bool IsValid(std::string* error) const;
};

// What happened to one offer.
struct OfferDecision {
  int offer = -1;  // Index into the offers, in offer order.
  bool accepted = false;
  // Robot indices into Team::robots, increasing; empty when declined.
  std::vector<int> coalition;
};
bool operator==(const OfferDecision& a, const OfferDecision& b);
bool operator!=(const OfferDecision& a, const OfferDecision& b);
// "offer 3: accepted by {0, 2}" / "offer 4: declined".
std::ostream& operator<<(std::ostream& os, const OfferDecision& decision);

struct AssignmentResult {
  // One per offer, in offer order.
  std::vector<OfferDecision> decisions;

  // Number of accepted offers.
  int assigned() const;
  // Number of accepted offers among the first `offers` decisions.
  int AssignedAfter(int offers) const;
  // Tasks per robot, for a team of `robots` robots.
  std::vector<int> Loads(int robots) const;
};
bool operator==(const AssignmentResult& a, const AssignmentResult& b);
bool operator!=(const AssignmentResult& a, const AssignmentResult& b);
std::ostream& operator<<(std::ostream& os, const AssignmentResult& result);

// Statistics of one run (not part of the deterministic result).
struct AssignmentSummary {
  int offers = 0;
  int assigned = 0;
  int64_t setting_tests = 0;  // Compatibility queries (CanAdd, Check, custom).
  int64_t limit_reached = 0;  // Graph checks that hit a limit.
  int64_t nodes = 0;          // Optimal: branch-and-bound nodes.
  bool proven_optimal = true; // Optimal: false when max_optimal_nodes stopped it.
  double seconds = 0.0;

  // One line.
  std::string BriefReport() const;
};

// The mtmr::Task an offer becomes when `coalition` (robot indices, the
// offer's size of them) takes it.  Monitoring: {G(t), R(v, t)} with the
// offer's range and sight; centroid: {C2} / {C3} at the offer's point.  Task
// id = offer id.  Asserts the sizes match.
Task MakeTask(const TaskOffer& offer, const Team& team, const std::vector<int>& coalition);

// The setting of the accepted decisions: the team's robots, targets,
// obstacles and workspace, with the uav domain, and one task per accepted
// decision in offer order.
Scenario MakeSetting(const Team& team, const std::vector<TaskOffer>& offers,
                     const AssignmentResult& result);

// The online assigner of the baseline and synergy rules: offers arrive one at
// a time and each is decided at once.  A task taken may later end (Remove),
// and targets may join the team as they appear (AddTarget); the experiments,
// the simulation and the AMASE bridge all assign through it.
//
//   mtmr::Assigner assigner(team, options);
//   for (const mtmr::TaskOffer& offer : offers) assigner.Offer(offer);
//   int n = assigner.result().assigned();
//   assigner.Remove("o3");  // o3's robots are free of it again
class Assigner {
 public:
  // Asserts team.IsValid() and options.IsValid(), and that the rule is
  // kBaseline or kSynergy (kOptimal needs every offer: use Assign).  The team
  // is copied.
  Assigner(const Team& team, const AssignmentOptions& options);
  ~Assigner();
  Assigner(Assigner&&) noexcept;
  Assigner& operator=(Assigner&&) noexcept;

  // Decides `offer` (asserts offer.IsValid(), an id not currently held, and
  // that every entity it names is one of the team's robots or targets) and
  // returns the decision.
  const OfferDecision& Offer(const TaskOffer& offer);
  // Ends the held offer `id` (asserts it is held): its task leaves the
  // setting and its robots' loads drop.  Its decision stays in result().
  void Remove(const std::string& id);
  // Adds a target to the team (asserts a new, non-empty id), so that later
  // offers may name it.
  void AddTarget(const Target& target);

  // Whether the held tasks together are compatible by the exact checker
  // (test kExact).  With the graph or a custom test: true, each held task
  // having been accepted by that test.
  bool compatible() const;
  // Whether offer `id` is currently held (accepted and not removed).
  bool Holds(const std::string& id) const;
  // Every decision in the order made, removed offers included.
  const AssignmentResult& result() const;
  // Tasks per robot now (removed offers no longer count).
  const std::vector<int>& loads() const;
  const Team& team() const;
  const AssignmentSummary& summary() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Decides every offer in order with options.rule.  kBaseline and kSynergy run
// an Assigner; kOptimal searches for an assignment of the largest number of
// offers whose setting is compatible (exact rank condition), the offer order
// playing no part; among optima it returns the first the search meets
// (deterministic).  `summary` may be null.  Asserts valid inputs.
AssignmentResult Assign(const Team& team, const std::vector<TaskOffer>& offers,
                        const AssignmentOptions& options, AssignmentSummary* summary);

}  // namespace mtmr

#endif  // MTMR_ASSIGNMENT_H_
