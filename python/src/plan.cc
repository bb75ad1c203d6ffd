// Planning: the registry's planners, plan(), the Plan it returns, and verify().
#include <pybind11/stl.h>

#include <cmath>
#include <optional>

#include "bindings.h"
#include "convert.h"
#include "sensepath/core/error.h"
#include "sensepath/core/verify.h"

namespace sensepath::python {

namespace {

using namespace pybind11::literals;

struct PlannerInfo {
  std::string name, description;
  Capabilities capabilities;
  std::vector<OptionInfo> options;
};

/// An option's default as the Python value: Describe() writes reals, integers and booleans as
/// JSON, so JSON reads them back exactly; strings and choices are the text itself.
py::object TypedDefault(const OptionInfo& o) {
  if (o.type == "real" || o.type == "integer" || o.type == "bool")
    return FromJson(nlohmann::json::parse(o.default_value));
  return py::str(o.default_value);
}

struct Verification {
  std::string problem;
  PlanResult reflown;
};

nlohmann::json PlanJson(py::handle plan) {
  if (py::isinstance<PlanResult>(plan)) return ToJson(plan.cast<const PlanResult&>());
  if (py::isinstance<py::str>(plan)) {
    try {
      return nlohmann::json::parse(plan.cast<std::string>());
    } catch (const nlohmann::json::exception& e) {
      throw InputError("plan: malformed JSON (" + std::string(e.what()).substr(0, 120) + ")");
    }
  }
  return ToJson(plan, "plan");
}

/// Samples, the namedtuple sample() returns, made when the module is imported. Leaked on
/// purpose: a py::object must not be destroyed after the interpreter is finalized.
py::object* samples_type = nullptr;

/// The planner of this thread's last plan() call, reused when the next call names the same
/// planner and options: building one (binding and checking its options) costs a few
/// microseconds, a fifth of a greedy planner's whole plan. Plan() is const and each thread has
/// its own, so no planner object is used by two threads at once.
const Planner& ThreadPlanner(const std::string& name, const KeyValues& options) {
  thread_local struct {
    std::string name;
    KeyValues options;
    std::unique_ptr<Planner> planner;
  } last;
  if (!last.planner || last.name != name || last.options != options) {
    last.planner = Registry().Create(name, options);
    last.name = name;
    last.options = options;
  }
  return *last.planner;
}

}  // namespace

void BindPlan(py::module_& m) {
  samples_type = new py::object(py::module_::import("collections").attr("namedtuple")(
      "Samples", py::make_tuple("x", "y", "heading", "s")));
  samples_type->attr("__doc__") =
      "Poses along a plan's path: numpy arrays x, y, heading (rad) and arc length s.";
  m.attr("Samples") = *samples_type;

  py::class_<OptionInfo>(m, "OptionInfo", "One option of a planner (`sensepath planners`).")
      .def_readonly("key", &OptionInfo::key)
      .def_readonly("type", &OptionInfo::type, "real, integer, bool, string or choice")
      .def_property_readonly("default", &TypedDefault, "The default, as a Python value.")
      .def_readonly("range", &OptionInfo::range,
                    "Allowed values: '[min, max]', 'a|b|c', 'true|false', or '' (any).")
      .def_readonly("help", &OptionInfo::help)
      .def("__repr__", [](const OptionInfo& o) {
        return "OptionInfo(" + o.key + "=" + o.default_value + ", " + o.type +
               (o.range.empty() ? "" : " " + o.range) + ")";
      });

  py::class_<PlannerInfo>(m, "PlannerInfo", "A registered planner: what it does, serves and takes.")
      .def_readonly("name", &PlannerInfo::name)
      .def_readonly("description", &PlannerInfo::description)
      .def_property_readonly("capabilities", [](const PlannerInfo& p) {
            return FromJson(p.capabilities.ToJson());
          }, "What it serves: open_paths, closed_tours, free_start, footprints, disk_sensor, "
             "disk_regions, each True or False.")
      .def_readonly("options", &PlannerInfo::options)
      .def_property_readonly("defaults", [](const PlannerInfo& p) {
            py::dict out;
            for (const OptionInfo& o : p.options) out[py::str(o.key)] = TypedDefault(o);
            return out;
          }, "Every option's default, by key.")
      .def("__repr__", [](const PlannerInfo& p) {
        return "PlannerInfo('" + p.name + "': " + p.description + ")";
      });

  m.def("planners", [] {
          std::vector<PlannerInfo> out;
          for (const auto& e : Registry().entries())
            out.push_back({e.name, e.description, e.capabilities, e.describe()});
          return out;
        }, "Every registered planner, in the order of `sensepath planners`.");

  py::class_<Visit>(m, "Visit", "A target's first sensing along the path (§1.8).")
      .def_readonly("target", &Visit::target, "Index into the scenario's targets.")
      .def_readonly("s", &Visit::s, "Arc length at first sensing.")
      .def_readonly("t", &Visit::t, "s / vehicle speed.")
      .def("__repr__", [](const Visit& v) {
        return "Visit(target=" + std::to_string(v.target) + ", s=" +
               py::repr(py::float_(v.s)).cast<std::string>() + ")";
      });

  py::class_<PlanStats>(m, "Stats", "What a plan cost.")
      .def_readonly("wall_s", &PlanStats::wall_s, "The whole Plan() call, s.")
      .def_readonly("time_to_best_s", &PlanStats::time_to_best_s, "When the returned path was found, s.")
      .def_readonly("evaluations", &PlanStats::evaluations, "Path length evaluations (optimizers).")
      .def_readonly("nodes_expanded", &PlanStats::nodes_expanded, "Tree nodes created (discrete planners).")
      .def_readonly("peak_nodes", &PlanStats::peak_nodes, "Most tree nodes alive at once.")
      .def_readonly("iterations", &PlanStats::iterations, "Trials, optimizer iterations, ...")
      .def("__repr__", [](const PlanStats& s) {
        return "Stats(wall_s=" + py::repr(py::float_(s.wall_s)).cast<std::string>() +
               ", nodes_expanded=" + std::to_string(s.nodes_expanded) +
               ", evaluations=" + std::to_string(s.evaluations) + ")";
      });

  py::class_<PlanResult>(m, "Plan", R"doc(
What a planner returned (schema sensepath.plan/1): status, the path as segments from its start,
its length, the order in which the targets are first sensed and where, and what it cost. A plan
stopped by a limit has that limit's status and the best path found.)doc")
      .def_readonly("planner", &PlanResult::planner)
      .def_property_readonly("status", [](const PlanResult& r) { return ToString(r.status); },
                             "ok, time_limit, node_limit, memory_limit, step_limit, "
                             "evaluation_limit or failed.")
      .def_readonly("message", &PlanResult::message, "Why, when status is not ok.")
      .def_property_readonly("ok", [](const PlanResult& r) { return r.status == PlanStatus::kOk; })
      .def_readonly("senses_all", &PlanResult::senses_all, "The path senses every target.")
      .def_readonly("closes", &PlanResult::closes, "A closed tour's path ends at its start pose.")
      .def_readonly("length", &PlanResult::length, "In the scenario's length unit.")
      .def_readonly("turn_radius", &PlanResult::turn_radius)
      .def_property_readonly("length_rt", &PlanResult::length_rt, "length in turning radii.")
      .def_readonly("order", &PlanResult::order, "Targets in order of first sensing.")
      .def_readonly("visits", &PlanResult::visits, "Where each target is first sensed, in order.")
      .def_readonly("stats", &PlanResult::stats)
      .def_property_readonly("details", [](const PlanResult& r) -> py::object {
            return r.details.is_null() ? py::dict() : FromJson(r.details);
          }, "The planner's own specifics (backend return codes, heuristic used, ...).")
      .def_property_readonly("start", [](const PlanResult& r) {
            const Pose& p = r.path.start();
            return py::make_tuple(p.x, p.y, p.heading);
          }, "(x, y, heading) where the path starts.")
      .def_property_readonly("segments", [](const PlanResult& r) {
            py::list out;
            for (const Segment& s : r.path.segments())
              out.append(py::make_tuple(std::string(1, static_cast<char>(s.kind)), s.length));
            return out;
          }, "[(kind, length), ...]: 'L' left turn, 'R' right turn, 'S' straight.")
      .def_readonly("trace", &PlanResult::trace,
                    "The points an optimizer evaluated, in order (plan(..., trace=True)).")
      .def("sample", [](const PlanResult& r, double ds) {
            if (!(ds > 0) || !std::isfinite(ds)) throw InputError("sample: ds must be a positive number");
            if (r.path.length() / ds + r.path.segments().size() > 1e8)
              throw InputError("sample: ds gives more than 1e8 poses");
            std::vector<double> s;
            const std::vector<Pose> poses = r.path.Sample(ds, &s);
            std::vector<double> x(poses.size()), y(poses.size()), h(poses.size());
            for (size_t i = 0; i < poses.size(); ++i) {
              x[i] = poses[i].x;
              y[i] = poses[i].y;
              h[i] = poses[i].heading;
            }
            return (*samples_type)(ToArray(std::move(x)), ToArray(std::move(y)), ToArray(std::move(h)),
                                 ToArray(std::move(s)));
          }, "ds"_a, R"doc(
Poses of the flown path at most ds apart (each segment in equal pieces, every segment's ends
included): Samples(x, y, heading, s), numpy arrays, heading in radians, s the arc length.)doc")
      .def("to_dict", [](const PlanResult& r) { return FromJson(ToJson(r)); },
           "The plan JSON (schema sensepath.plan/1) as a dict, as `sensepath plan --json` prints it.")
      .def("to_json", [](const PlanResult& r, int indent) { return ToJson(r).dump(indent); },
           "indent"_a = -1, "The plan JSON as text.")
      .def_static("from_dict", [](const py::dict& d) { return PlanResultFromJson(ToJson(d, "plan")); },
                  "data"_a, "A plan from its JSON (for verify); stats and details are not read.")
      .def_static("from_json", [](const std::string& text) { return PlanResultFromJson(PlanJson(py::str(text))); },
                  "text"_a, "A plan from its JSON text (for verify); stats and details are not read.")
      .def("__repr__", [](const PlanResult& r) {
        std::string order;
        for (int t : r.order) order += (order.empty() ? "" : ", ") + std::to_string(t);
        return "Plan(planner='" + r.planner + "', status='" + ToString(r.status) + "', length=" +
               py::repr(py::float_(r.length)).cast<std::string>() + ", order=[" + order + "])";
      });

  m.def("plan", [](const Scenario& scenario, const std::string& planner, std::optional<double> step,
                   std::optional<double> step_rad, uint64_t seed, std::optional<double> time_limit,
                   int64_t node_limit, double memory_limit, bool trace, const py::kwargs& options) {
          PlanOptions o;
          if (step && step_rad) throw InputError("give step or step_rad, not both");
          if (step) o.step_rad = *step / scenario.vehicle.turn_radius;
          if (step_rad) o.step_rad = *step_rad;
          o.seed = seed;
          if (time_limit) o.time_limit_s = *time_limit;
          o.node_limit = node_limit;
          o.memory_limit_mb = memory_limit;
          o.record_trace = trace;
          o.Validate();
          const KeyValues kv = ToKeyValues(options);
          PlanResult r;
          {
            py::gil_scoped_release release;
            r = ThreadPlanner(planner, kv).Plan(scenario, o);
          }
          if (r.status == PlanStatus::kInvalidInput) throw InputError(r.message);
          return r;
        }, "scenario"_a, "planner"_a, py::kw_only(), "step"_a = py::none(), "step_rad"_a = py::none(),
        "seed"_a = 1, "time_limit"_a = py::none(), "node_limit"_a = 0, "memory_limit"_a = 0.0,
        "trace"_a = false, R"doc(
Plans `scenario` with the registered planner `planner` (see planners()), as `sensepath plan`.

step: the discrete step dS in the scenario's length unit, or step_rad: the heading change
dS / R_t (default 400 ft at R_t = 1700 ft, 0.2353 rad). seed: every random choice. time_limit
(s), node_limit (tree nodes alive at once), memory_limit (MiB of tree nodes, default 60 % of
physical memory): a plan that reaches one returns its best path with that status. trace: keep
the points an optimizer evaluated. Any other keyword is a planner option (key=value of
`sensepath plan --opt`). Bad input raises ValueError with the command line's message. The GIL
is released while planning, so plans in several threads run in parallel.)doc");

  py::class_<Verification>(m, "Verification", "The outcome of verify(): valid, or the first problem.")
      .def_property_readonly("valid", [](const Verification& v) { return v.problem.empty(); })
      .def_readonly("problem", &Verification::problem, "'' when valid, else the first problem.")
      .def_readonly("reflown", &Verification::reflown, "The plan as re-flown on the scenario.")
      .def("__bool__", [](const Verification& v) { return v.problem.empty(); })
      .def("__repr__", [](const Verification& v) {
        return v.problem.empty() ? std::string("Verification(valid)")
                                 : "Verification(invalid: " + v.problem + ")";
      });

  m.def("verify", [](const Scenario& scenario, py::handle plan) {
          const nlohmann::json j = PlanJson(plan);
          Verification v;
          v.problem = VerifyPlanJson(scenario, j, &v.reflown);
          return v;
        }, "scenario"_a, "plan"_a, R"doc(
Re-flies a plan (a Plan, its dict or its JSON text) on `scenario`, as `sensepath verify`: the
start, the turn radius, the length and length_rt, every target sensed, a closed tour back at its
start, the order and visits as stated. Returns a Verification (true when valid); a malformed
plan raises ValueError.)doc");
}

}  // namespace sensepath::python
