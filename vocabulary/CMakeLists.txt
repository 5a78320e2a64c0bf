# vocabulary: the words the engine, the log and the reanalysis share (how a
# contact is keyed, what its flags mean, which grains are rattlers, what
# units a file is in, how an input error and a number are written, the
# assertion tiers, which config keys a run reads). Depends on nothing; everything else may use it.
add_library(grainlog_vocabulary
  src/assertions.cpp
  src/config_keys.cpp
  src/input_error.cpp
  src/installation.cpp
  src/rattlers.cpp
  src/units.cpp
)
target_include_directories(grainlog_vocabulary PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The programs find the Python package from their own folder (installation.h).
target_compile_definitions(grainlog_vocabulary PRIVATE GRAINLOG_PYTHON_FROM_BINDIR="${GRAINLOG_PYTHON_FROM_BINDIR}")
set_target_properties(grainlog_vocabulary PROPERTIES EXPORT_NAME vocabulary)
if(GRAINLOG_VALIDATE)
  target_compile_definitions(grainlog_vocabulary PUBLIC GRAINLOG_VALIDATE)
endif()

# Beneath the installed log_format (which links it).
install(TARGETS grainlog_vocabulary EXPORT grainlogTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/grainlog DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
