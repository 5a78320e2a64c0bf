find_package(benchmark REQUIRED)
add_executable(grainlog_kernel_bench kernel_bench.cpp)
# OpenMP only for the benchmarks that put two simulations side by side.
target_link_libraries(grainlog_kernel_bench PRIVATE grainlog_engine benchmark::benchmark OpenMP::OpenMP_CXX)
target_compile_definitions(grainlog_kernel_bench PRIVATE GRAINLOG_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                         GRAINLOG_BENCH_CACHE_DIR="${CMAKE_CURRENT_BINARY_DIR}/packings")

# The run log's slip-event encoding measured on a real log (docs/log.md).
find_package(ZLIB REQUIRED)
add_executable(grainlog_log_encoding log_encoding.cpp)
target_link_libraries(grainlog_log_encoding PRIVATE grainlog_log_format ZLIB::ZLIB)

# Microseconds per step by phase, and each thread's share of the pair pass.
add_executable(grainlog_step_phases step_phases.cpp)
target_link_libraries(grainlog_step_phases PRIVATE grainlog_engine)

# Two threads against one thread on each core, stepped in alternate blocks
# in one process (the fairest two-thread scaling figure on a noisy host).
add_executable(grainlog_paired_threads paired_threads.cpp)
target_link_libraries(grainlog_paired_threads PRIVATE grainlog_engine)

# What numerics.precision = mixed costs in accuracy (docs/tradeoffs.md).
add_executable(grainlog_precision_error precision_error.cpp)
target_link_libraries(grainlog_precision_error PRIVATE grainlog_engine)
