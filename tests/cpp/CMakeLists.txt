find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(gtsom_nav_tests
  test_gtsom.cpp
  test_gtsom_growth.cpp
  test_maze.cpp
  test_world.cpp
  test_world_checkpoint.cpp
  test_state_space.cpp
  test_q_learner.cpp
  test_q_lambda.cpp
  test_agent.cpp
  test_exploration.cpp
  test_evaluation.cpp
  test_golden.cpp
  test_checkpoint_frames.cpp
)
target_link_libraries(gtsom_nav_tests PRIVATE gtsom_nav::core gtsom_nav_detail gtsom_nav_warnings GTest::gtest_main)
gtest_discover_tests(gtsom_nav_tests DISCOVERY_TIMEOUT 60)

# GridMapper (MRPT): its own executable, so that the GTSOM tests do not wait for it.
add_executable(gtsom_nav_mapper_tests test_grid_mapper.cpp test_grid_mapper_localization.cpp
  test_grid_mapper_checkpoint.cpp)
target_link_libraries(gtsom_nav_mapper_tests PRIVATE gtsom_nav::core gtsom_nav_detail gtsom_nav_warnings
  GTest::gtest_main)
gtest_discover_tests(gtsom_nav_mapper_tests DISCOVERY_TIMEOUT 60)

# The Python thread tests against the sanitized module (make test-asan configures the module
# in): LD_PRELOAD puts libasan first, as an ASan-built extension loaded by a plain Python needs.
if(GTSOM_NAV_SANITIZE AND TARGET _core)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                  OUTPUT_VARIABLE GTSOM_NAV_LIBASAN OUTPUT_STRIP_TRAILING_WHITESPACE)
  add_test(NAME python_threads_sanitized
           COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/pytest_with_core.py
                   $<TARGET_FILE:_core> -q -p no:cacheprovider
                   ${PROJECT_SOURCE_DIR}/tests/python/test_threads.py
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # Python itself leaks by design at exit: leaks are not checked here (they are in the C++ tests).
  set_tests_properties(python_threads_sanitized PROPERTIES
    ENVIRONMENT "LD_PRELOAD=${GTSOM_NAV_LIBASAN};ASAN_OPTIONS=detect_leaks=0:abort_on_error=1;PYTHONPATH=${PROJECT_SOURCE_DIR}/python"
    TIMEOUT 900)
endif()
