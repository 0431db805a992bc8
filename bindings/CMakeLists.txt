# pybind11 module gtsom_nav._core: one bind_<topic>.cpp per concept.
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.12 CONFIG REQUIRED)
pybind11_add_module(_core
  module.cpp
  bind_types.cpp
  bind_gtsom.cpp
  bind_grid_mapper.cpp
  bind_state_space.cpp
  bind_q_learner.cpp
  bind_maze.cpp
  bind_world.cpp
  bind_agent.cpp
  bind_evaluation.cpp
)
target_link_libraries(_core PRIVATE gtsom_nav::core gtsom_nav_detail gtsom_nav_warnings)
target_compile_definitions(_core PRIVATE GTSOM_NAV_VERSION="${PROJECT_VERSION}")
install(TARGETS _core DESTINATION gtsom_nav)
