cmake_minimum_required(VERSION 3.18)
# One version for the programs and the Python package: python/grainlog/VERSION.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/python/grainlog/VERSION" GRAINLOG_VERSION_TEXT LIMIT_COUNT 1)
project(grainlog VERSION ${GRAINLOG_VERSION_TEXT} LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)  # for clang-tidy (scripts/check_naming.sh)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GRAINLOG_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GRAINLOG_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(GRAINLOG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GRAINLOG_VALIDATE "Check the engine's whole structures every step (vocabulary/assertions.h)" OFF)
option(GRAINLOG_FUZZ "Build only log_format and its libFuzzer target (needs clang)" OFF)

# Results must not depend on the machine's FMA support: no contraction of a*b+c.
add_compile_options(-Wall -Wextra -ffp-contract=off)
# An assertion's message names its source file from the source folder's
# root: the programs hold no path of the machine that built them (but for
# the debug info of a build with -g, which debuggers read and
# `cmake --install --strip` removes).
add_compile_options(-fmacro-prefix-map=${CMAKE_SOURCE_DIR}/=)
# GCC 12's SLP vectorizer fuses a*b - c*d, a*d + c*b pairs into vfmaddsub
# even under -ffp-contract=off; the fused pair force then differed in its last
# bit between two instantiations of the same loop (and between x86-64-v3 and
# plain builds). Without SLP the engine's arithmetic is what the source says.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_compile_options(-fno-tree-slp-vectorize)
endif()

# x86-64-v4 (AVX-512) or x86-64-v3 (AVX2), the widest the build machine
# has: the pair kernel takes eight or four pairs at a time, the loops over
# grains the register's width. The results are the same bits on every
# width (IEEE operations, no contraction, no reassociation); the programs
# then need a machine with that instruction set (-DGRAINLOG_X86_64_V4=OFF
# stops at AVX2, -DGRAINLOG_X86_64_V3=OFF builds for any x86-64).
option(GRAINLOG_X86_64_V3 "Compile for x86-64-v3 when the build machine supports it" ON)
option(GRAINLOG_X86_64_V4 "Compile for x86-64-v4 when the build machine supports it (needs GRAINLOG_X86_64_V3)" ON)
if(GRAINLOG_X86_64_V3 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND NOT GRAINLOG_FUZZ)
  include(CheckCXXSourceRuns)
  if(GRAINLOG_X86_64_V4)
    set(CMAKE_REQUIRED_FLAGS "-march=x86-64-v4")
    check_cxx_source_runs(
      "int main() { return __builtin_cpu_supports(\"avx512f\") && __builtin_cpu_supports(\"avx512dq\") &&
                           __builtin_cpu_supports(\"avx512vl\") && __builtin_cpu_supports(\"avx512bw\") ? 0 : 1; }"
      GRAINLOG_HOST_HAS_X86_64_V4)
  endif()
  set(CMAKE_REQUIRED_FLAGS "-march=x86-64-v3")
  check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") ? 0 : 1; }" GRAINLOG_HOST_HAS_X86_64_V3)
  unset(CMAKE_REQUIRED_FLAGS)
  if(GRAINLOG_X86_64_V4 AND GRAINLOG_HOST_HAS_X86_64_V4)
    add_compile_options(-march=x86-64-v4)
    # GCC 12's AVX-512 intrinsics start from _mm512_undefined_pd(), which it
    # reports as used uninitialized wherever Eigen's packets or
    # std::experimental::simd inline them (GCC bug 105593).
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
      add_compile_options(-Wno-maybe-uninitialized -Wno-uninitialized)
    endif()
  elseif(GRAINLOG_HOST_HAS_X86_64_V3)
    add_compile_options(-march=x86-64-v3)
  endif()
endif()
if(GRAINLOG_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The installed layout, which the build folder repeats: the three programs
# in bin/, the Python package that draws the figures in
# GRAINLOG_INSTALL_PYTHONDIR (Debian's place for it under /usr), found by the
# programs relative to their own folder (vocabulary/installation.h).
include(GNUInstallDirs)
set(GRAINLOG_INSTALL_PYTHONDIR "lib/python3/dist-packages" CACHE STRING
    "Where the Python package grainlog is installed, relative to the prefix")
foreach(dir IN ITEMS CMAKE_INSTALL_BINDIR GRAINLOG_INSTALL_PYTHONDIR)
  if(IS_ABSOLUTE "${${dir}}")
    message(FATAL_ERROR "${dir} must be relative to the prefix (it is ${${dir}}): the programs find the Python "
                        "package relative to themselves")
  endif()
endforeach()
file(RELATIVE_PATH GRAINLOG_PYTHON_FROM_BINDIR "/prefix/${CMAKE_INSTALL_BINDIR}" "/prefix/${GRAINLOG_INSTALL_PYTHONDIR}")
set(GRAINLOG_PROGRAMS_DIR ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
# The build folder's Python package is the source's (a link, so an edit of
# python/ needs no build).
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/${GRAINLOG_INSTALL_PYTHONDIR})
file(CREATE_LINK ${CMAKE_SOURCE_DIR}/python/grainlog ${CMAKE_BINARY_DIR}/${GRAINLOG_INSTALL_PYTHONDIR}/grainlog SYMBOLIC)

if(GRAINLOG_FUZZ)
  # Instrument the library under test; libFuzzer supplies main.
  # Undefined behaviour stops the fuzzer like a crash, so that CI fails on it.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  find_package(HDF5 REQUIRED COMPONENTS C)
  add_subdirectory(vocabulary)
  add_subdirectory(log_format)
  add_subdirectory(tests/fuzz)
  return()
endif()

find_package(Threads REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)  # the kernel benchmarks only
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C CXX)
find_package(Boost 1.71 REQUIRED COMPONENTS program_options)

# The git revision is recorded in every run's outputs: generated at every
# build, so it names the source the programs were built from.
set(GRAINLOG_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
add_custom_target(grainlog_version ALL
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUT=${GRAINLOG_GENERATED_DIR}/grainlog_version.h
          -DVERSION=${PROJECT_VERSION} -P ${CMAKE_SOURCE_DIR}/cmake/git_version.cmake
  BYPRODUCTS ${GRAINLOG_GENERATED_DIR}/grainlog_version.h
  COMMENT "Recording the git revision")

add_subdirectory(vocabulary)
add_subdirectory(log_format)
add_subdirectory(engine)
add_subdirectory(reanalysis)
add_subdirectory(campaign)
add_subdirectory(examples)
include(cmake/packaging.cmake)

if(GRAINLOG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GRAINLOG_BUILD_BENCH)
  add_subdirectory(bench)
endif()
