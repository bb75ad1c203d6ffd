#include "sensepath/core/options.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>

#include "sensepath/core/error.h"

namespace sensepath {

std::optional<double> ParseNumber(const std::string& text) {
  size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {  // not a number, or out of range
    return std::nullopt;
  }
  if (used != text.size()) return std::nullopt;
  return v;
}

KeyValues ParseKeyValues(const std::vector<std::string>& items) {
  KeyValues kv;
  for (const std::string& item : items) {
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("malformed option '" + item + "' (expected key=value)");
    const std::string key = item.substr(0, eq);
    if (kv.count(key)) throw InputError("option '" + key + "' given twice");
    kv[key] = item.substr(eq + 1);
  }
  return kv;
}

namespace {

std::string FormatDouble(double v) {
  std::ostringstream out;
  out.precision(12);
  out << v;
  return out.str();
}

template <class Int>
std::string IntegerRange(Int lo, Int hi) {
  const bool low = lo != std::numeric_limits<Int>::min(), high = hi != std::numeric_limits<Int>::max();
  if (!low && !high) return "";
  return "[" + (low ? std::to_string(lo) : std::string("-inf")) + ", " +
         (high ? std::to_string(hi) : std::string("inf")) + "]";
}

template <class Int>
std::string IntegerRangeError(Int v, Int lo, Int hi) {
  if (v >= lo && v <= hi) return "";
  return "must be in " + IntegerRange(lo, hi) + ", got " + std::to_string(v);
}

template <class Int>
std::string SetInteger(Int* field, const std::string& text, Int lo, Int hi) {
  Int v{};
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size())
    return "'" + text + "' is not an integer";
  if (std::string error = IntegerRangeError(v, lo, hi); !error.empty()) return error;
  *field = v;
  return "";
}

std::string RealRangeError(double v, double lo, double hi) {
  if (!std::isfinite(v)) return "must be a finite number, got " + FormatDouble(v);
  if (v >= lo && v <= hi) return "";
  return "must be in [" + FormatDouble(lo) + ", " + FormatDouble(hi) + "], got " + FormatDouble(v);
}

std::string ChoiceError(const std::string& v, const std::vector<std::string>& choices) {
  if (choices.empty() || std::find(choices.begin(), choices.end(), v) != choices.end()) return "";
  std::string all;
  for (const auto& c : choices) all += (all.empty() ? "" : ", ") + c;
  return "'" + v + "' is not one of: " + all;
}

std::string RealRange(double lo, double hi) {
  if (std::isinf(lo) && std::isinf(hi)) return "";
  return "[" + FormatDouble(lo) + ", " + FormatDouble(hi) + "]";
}

}  // namespace

void OptionSet::Add(const std::string& key, double* field, std::string help, double min,
                    double max) {
  entries_.push_back({{key, "real", FormatDouble(*field), std::move(help), RealRange(min, max)},
                      [=](const std::string& text) -> std::string {
                        const std::optional<double> parsed = ParseNumber(text);
                        if (!parsed || !std::isfinite(*parsed))
                          return "'" + text + "' is not a finite number";
                        if (std::string error = RealRangeError(*parsed, min, max); !error.empty())
                          return error;
                        *field = *parsed;
                        return "";
                      },
                      [=] { return RealRangeError(*field, min, max); },
                      [=] { return nlohmann::json(*field); }});
}

void OptionSet::Add(const std::string& key, int64_t* field, std::string help, int64_t min,
                    int64_t max) {
  entries_.push_back({{key, "integer", std::to_string(*field), std::move(help), IntegerRange(min, max)},
                      [=](const std::string& t) { return SetInteger(field, t, min, max); },
                      [=] { return IntegerRangeError(*field, min, max); },
                      [=] { return nlohmann::json(*field); }});
}

void OptionSet::Add(const std::string& key, int* field, std::string help, int min, int max) {
  entries_.push_back({{key, "integer", std::to_string(*field), std::move(help), IntegerRange(min, max)},
                      [=](const std::string& t) { return SetInteger(field, t, min, max); },
                      [=] { return IntegerRangeError(*field, min, max); },
                      [=] { return nlohmann::json(*field); }});
}

void OptionSet::Add(const std::string& key, bool* field, std::string help) {
  entries_.push_back({{key, "bool", *field ? "true" : "false", std::move(help), "true|false"},
                      [=](const std::string& t) -> std::string {
                        if (t == "true" || t == "1" || t == "yes" || t == "on") *field = true;
                        else if (t == "false" || t == "0" || t == "no" || t == "off") *field = false;
                        else return "'" + t + "' is not true/false";
                        return "";
                      },
                      [] { return std::string(); },
                      [=] { return nlohmann::json(*field); }});
}

void OptionSet::Add(const std::string& key, std::string* field, std::string help,
                    std::vector<std::string> choices) {
  std::string type = "string", range;
  if (!choices.empty()) {
    type = "choice";
    for (size_t i = 0; i < choices.size(); ++i) range += (i ? "|" : "") + choices[i];
    help += " (" + range + ")";
  }
  entries_.push_back({{key, type, *field, std::move(help), range},
                      [=](const std::string& t) -> std::string {
                        if (std::string error = ChoiceError(t, choices); !error.empty()) return error;
                        *field = t;
                        return "";
                      },
                      [=] { return ChoiceError(*field, choices); },
                      [=] { return nlohmann::json(*field); }});
}

const OptionSet::Entry* OptionSet::Find(const std::string& key) const {
  for (const Entry& e : entries_)
    if (e.info.key == key) return &e;
  return nullptr;
}

void OptionSet::Apply(const KeyValues& kv, const std::string& context) const {
  for (const auto& [key, value] : kv) {
    const Entry* e = Find(key);
    if (!e) {
      std::string known;
      for (const Entry& x : entries_) known += (known.empty() ? "" : ", ") + x.info.key;
      throw InputError(context + ": unknown option '" + key + "'" +
                       (known.empty() ? " (it takes no options)" : " (known: " + known + ")"));
    }
    const std::string error = e->set(value);
    if (!error.empty()) throw InputError(context + ": option " + key + ": " + error);
  }
}

void OptionSet::Nest(const std::string& prefix, OptionSet other) {
  for (Entry& e : other.entries_) {
    e.info.key = prefix + e.info.key;
    entries_.push_back(std::move(e));
  }
}

std::string OptionSet::Check() const {
  for (const Entry& e : entries_)
    if (std::string error = e.check(); !error.empty()) return "option " + e.info.key + ": " + error;
  return "";
}

std::vector<OptionInfo> OptionSet::Describe() const {
  std::vector<OptionInfo> out;
  for (const Entry& e : entries_) {
    OptionInfo info = e.info;
    const nlohmann::json v = e.get();
    info.default_value = v.is_string() ? v.get<std::string>() : v.dump();
    out.push_back(info);
  }
  return out;
}

nlohmann::json OptionSet::ToJson() const {
  nlohmann::json j = nlohmann::json::object();
  for (const Entry& e : entries_) j[e.info.key] = e.get();
  return j;
}

}  // namespace sensepath
