# campaign: ensembles of engine runs (sizes x loading rates x seeds) from one
# INI file, on a local process pool or a Slurm job array. It runs the
# engine's program, grainlog-sim, and reads nothing of its logs but whether
# a run finished; grainlog-reanalyze summarizes the finished ones.
add_library(grainlog_campaign
  src/campaign_spec.cpp
  src/config_drift.cpp
  src/process_pool.cpp
  src/run_plan.cpp
  src/run_task.cpp
  src/slurm_script.cpp
)
target_include_directories(grainlog_campaign PUBLIC include)
target_link_libraries(grainlog_campaign PUBLIC grainlog_log_format grainlog_vocabulary PRIVATE Boost::program_options)

add_executable(grainlog-campaign app/main.cpp)
set_target_properties(grainlog-campaign PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${GRAINLOG_PROGRAMS_DIR})
install(TARGETS grainlog-campaign RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
add_dependencies(grainlog-campaign grainlog-sim grainlog-reanalyze grainlog_version)
target_include_directories(grainlog-campaign PRIVATE ${GRAINLOG_GENERATED_DIR})
target_link_libraries(grainlog-campaign PRIVATE grainlog_campaign Boost::program_options)
