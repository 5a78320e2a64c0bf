# engine: the time-stepping simulation. Knows nothing of analysis; its only
# product is the run (macro series, packings; the run log in log_format).
add_library(grainlog_engine
  src/config.cpp
  src/contact_forces.cpp
  src/contact_store.cpp
  src/csv_table.cpp
  src/errors.cpp
  src/grains.cpp
  src/integrator.cpp
  src/log_records.cpp
  src/lammps_data.cpp
  src/neighbor_list.cpp
  src/observables.cpp
  src/packing.cpp
  src/packing_generation.cpp
  src/packing_table.cpp
  src/periodic_cell.cpp
  src/protocols.cpp
  src/simulation.cpp
  src/spatial_order.cpp
  src/state_capture.cpp
  src/text_parsing.cpp
  src/thread_team.cpp
  src/work_split.cpp
)
target_include_directories(grainlog_engine PUBLIC include PRIVATE src)
target_link_libraries(grainlog_engine PUBLIC grainlog_log_format Threads::Threads)

add_executable(grainlog-sim
  app/cli.cpp
  app/interruption.cpp
  app/macro_csv.cpp
  app/main.cpp
  app/progress_line.cpp
  app/run_engine.cpp
  app/run_recorder.cpp
)
target_include_directories(grainlog-sim PRIVATE ${GRAINLOG_GENERATED_DIR})
add_dependencies(grainlog-sim grainlog_version)
target_link_libraries(grainlog-sim PRIVATE grainlog_engine Boost::program_options)
