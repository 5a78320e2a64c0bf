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
target_include_directories(grainlog_log_format PUBLIC include PRIVATE src)
target_include_directories(grainlog_log_format SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
target_link_libraries(grainlog_log_format PUBLIC grainlog_vocabulary PRIVATE ${HDF5_C_LIBRARIES} Boost::program_options ZLIB::ZLIB Threads::Threads)
target_compile_definitions(grainlog_log_format PRIVATE ${HDF5_C_DEFINITIONS})
