find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(gtsom_nav_tests
  test_gtsom.cpp
  test_gtsom_edges.cpp
  test_gtsom_growth.cpp
  test_maze.cpp
  test_world.cpp
  test_world_checkpoint.cpp
  test_world_batch.cpp
  test_state_space.cpp
  test_state_space_index.cpp
  test_q_learner.cpp
  test_q_lambda.cpp
  test_q_planning.cpp
  test_agent.cpp
  test_agent_set_maze.cpp
  test_exploration.cpp
  test_evaluation.cpp
  test_golden.cpp
  test_checkpoint_frames.cpp
)
target_link_libraries(gtsom_nav_tests PRIVATE gtsom_nav::core gtsom_nav_detail gtsom_nav_warnings GTest::gtest_main)
gtest_discover_tests(gtsom_nav_tests DISCOVERY_TIMEOUT 60)

# GridMapper (MRPT): its own executable, so that the GTSOM tests do not wait for it.
add_executable(gtsom_nav_mapper_tests test_grid_mapper.cpp test_grid_mapper_localization.cpp
  test_grid_mapper_checkpoint.cpp test_reference_points.cpp test_bounds.cpp)
# test_reference_points includes the mapper's private header (MRPT types).
target_link_libraries(gtsom_nav_mapper_tests PRIVATE gtsom_nav::core gtsom_nav_detail gtsom_nav_warnings
  mrpt::maps mrpt::slam GTest::gtest_main)
gtest_discover_tests(gtsom_nav_mapper_tests DISCOVERY_TIMEOUT 60)

# Allocation counts on the hot paths: replaces the global operator new, hence its own executable.
add_executable(gtsom_nav_hot_path_tests test_hot_path.cpp)
target_link_libraries(gtsom_nav_hot_path_tests PRIVATE gtsom_nav::core gtsom_nav_detail gtsom_nav_warnings
  GTest::gtest_main)
gtest_discover_tests(gtsom_nav_hot_path_tests DISCOVERY_TIMEOUT 60)
