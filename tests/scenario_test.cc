// Scenario loading: the format, and every class of bad input with its
// location (README.md, "Errors").
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "test_util.h"

namespace mtmr {
namespace {

struct BadInput {
  const char* name;
  std::string yaml;
  int line;       // expected 1-based line (0: no location)
  int column;     // expected 1-based column (0: do not check)
  const char* message;  // expected substring
};

std::ostream& operator<<(std::ostream& os, const BadInput& b) { return os << b.name; }

class ScenarioBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(ScenarioBadInput, IsRejectedWithLocatedMessage) {
  const BadInput& b = GetParam();
  Error error;
  std::optional<Scenario> s = ParseScenario(b.yaml, "bad.yaml", &error);
  ASSERT_FALSE(s.has_value()) << b.name << " was accepted";
  EXPECT_EQ(error.location.file, "bad.yaml");
  EXPECT_EQ(error.location.line, b.line) << error;
  if (b.column) {
    EXPECT_EQ(error.location.column, b.column) << error;
  }
  EXPECT_NE(error.message.find(b.message), std::string::npos) << error;
  EXPECT_EQ(error.ToString().rfind("bad.yaml:", 0), 0u) << error;
}

std::string Deep(int depth) {
  return "robots: [v1]\ntasks: " + std::string(depth, '[') + std::string(depth, ']') + "\n";
}

const std::string kHead = "robots: [v1, v2, v3]\ntargets: [t1, t2]\ntasks:\n";

INSTANTIATE_TEST_SUITE_P(
    Symbolic, ScenarioBadInput,
    ::testing::Values(
        BadInput{"EmptyFile", "", 0, 0, "empty"},
        BadInput{"OnlyComments", "# nothing\n\n", 0, 0, "no YAML document"},
        BadInput{"NotYaml", "robots: [v1\ntasks: {", 2, 6, "not valid YAML"},
        BadInput{"NotAMap", "- v1\n- v2\n", 1, 1, "scenario must be a map"},
        BadInput{"UnknownTopLevelKey", "robots: [v1]\ntask: []\n", 2, 1, "unknown key 'task'"},
        BadInput{"MissingTasks", "robots: [v1]\n", 1, 1, "missing key 'tasks'"},
        BadInput{"MissingRobots", "tasks: []\n", 1, 1, "missing key 'robots'"},
        BadInput{"RobotsNotAList", "robots: v1\ntasks: []\n", 1, 9, "robots must be a list"},
        BadInput{"UnknownInfoType", kHead + "  - constraints: [\"Q(v1)\"]\n", 4, 19,
                 "unknown information type 'Q'"},
        BadInput{"WrongArity", kHead + "  - constraints: [\"R(v1)\"]\n", 4, 19, "wrong arity"},
        BadInput{"UndefinedReferent", kHead + "  - constraints: [\"G(v9)\"]\n", 4, 19,
                 "undefined referent 'v9'"},
        BadInput{"MalformedInstance", kHead + "  - constraints: [\"R(v1,, v2)\"]\n", 4, 25,
                 "malformed instance"},
        BadInput{"MalformedInstanceUnquoted", kHead + "  - constraints: [R v1]\n", 4, 21,
                 "expected '('"},
        BadInput{"RepeatedReferent", kHead + "  - constraints: [\"R(v1, v1)\"]\n", 4, 20,
                 "appears twice"},
        BadInput{"RobotIdTwice", "robots: [v1, v1]\ntasks: []\n", 1, 14, "robot id 'v1' is used twice"},
        BadInput{"RobotAndTarget", "robots: [v1]\ntargets: [v1]\ntasks: []\n", 2, 11,
                 "both as robot and as target"},
        BadInput{"BadId", "robots: [\"v 1\"]\ntasks: []\n", 1, 10, "not a valid id"},
        BadInput{"BadTaskId", kHead + "  - {id: \"m 1\", constraints: [\"G(t1)\"]}\n", 4, 10,
                 "task id 'm 1' is not a valid id"},
        BadInput{"EmptyTaskId", kHead + "  - {id: \"\", constraints: [\"G(t1)\"]}\n", 4, 10,
                 "task id '' is not a valid id"},
        BadInput{"NoConstraints", kHead + "  - {id: x, constraints: []}\n", 4, 5, "has no constraints"},
        BadInput{"UnknownTaskType", kHead + "  - {id: x, type: patrol, robot: v1}\n", 4, 19,
                 "unknown task type 'patrol'"},
        BadInput{"MonitorMissingTarget", kHead + "  - {id: m, type: monitor, robot: v1}\n", 4, 5,
                 "missing key 'target'"},
        BadInput{"MonitorRobotIsTarget",
                 kHead + "  - {id: m, type: monitor, robot: t1, target: t2}\n", 4, 35,
                 "must be a robot"},
        BadInput{"CentroidRobotsNotList", kHead + "  - {id: c, type: centroid, robots: v1}\n", 4, 37,
                 "must be a list"},
        BadInput{"CentroidOfOne", kHead + "  - {id: c, type: centroid, robots: [v1]}\n", 4, 37,
                 "at least 2 robots"},
        BadInput{"CentroidOfFour",
                 "robots: [a, b, c, d]\ntasks:\n  - {type: centroid, robots: [a, b, c, d]}\n", 3, 30, "needs information type C4"},
        BadInput{"RelayOneEnd", kHead + "  - {id: r, type: relay, robot: v1, between: [v2]}\n", 4, 46, "exactly two"},
        BadInput{"TaskIdTwice",
                 kHead + "  - {id: a, constraints: [\"G(v1)\"]}\n  - {id: a, constraints: [\"G(v2)\"]}\n",
                 5, 10, "task id 'a' is used twice"},
        BadInput{"WrongTypedRange",
                 kHead + "  - {id: m, type: monitor, robot: v1, target: t1, range: far}\n", 4, 58,
                 "must be a number"},
        BadInput{"WrongTypedSight",
                 kHead + "  - {id: m, type: monitor, robot: v1, target: t1, line_of_sight: maybe}\n",
                 4, 66, "true or false"},
        BadInput{"UnknownTaskKey", kHead + "  - {id: m, type: monitor, robot: v1, target: t1, rnage: 3}\n",
                 4, 51, "unknown key 'rnage'"},
        BadInput{"OverSpecifiedCentroidAndGlobals",
                 kHead + "  - constraints: [\"C2(v1, v2)\", \"G(v1)\", \"G(v2)\"]\n", 4, 42,
                 "over-specified: constraint 'G(v2)'"},
        BadInput{"OverSpecifiedTwoTargets",
                 kHead + "  - constraints: [\"R(v1, t1)\", \"R(v1, t2)\"]\n", 4, 32,
                 "over-specified"},
        BadInput{"OverSpecifiedReversedPair",
                 kHead + "  - constraints: [\"R(v1, v2)\", \"R(v2, v1)\"]\n", 4, 32,
                 "over-specified"},
        BadInput{"DuplicateConstraint",
                 kHead + "  - constraints: [\"G(t1)\", \"G(t1)\"]\n", 4, 28, "listed twice"},
        BadInput{"AbsurdlyDeepFlowNesting", Deep(100000), 2, 72, "nesting deeper"},
        BadInput{"TabsAndGarbage", "robots: [v1]\n\ttasks: []\n", 2, 2, "not valid YAML"}));

INSTANTIATE_TEST_SUITE_P(
    Numeric, ScenarioBadInput,
    ::testing::Values(
        BadInput{"NanCoordinate", "robots: [{id: v1, start: [.nan, 0]}]\ntasks: []\n", 1, 27,
                 "must be finite"},
        BadInput{"InfiniteCoordinate", "robots: [v1]\ntargets: [{id: t, position: [0, .inf]}]\ntasks: []\n",
                 2, 33, "must be finite"},
        BadInput{"NegativeRadius", "robots: [{id: v1, radius: -1}]\ntasks: []\n", 1, 27,
                 "must not be negative"},
        BadInput{"NegativeRange",
                 "robots: [v1]\ntargets: [t]\ntasks:\n  - {type: monitor, robot: v1, target: t, range: -5}\n",
                 4, 50, "must be positive"},
        BadInput{"PointWithThreeCoordinates", "robots: [{id: v1, start: [1, 2, 3]}]\ntasks: []\n", 1, 26, "must be a point"},
        BadInput{"PolygonWithTwoVertices",
                 "robots: [v1]\nobstacles:\n  - {id: w, polygon: [[0, 0], [1, 0]]}\ntasks: []\n", 3,
                 22, "obstacle w"},
        BadInput{"BowTiePolygon",
                 "robots: [v1]\nobstacles:\n  - {id: w, polygon: [[0, 0], [2, 2], [2, 0], [0, 2]]}\n"
                 "tasks: []\n",
                 3, 0, "simple"},
        BadInput{"HoleOutsidePolygon",
                 "robots: [v1]\nobstacles:\n  - {id: w, polygon: [[0, 0], [4, 0], [4, 4], [0, 4]],\n"
                 "     holes: [[[10, 10], [11, 10], [11, 11]]]}\n"
                 "tasks: []\n",
                 4, 0, "obstacle w: hole 0"},
        BadInput{"AtNamesNothing",
                 "robots: [a, b]\ntasks:\n  - {type: centroid, robots: [a, b], at: base}\n", 3, 42,
                 "'base' is not a declared"},
        BadInput{"WorkspaceInverted", "workspace: {min: [10, 0], max: [0, 10]}\nrobots: [v1]\ntasks: []\n",
                 1, 12, "min must be below max"},
        BadInput{"ZeroTolerance",
                 "robots: [a, b]\ntasks:\n  - {type: centroid, robots: [a, b], tolerance: 0}\n", 3, 49, "must be positive"}));

TEST(Scenario, LoadsTypedAndRawTasks) {
  const Scenario s = testing::MustParse(R"yaml(
robots: [v1, {id: v2, start: [1, 2], radius: 0.25}, v3]
targets: [{id: t1, position: [40, 40]}]
tasks:
  - {id: m1, type: monitor, robot: v1, target: t1, range: 5}
  - {id: c1, type: centroid, robots: [v1, v2, v3], at: [50, 50], tolerance: 0.1}
  - {id: r1, type: relay, robot: v3, between: [v1, v2]}
  - {constraints: ["R(v2, v3)", {instance: "G(v1)", value: [1, 0]}]}
)yaml");
  ASSERT_EQ(s.tasks.size(), 4u);
  EXPECT_EQ(s.tasks[0].constraints[0].instance.ToString(), "G(t1)");
  EXPECT_EQ(s.tasks[0].constraints[1].instance.ToString(), "R(v1, t1)");
  EXPECT_EQ(*s.tasks[0].range, 5.0);
  EXPECT_EQ(s.tasks[1].constraints[0].instance.ToString(), "C3(v1, v2, v3)");
  EXPECT_EQ(*s.tasks[1].at_point, (Vec2{50, 50}));
  EXPECT_EQ(s.tasks[2].constraints[0].instance.ToString(), "M(v1, v2, v3)");
  EXPECT_EQ(s.tasks[3].id, "task4");
  EXPECT_EQ(*s.tasks[3].constraints[1].value, (Vec2{1, 0}));
  EXPECT_EQ(s.robots[1].radius, 0.25);
  EXPECT_EQ(*s.robots[1].start, (Vec2{1, 2}));
  EXPECT_EQ(s.robots[0].radius, 0.5);
  EXPECT_EQ(s.tasks[1].location.line, 6);
}

TEST(Scenario, WritesYamlThatLoadsBackEqual) {
  const Scenario s = testing::MustParse(R"yaml(
workspace: {min: [0, 0], max: [100, 100]}
robots: [{id: v1, start: [1.5, 2]}, v2, v3]
targets: [{id: t1, position: [40, 40]}]
obstacles:
  - {id: w, polygon: [[30, 30], [34, 30], [34, 60], [30, 60]]}
tasks:
  - {id: m1, type: monitor, robot: v1, target: t1, range: 5, line_of_sight: false}
  - {id: c1, type: centroid, robots: [v1, v2], at: t1}
  - {id: x, constraints: [{instance: "R(v2, v3)", value: [0.1, 0.2]}]}
)yaml");
  const Scenario back = testing::MustParse(ScenarioToYaml(s));
  ASSERT_EQ(back.tasks.size(), s.tasks.size());
  for (size_t i = 0; i < s.tasks.size(); ++i) {
    EXPECT_EQ(back.tasks[i].id, s.tasks[i].id);
    EXPECT_EQ(back.tasks[i].constraints, s.tasks[i].constraints);
    EXPECT_EQ(back.tasks[i].range, s.tasks[i].range);
    EXPECT_EQ(back.tasks[i].line_of_sight, s.tasks[i].line_of_sight);
    EXPECT_EQ(back.tasks[i].at_entity, s.tasks[i].at_entity);
  }
  EXPECT_EQ(back.obstacles[0].polygon.size(), 4u);
  EXPECT_EQ(*back.robots[0].start, (Vec2{1.5, 2}));
  EXPECT_EQ(back.workspace->max, (Vec2{100, 100}));
}

// An obstacle without an id is called "obstacle N", which is no valid id to
// write back; the writer leaves it out (a fuzzing finding,
// fuzz/corpus/check/obstacle-without-id-round-trip.yaml).
TEST(Scenario, ObstaclesWithoutIdsSurviveTheRoundTrip) {
  const Scenario s = testing::MustParse(
      "robots: [v1]\nobstacles:\n  - {polygon: [[0, 0], [2, 2], [0, 2]]}\n"
      "  - {id: w, polygon: [[5, 5], [6, 5], [6, 6]]}\n  - {id:, polygon: [[9, 9], [8, 8], [9, 8]]}\n"
      "tasks: []\n");
  ASSERT_EQ(s.obstacles.size(), 3u);
  EXPECT_EQ(s.obstacles[0].id, "obstacle 1");
  Error error;
  const std::optional<Scenario> back = ParseScenario(ScenarioToYaml(s), "back.yaml", &error);
  ASSERT_TRUE(back.has_value()) << error << "\n" << ScenarioToYaml(s);
  ASSERT_EQ(back->obstacles.size(), 3u);
  for (size_t i = 0; i < 3; ++i) EXPECT_EQ(back->obstacles[i].id, s.obstacles[i].id);
}

TEST(Scenario, NamesAnotherDomainFileRelativeToTheScenario) {
  const std::string dir = ::testing::TempDir();
  std::ofstream(dir + "/line.yaml") << "name: line\ntypes:\n  - {name: G, coefficients: [1]}\n"
                                       "  - {name: D, coefficients: [1, -1]}\n"
                                       "rules: [\"G(X) + D(Y, X) => G(Y)\"]\n";
  std::ofstream(dir + "/s.yaml") << "domain: line.yaml\nrobots: [a, b]\ntasks:\n"
                                    "  - constraints: [\"D(a, b)\"]\n";
  Error error;
  std::optional<Scenario> s = LoadScenario(dir + "/s.yaml", &error);
  ASSERT_TRUE(s) << error;
  EXPECT_EQ(s->domain.name, "line");
  EXPECT_EQ(s->domain.rules.size(), 1u);
}

TEST(Scenario, UnreadableFileNamesTheFile) {
  Error error;
  EXPECT_FALSE(LoadScenario("/nonexistent/x.yaml", &error));
  EXPECT_EQ(error.ToString(), "/nonexistent/x.yaml: cannot read scenario file");
}

TEST(Scenario, EveryShippedScenarioLoads) {
  for (const char* name : {"fig1.yaml"}) {
    Error error;
    EXPECT_TRUE(LoadScenario(std::string(MTMR_SOURCE_DIR) + "/data/scenarios/" + name, &error))
        << error;
  }
}

}  // namespace
}  // namespace mtmr
