# vocabulary: the words the engine, the log and the reanalysis share (how a
# contact is keyed, what its flags mean, which grains are rattlers, what
# units a file is in, how an input error and a number are written, the
# assertion tiers, which config keys a run reads). Depends on nothing; everything else may use it.
add_library(grainlog_vocabulary
  src/assertions.cpp
  src/config_keys.cpp
  src/input_error.cpp
  src/rattlers.cpp
  src/units.cpp
)
target_include_directories(grainlog_vocabulary PUBLIC include)
if(GRAINLOG_VALIDATE)
  target_compile_definitions(grainlog_vocabulary PUBLIC GRAINLOG_VALIDATE)
endif()
