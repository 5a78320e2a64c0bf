# log_bridge: what the run log records of a simulation (its samples and
# states as log_format's records).
add_library(grainlog_log_bridge
  src/log_records.cpp
  src/state_capture.cpp
)
target_include_directories(grainlog_log_bridge PUBLIC include PRIVATE src)
target_link_libraries(grainlog_log_bridge PUBLIC grainlog_packings grainlog_protocols grainlog_physics
                                                 grainlog_log_format)
