find_package(benchmark REQUIRED)
add_executable(grainlog_kernel_bench kernel_bench.cpp)
target_link_libraries(grainlog_kernel_bench PRIVATE grainlog_engine benchmark::benchmark)

# The run log's slip-event encoding measured on a real log (docs/log.md).
find_package(ZLIB REQUIRED)
add_executable(grainlog_log_encoding log_encoding.cpp)
target_link_libraries(grainlog_log_encoding PRIVATE grainlog_log_format ZLIB::ZLIB)
