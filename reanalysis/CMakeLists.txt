# reanalysis: reads run logs through log_format and never runs or links the
# engine (the rattler rule both use is in vocabulary/).
# The library rebuilds fields from snapshots, coarse-grains them and exports
# them; the program grainlog-reanalyze is its command line and draws its
# figures with the Python package's grainlog.plots (python/). CGAL is
# confined to src/tessellation.cpp.
find_package(CGAL REQUIRED)
add_library(grainlog_reanalysis
  src/chi4_ensemble.cpp
  src/coarse_graining.cpp
  src/collapse_fit.cpp
  src/collapse_study.cpp
  src/crossover.cpp
  src/crossover_reduction.cpp
  src/csv_export.cpp
  src/element_strain.cpp
  src/grain_stress.cpp
  src/h5md_export.cpp
  src/lammps_dump_export.cpp
  src/log_reduction.cpp
  src/multiscale.cpp
  src/multiscale_session.cpp
  src/overlap_reduction.cpp
  src/power_law_fit.cpp
  src/run_timeline.cpp
  src/snapshot_analysis.cpp
  src/snapshot_export.cpp
  src/snapshot_view.cpp
  src/susceptibility.cpp
  src/sweep.cpp
  src/tessellation.cpp
  src/text_values.cpp
  src/vtk_export.cpp
  src/window_selection.cpp
)
target_include_directories(grainlog_reanalysis PUBLIC include PRIVATE src)
target_link_libraries(grainlog_reanalysis PUBLIC grainlog_log_format Eigen3::Eigen
                                          PRIVATE CGAL::CGAL Boost::program_options hdf5::hdf5)
target_compile_definitions(grainlog_reanalysis PRIVATE ${HDF5_C_DEFINITIONS})

add_executable(grainlog-reanalyze
  app/chi4_command.cpp
  app/collapse_command.cpp
  app/compare_command.cpp
  app/export_command.cpp
  app/inspect.cpp
  app/main.cpp
  app/multiscale_command.cpp
  app/multiscale_setup.cpp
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
