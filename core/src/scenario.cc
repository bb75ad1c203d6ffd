#include "sensepath/core/scenario.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "sensepath/core/angle.h"
#include "sensepath/core/error.h"
#include "sensepath/core/options.h"

namespace sensepath {

using nlohmann::json;

namespace {

void CheckKeys(const json& j, const std::string& where, const std::set<std::string>& allowed) {
  for (const auto& [key, value] : j.items())
    if (!allowed.count(key)) throw InputError(where + ": unknown field '" + key + "'");
}

double Number(const json& j, const std::string& key, const std::string& where) {
  if (!j.contains(key)) throw InputError(where + "." + key + " is missing");
  const json& v = j.at(key);
  if (!v.is_number()) throw InputError(where + "." + key + " must be a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw InputError(where + "." + key + " must be finite");
  return d;
}

Eigen::Vector2d Point(const json& j, const std::string& where, const std::string& alternative = "") {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
    throw InputError(where + " must be an [x, y] pair of numbers" + alternative);
  Eigen::Vector2d p(j[0].get<double>(), j[1].get<double>());
  if (!p.allFinite()) throw InputError(where + " must be finite");
  return p;
}

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

// Parses a line of comma-separated finite numbers, exactly `count` of them.
std::vector<double> Numbers(const std::string& line, size_t count, const std::string& where) {
  std::vector<double> out;
  std::stringstream in(line);
  std::string item;
  while (std::getline(in, item, ',')) {
    const std::optional<double> v = ParseNumber(Trim(item));
    if (!v) throw InputError(where + ": '" + Trim(line) + "' is not a list of numbers");
    if (!std::isfinite(*v)) throw InputError(where + ": non-finite number in '" + Trim(line) + "'");
    out.push_back(*v);
  }
  if (out.size() != count)
    throw InputError(where + ": expected " + std::to_string(count) + " comma-separated numbers, got '" +
                     Trim(line) + "'");
  return out;
}

}  // namespace

bool Scenario::has_regions() const {
  for (double r : regions)
    if (r > 0.0) return true;
  return false;
}

bool Scenario::uses_sensor() const {
  for (size_t i = 0; i < targets.size(); ++i)
    if (!(region(i) > 0.0)) return true;
  return false;
}

void Scenario::Validate() const {
  const std::string where = id.empty() ? "scenario" : id;
  if (free_start && !closed())
    throw InputError(where + ": free start on an open tour: only a closed tour "
                     "(\"tour\": \"closed\") may leave vehicle.x, y and heading out");
  if (!std::isfinite(start.x) || !std::isfinite(start.y) || !std::isfinite(start.heading))
    throw InputError(where + ": vehicle pose must be finite");
  if (std::abs(start.heading) > kMaxAbsHeadingRad)
    throw InputError(where + ": vehicle.heading must be within +-1e6 rad (a larger heading has no "
                     "meaningful angle in floating point)");
  if (!std::isfinite(vehicle.turn_radius) || vehicle.turn_radius <= 0.0)
    throw InputError(where + ": vehicle.turn_radius must be positive");
  const double far = kMaxAbsCoordinateRt * vehicle.turn_radius;
  auto beyond = [far](const Eigen::Vector2d& p) { return !(std::abs(p.x()) <= far && std::abs(p.y()) <= far); };
  if (beyond(start.position()))
    throw InputError(where + ": vehicle position must be within 1e9 turning radii of the origin");
  for (size_t i = 0; i < targets.size(); ++i)
    if (targets[i].allFinite() && beyond(targets[i]))
      throw InputError(where + ": targets[" + std::to_string(i) +
                       "] must be within 1e9 turning radii of the origin");
  if (!std::isfinite(vehicle.speed) || vehicle.speed <= 0.0)
    throw InputError(where + ": vehicle.speed must be positive");
  if (targets.empty()) throw InputError(where + ": no targets");
  if (targets.size() > 64) throw InputError(where + ": at most 64 targets are supported");
  for (size_t i = 0; i < targets.size(); ++i)
    if (!targets[i].allFinite())
      throw InputError(where + ": targets[" + std::to_string(i) + "] must be finite");
  if (!regions.empty() && regions.size() != targets.size())
    throw InputError(where + ": regions must be empty or hold one radius per target");
  for (size_t i = 0; i < regions.size(); ++i)
    if (!std::isfinite(regions[i]) || regions[i] < 0.0)
      throw InputError(where + ": targets[" + std::to_string(i) +
                       "] region radius must be positive, or 0 for a target the sensor senses");
}

double LengthScale(const Scenario& s) {
  double scale = s.vehicle.turn_radius;
  const auto grow = [&](double v) { scale = std::max(scale, std::abs(v)); };
  grow(s.start.x);
  grow(s.start.y);
  for (const auto& t : s.targets) {
    grow(t.x());
    grow(t.y());
  }
  for (double r : s.regions) grow(r);
  return scale;
}

Scenario ScenarioFromJson(const json& j) {
  if (!j.is_object()) throw InputError("scenario must be a JSON object");
  CheckKeys(j, "scenario", {"id", "tour", "vehicle", "sensor", "targets"});
  Scenario s;
  if (j.contains("id")) {
    if (j["id"].is_string()) s.id = j["id"].get<std::string>();
    else if (j["id"].is_number_integer()) s.id = std::to_string(j["id"].get<int64_t>());
    else throw InputError("scenario.id must be a string or an integer");
  }
  if (j.contains("tour")) {
    const json& t = j["tour"];
    if (t == "open") s.tour = Tour::kOpen;
    else if (t == "closed") s.tour = Tour::kClosed;
    else throw InputError("scenario.tour must be \"open\" or \"closed\", not " + t.dump());
  }
  if (!j.contains("vehicle")) throw InputError("scenario.vehicle is missing");
  const json& v = j["vehicle"];
  if (!v.is_object()) throw InputError("vehicle must be an object");
  CheckKeys(v, "vehicle", {"x", "y", "heading", "turn_radius", "speed"});
  // A closed tour may leave its whole start pose out (free start); anything else needs all of it.
  const bool any_pose = v.contains("x") || v.contains("y") || v.contains("heading");
  if (!any_pose && s.closed()) {
    s.free_start = true;
  } else {
    for (const char* key : {"x", "y", "heading"})
      if (!v.contains(key))
        throw InputError(std::string("vehicle.") + key + " is missing" +
                         (s.closed() ? " (a closed tour gives all of x, y and heading, or none: a free start)"
                                     : " (only a closed tour may leave its start free)"));
    s.start = {Number(v, "x", "vehicle"), Number(v, "y", "vehicle"), Number(v, "heading", "vehicle")};
  }
  if (v.contains("turn_radius")) s.vehicle.turn_radius = Number(v, "turn_radius", "vehicle");
  if (v.contains("speed")) s.vehicle.speed = Number(v, "speed", "vehicle");

  if (j.contains("sensor")) {
    const json& f = j["sensor"];
    if (!f.is_object() || !f.contains("type") || !f["type"].is_string())
      throw InputError("sensor must be an object with a \"type\"");
    const std::string type = f["type"].get<std::string>();
    if (type == "rectangle") {
      CheckKeys(f, "sensor", {"type", "along_track", "cross_track"});
      s.sensor = Footprint::Rectangle(Number(f, "along_track", "sensor"),
                                      Number(f, "cross_track", "sensor"));
    } else if (type == "polygon") {
      CheckKeys(f, "sensor", {"type", "vertices"});
      if (!f.contains("vertices") || !f["vertices"].is_array())
        throw InputError("sensor.vertices must be an array of [x, y] pairs");
      std::vector<Eigen::Vector2d> vs;
      for (size_t i = 0; i < f["vertices"].size(); ++i)
        vs.push_back(Point(f["vertices"][i], "sensor.vertices[" + std::to_string(i) + "]"));
      s.sensor = Footprint::Polygon(std::move(vs));
    } else if (type == "disk") {
      CheckKeys(f, "sensor", {"type", "radius"});
      s.sensor = Footprint::Disk(Number(f, "radius", "sensor"));
    } else {
      throw InputError("sensor.type must be \"rectangle\", \"polygon\" or \"disk\", not \"" + type + "\"");
    }
  }
  if (!j.contains("targets") || !j["targets"].is_array())
    throw InputError("scenario.targets must be an array of [x, y] or [x, y, r] arrays");
  for (size_t i = 0; i < j["targets"].size(); ++i) {
    const json& t = j["targets"][i];
    const std::string where = "targets[" + std::to_string(i) + "]";
    if (t.is_array() && t.size() == 3) {
      if (!t[0].is_number() || !t[1].is_number() || !t[2].is_number())
        throw InputError(where + " must be an [x, y, r] triple of numbers");
      s.targets.emplace_back(t[0].get<double>(), t[1].get<double>());
      if (!s.targets.back().allFinite()) throw InputError(where + " must be finite");
      const double r = t[2].get<double>();
      if (!std::isfinite(r) || r <= 0.0)
        throw InputError(where + ": region radius r must be a positive number");
      s.regions.resize(i, 0.0);
      s.regions.push_back(r);
    } else {
      s.targets.push_back(Point(t, where, " or [x, y, r]"));
    }
  }
  if (!s.regions.empty()) s.regions.resize(s.targets.size(), 0.0);
  s.Validate();
  return s;
}

json ScenarioToJson(const Scenario& s) {
  json j;
  if (!s.id.empty()) j["id"] = s.id;
  // Only what differs from the thesis's problem is written, so that every file written before
  // closed tours and regions existed is written again byte for byte.
  if (s.closed()) j["tour"] = "closed";
  if (s.free_start) {
    j["vehicle"] = {{"turn_radius", s.vehicle.turn_radius}, {"speed", s.vehicle.speed}};
  } else {
    j["vehicle"] = {{"x", s.start.x}, {"y", s.start.y}, {"heading", s.start.heading},
                    {"turn_radius", s.vehicle.turn_radius}, {"speed", s.vehicle.speed}};
  }
  if (s.sensor.is_disk()) {
    j["sensor"] = {{"type", "disk"}, {"radius", s.sensor.radius()}};
  } else if (s.sensor.is_rectangle()) {
    j["sensor"] = {{"type", "rectangle"},
                   {"along_track", s.sensor.along_track()},
                   {"cross_track", s.sensor.cross_track()}};
  } else {
    json vs = json::array();
    for (const auto& v : s.sensor.vertices()) vs.push_back({v.x(), v.y()});
    j["sensor"] = {{"type", "polygon"}, {"vertices", vs}};
  }
  json ts = json::array();
  for (size_t i = 0; i < s.targets.size(); ++i) {
    const auto& t = s.targets[i];
    if (s.region(i) > 0.0) ts.push_back({t.x(), t.y(), s.region(i)});
    else ts.push_back({t.x(), t.y()});
  }
  j["targets"] = ts;
  return j;
}

std::vector<Scenario> ParseScenarioJson(const std::string& text, const std::string& source) {
  // A single (possibly multi-line) object, or JSON Lines.
  try {
    json j = json::parse(text);
    if (j.is_object()) {
      Scenario s = ScenarioFromJson(j);
      if (s.id.empty()) s.id = source;
      return {s};
    }
  } catch (const json::exception&) {
    // not a single document: try JSON Lines below
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
  std::vector<Scenario> out;
  std::stringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (Trim(line).empty()) continue;
    const std::string where = source + ":" + std::to_string(n);
    json j;
    try {
      j = json::parse(line);
    } catch (const json::exception& e) {
      throw InputError(where + ": malformed JSON (" + std::string(e.what()).substr(0, 120) + ")");
    }
    try {
      Scenario s = ScenarioFromJson(j);
      if (s.id.empty()) s.id = where;
      out.push_back(std::move(s));
    } catch (const InputError& e) {
      throw InputError(where + ": " + e.what());
    }
  }
  if (out.empty()) throw InputError(source + ": no scenario");
  return out;
}

std::vector<Scenario> ParseTargetsTxt(const std::string& text, const std::string& source) {
  std::vector<std::pair<int, std::string>> lines;
  {
    std::stringstream in(text);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n)
      if (!Trim(line).empty()) lines.emplace_back(n, Trim(line));
  }
  std::vector<Scenario> out;
  size_t i = 0;
  auto next = [&](const char* what) -> const std::pair<int, std::string>& {
    if (i >= lines.size())
      throw InputError(source + ": truncated targets.txt, expected " + what + " after line " +
                       (lines.empty() ? std::string("0") : std::to_string(lines.back().first)));
    return lines[i++];
  };
  while (i < lines.size()) {
    Scenario s;
    const auto& [n0, pose_line] = next("the \"x,y,psi\" line");
    const auto pose = Numbers(pose_line, 3, source + ":" + std::to_string(n0));
    s.start = {pose[0], pose[1], pose[2]};
    const auto& [n1, count_line] = next("the target count");
    const auto count = Numbers(count_line, 1, source + ":" + std::to_string(n1));
    if (count[0] < 1 || count[0] > 64 || count[0] != std::floor(count[0]))
      throw InputError(source + ":" + std::to_string(n1) + ": target count must be an integer in 1..64");
    for (int t = 0; t < static_cast<int>(count[0]); ++t) {
      const auto& [nt, tl] = next("a target \"x,y\" line");
      const auto xy = Numbers(tl, 2, source + ":" + std::to_string(nt));
      s.targets.emplace_back(xy[0], xy[1]);
    }
    const auto& [ns, set_line] = next("the set number");
    const auto set = Numbers(set_line, 1, source + ":" + std::to_string(ns));
    std::ostringstream id;
    id << std::setprecision(15) << set[0];
    s.id = id.str();
    s.Validate();
    out.push_back(std::move(s));
  }
  if (out.empty()) throw InputError(source + ": no scenario");
  return out;
}

Scenario ParseDtspn(const std::string& text, const std::string& source, double turn_radius) {
  if (!std::isfinite(turn_radius) || turn_radius <= 0.0)
    throw InputError(source + ": the DTSPN turn radius must be a positive number");
  Scenario s;
  s.id = source;
  s.tour = Tour::kClosed;
  s.free_start = true;
  s.vehicle.turn_radius = turn_radius;
  s.vehicle.speed = 1.0;
  std::stringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (Trim(line).empty()) continue;
    const std::string where = source + ":" + std::to_string(n);
    std::stringstream fields(line);
    std::vector<double> v;
    for (std::string item; fields >> item;) {
      const std::optional<double> x = ParseNumber(item);
      if (!x) throw InputError(where + ": '" + Trim(line) + "' is not an \"x y r\" line of numbers");
      if (!std::isfinite(*x)) throw InputError(where + ": non-finite number in '" + Trim(line) + "'");
      v.push_back(*x);
    }
    if (v.size() != 3)
      throw InputError(where + ": expected 3 numbers \"x y r\", got '" + Trim(line) + "'");
    if (v[2] <= 0.0)
      throw InputError(where + ": region radius r must be positive, got '" + Trim(line) + "'");
    s.targets.emplace_back(v[0], v[1]);
    s.regions.push_back(v[2]);
  }
  if (s.targets.empty()) throw InputError(source + ": no regions (expected \"x y r\" lines)");
  if (s.targets.size() > 64) throw InputError(source + ": at most 64 regions are supported");
  s.Validate();
  return s;
}

ScenarioFormat ScenarioFormatFromString(const std::string& name, const std::string& field) {
  if (name == "auto") return ScenarioFormat::kAuto;
  if (name == "json") return ScenarioFormat::kJson;
  if (name == "targets") return ScenarioFormat::kTargets;
  if (name == "dtspn") return ScenarioFormat::kDtspn;
  throw InputError(field + " must be auto, json, targets or dtspn, not '" + name + "'");
}

std::vector<Scenario> ReadScenarios(const std::string& path, ScenarioFormat format,
                                    double turn_radius) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot open scenario file '" + path + "'");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) throw InputError(path + ": empty scenario file");
  switch (format) {
    case ScenarioFormat::kDtspn:
      return {ParseDtspn(text, path, turn_radius)};
    case ScenarioFormat::kJson:
      return ParseScenarioJson(text, path);
    case ScenarioFormat::kTargets:
      return ParseTargetsTxt(text, path);
    case ScenarioFormat::kAuto:
      break;
  }
  if (text[first] == '{') return ParseScenarioJson(text, path);
  if (text[first] == '[') throw InputError(path + ": expected a JSON object, not an array");
  return ParseTargetsTxt(text, path);
}

Scenario OnlyScenario(std::vector<Scenario> all, const std::string& source) {
  if (all.size() != 1)
    throw InputError(source + ": holds " + std::to_string(all.size()) +
                     " scenarios; one is expected here");
  return std::move(all.front());
}

Scenario ReadScenario(const std::string& path, ScenarioFormat format, double turn_radius) {
  return OnlyScenario(ReadScenarios(path, format, turn_radius), path);
}

std::string ScenariosToJsonLines(const std::vector<Scenario>& scenarios) {
  std::string out;
  for (const auto& s : scenarios) out += ScenarioToJson(s).dump() + "\n";
  return out;
}

std::string ScenariosToTargetsTxt(const std::vector<Scenario>& scenarios) {
  std::ostringstream out;
  out << std::setprecision(17);
  for (size_t k = 0; k < scenarios.size(); ++k) {
    const auto& s = scenarios[k];
    const std::string where = s.id.empty() ? "scenario" : s.id;
    if (s.closed()) throw InputError(where + ": targets.txt cannot hold a closed tour");
    if (s.has_regions()) throw InputError(where + ": targets.txt cannot hold disk regions");
    out << s.start.x << "," << s.start.y << "," << s.start.heading << "\n" << s.targets.size() << "\n";
    for (const auto& t : s.targets) out << t.x() << "," << t.y() << "\n";
    out << k << "\n";
  }
  return out.str();
}

}  // namespace sensepath
