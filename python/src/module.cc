// sensepath._sensepath: the library behind `import sensepath` (python/sensepath/__init__.py).
// Every call goes to the same library functions as the command line, so both give the same
// plans and the same one-line messages; bad input raises ValueError with that message.
#include "bindings.h"

#include "sensepath/core/error.h"
#include "sensepath/experiments/builtin.h"

namespace sensepath::python {

const PlannerRegistry& Registry() {
  static const PlannerRegistry registry = experiments::BuiltinRegistry();
  return registry;
}

}  // namespace sensepath::python

PYBIND11_MODULE(_sensepath, m) {
  namespace sp = sensepath::python;
  m.doc() = "sensepath: the shortest flyable path along which an aircraft's sensor footprint "
            "passes over every target (Howlett 2003). Import the package `sensepath`.";
  pybind11::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const sensepath::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  sp::Registry();
  sp::BindScenario(m);
  sp::BindPlan(m);
  sp::BindStudies(m);
}
