# reanalysis: reads run logs through log_format, never calls the engine.
# The library rebuilds fields from snapshots and exports them; the program
# grainlog-reanalyze is its command line; plots/ holds the matplotlib scripts.
add_library(grainlog_reanalysis
  src/csv_export.cpp
  src/h5md_export.cpp
  src/lammps_dump_export.cpp
  src/snapshot_export.cpp
  src/snapshot_view.cpp
  src/vtk_export.cpp
)
target_include_directories(grainlog_reanalysis PUBLIC include PRIVATE src)
target_include_directories(grainlog_reanalysis SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(grainlog_reanalysis PUBLIC grainlog_log_format PRIVATE ${HDF5_C_LIBRARIES})
target_compile_definitions(grainlog_reanalysis PRIVATE ${HDF5_C_DEFINITIONS})

add_executable(grainlog-reanalyze
  app/export_command.cpp
  app/inspect.cpp
  app/main.cpp
  app/tables.cpp
)
target_link_libraries(grainlog-reanalyze PRIVATE grainlog_reanalysis Boost::program_options)
