# engine: the time-stepping simulation. Knows nothing of analysis; its only
# product is the run (macro series, packings; the run log in log_format).
# Its layers, one library each, linked only along the architecture's
# arrows (ARCHITECTURE.md; tests/layering checks that a wrong include fails
# to build):
#   runtime     the threads: the team, parallel passes and their shares, phase timers
#   physics     grains, contacts and their law, the cell, neighbour list, step     -> runtime
#   protocols   the config, preparation and biaxial test, observables               -> physics
#   packings    packings in and out: generation, state files, LAMMPS, CSV          -> physics, log_format
#   log_bridge  what the run log records of a simulation                             -> packings, protocols
add_subdirectory(runtime)
add_subdirectory(physics)
add_subdirectory(protocols)
add_subdirectory(packings)
add_subdirectory(log_bridge)

# All of the engine, for its program, the tests and the benchmarks.
add_library(grainlog_engine INTERFACE)
target_link_libraries(grainlog_engine INTERFACE grainlog_log_bridge grainlog_packings grainlog_protocols
                                                grainlog_physics grainlog_runtime)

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
set_target_properties(grainlog-sim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${GRAINLOG_PROGRAMS_DIR})
install(TARGETS grainlog-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
