# A user's own program that reads run logs through the installed grainlog
# (find_package against a prefix); built and run by tests/install/check_install.sh
# and scripts/check_package.sh, never as part of the project's own build.
cmake_minimum_required(VERSION 3.18)
project(grainlog_consumer LANGUAGES CXX)

find_package(grainlog 0.1 REQUIRED)

add_executable(count_log count_log.cpp)
target_compile_features(count_log PRIVATE cxx_std_17)
target_link_libraries(count_log PRIVATE grainlog::log_format)
