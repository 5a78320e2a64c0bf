# packings: packings in and out: generation, spatial order of ids, state,
# LAMMPS and CSV files. text_parsing and packing_table are private to it.
add_library(grainlog_packings
  src/csv_table.cpp
  src/lammps_data.cpp
  src/packing.cpp
  src/packing_generation.cpp
  src/packing_state.cpp
  src/packing_table.cpp
  src/spatial_order.cpp
  src/text_parsing.cpp
)
target_include_directories(grainlog_packings PUBLIC include PRIVATE src)
target_link_libraries(grainlog_packings PUBLIC grainlog_physics grainlog_log_format grainlog_vocabulary)
