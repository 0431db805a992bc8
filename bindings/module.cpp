// gtsom_nav._core: the C++ core of gtsom-nav. Users import the facade `gtsom_nav` instead.
#include "bindings.hpp"
#include "busy.hpp"
#include "gtsom_nav/q_learner.hpp"
#include "gtsom_nav/state_space.hpp"

namespace py = pybind11;

PYBIND11_MODULE(_core, m) {
  using namespace gtsom_nav;
  m.doc() =
      "C++ core of gtsom-nav (GTSOM network, maze world, mapper, agent). "
      "Import `gtsom_nav`, not this module.";
  m.attr("__version__") = GTSOM_NAV_VERSION;
  bindings::bind_types(m);
  bindings::bind_gtsom(m);
  bindings::bind_grid_mapper(m);
  bindings::bind_state_space(m);
  bindings::bind_q_learner(m);
  bindings::bind_maze(m);
  bindings::bind_world(m);
  bindings::bind_world_batch(m);
  bindings::bind_agent(m);
  bindings::bind_evaluation(m);
  bindings::bind_real_data(m);

  // QLearner and the state spaces have no GIL-free call of their own, so nothing marks them
  // busy: this does, for the tests of their busy checks (tests/python/test_threads.py).
  m.def(
      "_hold_busy",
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
          throw py::type_error("_hold_busy: expected a QLearner or a state space");
        }
        const bindings::BusyGuard busy(address, name, "_hold_busy()");
        wait();
      },
      py::arg("obj"), py::arg("wait"),
      "For tests: mark a QLearner or a state space busy, as a GIL-free call would, until "
      "wait() returns (e.g. threading.Event().wait, which lets other threads run).");
}
