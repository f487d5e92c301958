// IncrementalChecker agrees with a check from scratch after every add and
// remove.
#include <gtest/gtest.h>

#include <random>

#include "mtmr/incremental.h"
#include "test_util.h"

namespace mtmr {
namespace {

// A random pool of tasks over robots r0..r(n-1) and targets t0..t2.
std::vector<std::vector<std::string>> Pool(std::mt19937_64& rng, int robots, int count) {
  auto pick = [&](int n) { return static_cast<int>(rng() % n); };
  auto robot = [&](int i) { return "r" + std::to_string(i); };
  std::vector<std::vector<std::string>> tasks;
  while (static_cast<int>(tasks.size()) < count) {
    int a = pick(robots), b = pick(robots), c = pick(robots);
    switch (pick(5)) {
      case 0: tasks.push_back({"R(" + robot(a) + ", t" + std::to_string(pick(3)) + ")"}); break;
      case 1: if (a != b) tasks.push_back({"C2(" + robot(a) + ", " + robot(b) + ")"}); break;
      case 2:
        if (a != b && b != c && a != c)
          tasks.push_back({"C3(" + robot(a) + ", " + robot(b) + ", " + robot(c) + ")"});
        break;
      case 3:
        if (a != b && b != c && a != c)
          tasks.push_back({"M(" + robot(a) + ", " + robot(b) + ", " + robot(c) + ")"});
        break;
      default: if (a != b) tasks.push_back({"R(" + robot(a) + ", " + robot(b) + ")"}); break;
    }
  }
  return tasks;
}

TEST(IncrementalChecker, AgreesWithFromScratchAfterEveryAddAndRemove) {
  std::mt19937_64 rng(7);
  std::vector<std::string> robots, targets = {"t0", "t1", "t2"};
  const int n = 6;
  for (int i = 0; i < n; ++i) robots.push_back("r" + std::to_string(i));
  for (int round = 0; round < 40; ++round) {
    const auto pool = Pool(rng, n, 10);
    const Scenario all = testing::RawScenario(robots, targets, pool);
    IncrementalChecker checker(all);
    std::vector<int> held;  // indices into pool
    std::vector<int> handles;
    for (int step = 0; step < 30; ++step) {
      const bool add = held.empty() || rng() % 3 != 0;
      if (add) {
        const int i = static_cast<int>(rng() % pool.size());
        std::vector<std::vector<std::string>> with;
        for (int h : held) with.push_back(pool[h]);
        with.push_back(pool[i]);
        const bool expected = Check(testing::RawScenario(robots, targets, with), {}).compatible();
        EXPECT_EQ(checker.CanAdd(all.tasks[i]), expected && checker.compatible());
        handles.push_back(checker.Add(all.tasks[i]));
        held.push_back(i);
      } else {
        const size_t k = rng() % held.size();
        checker.Remove(handles[k]);
        held.erase(held.begin() + k);
        handles.erase(handles.begin() + k);
      }
      std::vector<std::vector<std::string>> now;
      for (int h : held) now.push_back(pool[h]);
      const bool expected =
          now.empty() || Check(testing::RawScenario(robots, targets, now), {}).compatible();
      ASSERT_EQ(checker.compatible(), expected) << "round " << round << " step " << step;
      ASSERT_EQ(checker.size(), static_cast<int>(held.size()));
    }
  }
}

TEST(IncrementalChecker, CanAddLeavesTheSettingUnchanged) {
  const Scenario s = testing::RawScenario({"a", "b"}, {"t"}, {{"R(a, t)"}, {"G(a)"}, {"C2(a, b)"}});
  IncrementalChecker checker(s);
  checker.Add(s.tasks[0]);
  EXPECT_FALSE(checker.CanAdd(s.tasks[1]));
  EXPECT_TRUE(checker.CanAdd(s.tasks[2]));
  EXPECT_TRUE(checker.compatible());
  EXPECT_EQ(checker.size(), 1);
}

TEST(IncrementalChecker, RemovingTheConflictingTaskRestoresCompatibility) {
  const Scenario s = testing::RawScenario({"a"}, {"t1", "t2"}, {{"R(a, t1)"}, {"R(a, t2)"}});
  IncrementalChecker checker(s);
  checker.Add(s.tasks[0]);
  const int second = checker.Add(s.tasks[1]);
  EXPECT_FALSE(checker.compatible());
  checker.Remove(second);
  EXPECT_TRUE(checker.compatible());
}

}  // namespace
}  // namespace mtmr
