# What `cmake --install` puts into a prefix besides the programs and the
# libraries (installed beside their targets): the CMake package that a
# user's program finds with find_package(grainlog), the Python package that
# the figures use, the man pages and bash completion made from the
# programs' own --help, the docs and examples; and the Debian package CPack
# makes of it all (`cpack -G DEB`; scripts/check_package.sh tests it).
include(CMakePackageConfigHelpers)

# The CMake package: grainlog::log_format and what it links.
set(GRAINLOG_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/grainlog)
install(EXPORT grainlogTargets NAMESPACE grainlog:: DESTINATION ${GRAINLOG_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/grainlogConfig.cmake.in ${CMAKE_BINARY_DIR}/grainlogConfig.cmake
                              INSTALL_DESTINATION ${GRAINLOG_INSTALL_CMAKEDIR})
# 0.N: a new minor version may change what a program linking the library sees.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/grainlogConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/grainlogConfig.cmake ${CMAKE_BINARY_DIR}/grainlogConfigVersion.cmake
        DESTINATION ${GRAINLOG_INSTALL_CMAKEDIR})

install(DIRECTORY python/grainlog DESTINATION ${GRAINLOG_INSTALL_PYTHONDIR} PATTERN __pycache__ EXCLUDE)

install(FILES README.md ARCHITECTURE.md log_format/FORMAT.md cmake/debian/copyright DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} PATTERN scripts EXCLUDE)
install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples
        PATTERN CMakeLists.txt EXCLUDE PATTERN *.cpp EXCLUDE)
# Debian's changelog of a native package: one entry, this version.
string(TIMESTAMP GRAINLOG_PACKAGE_DATE "%a, %d %b %Y %H:%M:%S +0000" UTC)
set(GRAINLOG_MAINTAINER "grainlog maintainers <maintainers@users.noreply.grainlog.example>")
file(WRITE ${CMAKE_BINARY_DIR}/debian/changelog
     "grainlog (${PROJECT_VERSION}) unstable; urgency=medium\n\n  * grainlog ${PROJECT_VERSION}.\n\n"
     " -- ${GRAINLOG_MAINTAINER}  ${GRAINLOG_PACKAGE_DATE}\n")
execute_process(COMMAND gzip -9nf ${CMAKE_BINARY_DIR}/debian/changelog COMMAND_ERROR_IS_FATAL ANY)
install(FILES ${CMAKE_BINARY_DIR}/debian/changelog.gz DESTINATION ${CMAKE_INSTALL_DOCDIR})

# Man pages (help2man, from --help and --version) and bash completion
# (cmake/bash_completion.sh, from --help), made after the programs are.
find_program(GRAINLOG_HELP2MAN help2man)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/man)
set(grainlog_programs grainlog-sim grainlog-reanalyze grainlog-campaign)
set(grainlog-sim_summary "2D frictional-disk DEM in a stress-controlled periodic cell, writing a run log")
set(grainlog-reanalyze_summary "fields, correlation lengths, collapse fits and chi4 rebuilt from grainlog run logs")
set(grainlog-campaign_summary "ensembles of grainlog-sim runs on a local process pool or a Slurm job array")
set(generated_docs "")
foreach(program IN LISTS grainlog_programs)
  set(completion ${CMAKE_BINARY_DIR}/completions/${program})
  add_custom_command(OUTPUT ${completion}
                     COMMAND bash ${CMAKE_SOURCE_DIR}/cmake/bash_completion.sh $<TARGET_FILE:${program}> ${completion}
                     DEPENDS ${program} ${CMAKE_SOURCE_DIR}/cmake/bash_completion.sh
                     COMMENT "Bash completion of ${program}")
  list(APPEND generated_docs ${completion})
  install(FILES ${completion} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
  if(GRAINLOG_HELP2MAN)
    set(page ${CMAKE_BINARY_DIR}/man/${program}.1)
    add_custom_command(OUTPUT ${page}.gz
                       COMMAND ${GRAINLOG_HELP2MAN} --no-info --section=1 "--name=${${program}_summary}"
                               --output=${page} $<TARGET_FILE:${program}>
                       COMMAND gzip -9nf ${page}
                       DEPENDS ${program}
                       COMMENT "Man page of ${program}")
    list(APPEND generated_docs ${page}.gz)
    install(FILES ${page}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  endif()
endforeach()
if(NOT GRAINLOG_HELP2MAN)
  message(STATUS "help2man not found: no man pages (scripts/setup.sh installs it)")
endif()
add_custom_target(grainlog_program_docs ALL DEPENDS ${generated_docs})

# The Debian package: the install above under /usr (configure with
# -DCMAKE_INSTALL_PREFIX=/usr, so that the libraries go to Debian's
# multiarch folder), its Depends those of the programs' shared libraries
# (dpkg-shlibdeps) and the Python packages the figures import.
set(CPACK_PACKAGE_NAME grainlog)
set(CPACK_PACKAGE_VENDOR "grainlog")
set(CPACK_PACKAGE_CONTACT "${GRAINLOG_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "criticality of dense granular flow: a 2D frictional-disk DEM and its reanalysis")
# The synopsis is the summary above; this is the extended description.
string(CONCAT CPACK_PACKAGE_DESCRIPTION
       "grainlog-sim runs a frictional-disk simulation in a stress-controlled\n"
       "periodic cell and writes a compact run log; grainlog-reanalyze rebuilds\n"
       "any window of it and computes multi-scale fields, correlation lengths,\n"
       "collapse fits and chi4; grainlog-campaign runs ensembles locally or on\n"
       "Slurm. The package also holds the Python reader (import grainlog) and\n"
       "the C++ library that reads run logs (find_package(grainlog)).")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3, python3-numpy, python3-h5py, python3-matplotlib")
# What a C++ program that links grainlog::log_format needs to build.
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "cmake, g++, libhdf5-dev, libboost-program-options-dev, zlib1g-dev")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_STRIP_FILES ON)
set(CPACK_GENERATOR DEB)
include(CPack)
