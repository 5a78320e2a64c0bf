# The log reader's fuzz target (libFuzzer): configure a separate build with
# clang and -DGRAINLOG_FUZZ=ON (scripts/test.sh does), which builds only
# log_format and this, instrumented with AddressSanitizer and UBSan.
add_executable(fuzz_log_reader fuzz_log_reader.cpp)
target_compile_options(fuzz_log_reader PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_log_reader PRIVATE -fsanitize=fuzzer)
target_link_libraries(fuzz_log_reader PRIVATE grainlog_log_format)
