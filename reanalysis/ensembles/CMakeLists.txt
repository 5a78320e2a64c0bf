# ensembles: over many runs' summaries: the collapse of l* (eqs. 2 and 3,
# Eigen's LevenbergMarquardt, bootstrap), the power law alone, and chi4
# pooled and by Delta.
add_library(grainlog_reanalysis_ensembles src/chi4_ensemble.cpp src/collapse_fit.cpp src/collapse_study.cpp
                                          src/power_law_fit.cpp)
target_include_directories(grainlog_reanalysis_ensembles PUBLIC include)
target_link_libraries(grainlog_reanalysis_ensembles PUBLIC grainlog_reanalysis_reductions)
