#include "sensepath/experiments/config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "sensepath/core/error.h"
#include "sensepath/core/planner.h"
#include "sensepath/experiments/generate.h"
#include "sensepath/experiments/text_io.h"

namespace sensepath::experiments {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json YamlToJson(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return nullptr;
    case YAML::NodeType::Sequence: {
      json a = json::array();
      for (const auto& item : node) a.push_back(YamlToJson(item));
      return a;
    }
    case YAML::NodeType::Map: {
      json o = json::object();
      for (const auto& kv : node) o[kv.first.as<std::string>()] = YamlToJson(kv.second);
      return o;
    }
    case YAML::NodeType::Scalar: {
      const std::string text = node.Scalar();
      if (node.Tag() == "!") return text;  // quoted: always a string
      int64_t i;
      double d;
      bool b;
      if (YAML::convert<int64_t>::decode(node, i)) return i;
      if (YAML::convert<double>::decode(node, d)) return d;
      if (YAML::convert<bool>::decode(node, b)) return b;
      if (text == "~" || text == "null") return nullptr;
      return text;
    }
  }
  return nullptr;
}

// Field access that names the field in every error.
const json& Need(const json& j, const std::string& key, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) throw InputError(where + key + ": missing field");
  return j.at(key);
}

void CheckKeys(const json& j, const std::string& where, const std::set<std::string>& allowed) {
  if (!j.is_object()) throw InputError((where.empty() ? "config" : where) + ": expected a mapping");
  for (const auto& [key, value] : j.items())
    if (!allowed.count(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw InputError(where + key + ": unknown field (allowed: " + list + ")");
    }
}

double Number(const json& j, const std::string& field) {
  if (!j.is_number()) throw InputError(field + ": expected a number");
  const double v = j.get<double>();
  if (!std::isfinite(v)) throw InputError(field + ": must be finite");
  return v;
}

int64_t Integer(const json& j, const std::string& field) {
  if (!j.is_number_integer()) throw InputError(field + ": expected an integer");
  return j.get<int64_t>();
}

// A scalar or a list of scalars, as a list.
std::vector<json> List(const json& j, const std::string& field) {
  if (j.is_array()) {
    if (j.empty()) throw InputError(field + ": must not be empty");
    return {j.begin(), j.end()};
  }
  return {j};
}

std::string OptionValue(const json& v, const std::string& field) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_integer()) return std::to_string(v.get<int64_t>());
  // Shortest round-trip form, as OptionSet::Describe writes defaults, so an explicit default
  // gives the same canonical options (and run key) as an omitted one.
  if (v.is_number()) return json(v.get<double>()).dump();
  throw InputError(field + ": expected a number, string or boolean");
}

// Vehicle and sensor of a generator spec, read by the scenario reader itself (so the fields and
// their checks are the scenario format's) from a scenario with a dummy start and target.
void ReadVehicleAndSensor(const json& spec, const std::string& where, GenerateOptions& o) {
  json s = {{"vehicle", {{"x", 0}, {"y", 0}, {"heading", 0}}}, {"targets", {{0, 0}}}};
  if (spec.contains("vehicle")) {
    const json& v = spec["vehicle"];
    CheckKeys(v, where + "vehicle.", {"turn_radius", "speed"});
    for (const auto& [key, value] : v.items()) s["vehicle"][key] = value;
  }
  if (spec.contains("sensor")) s["sensor"] = spec["sensor"];
  try {
    const Scenario parsed = ScenarioFromJson(s);
    o.vehicle = parsed.vehicle;
    o.sensor = parsed.sensor;
  } catch (const InputError& e) {
    throw InputError(where + "vehicle/sensor: " + e.what());
  }
}

std::vector<Scenario> ReadSource(const json& src, const std::string& where,
                                 const std::string& base_dir) {
  CheckKeys(src, where, {"file", "format", "turn_radius", "generate", "limit", "name"});
  const bool has_file = src.contains("file"), has_gen = src.contains("generate");
  if (has_file == has_gen) throw InputError(where + "file: give exactly one of 'file' or 'generate'");
  std::vector<Scenario> out;
  std::string prefix = src.contains("name") && src["name"].is_string() ? src["name"].get<std::string>() : "";
  if (has_file) {
    if (!src["file"].is_string()) throw InputError(where + "file: expected a path");
    fs::path p = src["file"].get<std::string>();
    if (p.is_relative()) p = fs::path(base_dir) / p;
    // A DTSPN instance is read only when asked for, with its turn radius (as the CLI's --format).
    ScenarioFormat format = ScenarioFormat::kAuto;
    if (src.contains("format")) {
      if (!src["format"].is_string()) throw InputError(where + "format: expected a string");
      format = ScenarioFormatFromString(src["format"].get<std::string>(), where + "format");
    }
    double turn_radius = 0.0;
    if (src.contains("turn_radius") != (format == ScenarioFormat::kDtspn))
      throw InputError(where + "turn_radius: given with format: dtspn, and only then");
    if (src.contains("turn_radius")) {
      turn_radius = Number(src["turn_radius"], where + "turn_radius");
      if (turn_radius <= 0.0) throw InputError(where + "turn_radius: must be positive");
    }
    RequireReadableFile(p.string(), where + "file");
    try {
      out = ReadScenarios(p.string(), format, turn_radius);
    } catch (const InputError& e) {
      throw InputError(where + "file: " + e.what());
    }
    if (prefix.empty()) prefix = p.stem().string();
  } else {
    if (src.contains("format") || src.contains("turn_radius"))
      throw InputError(where + "format: applies to a scenario file only");
    const json& g = src["generate"];
    const std::string gw = where + "generate.";
    CheckKeys(g, gw, {"targets", "count", "seed", "world_rt", "vehicle", "sensor"});
    GenerateOptions o;
    const int64_t count = Integer(Need(g, "count", gw), gw + "count");
    // Every scenario of a config is held at once: a million is far beyond a thesis-sized set
    // (2,000), and larger sets are split into several configs.
    if (count < 1 || count > 1000000) throw InputError(gw + "count: must be in 1..1000000");
    o.count = static_cast<int>(count);
    if (g.contains("seed")) {
      const int64_t seed = Integer(g["seed"], gw + "seed");
      if (seed < 0) throw InputError(gw + "seed: must be non-negative");
      o.seed = static_cast<uint64_t>(seed);
    }
    if (g.contains("world_rt")) {
      o.world_rt = Number(g["world_rt"], gw + "world_rt");
      if (!(o.world_rt > 0 && o.world_rt <= kMaxWorldRt))
        throw InputError(gw + "world_rt: must be in (0, 1e6]");
    }
    ReadVehicleAndSensor(g, gw, o);
    for (const json& t : List(Need(g, "targets", gw), gw + "targets")) {
      const int64_t n = Integer(t, gw + "targets");
      if (n < 1 || n > 64) throw InputError(gw + "targets: must be in 1..64");
      o.targets = static_cast<int>(n);
      // Thesis §4.1.1/§4.3.1: a fresh set of `count` scenarios for every target count.
      for (Scenario& s : GenerateScenarios(o)) {
        s.id = "gen" + std::to_string(o.seed) + "-t" + std::to_string(n) + "-" + s.id;
        out.push_back(std::move(s));
      }
    }
  }
  if (src.contains("limit")) {
    const int64_t limit = Integer(src["limit"], where + "limit");
    if (limit < 1) throw InputError(where + "limit: must be positive");
    if (static_cast<size_t>(limit) < out.size()) out.resize(limit);
  }
  if (has_file)
    for (size_t i = 0; i < out.size(); ++i) out[i].id = prefix + ":" + std::to_string(i);
  else if (!prefix.empty())
    for (Scenario& s : out) s.id = prefix + ":" + s.id;
  if (out.empty()) throw InputError(where + "file: holds no scenarios");
  return out;
}

// `bound: {time_limit_s, <TourBoundOptions keys>}`; `{}` or an empty `bound:` asks for the
// defaults.
BoundSpec ReadBound(const json& j) {
  if (!j.is_object() && !j.is_null())
    throw InputError("bound: expected a mapping (time_limit_s and bound options)");
  BoundSpec b;
  b.enabled = true;
  const json given = j.is_null() ? json::object() : j;
  for (const auto& [key, value] : given.items()) {
    if (key == "time_limit_s") {
      b.time_limit_s = Number(value, "bound.time_limit_s");
      if (b.time_limit_s < 0) throw InputError("bound.time_limit_s: must be non-negative (0 = none)");
    } else {
      b.options[key] = OptionValue(value, "bound." + key);
    }
  }
  OptionSet set;
  b.tour.Declare(set);
  set.Apply(b.options, "bound");  // names the key, and the known ones (besides time_limit_s)
  if (const std::string error = OptionsError(b.tour); !error.empty())
    throw InputError("bound: " + error);
  b.all_options = set.ToJson().dump();
  return b;
}

}  // namespace

nlohmann::json ReadYamlOrJson(const std::string& path) {
  return ParseYamlOrJson(ReadTextFile(path, "config"), path);
}

nlohmann::json ParseYamlOrJson(const std::string& text, const std::string& path) {
  const size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && (text[first] == '{' || text[first] == '[')) {
    try {
      return json::parse(text);
    } catch (const json::exception& e) {
      throw InputError("config '" + path + "': malformed JSON: " + e.what());
    }
  }
  try {
    return YamlToJson(YAML::Load(text));
  } catch (const YAML::Exception& e) {
    throw InputError("config '" + path + "': malformed YAML: " + e.what());
  }
}

ExperimentConfig ParseExperimentConfig(const json& j, const std::string& base_dir,
                                       const PlannerRegistry& registry) {
  CheckKeys(j, "", {"name", "description", "scenarios", "planners", "steps_rad", "steps_ft",
                    "seeds", "time_limit_s", "node_limit", "memory_limit_mb", "bound"});
  ExperimentConfig c;
  if (j.contains("name")) {
    if (!j["name"].is_string()) throw InputError("name: expected a string");
    c.name = j["name"].get<std::string>();
  }
  // Scenarios: one source or a list of sources.
  const json& sources = Need(j, "scenarios", "");
  const std::vector<json> list = List(sources, "scenarios");
  for (size_t i = 0; i < list.size(); ++i) {
    const std::string where = sources.is_array() ? "scenarios[" + std::to_string(i) + "]." : "scenarios.";
    for (Scenario& s : ReadSource(list[i], where, base_dir)) c.scenarios.push_back(std::move(s));
  }
  std::set<std::string> ids;
  for (const Scenario& s : c.scenarios)
    if (!ids.insert(s.id).second)
      throw InputError("scenarios: duplicate scenario id '" + s.id + "' (give each source a 'name')");

  // Planners.
  const json& planners = Need(j, "planners", "");
  if (!planners.is_array() || planners.empty()) throw InputError("planners: expected a non-empty list");
  std::set<std::string> labels;
  for (size_t i = 0; i < planners.size(); ++i) {
    const std::string where = "planners[" + std::to_string(i) + "].";
    json p = planners[i];
    if (p.is_string()) p = json{{"name", p}};
    CheckKeys(p, where, {"name", "label", "options"});
    PlannerSpec spec;
    const json& name = Need(p, "name", where);
    if (!name.is_string()) throw InputError(where + "name: expected a planner name");
    spec.name = name.get<std::string>();
    spec.label = spec.name;
    if (p.contains("label")) {
      if (!p["label"].is_string()) throw InputError(where + "label: expected a string");
      spec.label = p["label"].get<std::string>();
    }
    if (p.contains("options") && !p["options"].is_null()) {
      if (!p["options"].is_object()) throw InputError(where + "options: expected a mapping");
      for (const auto& [key, value] : p["options"].items())
        spec.options[key] = OptionValue(value, where + "options." + key);
    }
    if (!registry.Find(spec.name)) {
      std::string known;
      for (const auto& n : registry.names()) known += (known.empty() ? "" : ", ") + n;
      throw InputError(where + "name: unknown planner '" + spec.name + "' (known: " + known + ")");
    }
    try {
      registry.Create(spec.name, spec.options);
    } catch (const InputError& e) {
      throw InputError(where + "options: " + e.what());
    }
    for (const OptionInfo& info : registry.Find(spec.name)->describe())
      spec.all_options[info.key] = info.default_value;
    for (const auto& [k, v] : spec.options) spec.all_options[k] = v;
    if (!labels.insert(spec.label).second)
      throw InputError(where + "label: duplicate label '" + spec.label + "'");
    c.planners.push_back(std::move(spec));
  }

  // Steps (§3.1.2: dpsi = dS / R_t), as radians or as lengths in the scenarios' unit.
  if (j.contains("steps_rad") && j.contains("steps_ft"))
    throw InputError("steps_ft: give steps_rad or steps_ft, not both");
  if (j.contains("steps_rad")) {
    for (const json& v : List(j["steps_rad"], "steps_rad")) {
      const double s = Number(v, "steps_rad");
      if (!(s > 0)) throw InputError("steps_rad: every step must be positive");
      c.steps_rad.push_back(s);
    }
  } else if (j.contains("steps_ft")) {
    double rt = c.scenarios.front().vehicle.turn_radius;
    for (const Scenario& s : c.scenarios)
      if (s.vehicle.turn_radius != rt)
        throw InputError("steps_ft: scenarios have different turn radii; use steps_rad");
    for (const json& v : List(j["steps_ft"], "steps_ft")) {
      const double s = Number(v, "steps_ft");
      if (!(s > 0)) throw InputError("steps_ft: every step must be positive");
      c.steps_rad.push_back(s / rt);
    }
  } else {
    c.steps_rad.push_back(kDefaultStepRad);
  }

  if (j.contains("seeds")) {
    for (const json& v : List(j["seeds"], "seeds")) {
      const int64_t s = Integer(v, "seeds");
      if (s < 0) throw InputError("seeds: must be non-negative");
      c.seeds.push_back(static_cast<uint64_t>(s));
    }
  } else {
    c.seeds.push_back(1);
  }
  if (j.contains("time_limit_s")) {
    c.time_limit_s = Number(j["time_limit_s"], "time_limit_s");
    if (c.time_limit_s < 0) throw InputError("time_limit_s: must be non-negative (0 = none)");
  }
  if (j.contains("node_limit")) {
    c.node_limit = Integer(j["node_limit"], "node_limit");
    if (c.node_limit < 0) throw InputError("node_limit: must be non-negative (0 = none)");
  }
  if (j.contains("memory_limit_mb")) {
    c.memory_limit_mb = Number(j["memory_limit_mb"], "memory_limit_mb");
    if (c.memory_limit_mb < 0) throw InputError("memory_limit_mb: must be non-negative (0 = the default: 60 % of physical memory, shared among --jobs)");
  }
  if (j.contains("bound")) c.bound = ReadBound(j["bound"]);
  return c;
}

ExperimentConfig ReadExperimentConfig(const std::string& path, const PlannerRegistry& registry) {
  const json j = ReadYamlOrJson(path);
  ExperimentConfig c = ParseExperimentConfig(j, fs::path(path).parent_path().string(), registry);
  if (c.name.empty()) c.name = fs::path(path).stem().string();
  return c;
}

std::string HashHex(const std::string& bytes) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char ch : bytes) {
    h ^= ch;
    h *= 0x100000001b3ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string ScenarioHash(const Scenario& scenario) {
  Scenario s = scenario;
  s.id.clear();
  return HashHex(ScenarioToJson(s).dump());
}

std::string CanonicalOptions(const KeyValues& options) {
  json o = json::object();
  for (const auto& [k, v] : options) o[k] = v;
  return o.dump();
}

}  // namespace sensepath::experiments
