# The C++ core: one .cpp per public header.
add_library(gtsom_nav_core STATIC
  src/gtsom.cpp
  src/maze.cpp
  src/world.cpp
  src/grid_mapper.cpp
)
add_library(gtsom_nav::core ALIAS gtsom_nav_core)
target_include_directories(gtsom_nav_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(gtsom_nav_core
  PUBLIC Eigen3::Eigen
  PRIVATE gtsom_nav_warnings box2d::box2d mrpt::maps mrpt::slam)
