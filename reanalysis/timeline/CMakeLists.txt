# timeline: a log's macro series as the analyses read it (tau_c, the
# biaxial test's rows) and the windows chosen on it (window_selection.h).
add_library(grainlog_reanalysis_timeline src/run_timeline.cpp src/window_selection.cpp)
target_include_directories(grainlog_reanalysis_timeline PUBLIC include)
target_link_libraries(grainlog_reanalysis_timeline PUBLIC grainlog_reanalysis_common grainlog_log_format)
