find_package(GTest REQUIRED)
include(GoogleTest)

add_library(grainlog_test_support STATIC support/builders.cpp)
target_include_directories(grainlog_test_support PUBLIC support)
target_link_libraries(grainlog_test_support PUBLIC grainlog_engine)

add_executable(grainlog_tests
  test_cell_control.cpp
  test_config.cpp
  test_contact_law.cpp
  test_determinism.cpp
  test_energy.cpp
  test_grain_passes.cpp
  test_lammps_berendsen.cpp
  test_lammps_trajectory.cpp
  test_log_stream.cpp
  test_momentum.cpp
  test_mixed_precision.cpp
  test_neighbor_list.cpp
  test_packing_io.cpp
  test_parallel_pass.cpp
  test_periodic_boundary.cpp
  test_rattlers.cpp
  test_run_id.cpp
  test_run_summary.cpp
  test_reduced_models.cpp
  test_sliding_contact.cpp
  test_spatial_order.cpp
  test_text_file.cpp
  test_thread_team.cpp
  test_two_disk_collision.cpp
  test_validation.cpp
  test_vector_pairs.cpp
  test_work_split.cpp
)
find_package(ZLIB REQUIRED)
target_link_libraries(grainlog_tests PRIVATE grainlog_test_support GTest::gtest_main ZLIB::ZLIB ${HDF5_C_LIBRARIES})
target_compile_definitions(grainlog_tests PRIVATE GRAINLOG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_include_directories(grainlog_tests SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
gtest_discover_tests(grainlog_tests DISCOVERY_TIMEOUT 60)

# The reanalysis library on cases with known answers, and on a real log
# against naive computations (test_reference_fields.cpp runs grainlog-sim).
add_executable(grainlog_reanalysis_tests test_chi4_ensemble.cpp test_collapse_fit.cpp test_collapse_study.cpp test_multiscale.cpp test_reference_fields.cpp
                                         test_susceptibility.cpp)
target_link_libraries(grainlog_reanalysis_tests PRIVATE grainlog_test_support grainlog_reanalysis GTest::gtest_main)
target_compile_definitions(grainlog_reanalysis_tests PRIVATE GRAINLOG_SIM="$<TARGET_FILE:grainlog-sim>")
add_dependencies(grainlog_reanalysis_tests grainlog-sim)
gtest_discover_tests(grainlog_reanalysis_tests DISCOVERY_TIMEOUT 60)

# The command-line program, driven as a user would.
add_executable(grainlog_cli_tests test_cli.cpp test_lammps_example_cli.cpp test_multiscale_cli.cpp test_prepared_run_cli.cpp
                                  test_refusals_cli.cpp test_run_log_cli.cpp)
target_link_libraries(grainlog_cli_tests PRIVATE grainlog_test_support GTest::gtest_main)
target_compile_definitions(grainlog_cli_tests PRIVATE GRAINLOG_SIM="$<TARGET_FILE:grainlog-sim>"
                                                      GRAINLOG_REANALYZE="$<TARGET_FILE:grainlog-reanalyze>"
                                                      GRAINLOG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(grainlog_cli_tests grainlog-sim grainlog-reanalyze)
gtest_discover_tests(grainlog_cli_tests DISCOVERY_TIMEOUT 60)

# The campaign runner, driven as a user would (it runs grainlog-sim).
add_executable(grainlog_campaign_tests test_campaign_cli.cpp)
target_link_libraries(grainlog_campaign_tests PRIVATE grainlog_test_support GTest::gtest_main)
target_compile_definitions(grainlog_campaign_tests PRIVATE GRAINLOG_CAMPAIGN="$<TARGET_FILE:grainlog-campaign>"
                                                           GRAINLOG_REANALYZE="$<TARGET_FILE:grainlog-reanalyze>")
add_dependencies(grainlog_campaign_tests grainlog-campaign grainlog-sim grainlog-reanalyze)
gtest_discover_tests(grainlog_campaign_tests DISCOVERY_TIMEOUT 60)

# The Python package (python/grainlog) against the programs on real logs,
# with Debian's python3, numpy, h5py, pandas, pytest and the clients
# (MDAnalysis, VTK: scripts/test.sh installs them): from the source tree,
# run in the build folder, and from a copy installed by pip into a fresh
# virtual environment.
set(GRAINLOG_PROGRAMS_ENV "GRAINLOG_SIM=$<TARGET_FILE:grainlog-sim>;GRAINLOG_REANALYZE=$<TARGET_FILE:grainlog-reanalyze>")
add_test(NAME Python.Package COMMAND /usr/bin/python3 -W ignore::DeprecationWarning -m pytest -q -p no:cacheprovider
                                     --basetemp=${CMAKE_BINARY_DIR}/python_tests_tmp
                                     ${CMAKE_SOURCE_DIR}/python/tests
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(Python.Package PROPERTIES ENVIRONMENT "${GRAINLOG_PROGRAMS_ENV};PYTHONPATH=${CMAKE_SOURCE_DIR}/python")
add_test(NAME Python.InstalledPackage COMMAND ${CMAKE_SOURCE_DIR}/python/tests/installed_copy.sh
                                              ${CMAKE_BINARY_DIR}/python_installed)
set_tests_properties(Python.InstalledPackage PROPERTIES ENVIRONMENT "${GRAINLOG_PROGRAMS_ENV}")

# The documents and comments speak of the software as it is, not of how it
# was made (the patterns: tests/docs_check/history_words.txt).
add_test(NAME Docs.SpeakOfTheSoftwareAsItIs
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/docs_check/check_history_words.py ${CMAKE_SOURCE_DIR})

# How docs/reproduction.md states a number beside the paper's
# (docs/scripts/report_rules.py): unconstrained fits, distances in
# standard errors, readings that follow them.
add_test(NAME Docs.ReportRules COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/docs/scripts/test_report_rules.py -v)
# The tables of docs/reproduction.md's "Why tau_c differs" (why_tau_c_table.py).
add_test(NAME Docs.WhyTauCTable COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/docs/scripts/test_why_tau_c_table.py -v)
# The README and docs/performance.md within their size bars.
add_test(NAME Docs.WithinTheirSizes
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/docs_check/check_document_sizes.py ${CMAKE_SOURCE_DIR})

# The engine's layers, enforced by the build: a source of a lower layer that
# includes a higher one's header does not compile (each library sees only
# the headers of the layers it links), and ARCHITECTURE.md's arrows are the
# CMake graph's.
foreach(wrong IN ITEMS physics:protocols packings:log_bridge runtime:physics)
  string(REPLACE ":" ";" pair "${wrong}")
  list(GET pair 0 lower)
  list(GET pair 1 higher)
  set(target layering_${lower}_includes_${higher})
  add_library(${target} OBJECT EXCLUDE_FROM_ALL layering/${lower}_includes_${higher}.cpp)
  target_link_libraries(${target} PRIVATE grainlog_${lower})
  add_test(NAME Layers.${lower}_cannot_include_${higher}
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target ${target})
  set_tests_properties(Layers.${lower}_cannot_include_${higher} PROPERTIES
                       PASS_REGULAR_EXPRESSION "grainlog/engine/${higher}/[a-z_]+\\.h: No such file")
endforeach()
add_test(NAME Layers.ArchitectureNamesTheBuildsArrows
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/docs_check/check_layer_graph.py ${CMAKE_SOURCE_DIR})
