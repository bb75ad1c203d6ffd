#pragma once
// Conversions between Python objects and the library's JSON and key=value forms, so that the
// bindings hand every value to the library's own readers (ScenarioFromJson, the option parser)
// and never re-implement their checks.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sensepath/core/options.h"

namespace sensepath::python {

namespace py = pybind11;

/// A Python value of JSON's kinds (dict with str keys, list/tuple, str, int, float, bool, None;
/// numpy scalars and arrays through their Python values) as JSON. Throws InputError naming
/// `where` for anything else.
nlohmann::json ToJson(py::handle value, const std::string& where);
/// JSON as the Python value json.loads would give.
py::object FromJson(const nlohmann::json& j);

/// Planner options given as Python keyword arguments, as the key=value strings of
/// `sensepath plan --opt`: True/False as true/false, numbers as their shortest exact text,
/// a list or tuple as its items joined by commas ("order": [2, 0, 1] is "2,0,1").
KeyValues ToKeyValues(const py::dict& options);

/// `values` as a 1-D numpy array that owns them (moved, not copied).
py::array_t<double> ToArray(std::vector<double> values);

}  // namespace sensepath::python
