# The C++ core: one public header per concept and, per concept, a source per job: parameter
# checks (*_params.cpp), dynamics, checkpoint (*_checkpoint.cpp); the mapper and the maze have
# one folder each (docs/notes/core.md §1).
add_library(gtsom_nav_core STATIC
  src/gtsom.cpp
  src/gtsom_params.cpp
  src/gtsom_views.cpp
  src/gtsom_checkpoint.cpp
  src/distance_kernel_sse2.cpp
  src/distance_kernel_avx2.cpp
  src/maze/geometry.cpp
  src/maze/builtin.cpp
  src/maze/parse.cpp
  src/world.cpp
  src/world_params.cpp
  src/world_checkpoint.cpp
  src/world_batch.cpp
  src/grid_mapper/params.cpp
  src/grid_mapper/grid.cpp
  src/grid_mapper/scan_to_map.cpp
  src/grid_mapper/reference_points.cpp
  src/grid_mapper/icp_slam.cpp
  src/grid_mapper/mcl.cpp
  src/grid_mapper/mapper.cpp
  src/grid_mapper/metrics_export.cpp
  src/grid_mapper/checkpoint.cpp
  src/state_space.cpp
  src/state_space_params.cpp
  src/state_space_checkpoint.cpp
  src/state_space_index.cpp
  src/q_learner.cpp
  src/q_learner_params.cpp
  src/q_learner_checkpoint.cpp
  src/q_planning.cpp
  src/scan_reduction.cpp
  src/collision_check.cpp
  src/agent.cpp
  src/agent_params.cpp
  src/agent_checkpoint.cpp
  src/evaluation.cpp
  src/io/rawlog.cpp
  src/io/rawlog_guard.cpp
  src/io/rawlog_write.cpp
  src/io/simplemap.cpp
  src/io/replay.cpp
)
# The AVX2 build of the winner-search kernel; chosen at run time only where the CPU has it.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64|amd64")
  set_source_files_properties(src/distance_kernel_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2")
endif()
add_library(gtsom_nav::core ALIAS gtsom_nav_core)
target_include_directories(gtsom_nav_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# The private layer src/detail/ (require, angles, checkpoint framing, what the field lists
# derive): for the core's own sources, and for the tests that check the framing from outside.
add_library(gtsom_nav_detail INTERFACE)
target_include_directories(gtsom_nav_detail INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gtsom_nav_core
  PUBLIC Eigen3::Eigen
  PRIVATE gtsom_nav_warnings box2d::box2d mrpt::maps mrpt::slam Threads::Threads ZLIB::ZLIB)
