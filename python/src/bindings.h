#pragma once
// The parts of the module sensepath._sensepath, one function per source file, and what they
// share.

#include <pybind11/pybind11.h>

#include "sensepath/core/registry.h"

namespace sensepath::python {

namespace py = pybind11;

/// Every registered planner (experiments::BuiltinRegistry), built once when the module is
/// imported. Create() and the planners it builds are const, so threads share it.
const PlannerRegistry& Registry();

void BindScenario(py::module_& m);  // scenario.cc: Scenario, load_scenarios, generate
void BindPlan(py::module_& m);      // plan.cc: planners, plan, Plan, verify
void BindStudies(py::module_& m);   // studies.cc: landscape, run_experiment, load_runs

}  // namespace sensepath::python
