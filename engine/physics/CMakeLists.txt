# physics: grains, contacts and their law, the cell, neighbour list, the
# step. The pair kernels' internals (pair_geometry.h, vector_pairs.h) are
# private to it.
add_library(grainlog_physics
  src/contact_forces.cpp
  src/contact_store.cpp
  src/fire_relaxation.cpp
  src/grain_records.cpp
  src/grains.cpp
  src/integrator.cpp
  src/neighbor_list.cpp
  src/pair_pass_context.cpp
  src/periodic_cell.cpp
  src/simulation.cpp
  src/validation.cpp
  src/vector_pairs.cpp
)
target_include_directories(grainlog_physics PUBLIC include PRIVATE src)
target_link_libraries(grainlog_physics PUBLIC grainlog_runtime grainlog_vocabulary)
