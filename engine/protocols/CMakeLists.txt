# protocols: the config, the preparation and the biaxial test, observables.
add_library(grainlog_protocols
  src/config.cpp
  src/observables.cpp
  src/protocols.cpp
)
target_include_directories(grainlog_protocols PUBLIC include PRIVATE src)
target_link_libraries(grainlog_protocols PUBLIC grainlog_physics grainlog_vocabulary)
