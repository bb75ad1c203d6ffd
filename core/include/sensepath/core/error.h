#pragma once
// Bad input (unreadable file, malformed JSON, out-of-range value) is reported by throwing
// InputError with a message that names the field; the CLI prints it as one line and exits
// non-zero. Planners never throw for bad options: Planner::Plan() returns
// PlanStatus::kInvalidInput with the message PlannerRegistry::Create would have thrown.

#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>

namespace sensepath {

/// `text` with every byte that is not printable ASCII or part of valid UTF-8 written as \xNN
/// (tab as \t), cut to `max_bytes` with "...": a message quoting a binary file stays one
/// readable line, is not cut at a NUL byte and sends no control codes to a terminal. Escaping
/// twice changes nothing.
std::string Printable(std::string_view text, size_t max_bytes = 1000);

/// Its message is made Printable() where it is built, so every reader's error quoting input
/// bytes is safe to print, whoever catches it.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(Printable(what)) {}
};

}  // namespace sensepath
