// A setting that grows and shrinks one task at a time, answering "would adding
// this task keep the setting compatible?" without starting over: the exact
// checker's row-echelon basis, extended and rolled back in place.
//
// Example:
//   mtmr::IncrementalChecker checker(scenario.domain, robot_ids, target_ids);
//   if (checker.CanAdd(task)) handle = checker.Add(task);
//   checker.Remove(handle);
#ifndef MTMR_INCREMENTAL_H_
#define MTMR_INCREMENTAL_H_

#include <memory>
#include <string>
#include <vector>

#include "mtmr/info.h"
#include "mtmr/scenario.h"

namespace mtmr {

class IncrementalChecker {
 public:
  // `domain` must outlive the checker.  Tasks may refer to the given robots
  // (controlled) and targets (uncontrolled) only.
  IncrementalChecker(const Domain& domain, const std::vector<std::string>& robots,
                     const std::vector<std::string>& targets);
  // All robots and targets of `scenario`, with none of its tasks added.
  explicit IncrementalChecker(const Scenario& scenario);
  ~IncrementalChecker();
  IncrementalChecker(IncrementalChecker&&) noexcept;
  IncrementalChecker& operator=(IncrementalChecker&&) noexcept;

  // True when the current setting plus `task` is compatible.  Leaves the
  // setting unchanged.  Asserts that the task's instances are well formed
  // over known entities.
  bool CanAdd(const Task& task);
  // Adds `task` (whether or not the result is compatible) and returns a handle
  // for Remove.
  int Add(const Task& task);
  // Removes a task added earlier.  Cost: re-adds the tasks added after it.
  void Remove(int handle);

  // Makes a further target known (asserts a new id), so that tasks added
  // later may refer to it.  Targets add no unknowns: nothing else changes.
  void AddTarget(const std::string& id);

  // Whether the current setting is compatible.
  bool compatible() const;
  // Number of tasks currently held.
  int size() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mtmr

#endif  // MTMR_INCREMENTAL_H_
