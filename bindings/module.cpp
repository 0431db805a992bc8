// gtsom_nav._core: the C++ core of gtsom-nav. Users import the facade `gtsom_nav` instead.
#include "bindings.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() =
      "C++ core of gtsom-nav (GTSOM network, maze world, mapper, agent). "
      "Import `gtsom_nav`, not this module.";
  m.attr("__version__") = GTSOM_NAV_VERSION;
  gtsom_nav::bindings::bind_types(m);
  gtsom_nav::bindings::bind_gtsom(m);
  gtsom_nav::bindings::bind_grid_mapper(m);
  gtsom_nav::bindings::bind_state_space(m);
  gtsom_nav::bindings::bind_q_learner(m);
  gtsom_nav::bindings::bind_maze(m);
  gtsom_nav::bindings::bind_world(m);
  gtsom_nav::bindings::bind_agent(m);
  gtsom_nav::bindings::bind_evaluation(m);
}
