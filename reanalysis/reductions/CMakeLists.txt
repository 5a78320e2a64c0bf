# reductions: one log reduced: states x windows (sweep.h), an open log with
# its timeline and snapshot cache (multiscale_session.h), Q and chi4 from
# slip onsets (susceptibility.h), and what summarize writes of a log
# (log_reduction.h: the macro series, crossovers, overlaps; the members of
# an ensemble loaded and checked).
add_library(grainlog_reanalysis_reductions
  src/crossover_reduction.cpp
  src/log_reduction.cpp
  src/multiscale_session.cpp
  src/overlap_reduction.cpp
  src/susceptibility.cpp
  src/sweep.cpp
)
target_include_directories(grainlog_reanalysis_reductions PUBLIC include)
target_link_libraries(grainlog_reanalysis_reductions PUBLIC grainlog_reanalysis_fields grainlog_reanalysis_timeline)
