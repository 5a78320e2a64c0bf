# runtime: the step's threads: the team, parallel passes and their shares,
# phase timers. Below the physics, which sees only its passes.
add_library(grainlog_runtime
  src/parallel_pass.cpp
  src/step_runtime.cpp
  src/thread_team.cpp
  src/work_split.cpp
)
target_include_directories(grainlog_runtime PUBLIC include PRIVATE src)
target_link_libraries(grainlog_runtime PUBLIC grainlog_vocabulary Threads::Threads)
