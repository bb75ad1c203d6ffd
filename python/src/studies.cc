// Studies: path-length landscapes, experiment sweeps and their results databases.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <sstream>

#include "bindings.h"
#include "convert.h"
#include "sensepath/core/error.h"
#include "sensepath/search/orders.h"
#include "sensepath/experiments/landscape.h"
#include "sensepath/experiments/runner.h"

namespace sensepath::python {

namespace {

using namespace pybind11::literals;

struct LandscapeResult {
  std::string param;
  double turn_radius = 0.0;
  search::Landscape grid;

  bool two_d() const { return grid.dim1 >= 0; }
  std::vector<py::ssize_t> shape() const {
    if (!two_d()) return {static_cast<py::ssize_t>(grid.axis0.size())};
    return {static_cast<py::ssize_t>(grid.axis1.size()), static_cast<py::ssize_t>(grid.axis0.size())};
  }
  std::vector<py::ssize_t> strides() const {
    const auto row = static_cast<py::ssize_t>(grid.axis0.size() * sizeof(double));
    if (!two_d()) return {sizeof(double)};
    return {row, sizeof(double)};
  }
};

/// A numpy view of `values`, kept alive by (and with its base set to) the Landscape `owner`.
py::array_t<double> View(std::vector<double>& values, std::vector<py::ssize_t> shape,
                         std::vector<py::ssize_t> strides, py::handle owner) {
  return py::array_t<double>(std::move(shape), std::move(strides), values.data(), owner);
}

/// An integer or a sequence of integers (numpy's included).
std::vector<int> Ints(const py::object& value, const char* name) {
  const auto integer = [](const py::object& v) { return py::isinstance<py::int_>(v) || py::hasattr(v, "__index__"); };
  if (integer(value)) return {py::int_(value).cast<int>()};
  std::vector<int> out;
  for (const auto& item : value) {
    const auto v = py::reinterpret_borrow<py::object>(item);
    if (!integer(v)) throw InputError(std::string(name) + ": expected integers");
    out.push_back(py::int_(v).cast<int>());
  }
  return out;
}

/// The runs as columns, one list per column a reader of `runs` sees (ForEachReadColumn).
py::dict Columns(const std::vector<experiments::RunRow>& rows) {
  std::vector<py::list> columns;
  std::vector<const char*> names;
  for (const experiments::RunRow& row : rows) {
    size_t k = 0;
    experiments::ForEachReadColumn(row, [&](const char* name, const auto& field) {
      if (k == columns.size()) {
        columns.emplace_back();
        names.push_back(name);
      }
      columns[k++].append(py::cast(field));
    });
  }
  if (rows.empty()) {  // the columns of an empty table
    experiments::RunRow none;
    experiments::ForEachReadColumn(none, [&](const char* name, const auto&) {
      names.push_back(name);
      columns.emplace_back();
    });
  }
  py::dict out;
  for (size_t k = 0; k < names.size(); ++k) out[names[k]] = columns[k];
  return out;
}

}  // namespace

void BindStudies(py::module_& m) {
  py::class_<experiments::Roughness>(m, "Roughness",
                                     "How rugged a landscape is along its grid lines (§2.3).")
      .def_readonly("lines", &experiments::Roughness::lines)
      .def_readonly("jumps_per_line", &experiments::Roughness::jumps_per_line)
      .def_readonly("total_variation_rt", &experiments::Roughness::total_variation_rt,
                    "Sum of |steps| along a line, in turning radii, mean over the lines.")
      .def_readonly("largest_jump_rt", &experiments::Roughness::largest_jump_rt)
      .def("__repr__", [](const experiments::Roughness& r) {
        return "Roughness(lines=" + std::to_string(r.lines) + ", jumps_per_line=" +
               py::repr(py::float_(r.jumps_per_line)).cast<std::string>() + ")";
      });

  py::class_<LandscapeResult>(m, "Landscape", py::buffer_protocol(), R"doc(
Path length over a 1-D or 2-D grid of a constrained-end parameterization (Figs. 2.6, 2.9).
values[j, i] is the length at (axis0[i], axis1[j]) (values[i] in 1-D), in the scenario's unit.
values, axis0 and axis1 are numpy views of the landscape's own memory (no copy; their base is
this object, which also exposes values through the buffer protocol: numpy.asarray(landscape)).)doc")
      .def_buffer([](LandscapeResult& l) {
        return py::buffer_info(l.grid.values.data(), sizeof(double),
                               py::format_descriptor<double>::format(),
                               static_cast<py::ssize_t>(l.shape().size()), l.shape(), l.strides());
      })
      .def_readonly("param", &LandscapeResult::param)
      .def_property_readonly("dims", [](const LandscapeResult& l) {
            return l.two_d() ? py::make_tuple(l.grid.dim0, l.grid.dim1) : py::make_tuple(l.grid.dim0);
          }, "The swept variables.")
      .def_property_readonly("values", [](py::object self) {
            auto& l = self.cast<LandscapeResult&>();
            return View(l.grid.values, l.shape(), l.strides(), self);
          })
      .def_property_readonly("axis0", [](py::object self) {
            auto& l = self.cast<LandscapeResult&>();
            return View(l.grid.axis0, {static_cast<py::ssize_t>(l.grid.axis0.size())}, {sizeof(double)}, self);
          }, "Values of the first swept variable, rad.")
      .def_property_readonly("axis1", [](py::object self) {
            auto& l = self.cast<LandscapeResult&>();
            return View(l.grid.axis1, {static_cast<py::ssize_t>(l.grid.axis1.size())}, {sizeof(double)}, self);
          }, "Values of the second swept variable, rad (empty in 1-D).")
      .def("roughness", [](const LandscapeResult& l, double jump_rt_per_rad) {
            return experiments::MeasureRoughness(l.grid, l.turn_radius, jump_rt_per_rad);
          }, "jump_rt_per_rad"_a = 10.0,
          "Jumps (steps steeper than jump_rt_per_rad R_t per rad) and total variation per grid line.")
      .def("to_csv", [](const LandscapeResult& l) { return experiments::LandscapeCsv(l.grid); },
           "The CSV of `sensepath landscape`.");

  m.def("landscape", [](const Scenario& scenario, const std::string& param, const py::object& dims,
                        int points, py::object order, py::object base, const py::kwargs& linkage) {
          experiments::LandscapeRequest r;
          r.param = param;
          r.points = points;
          r.options = ToKeyValues(linkage);
          const std::vector<int> d = Ints(dims, "dims");
          if (d.empty() || d.size() > 2) throw InputError("dims takes one or two variables");
          r.dim0 = d[0];
          r.dim1 = d.size() == 2 ? d[1] : -1;
          if (!order.is_none()) {
            std::string text;
            for (int t : Ints(order, "order")) text += (text.empty() ? "" : ",") + std::to_string(t);
            r.order = search::ParseOrder(text, static_cast<int>(scenario.targets.size()));
          }
          if (!base.is_none()) r.base = base.cast<std::vector<double>>();
          LandscapeResult out{param, scenario.vehicle.turn_radius, {}};
          {
            py::gil_scoped_release release;
            out.grid = experiments::ComputeLandscape(scenario, r);
          }
          return out;
        }, "scenario"_a, "param"_a = "linkage", "dims"_a = 0, "points"_a = 360, "order"_a = py::none(),
        "base"_a = py::none(), R"doc(
Path length over a grid of the constrained-end variables, as `sensepath landscape`.

param: "dubins" (the headings at the targets, §2.2), "dubins-reduced" (§2.2.3) or "linkage"
(phi of each segment, §2.3). dims: the swept variable, or two of them for a 2-D grid. points:
grid points per swept variable over [0, 2 pi). order: the target order (default 0, 1, ...).
base: the values of the other variables (default 0). Other keywords are the linkage geometry
(standoff, offset, breakage).)doc");

  py::class_<experiments::RunnerSummary>(m, "RunSummary", "What run_experiment() did.")
      .def_readonly("listed", &experiments::RunnerSummary::listed, "Runs of the config.")
      .def_readonly("skipped", &experiments::RunnerSummary::skipped, "Already in the database.")
      .def_readonly("ran", &experiments::RunnerSummary::ran)
      .def_readonly("not_ok", &experiments::RunnerSummary::not_ok, "Stopped by a limit or failed.")
      .def_readonly("unsensed", &experiments::RunnerSummary::unsensed,
                    "Results that do not sense every target.")
      .def_readonly("bounds_ran", &experiments::RunnerSummary::bounds_ran,
                    "Lower bounds computed (a config with bound:), one per scenario.")
      .def_readonly("bounds_skipped", &experiments::RunnerSummary::bounds_skipped,
                    "Lower bounds already in the database.")
      .def_readonly("wall_s", &experiments::RunnerSummary::wall_s)
      .def("__repr__", [](const experiments::RunnerSummary& s) {
        return "RunSummary(listed=" + std::to_string(s.listed) + ", ran=" + std::to_string(s.ran) +
               ", skipped=" + std::to_string(s.skipped) + ", not_ok=" + std::to_string(s.not_ok) + ")";
      });

  m.def("run_experiment", [](py::object config, const std::filesystem::path& db, int jobs) {
          if (jobs < 1) throw InputError("jobs must be positive");
          experiments::ExperimentConfig c;
          if (py::isinstance<py::dict>(config)) {
            const std::string cwd = std::filesystem::current_path().string();
            c = experiments::ParseExperimentConfig(ToJson(config, "config"), cwd, Registry());
            if (c.name.empty()) c.name = db.stem().string();
          } else {
            c = experiments::ReadExperimentConfig(config.cast<std::filesystem::path>().string(), Registry());
          }
          experiments::RunnerOptions o;
          o.jobs = jobs;
          std::ostringstream log;
          experiments::RunnerSummary summary;
          {
            py::gil_scoped_release release;
            experiments::ResultsDb results(db.string(), experiments::ResultsDb::Mode::kReadWrite, "db");
            summary = experiments::RunExperiment(c, Registry(), results, o, log);
          }
          if (!log.str().empty()) py::module_::import("sys").attr("stderr").attr("write")(log.str());
          return summary;
        }, "config"_a, "db"_a, "jobs"_a = 1, R"doc(
Runs the sweep a config describes into the SQLite database `db`, as `sensepath experiment`:
config is a YAML or JSON file, or a dict of the same fields (experiments/configs/README.md;
relative scenario files are then read from the current folder, and the name defaults to the
database's stem). Runs already in the database are skipped; `jobs` run in parallel.)doc");

  m.def("_runs", [](const std::filesystem::path& db, bool latest) {
          std::vector<experiments::RunRow> rows;
          {
            py::gil_scoped_release release;
            rows = experiments::ResultsDb(db.string(), experiments::ResultsDb::Mode::kReadOnly, "db").Rows();
            if (latest) rows = experiments::LatestRuns(rows);
          }
          return Columns(rows);
        }, "db"_a, "latest"_a = false, "The runs table as a dict of columns (load_runs builds the DataFrame).");
}

}  // namespace sensepath::python
