# Tests: depend on the kernel, the oracles, the formats and the engines (and GoogleTest).
find_package(GTest REQUIRED)
find_package(rapidcheck CONFIG REQUIRED)  # no version file: do not ask for one
find_package(Python3 REQUIRED COMPONENTS Interpreter)
include(GoogleTest)

add_executable(topofuzz_tests
  test_campaign.cpp
  test_lockstep.cpp
  test_campaign_isolation.cpp
  test_diff_report.cpp
  test_diff_compare.cpp
  test_complexity.cpp
  test_compaction.cpp
  test_composite.cpp
  test_errors.cpp
  test_exhaust.cpp
  test_formats.cpp
  test_kernel.cpp
  test_known_meshes.cpp
  test_linear_policy.cpp
  test_model.cpp
  test_oracle_rules.cpp
  test_properties.cpp
  test_random_sequences.cpp
  test_readers.cpp
  test_schemes.cpp
  test_third_party.cpp
  test_validators.cpp)
target_link_libraries(topofuzz_tests PRIVATE topofuzz::oracles topofuzz::formats topofuzz::fuzz
                      rapidcheck_gtest rapidcheck GTest::gtest GTest::gtest_main topofuzz_warnings)
target_compile_definitions(topofuzz_tests PRIVATE TOPOFUZZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(topofuzz_tests PRIVATE topofuzz::diff)
# -rdynamic: a crashing worker's stack is named from the dynamic symbol table
set_target_properties(topofuzz_tests PROPERTIES ENABLE_EXPORTS ON)

# ptrmesh, the planted-bug library of test_third_party.cpp, as an adapter plugin too:
#   topofuzz diff --adapter build/release/tests/libptrmesh_adapter.so:stale-corner
add_library(ptrmesh_adapter MODULE planted/plugin.cpp)
target_link_libraries(ptrmesh_adapter PRIVATE topofuzz::diff topofuzz_warnings)
target_include_directories(topofuzz_tests PRIVATE ${PROJECT_SOURCE_DIR}/bench)  # bench/fixtures.hpp
if(TOPOFUZZ_BUILD_ADAPTERS)
  target_sources(topofuzz_tests PRIVATE test_builders.cpp test_diff.cpp test_native.cpp)
  target_link_libraries(topofuzz_tests PRIVATE topofuzz::diff topofuzz::cgal topofuzz::cgal_polyhedron topofuzz::cgal_lcc topofuzz::openmesh)
endif()

# Debian's libcgal-demo ships real meshes; they are unpacked at test time, never committed.
set(TOPOFUZZ_CGAL_DATA "/usr/share/doc/libcgal-dev/data.tar.gz" CACHE FILEPATH
    "data.tar.gz of Debian's libcgal-demo")
set(cgal_dir ${CMAKE_CURRENT_BINARY_DIR}/cgal-data)
add_test(NAME unpack_cgal_data
         COMMAND ${CMAKE_COMMAND} -E tar xzf ${TOPOFUZZ_CGAL_DATA} data/meshes
         WORKING_DIRECTORY ${cgal_dir})
file(MAKE_DIRECTORY ${cgal_dir})
set_tests_properties(unpack_cgal_data PROPERTIES FIXTURES_SETUP cgal_data)

# Rule mutants: each oracle rule of docs/oracle-rules.md disabled alone must fail its own
# negative tests (and they pass with nothing disabled).
add_test(NAME rule_mutants
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/rule_mutants.py
                 $<TARGET_FILE:topofuzz_tests> ${PROJECT_SOURCE_DIR}/docs/oracle-rules.md
                 --report ${CMAKE_CURRENT_BINARY_DIR}/rule-mutants.md)
set_tests_properties(rule_mutants PROPERTIES TIMEOUT 900)

gtest_discover_tests(topofuzz_tests DISCOVERY_TIMEOUT 60
  PROPERTIES FIXTURES_REQUIRED cgal_data
             ENVIRONMENT "TOPOFUZZ_CGAL_MESHES=${cgal_dir}/data/meshes")

if(TOPOFUZZ_BUILD_CLI)
  # `topofuzz check --json` on every CGAL mesh against an independent count in Python
  add_test(NAME real_data_cgal_check_json
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/real_data_check.py
                   $<TARGET_FILE:topofuzz> ${TOPOFUZZ_CGAL_DATA} ${CMAKE_CURRENT_BINARY_DIR}/cgal-json)
  # the command line's contract: exit codes and FILE:LINE diagnostics
  add_test(NAME cli_contract
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_contract.py
                   $<TARGET_FILE:topofuzz> ${PROJECT_SOURCE_DIR})
  # every entry point on bad input and bad file systems: non-UTF-8, full disks, folders,
  # FIFOs, outputs over inputs, option values, missing paths, holes through .ops
  add_test(NAME cli_robustness
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli_robustness.py
                   $<TARGET_FILE:topofuzz> ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli_robustness PROPERTIES TIMEOUT 600)
  # the commands in-process: check's linear cost on .ops, counted
  target_sources(topofuzz_tests PRIVATE test_cli.cpp test_source_mutants.cpp)
  target_link_libraries(topofuzz_tests PRIVATE topofuzz_cli)
endif()

# The adapter API from outside: install the package, build examples/tinymesh-adapter against
# it with scripts/diff-gate.sh (the script examples/github-actions calls), and check that it
# passes clean and catches its planted bug. Not under sanitizers: the installed libraries
# would need the same instrumentation in the consumer.
if(TOPOFUZZ_BUILD_CLI AND NOT TOPOFUZZ_SANITIZE AND NOT TOPOFUZZ_FUZZ)
  add_test(NAME installed_package_example
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/installed_example.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/installed-example)
  set_tests_properties(installed_package_example PROPERTIES TIMEOUT 300)
endif()

# Adapter plugins (`topofuzz diff --adapter`): the CGAL and OpenMesh plugins replay a known
# finding like the compiled-in adapters, and a plugin of another ABI or build, a shared object
# without the entry point and a missing file are refused with exit 2 and a message saying why.
if(TOPOFUZZ_BUILD_CLI AND TOPOFUZZ_BUILD_ADAPTERS)
  add_library(test_plugin_wrong_abi MODULE plugins/wrong_abi.cpp)
  target_link_libraries(test_plugin_wrong_abi PRIVATE topofuzz::diff topofuzz_warnings)
  add_library(test_plugin_wrong_build MODULE plugins/wrong_abi.cpp)
  target_link_libraries(test_plugin_wrong_build PRIVATE topofuzz::diff topofuzz_warnings)
  target_compile_definitions(test_plugin_wrong_build PRIVATE TOPOFUZZ_TEST_WRONG_BUILD=1)
  add_library(test_plugin_not_a_plugin MODULE plugins/not_a_plugin.cpp)
  target_link_libraries(test_plugin_not_a_plugin PRIVATE topofuzz_warnings)
  add_test(NAME adapter_plugins
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/plugin_check.py
                   $<TARGET_FILE:topofuzz> $<TARGET_FILE:topofuzz_adapter_cgal>
                   $<TARGET_FILE:topofuzz_adapter_openmesh> $<TARGET_FILE:test_plugin_wrong_abi>
                   $<TARGET_FILE:test_plugin_wrong_build> $<TARGET_FILE:test_plugin_not_a_plugin>
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(adapter_plugins PROPERTIES TIMEOUT 300)
  if(TOPOFUZZ_SANITIZE)
    # A plugin links its own static copy of topofuzz::diff (plugins are self-contained by
    # design; the ABI check guards the boundary), so the process holds two copies of its
    # globals, and clang's ASan reports their typeinfo names as an ODR violation.
    set_tests_properties(adapter_plugins PROPERTIES ENVIRONMENT
      "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:detect_odr_violation=0")
  endif()
endif()

# The committed report renders in a browser: headless Chromium (Debian chromium) loads
# reports/index.html, and its tables and plot images must all be there.
find_program(CHROMIUM NAMES chromium chromium-browser)
add_test(NAME report_renders_in_chromium
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/report_render_check.py
                 ${PROJECT_SOURCE_DIR}/reports/index.html ${CHROMIUM})
set_tests_properties(report_renders_in_chromium PROPERTIES TIMEOUT 180)

# The report marks a quick run and judges no goal on it, its finding links resolve, and a
# missing --in exits 2 (make_report.py; `topofuzz report` and `topofuzz bench` too with the CLI).
if(TOPOFUZZ_BUILD_CLI)
  add_test(NAME report_quick_run
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/report_quick_check.py
                   ${PROJECT_SOURCE_DIR} $<TARGET_FILE:topofuzz>)
else()
  add_test(NAME report_quick_run
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/report_quick_check.py
                   ${PROJECT_SOURCE_DIR})
endif()
set_tests_properties(report_quick_run PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
