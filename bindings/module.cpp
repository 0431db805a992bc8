// gtsom_nav._core: the C++ core of gtsom-nav. Users import the facade `gtsom_nav` instead.
#include "bindings.hpp"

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
}
