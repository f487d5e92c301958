#include "mtmr/incremental.h"

#include <algorithm>

#include "core/expects.h"
#include "core/row_echelon.h"
#include "core/semantics.h"

namespace mtmr {

struct IncrementalChecker::Impl {
  struct Held {
    int handle;
    std::vector<internal::SparseRow> rows;  // task-chosen rows only
    int inserted = 0;    // rows that went into the basis
    bool dependent = false;  // some row was dependent
  };

  Impl(const Domain& d, const std::vector<std::string>& robots,
       const std::vector<std::string>& targets)
      : domain(d), columns(robots), echelon(static_cast<int>(robots.size())) {
    for (const std::string& r : robots) known.push_back(r);
    for (const std::string& t : targets) known.push_back(t);
    std::sort(known.begin(), known.end());
  }

  std::vector<internal::SparseRow> Rows(const Task& task) const {
    std::vector<internal::SparseRow> rows;
    for (const Constraint& c : task.constraints) {
      for (const std::string& r : c.instance.referents)
        internal::Expects(std::binary_search(known.begin(), known.end(), r),
                          "task refers to an entity the checker does not know");
      internal::SparseRow row = internal::RobotRow(domain, columns, c.instance);
      if (!row.empty()) rows.push_back(std::move(row));
    }
    return rows;
  }

  // Inserts rows while they stay independent; records how many went in.
  void Insert(Held* held) {
    held->inserted = 0;
    held->dependent = false;
    if (dependent_tasks > 0) {  // Already incompatible: the basis is frozen.
      held->dependent = true;
      ++dependent_tasks;
      return;
    }
    for (const internal::SparseRow& row : held->rows) {
      if (!echelon.Insert(row, held->handle, nullptr, nullptr)) {
        held->dependent = true;
        ++dependent_tasks;
        return;
      }
      ++held->inserted;
    }
  }

  void Undo(const Held& held) {
    for (int i = 0; i < held.inserted; ++i) echelon.PopBack();
    if (held.dependent) --dependent_tasks;
  }

  const Domain& domain;
  internal::RobotColumns columns;
  internal::RowEchelon echelon;
  std::vector<std::string> known;
  std::vector<Held> held;  // in insertion order
  int dependent_tasks = 0;
  int next_handle = 0;
};

IncrementalChecker::IncrementalChecker(const Domain& domain,
                                       const std::vector<std::string>& robots,
                                       const std::vector<std::string>& targets)
    : impl_(std::make_unique<Impl>(domain, robots, targets)) {}

IncrementalChecker::IncrementalChecker(const Scenario& scenario)
    : IncrementalChecker(scenario.domain, IdsOf(scenario.robots), IdsOf(scenario.targets)) {}

IncrementalChecker::~IncrementalChecker() = default;
IncrementalChecker::IncrementalChecker(IncrementalChecker&&) noexcept = default;
IncrementalChecker& IncrementalChecker::operator=(IncrementalChecker&&) noexcept = default;

bool IncrementalChecker::CanAdd(const Task& task) {
  if (impl_->dependent_tasks > 0) return false;
  Impl::Held probe{-1, impl_->Rows(task)};
  impl_->Insert(&probe);
  const bool ok = !probe.dependent;
  impl_->Undo(probe);
  return ok;
}

int IncrementalChecker::Add(const Task& task) {
  Impl::Held held{impl_->next_handle++, impl_->Rows(task)};
  impl_->Insert(&held);
  impl_->held.push_back(std::move(held));
  return impl_->held.back().handle;
}

void IncrementalChecker::Remove(int handle) {
  auto& held = impl_->held;
  auto it = std::find_if(held.begin(), held.end(),
                         [&](const Impl::Held& h) { return h.handle == handle; });
  internal::Expects(it != held.end(), "Remove of a task that is not held");
  const size_t index = static_cast<size_t>(it - held.begin());
  // Roll back to just before the task, then re-add the later ones.
  for (size_t i = held.size(); i-- > index;) impl_->Undo(held[i]);
  held.erase(held.begin() + index);
  for (size_t i = index; i < held.size(); ++i) impl_->Insert(&held[i]);
}

void IncrementalChecker::AddTarget(const std::string& id) {
  std::vector<std::string>& known = impl_->known;
  const auto at = std::lower_bound(known.begin(), known.end(), id);
  internal::Expects(at == known.end() || *at != id, "AddTarget: the id is known already");
  known.insert(at, id);
}

bool IncrementalChecker::compatible() const { return impl_->dependent_tasks == 0; }
int IncrementalChecker::size() const { return static_cast<int>(impl_->held.size()); }

}  // namespace mtmr
