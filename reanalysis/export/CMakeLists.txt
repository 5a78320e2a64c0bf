# export: snapshots for other programs, one file per format (VTK, H5MD,
# LAMMPS dump, CSV) behind snapshot_export.h.
add_library(grainlog_reanalysis_export src/csv_export.cpp src/h5md_export.cpp src/lammps_dump_export.cpp
                                       src/snapshot_export.cpp src/vtk_export.cpp)
target_include_directories(grainlog_reanalysis_export PUBLIC include PRIVATE src)
target_link_libraries(grainlog_reanalysis_export PUBLIC grainlog_reanalysis_fields PRIVATE hdf5::hdf5)
target_compile_definitions(grainlog_reanalysis_export PRIVATE ${HDF5_C_DEFINITIONS})
