#include "sensepath/core/plan_result.h"

#include <cmath>

#include "sensepath/core/error.h"

namespace sensepath {

using nlohmann::json;

namespace {
constexpr std::pair<PlanStatus, const char*> kStatusNames[] = {
    {PlanStatus::kOk, "ok"},
    {PlanStatus::kTimeLimit, "time_limit"},
    {PlanStatus::kNodeLimit, "node_limit"},
    {PlanStatus::kMemoryLimit, "memory_limit"},
    {PlanStatus::kStepLimit, "step_limit"},
    {PlanStatus::kEvaluationLimit, "evaluation_limit"},
    {PlanStatus::kInvalidInput, "invalid_input"},
    {PlanStatus::kFailed, "failed"},
};

double FiniteNumber(const json& j, const char* key, const std::string& where) {
  if (!j.contains(key) || !j[key].is_number())
    throw InputError(where + "." + key + " must be a number");
  const double v = j[key].get<double>();
  if (!std::isfinite(v)) throw InputError(where + "." + key + " must be finite");
  return v;
}
}  // namespace

const char* ToString(PlanStatus status) {
  for (const auto& [s, name] : kStatusNames)
    if (s == status) return name;
  return "failed";
}

PlanStatus PlanStatusFromString(const std::string& name) {
  for (const auto& [s, n] : kStatusNames)
    if (name == n) return s;
  throw InputError("plan.status: unknown status '" + name + "'");
}

json ToJson(const PlanResult& r) {
  json segments = json::array();
  for (const Segment& s : r.path.segments())
    segments.push_back({{"kind", std::string(1, static_cast<char>(s.kind))}, {"length", s.length}});
  json visits = json::array();
  for (const Visit& v : r.visits) visits.push_back({{"target", v.target}, {"s", v.s}, {"t", v.t}});
  json j = {
      {"schema", "sensepath.plan/1"},
      {"planner", r.planner},
      {"status", ToString(r.status)},
      {"start", {{"x", r.path.start().x}, {"y", r.path.start().y}, {"heading", r.path.start().heading}}},
      {"turn_radius", r.turn_radius},
      {"segments", segments},
      {"length", r.length},
      {"length_rt", r.length_rt()},
      {"order", r.order},
      {"visits", visits},
      {"stats",
       {{"wall_s", r.stats.wall_s},
        {"time_to_best_s", r.stats.time_to_best_s},
        {"evaluations", r.stats.evaluations},
        {"nodes_expanded", r.stats.nodes_expanded},
        {"peak_nodes", r.stats.peak_nodes},
        {"iterations", r.stats.iterations}}},
  };
  if (!r.message.empty()) j["message"] = r.message;
  if (!r.trace.empty()) j["trace"] = r.trace;
  if (!r.details.is_null()) j["details"] = r.details;
  return j;
}

PlanResult PlanResultFromJson(const json& j) {
  if (!j.is_object()) throw InputError("plan must be a JSON object");
  if (!j.contains("schema") || j["schema"] != "sensepath.plan/1")
    throw InputError("plan.schema must be \"sensepath.plan/1\"");
  PlanResult r;
  if (j.contains("planner") && j["planner"].is_string()) r.planner = j["planner"];
  if (!j.contains("status") || !j["status"].is_string())
    throw InputError("plan.status must be a string");
  r.status = PlanStatusFromString(j["status"]);
  if (!j.contains("start") || !j["start"].is_object()) throw InputError("plan.start is missing");
  const Pose start{FiniteNumber(j["start"], "x", "plan.start"),
                   FiniteNumber(j["start"], "y", "plan.start"),
                   FiniteNumber(j["start"], "heading", "plan.start")};
  r.turn_radius = FiniteNumber(j, "turn_radius", "plan");
  if (r.turn_radius <= 0) throw InputError("plan.turn_radius must be positive");
  r.path = Path(start, r.turn_radius);
  if (!j.contains("segments") || !j["segments"].is_array())
    throw InputError("plan.segments must be an array");
  for (size_t i = 0; i < j["segments"].size(); ++i) {
    const json& s = j["segments"][i];
    const std::string where = "plan.segments[" + std::to_string(i) + "]";
    if (!s.is_object() || !s.contains("kind") || !s["kind"].is_string())
      throw InputError(where + ".kind must be \"L\", \"R\" or \"S\"");
    const std::string kind = s["kind"];
    if (kind != "L" && kind != "R" && kind != "S")
      throw InputError(where + ".kind must be \"L\", \"R\" or \"S\", not \"" + kind + "\"");
    const double len = FiniteNumber(s, "length", where);
    if (len < 0) throw InputError(where + ".length must be non-negative");
    r.path.Append(static_cast<SegmentKind>(kind[0]), len);
  }
  r.length = FiniteNumber(j, "length", "plan");
  if (j.contains("order")) {
    if (!j["order"].is_array()) throw InputError("plan.order must be an array of integers");
    for (const auto& o : j["order"]) {
      if (!o.is_number_integer()) throw InputError("plan.order must be an array of integers");
      r.order.push_back(o.get<int>());
    }
  }
  if (j.contains("visits")) {
    if (!j["visits"].is_array()) throw InputError("plan.visits must be an array");
    for (size_t i = 0; i < j["visits"].size(); ++i) {
      const json& v = j["visits"][i];
      const std::string where = "plan.visits[" + std::to_string(i) + "]";
      if (!v.is_object() || !v.contains("target") || !v["target"].is_number_integer())
        throw InputError(where + ".target must be an integer");
      r.visits.push_back({v["target"].get<int>(), FiniteNumber(v, "s", where),
                          FiniteNumber(v, "t", where)});
    }
  }
  return r;
}

nlohmann::json NumberOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace sensepath
