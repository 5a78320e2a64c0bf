# fields: one snapshot as geometry and the multi-scale fields rebuilt from
# it: the tessellation (CGAL, confined to src/tessellation.cpp), each
# grain's stress (eq. 1), the elements' strain, coarse-graining in boxes,
# the per-snapshot cache, the curves <x^q>(L) and their crossover l*.
find_package(CGAL REQUIRED)
add_library(grainlog_reanalysis_fields
  src/coarse_graining.cpp
  src/crossover.cpp
  src/element_strain.cpp
  src/grain_stress.cpp
  src/multiscale.cpp
  src/snapshot_analysis.cpp
  src/snapshot_view.cpp
  src/tessellation.cpp
)
target_include_directories(grainlog_reanalysis_fields PUBLIC include)
target_link_libraries(grainlog_reanalysis_fields PUBLIC grainlog_reanalysis_common grainlog_log_format Eigen3::Eigen
                                                 PRIVATE CGAL::CGAL)
