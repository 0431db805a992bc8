# Benchmarks print figures; they assert nothing. Run them with `make bench`.
add_executable(bench_gtsom bench_gtsom.cpp)
target_link_libraries(bench_gtsom PRIVATE gtsom_nav::core gtsom_nav_detail gtsom_nav_warnings)
# Mapping report: ATE, map accuracy and us/update per localization mode.
add_executable(bench_mapper bench_mapper.cpp)
target_include_directories(bench_mapper PRIVATE ${PROJECT_SOURCE_DIR}/tests/cpp)
target_link_libraries(bench_mapper PRIVATE gtsom_nav::core gtsom_nav_detail gtsom_nav_warnings)
add_executable(bench_world bench_world.cpp)
target_include_directories(bench_world PRIVATE ${PROJECT_SOURCE_DIR}/tests/cpp)
target_link_libraries(bench_world PRIVATE gtsom_nav::core gtsom_nav_detail gtsom_nav_warnings)
add_executable(bench_agent bench_agent.cpp)
target_link_libraries(bench_agent PRIVATE gtsom_nav::core gtsom_nav_detail gtsom_nav_warnings)
add_executable(bench_state_spaces bench_state_spaces.cpp)
target_link_libraries(bench_state_spaces PRIVATE gtsom_nav::core gtsom_nav_detail gtsom_nav_warnings)
# WorldBatch's thread pool against a std::thread per chunk per step.
add_executable(bench_world_batch bench_world_batch.cpp)
target_link_libraries(bench_world_batch PRIVATE gtsom_nav::core gtsom_nav_warnings Threads::Threads)
# The agent on a real building, per stage: needs a maze from export_maze.py.
add_executable(bench_building bench_building.cpp)
target_link_libraries(bench_building PRIVATE gtsom_nav::core gtsom_nav_detail gtsom_nav_warnings)
# A real log (MRPT's SENA loop) replayed by our mapper and by MRPT's CMetricMapBuilderICP in
# one process: time per scan and our RMS from MRPT's trajectory (the replay-speed bar).
add_executable(bench_replay_mrpt bench_replay_mrpt.cpp)
target_link_libraries(bench_replay_mrpt PRIVATE gtsom_nav::core gtsom_nav_warnings mrpt::slam)
