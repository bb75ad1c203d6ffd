#pragma once
// key=value options. Every planner has a plain Options struct with in-class defaults (as Ceres'
// Solver::Options); Options::Declare(OptionSet&) binds each field to a key so the CLI, the
// experiment configs and the registry can set it by name (as OMPL's declareParam).

#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace sensepath {

using KeyValues = std::map<std::string, std::string>;

/// The whole of `text` as a number (std::stod's syntax; leading blanks allowed), or nullopt.
/// Non-finite values ("inf", "nan") come back as parsed: callers that need finite check.
std::optional<double> ParseNumber(const std::string& text);

/// Parses "key=value" strings. Throws InputError on a missing '=', an empty key or a repeat.
KeyValues ParseKeyValues(const std::vector<std::string>& items);

struct OptionInfo {
  std::string key;
  std::string type;           ///< "real", "integer", "bool", "string" or "choice"
  std::string default_value;  ///< as it would be written after '='
  std::string help;
  std::string range;  ///< allowed values: "[min, max]", "a|b|c", "true|false", or "" (any)
};

class OptionSet {
 public:
  void Add(const std::string& key, double* field, std::string help,
           double min = -std::numeric_limits<double>::infinity(),
           double max = std::numeric_limits<double>::infinity());
  void Add(const std::string& key, int64_t* field, std::string help,
           int64_t min = std::numeric_limits<int64_t>::min(),
           int64_t max = std::numeric_limits<int64_t>::max());
  void Add(const std::string& key, int* field, std::string help,
           int min = std::numeric_limits<int>::min(), int max = std::numeric_limits<int>::max());
  void Add(const std::string& key, bool* field, std::string help);
  /// A free string, or one of `choices` when given.
  void Add(const std::string& key, std::string* field, std::string help,
           std::vector<std::string> choices = {});
  /// Every option of `other` (another method's, declared on fields that outlive this set) under
  /// the key `prefix` + its own: touring's "bound." options are the bound's.
  void Nest(const std::string& prefix, OptionSet other);

  /// Sets every key of `kv`. Throws InputError naming the key for an unknown key, a malformed
  /// value or one out of range; `context` (the planner name) prefixes the message.
  void Apply(const KeyValues& kv, const std::string& context) const;
  /// The first bound field whose current value is outside its declared range ("option key:
  /// must be in [min, max], got v"), or "". This is how a struct set field by field in C++
  /// is held to the same ranges as one set by key=value.
  std::string Check() const;
  /// Current values (the defaults, before Apply).
  std::vector<OptionInfo> Describe() const;
  /// Current values as a JSON object (recorded with every experiment run).
  nlohmann::json ToJson() const;

 private:
  struct Entry {
    OptionInfo info;
    std::function<std::string(const std::string&)> set;  // returns an error or ""
    std::function<std::string()> check;                  // the current value's error or ""
    std::function<nlohmann::json()> get;
  };
  const Entry* Find(const std::string& key) const;
  std::vector<Entry> entries_;
};

}  // namespace sensepath
