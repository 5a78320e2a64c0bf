# log_format: writes and reads run logs. Depends on neither the engine nor
# the reanalysis.
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
find_package(Boost 1.71 REQUIRED COMPONENTS program_options)  # the run id: the config's keys (and Boost.CRC)
add_library(grainlog_log_format
  src/atomic_file.cpp
  src/block_stream.cpp
  src/byte_codec.cpp
  src/compressed_section.cpp
  src/hdf5_io.cpp
  src/macro_csv.cpp
  src/records.cpp
  src/run_id.cpp
  src/run_summary.cpp
  src/run_log.cpp
  src/snapshot_worker.cpp
  src/state_file.cpp
  src/text_file.cpp
  src/writer_lock.cpp
)
target_include_directories(grainlog_log_format PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                              PRIVATE src)
# HDF5, zlib, Boost and the threads are the library's own business (no
# public header includes them): a program that links log_format (the
# installed grainlog::log_format, cmake/grainlogConfig.cmake.in) needs them
# at link time only.
target_link_libraries(grainlog_log_format PUBLIC grainlog_vocabulary
                                          PRIVATE hdf5::hdf5 Boost::program_options ZLIB::ZLIB Threads::Threads)
target_compile_definitions(grainlog_log_format PRIVATE ${HDF5_C_DEFINITIONS})
set_target_properties(grainlog_log_format PROPERTIES EXPORT_NAME log_format)

# The library a user's own program links to read run logs (docs/FORMAT.md):
# grainlog::log_format of the installed CMake package.
install(TARGETS grainlog_log_format EXPORT grainlogTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/grainlog DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
