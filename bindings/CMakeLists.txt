# pybind11 module gtsom_nav._core: one bind_<topic>.cpp per concept.
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.12 CONFIG REQUIRED)
# Docstrings of the parameter fields, from the headers' comments (one source).
file(GLOB GTSOM_NAV_PUBLIC_HEADERS ${PROJECT_SOURCE_DIR}/cpp/include/gtsom_nav/*.hpp)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/field_docs.hpp
  COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/gen_field_docs.py
          ${CMAKE_CURRENT_BINARY_DIR}/field_docs.hpp ${GTSOM_NAV_PUBLIC_HEADERS}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gen_field_docs.py ${GTSOM_NAV_PUBLIC_HEADERS}
  COMMENT "Docstrings of the parameter fields from the headers")
pybind11_add_module(_core
  ${CMAKE_CURRENT_BINARY_DIR}/field_docs.hpp
  module.cpp
  bind_types.cpp
  bind_gtsom.cpp
  bind_grid_mapper.cpp
  bind_state_space.cpp
  bind_q_learner.cpp
  bind_maze.cpp
  bind_world.cpp
  bind_world_batch.cpp
  bind_agent.cpp
  bind_evaluation.cpp
  bind_real_data.cpp
)
target_include_directories(_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(_core PRIVATE gtsom_nav::core gtsom_nav_warnings)
target_compile_definitions(_core PRIVATE GTSOM_NAV_VERSION="${PROJECT_VERSION}")
install(TARGETS _core DESTINATION gtsom_nav)

# The test-only module gtsom_nav._test_hooks (tests/python/native/): only when asked for, as
# `make install` does for the tests; never in a default build or wheel.
if(GTSOM_NAV_BUILD_TEST_HOOKS)
  pybind11_add_module(_test_hooks ${PROJECT_SOURCE_DIR}/tests/python/native/test_hooks.cpp)
  target_include_directories(_test_hooks PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(_test_hooks PRIVATE gtsom_nav::core gtsom_nav_warnings)
  install(TARGETS _test_hooks DESTINATION gtsom_nav)
endif()
