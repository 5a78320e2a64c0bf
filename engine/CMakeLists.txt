# engine: the time-stepping simulation. Knows nothing of analysis; its only
# product is the run (macro series, packings; the run log in log_format).
# Its layers, one folder each (under include/grainlog/engine and src):
#   physics     grains, contacts and their law, the cell, neighbour list, step
#   runtime     the threads: the team, parallel passes and their shares, phase timers
#   protocols   the config, preparation and biaxial test, observables
#   packings    packings in and out: generation, state files, LAMMPS, CSV
#   log_bridge  what the run log records of a simulation
add_library(grainlog_engine
  src/log_bridge/log_records.cpp
  src/log_bridge/state_capture.cpp
  src/packings/csv_table.cpp
  src/packings/lammps_data.cpp
  src/packings/packing.cpp
  src/packings/packing_generation.cpp
  src/packings/packing_table.cpp
  src/packings/spatial_order.cpp
  src/packings/text_parsing.cpp
  src/physics/contact_forces.cpp
  src/physics/contact_store.cpp
  src/physics/grains.cpp
  src/physics/grain_records.cpp
  src/physics/integrator.cpp
  src/physics/neighbor_list.cpp
  src/physics/periodic_cell.cpp
  src/physics/simulation.cpp
  src/physics/vector_pairs.cpp
  src/protocols/config.cpp
  src/protocols/errors.cpp
  src/protocols/observables.cpp
  src/protocols/protocols.cpp
  src/runtime/parallel_pass.cpp
  src/runtime/step_runtime.cpp
  src/runtime/thread_team.cpp
  src/runtime/work_split.cpp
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
