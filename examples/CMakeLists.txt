# Long checks that users run by hand (too long for the test suite).
add_executable(grainlog_long_run_drift long_run_drift.cpp)
target_link_libraries(grainlog_long_run_drift PRIVATE grainlog_engine)
