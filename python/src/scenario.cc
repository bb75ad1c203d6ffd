// Scenario and the functions that make scenarios: the library's readers and generator.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <optional>

#include "bindings.h"
#include "convert.h"
#include "sensepath/core/error.h"
#include "sensepath/core/scenario.h"
#include "sensepath/experiments/generate.h"

namespace sensepath::python {

using namespace pybind11::literals;

void BindScenario(py::module_& m) {
  py::class_<Scenario> scenario(m, "Scenario", R"doc(
A planning problem: start pose, vehicle, sensor footprint and targets (thesis §1.4), and beyond
the thesis closed tours, a free start, disk regions and disk sensors (docs/formats.md).

Build one with Scenario(dict) / Scenario.from_dict, Scenario.from_json, Scenario.from_file or
Scenario.from_targets_txt; to_dict() gives the scenario JSON back. A Scenario is immutable: to
change one, edit its dict and build another. Bad input raises ValueError naming the field.)doc");
  scenario.def(py::init([](const py::dict& d) { return ScenarioFromJson(ToJson(d, "scenario")); }),
           "data"_a, "The scenario of a dict in the scenario JSON format (docs/formats.md).")
      .def_static("from_dict", [](const py::dict& d) { return ScenarioFromJson(ToJson(d, "scenario")); },
                  "data"_a, "The scenario of a dict in the scenario JSON format (docs/formats.md).")
      .def_static("from_json", [](const std::string& text) {
            return OnlyScenario(ParseScenarioJson(text, "<json>"), "<json>");
          }, "text"_a, "The one scenario of a JSON text (an object, or JSON Lines of one line).")
      .def_static("from_targets_txt", [](const std::string& text) {
            return OnlyScenario(ParseTargetsTxt(text, "<targets.txt>"), "<targets.txt>");
          }, "text"_a, "The one scenario of a text in the thesis's targets.txt format (Appendix A).")
      .def_static("from_file", [](const std::filesystem::path& path, const std::string& format,
                                  std::optional<double> turn_radius) {
            return ReadScenario(path.string(), ScenarioFormatFromString(format, "format"), turn_radius.value_or(0.0));
          }, "path"_a, "format"_a = "auto", "turn_radius"_a = py::none(), R"doc(
The one scenario of a file. format: "auto" (JSON if the first character is '{', else
targets.txt), "json", "targets" or "dtspn" (a DTSPN instance, "x y r" lines: a closed tour with
a free start, which needs turn_radius).)doc")
      .def("to_dict", [](const Scenario& s) { return FromJson(ScenarioToJson(s)); },
           "The scenario JSON as a dict: Scenario(s.to_dict()) == s.")
      .def("to_json", [](const Scenario& s) { return ScenarioToJson(s).dump(); },
           "The scenario JSON as one line of text.")
      .def_readonly("id", &Scenario::id, "Free label (readers set '<file>:<n>').")
      .def_property_readonly("closed", &Scenario::closed, "True for a closed tour.")
      .def_readonly("free_start", &Scenario::free_start,
                    "A closed tour whose start pose the planner chooses.")
      .def_property_readonly("start", [](const Scenario& s) -> py::object {
            if (s.free_start) return py::none();
            return py::make_tuple(s.start.x, s.start.y, s.start.heading);
          }, "(x, y, heading) of the start pose, heading in radians from +x; None for a free start.")
      .def_property_readonly("turn_radius", [](const Scenario& s) { return s.vehicle.turn_radius; },
                             "The vehicle's turn radius R_t, in the scenario's length unit.")
      .def_property_readonly("speed", [](const Scenario& s) { return s.vehicle.speed; },
                             "The vehicle's speed (times over target are s / speed).")
      .def_property_readonly("targets", [](const Scenario& s) {
            py::array_t<double> out({static_cast<py::ssize_t>(s.targets.size()), py::ssize_t{2}});
            auto a = out.mutable_unchecked<2>();
            for (size_t i = 0; i < s.targets.size(); ++i) {
              a(i, 0) = s.targets[i].x();
              a(i, 1) = s.targets[i].y();
            }
            return out;
          }, "The targets as an n x 2 array of x, y (a copy).")
      .def_property_readonly("regions", [](const Scenario& s) {
            std::vector<double> r(s.targets.size());
            for (size_t i = 0; i < r.size(); ++i) r[i] = s.region(i);
            return r;
          }, "Per target, the radius of its own disk region, or 0 when the sensor senses it.")
      .def("__eq__", [](const Scenario& a, const Scenario& b) {
            nlohmann::json x = ScenarioToJson(a), y = ScenarioToJson(b);
            x.erase("id");
            y.erase("id");
            return x == y;
          }, py::is_operator(), "Equal when they state the same problem (the id, a label, is not compared).")
      .def("__repr__", [](const Scenario& s) {
            std::string out = "Scenario(id=" + py::repr(py::str(s.id)).cast<std::string>() + ", " +
                              std::to_string(s.targets.size()) + " targets, " +
                              (s.closed() ? (s.free_start ? "closed tour, free start" : "closed tour")
                                          : "open path") + ", turn_radius=" +
                              py::repr(py::float_(s.vehicle.turn_radius)).cast<std::string>() + ")";
            return out;
          })
      .def(py::pickle([](const Scenario& s) { return ScenarioToJson(s).dump(); },
                      [](const std::string& text) { return OnlyScenario(ParseScenarioJson(text, "<pickle>"), "<pickle>"); }));
  // Wherever a Scenario is taken, its dict is taken too.
  py::implicitly_convertible<py::dict, Scenario>();

  m.def("load_scenarios", [](const std::filesystem::path& path, const std::string& format,
                             std::optional<double> turn_radius) {
          return ReadScenarios(path.string(), ScenarioFormatFromString(format, "format"), turn_radius.value_or(0.0));
        }, "path"_a, "format"_a = "auto", "turn_radius"_a = py::none(), R"doc(
Every scenario of a file: JSON (one object or JSON Lines), the thesis's targets.txt (blocks may
be concatenated) or, with format="dtspn" and turn_radius, a DTSPN instance.)doc");

  m.def("generate", [](int targets, int count, uint64_t seed, double world_rt) {
          experiments::GenerateOptions o;
          o.targets = targets;
          o.count = count;
          o.seed = seed;
          o.world_rt = world_rt;
          return experiments::GenerateScenarios(o);
        }, "targets"_a, "count"_a, "seed"_a = 1, "world_rt"_a = 2.35, R"doc(
A seeded set of the thesis distribution (§4.1.1): start and targets uniform in a world_rt x
world_rt square of turn radii, heading uniform, thesis vehicle and footprint. Scenario k depends
only on (seed, k) and is the k-th line of `sensepath generate` with the same arguments.)doc");
}

}  // namespace sensepath::python
