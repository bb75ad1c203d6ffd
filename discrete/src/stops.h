#pragma once
// The status and message of a discrete planner stopped by one of its budgets: the budget's own
// status (never ok) and a message naming the limit that was hit and what the plan carries.
// Private to discrete/.

#include <cstdint>
#include <cstdio>
#include <string>

#include "sensepath/core/planner.h"

namespace sensepath::discrete {

inline std::string BudgetNumber(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

inline std::string BestPathNote(bool have_path) {
  return have_path ? "; best path so far" : "; no path sensing every target found yet";
}

/// time_limit: "time limit of 2 s reached; best path so far".
inline void StopForTime(const PlanOptions& options, bool have_path, PlanResult* result) {
  result->status = PlanStatus::kTimeLimit;
  result->message = "time limit of " + BudgetNumber(options.time_limit_s) + " s reached" + BestPathNote(have_path);
}

/// node_limit when `live` nodes reached options.node_limit, else memory_limit (the nodes'
/// memory reached the plan's memory limit), each naming its limit.
inline void StopForNodes(const PlanOptions& options, int64_t live, bool have_path, PlanResult* result) {
  if (options.node_limit > 0 && live >= options.node_limit) {
    result->status = PlanStatus::kNodeLimit;
    result->message = "node limit of " + std::to_string(options.node_limit) + " live tree nodes reached" +
                      BestPathNote(have_path);
  } else {
    const double mb = options.memory_limit_mb > 0 ? options.memory_limit_mb : DefaultMemoryLimitMb();
    result->status = PlanStatus::kMemoryLimit;
    result->message = "memory limit of " + BudgetNumber(mb) + " MiB of tree nodes reached" +
                      BestPathNote(have_path);
  }
}

}  // namespace sensepath::discrete
