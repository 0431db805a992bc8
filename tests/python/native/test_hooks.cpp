// gtsom_nav._test_hooks: what the tests need and the package does not ship (built only with
// -DGTSOM_NAV_BUILD_TEST_HOOKS=ON, as `make install` does for the tests).
//
// QLearner and the state spaces have no GIL-free call of their own, so nothing in
// gtsom_nav._core marks them busy; hold_busy does, as such a call would, for the tests of their
// busy checks (tests/python/test_threads.py). It registers in the same busy registry as _core
// (pybind11's shared data, bindings/busy.hpp) and casts the objects through the same pybind11
// type registry, so _core's checks see the mark.
#include <pybind11/pybind11.h>

#include "busy.hpp"
#include "gtsom_nav/q_learner.hpp"
#include "gtsom_nav/state_space.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_test_hooks, m) {
  using namespace gtsom_nav;
  py::module_::import("gtsom_nav._core");  // the types below are registered there
  m.doc() = "Test-only hooks of gtsom-nav (not part of the package's API).";
  m.def(
      "hold_busy",
      [](const py::object& obj, const py::function& wait) {
        const void* address = nullptr;
        const char* name = nullptr;
        if (py::isinstance<QLearner>(obj)) {
          address = &obj.cast<const QLearner&>();
          name = "QLearner";
        } else if (py::isinstance<GtsomStateSpace>(obj)) {
          address = static_cast<const StateSpace*>(&obj.cast<const GtsomStateSpace&>());
          name = "GtsomStateSpace";
        } else if (py::isinstance<GridStateSpace>(obj)) {
          address = static_cast<const StateSpace*>(&obj.cast<const GridStateSpace&>());
          name = "GridStateSpace";
        } else {
          throw py::type_error("hold_busy: expected a QLearner or a state space");
        }
        const bindings::BusyGuard busy(address, name, "hold_busy()");
        wait();
      },
      py::arg("obj"), py::arg("wait"),
      "Mark a QLearner or a state space busy, as a GIL-free call would, until wait() returns "
      "(e.g. threading.Event().wait, which lets other threads run).");
}
