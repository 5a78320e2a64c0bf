find_package(GTest REQUIRED)
include(GoogleTest)

add_library(grainlog_test_support STATIC support/builders.cpp)
target_include_directories(grainlog_test_support PUBLIC support)
target_link_libraries(grainlog_test_support PUBLIC grainlog_engine)

# The run logs that the command-line tests only read, made once per ctest
# run by a fixture test per set (tests/fixtures/make_logs.sh), which ctest
# runs before any test that requires it. They are made by the programs of
# GRAINLOG_FIXTURE_PROGRAMS_DIR where it is set (scripts/test.sh gives the
# sanitizer build the Release build's, which write the same bits), else by
# this build's; the engine beneath the campaign tests is that one too.
# Fixtures.ThisBuildsEngineWritesThem reruns two of the sets' scenes with
# this build's engine and compares the bytes.
set(GRAINLOG_FIXTURE_PROGRAMS_DIR "" CACHE PATH
    "A build folder whose grainlog-sim makes the tests' fixture logs (default: this build's)")
if(GRAINLOG_FIXTURE_PROGRAMS_DIR)
  set(GRAINLOG_FIXTURE_SIM ${GRAINLOG_FIXTURE_PROGRAMS_DIR}/bin/grainlog-sim)
else()
  set(GRAINLOG_FIXTURE_SIM $<TARGET_FILE:grainlog-sim>)
endif()
set(GRAINLOG_FIXTURES_DIR ${CMAKE_BINARY_DIR}/test_fixtures)
set(make_logs ${CMAKE_SOURCE_DIR}/tests/fixtures/make_logs.sh)
foreach(fixture_set IN ITEMS refusals fields runlog)
  add_test(NAME Fixtures.${fixture_set}
           COMMAND bash ${make_logs} make ${GRAINLOG_FIXTURE_SIM} ${GRAINLOG_FIXTURES_DIR} ${fixture_set})
  # A high cost starts them first: many tests wait for them.
  set_tests_properties(Fixtures.${fixture_set} PROPERTIES FIXTURES_SETUP logs_${fixture_set} COST 1000)
endforeach()
add_test(NAME Fixtures.ThisBuildsEngineWritesThem
         COMMAND bash ${make_logs} same $<TARGET_FILE:grainlog-sim> ${GRAINLOG_FIXTURES_DIR}
                 ${CMAKE_BINARY_DIR}/fixtures_rerun)
set_tests_properties(Fixtures.ThisBuildsEngineWritesThem PROPERTIES FIXTURES_REQUIRED "logs_refusals;logs_fields")

# gtest_discover_tests for `target`'s suites, each suite given as SUITE:SET
# with the fixture set it reads, the rest with none.
function(grainlog_discover_tests target)
  set(others "")
  foreach(group IN LISTS ARGN)
    string(REPLACE ":" ";" pair "${group}")
    list(GET pair 0 suite)
    list(GET pair 1 fixture_set)
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 TEST_FILTER "${suite}.*"
                         PROPERTIES FIXTURES_REQUIRED logs_${fixture_set})
    string(APPEND others ":${suite}.*")
  endforeach()
  if(others)
    string(SUBSTRING "${others}" 1 -1 others)
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${others}")
  else()
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

add_executable(grainlog_tests
  test_cell_control.cpp
  test_config.cpp
  test_contact_law.cpp
  test_determinism.cpp
  test_energy.cpp
  test_fire_steering.cpp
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
# White-box tests of headers private to their layer (validation.h,
# spatial_order.h): no other layer sees them.
target_include_directories(grainlog_tests PRIVATE ${CMAKE_SOURCE_DIR}/engine/physics/src
                                                  ${CMAKE_SOURCE_DIR}/engine/packings/src)
grainlog_discover_tests(grainlog_tests)

# The reanalysis library on cases with known answers, and on a real log
# against naive computations (test_reference_fields.cpp reads a fixture log).
add_executable(grainlog_reanalysis_tests test_chi4_ensemble.cpp test_collapse_fit.cpp test_collapse_study.cpp test_multiscale.cpp test_reference_fields.cpp
                                         test_susceptibility.cpp)
target_link_libraries(grainlog_reanalysis_tests PRIVATE grainlog_test_support grainlog_reanalysis GTest::gtest_main)
target_compile_definitions(grainlog_reanalysis_tests PRIVATE GRAINLOG_FIXTURES_DIR="${GRAINLOG_FIXTURES_DIR}")
add_dependencies(grainlog_reanalysis_tests grainlog-sim)
grainlog_discover_tests(grainlog_reanalysis_tests ReferenceFields:fields)

# The key table's own test: a build whose table has the keys of
# key_table/config_key_probe.def too, compiled into the table, the engine's
# config and its command line (nothing else names them), to see a key
# declared once reach every reader of keys; the libraries beneath read the
# table as this build has it.
add_executable(grainlog_key_table_tests key_table/test_added_key.cpp ${CMAKE_SOURCE_DIR}/vocabulary/src/config_keys.cpp
                                        ${CMAKE_SOURCE_DIR}/engine/protocols/src/config.cpp
                                        ${CMAKE_SOURCE_DIR}/engine/app/cli.cpp)
target_compile_definitions(grainlog_key_table_tests
                           PRIVATE GRAINLOG_EXTRA_CONFIG_KEYS="${CMAKE_CURRENT_SOURCE_DIR}/key_table/config_key_probe.def")
target_include_directories(grainlog_key_table_tests PRIVATE ${CMAKE_SOURCE_DIR}/engine/protocols/include
                                                            ${CMAKE_SOURCE_DIR}/engine/physics/include
                                                            ${CMAKE_SOURCE_DIR}/engine/runtime/include)
target_link_libraries(grainlog_key_table_tests PRIVATE grainlog_campaign grainlog_log_format grainlog_vocabulary
                                                       Boost::program_options GTest::gtest_main)
gtest_discover_tests(grainlog_key_table_tests DISCOVERY_TIMEOUT 60)
# The Python reader's copy of what the run id reads of the table
# (python/grainlog/_config_keys.py), held to what the table prints.
add_executable(grainlog_python_key_table key_table/python_key_table.cpp)
target_link_libraries(grainlog_python_key_table PRIVATE grainlog_vocabulary)
add_test(NAME KeyTable.ThePythonCopyIsCurrent
         COMMAND bash -c "diff <(\"$<TARGET_FILE:grainlog_python_key_table>\") \"${CMAKE_SOURCE_DIR}/python/grainlog/_config_keys.py\" || { echo 'regenerate it: build/tests/grainlog_python_key_table > python/grainlog/_config_keys.py'; exit 1; }")

# The command-line program, driven as a user would.
add_executable(grainlog_cli_tests test_cli.cpp test_lammps_example_cli.cpp test_multiscale_cli.cpp test_option_ranges_cli.cpp
                                  test_prepared_run_cli.cpp test_refusals_cli.cpp test_run_log_cli.cpp)
target_link_libraries(grainlog_cli_tests PRIVATE grainlog_test_support grainlog_reanalysis_common GTest::gtest_main)
target_compile_definitions(grainlog_cli_tests PRIVATE GRAINLOG_SIM="$<TARGET_FILE:grainlog-sim>"
                                                      GRAINLOG_REANALYZE="$<TARGET_FILE:grainlog-reanalyze>"
                                                      GRAINLOG_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                      GRAINLOG_FIXTURES_DIR="${GRAINLOG_FIXTURES_DIR}")
add_dependencies(grainlog_cli_tests grainlog-sim grainlog-reanalyze)
grainlog_discover_tests(grainlog_cli_tests Refusals:refusals Multiscale:fields RunLog:runlog)

# The campaign runner, driven as a user would (it runs grainlog-sim).
add_executable(grainlog_campaign_tests test_campaign_cli.cpp)
target_link_libraries(grainlog_campaign_tests PRIVATE grainlog_test_support grainlog_campaign GTest::gtest_main)
target_compile_definitions(grainlog_campaign_tests PRIVATE GRAINLOG_CAMPAIGN="$<TARGET_FILE:grainlog-campaign>"
                                                           GRAINLOG_REANALYZE="$<TARGET_FILE:grainlog-reanalyze>")
add_dependencies(grainlog_campaign_tests grainlog-campaign grainlog-sim grainlog-reanalyze)
# The campaign's own logic (plans, kills and restarts, Slurm, drift) runs in
# this build; the runs beneath it are GRAINLOG_FIXTURE_PROGRAMS_DIR's engine
# where that is set (the engine's resume and kills run in this build in
# RunLog.*), through the campaign's documented GRAINLOG_SIM.
gtest_discover_tests(grainlog_campaign_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES ENVIRONMENT "GRAINLOG_SIM=${GRAINLOG_FIXTURE_SIM}")

# The Python package (python/grainlog) against the programs on real logs,
# with Debian's python3, numpy, h5py, pandas, pytest and the clients
# (MDAnalysis, VTK: scripts/setup.sh installs them): from the source tree,
# run in the build folder, and from a copy installed by pip into a fresh
# virtual environment.
# The logs they read are made by the fixtures' engine (GRAINLOG_FIXTURE_SIM:
# the Release one under the sanitizers), and read by this build's programs.
set(GRAINLOG_PROGRAMS_ENV "GRAINLOG_SIM=${GRAINLOG_FIXTURE_SIM};GRAINLOG_REANALYZE=$<TARGET_FILE:grainlog-reanalyze>")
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

# The engine's and reanalysis's layers, enforced by the build: a source of
# a lower layer that includes a higher one's header does not compile (each
# library sees only the headers of the layers it links), and
# ARCHITECTURE.md's arrows are the CMake graph's.
foreach(wrong IN ITEMS engine:physics:protocols engine:packings:log_bridge engine:runtime:physics
                       reanalysis:fields:reductions reanalysis:timeline:fields reanalysis:export:reductions
                       reanalysis:reductions:ensembles reanalysis:common:fields)
  string(REPLACE ":" ";" parts "${wrong}")
  list(GET parts 0 wing)
  list(GET parts 1 lower)
  list(GET parts 2 higher)
  if(wing STREQUAL "engine")
    set(source layering/${lower}_includes_${higher}.cpp)
    set(library grainlog_${lower})
  else()
    set(source layering/${wing}_${lower}_includes_${higher}.cpp)
    set(library grainlog_${wing}_${lower})
  endif()
  set(target layering_${wing}_${lower}_includes_${higher})
  add_library(${target} OBJECT EXCLUDE_FROM_ALL ${source})
  target_link_libraries(${target} PRIVATE ${library})
  add_test(NAME Layers.${wing}_${lower}_cannot_include_${higher}
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target ${target})
  set_tests_properties(Layers.${wing}_${lower}_cannot_include_${higher} PROPERTIES
                       PASS_REGULAR_EXPRESSION "grainlog/${wing}/${higher}/[a-z_]+\\.h: No such file")
endforeach()
add_test(NAME Layers.ArchitectureNamesTheBuildsArrows
         COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/tests/docs_check/check_layer_graph.py ${CMAKE_SOURCE_DIR})

# cmake --install into a prefix, moved, used from outside the source and
# build folders, and a program of a user's built against it with
# find_package(grainlog) (tests/install/check_install.sh, tests/consumer/).
set(consumer_link_flags "")
if(GRAINLOG_SANITIZE)
  set(consumer_link_flags "-fsanitize=address,undefined")
endif()
add_test(NAME Install.MovedPrefixAndConsumer
         COMMAND bash ${CMAKE_SOURCE_DIR}/tests/install/check_install.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}
                 ${CMAKE_BINARY_DIR}/install_check "${consumer_link_flags}")

# Every ready engine config of examples/ passes the engine's --check, from
# the source root as the README runs them (the campaign files have their own
# tests).
file(GLOB example_configs RELATIVE ${CMAKE_SOURCE_DIR} CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/examples/*.ini)
foreach(config IN LISTS example_configs)
  get_filename_component(name ${config} NAME_WE)
  if(name MATCHES "^campaign_")
    continue()
  endif()
  add_test(NAME Examples.${name}_is_valid COMMAND $<TARGET_FILE:grainlog-sim> --check ${config}
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(Examples.${name}_is_valid PROPERTIES PASS_REGULAR_EXPRESSION "the config is valid")
endforeach()
