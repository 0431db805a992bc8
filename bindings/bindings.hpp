#pragma once
// One bind_<topic>(m) per concept; module.cpp calls them in dependency order.
#include <pybind11/pybind11.h>

namespace gtsom_nav::bindings {

void bind_types(pybind11::module_& m);
void bind_gtsom(pybind11::module_& m);
void bind_grid_mapper(pybind11::module_& m);
void bind_state_space(pybind11::module_& m);
void bind_q_learner(pybind11::module_& m);
void bind_maze(pybind11::module_& m);
void bind_world(pybind11::module_& m);
void bind_world_batch(pybind11::module_& m);
void bind_agent(pybind11::module_& m);
void bind_evaluation(pybind11::module_& m);
void bind_real_data(pybind11::module_& m);

}  // namespace gtsom_nav::bindings
