# vocabulary: the words the engine, the log and the reanalysis share (how a
# contact is keyed, what its flags mean, which grains are rattlers, what
# units a file is in). Depends on nothing; everything else may use it.
add_library(grainlog_vocabulary
  src/rattlers.cpp
  src/units.cpp
)
target_include_directories(grainlog_vocabulary PUBLIC include)
