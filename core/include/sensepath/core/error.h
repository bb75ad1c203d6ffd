#pragma once
// Bad input (unreadable file, malformed JSON, out-of-range value) is reported by throwing
// InputError with a message that names the field; the CLI prints it as one line and exits
// non-zero. Planners never throw for bad options: Planner::Plan() returns
// PlanStatus::kInvalidInput with the message PlannerRegistry::Create would have thrown.

#include <stdexcept>
#include <string>

namespace sensepath {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace sensepath
