find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(gtsom_nav_tests
  test_gtsom.cpp
  test_state_space.cpp
  test_q_learner.cpp
)
target_link_libraries(gtsom_nav_tests PRIVATE gtsom_nav::core gtsom_nav_warnings GTest::gtest_main)
gtest_discover_tests(gtsom_nav_tests DISCOVERY_TIMEOUT 60)
