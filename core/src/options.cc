#include "sensepath/core/options.h"

#include <algorithm>
#include <charconv>
#include <cmath>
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
std::string SetInteger(Int* field, const std::string& text, Int lo, Int hi) {
  Int v{};
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || ptr != text.data() + text.size())
    return "'" + text + "' is not an integer";
  if (v < lo || v > hi)
    return "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + text;
  *field = v;
  return "";
}

}  // namespace

void OptionSet::Add(const std::string& key, double* field, std::string help, double min,
                    double max) {
  entries_.push_back({{key, "real", FormatDouble(*field), std::move(help)},
                      [=](const std::string& text) -> std::string {
                        const std::optional<double> parsed = ParseNumber(text);
                        if (!parsed || !std::isfinite(*parsed))
                          return "'" + text + "' is not a finite number";
                        const double v = *parsed;
                        if (v < min || v > max)
                          return "must be in [" + FormatDouble(min) + ", " + FormatDouble(max) +
                                 "], got " + text;
                        *field = v;
                        return "";
                      },
                      [=] { return nlohmann::json(*field); }});
}

void OptionSet::Add(const std::string& key, int64_t* field, std::string help, int64_t min,
                    int64_t max) {
  entries_.push_back({{key, "integer", std::to_string(*field), std::move(help)},
                      [=](const std::string& t) { return SetInteger(field, t, min, max); },
                      [=] { return nlohmann::json(*field); }});
}

void OptionSet::Add(const std::string& key, int* field, std::string help, int min, int max) {
  entries_.push_back({{key, "integer", std::to_string(*field), std::move(help)},
                      [=](const std::string& t) { return SetInteger(field, t, min, max); },
                      [=] { return nlohmann::json(*field); }});
}

void OptionSet::Add(const std::string& key, bool* field, std::string help) {
  entries_.push_back({{key, "bool", *field ? "true" : "false", std::move(help)},
                      [=](const std::string& t) -> std::string {
                        if (t == "true" || t == "1" || t == "yes" || t == "on") *field = true;
                        else if (t == "false" || t == "0" || t == "no" || t == "off") *field = false;
                        else return "'" + t + "' is not true/false";
                        return "";
                      },
                      [=] { return nlohmann::json(*field); }});
}

void OptionSet::Add(const std::string& key, std::string* field, std::string help,
                    std::vector<std::string> choices) {
  std::string type = "string";
  if (!choices.empty()) {
    type = "choice";
    help += " (";
    for (size_t i = 0; i < choices.size(); ++i) help += (i ? "|" : "") + choices[i];
    help += ")";
  }
  entries_.push_back({{key, type, *field, std::move(help)},
                      [=](const std::string& t) -> std::string {
                        if (!choices.empty() &&
                            std::find(choices.begin(), choices.end(), t) == choices.end()) {
                          std::string all;
                          for (const auto& c : choices) all += (all.empty() ? "" : ", ") + c;
                          return "'" + t + "' is not one of: " + all;
                        }
                        *field = t;
                        return "";
                      },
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
