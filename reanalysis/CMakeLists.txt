# reanalysis: reads run logs through log_format and never runs or links the
# engine (the rattler rule both use is in vocabulary/).
# The libraries rebuild fields from snapshots, coarse-grain them, reduce
# logs and ensembles and export snapshots; the program grainlog-reanalyze
# is their command line and draws its figures with the Python package's
# grainlog.plots (python/). CGAL is confined to fields/src/tessellation.cpp.
# Its layers, one library each, linked only along the arrows of
# ARCHITECTURE.md (tests/layering checks that a wrong include fails to
# build):
#   common      numbers and lists as users write them, notes
#   fields      a snapshot's geometry, tessellation, eq. 1, strain, boxes, l*   -> common
#   timeline    the macro series, tau_c, the windows                            -> common
#   reductions  states x windows, an open log, chi4 of one log, summarize       -> fields, timeline
#   ensembles   the collapse (eqs. 2, 3), the power law, chi4 over summaries    -> reductions
#   export      snapshots as VTK, H5MD, LAMMPS dump, CSV                        -> fields
foreach(layer IN ITEMS common fields timeline reductions ensembles export)
  add_subdirectory(${layer})
endforeach()

# All of the analysis, for its program and the tests.
add_library(grainlog_reanalysis INTERFACE)
target_link_libraries(grainlog_reanalysis INTERFACE grainlog_reanalysis_ensembles grainlog_reanalysis_export)

add_executable(grainlog-reanalyze
  app/chi4_command.cpp
  app/collapse_command.cpp
  app/compare_command.cpp
  app/export_command.cpp
  app/inspect.cpp
  app/main.cpp
  app/multiscale_command.cpp
  app/multiscale_setup.cpp
  app/option_ranges.cpp
  app/map_command.cpp
  app/output_paths.cpp
  app/figures_command.cpp
  app/plot_script.cpp
  app/summarize_command.cpp
  app/tables.cpp
)
target_link_libraries(grainlog-reanalyze PRIVATE grainlog_reanalysis Boost::program_options)
set_target_properties(grainlog-reanalyze PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${GRAINLOG_PROGRAMS_DIR})
install(TARGETS grainlog-reanalyze RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Summaries record the version that made them.
target_include_directories(grainlog-reanalyze PRIVATE ${GRAINLOG_GENERATED_DIR})
add_dependencies(grainlog-reanalyze grainlog_version)
