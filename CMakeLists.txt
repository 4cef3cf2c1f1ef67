cmake_minimum_required(VERSION 3.25)
project(topofuzz VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Verification and fuzzing test bed for topological mesh operators")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TOPOFUZZ_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TOPOFUZZ_WERROR "Treat warnings as errors" OFF)
option(TOPOFUZZ_BUILD_TESTS "Build the test suite" ON)
option(TOPOFUZZ_BUILD_CLI "Build the topofuzz command line" ON)
option(TOPOFUZZ_BUILD_ADAPTERS "Build the CGAL and OpenMesh adapters and the benchmarks" ON)
# The differential engine needs nlohmann-json; the OSS-Fuzz image has neither it nor the
# adapters, so its build (fuzz/oss-fuzz-build.sh) turns this off with the adapters.
option(TOPOFUZZ_BUILD_DIFF "Build the differential engine (diff/)" ON)
if(NOT TOPOFUZZ_BUILD_DIFF AND (TOPOFUZZ_BUILD_CLI OR TOPOFUZZ_BUILD_ADAPTERS OR TOPOFUZZ_BUILD_TESTS))
  message(FATAL_ERROR "TOPOFUZZ_BUILD_DIFF=OFF needs TOPOFUZZ_BUILD_CLI, TOPOFUZZ_BUILD_ADAPTERS and TOPOFUZZ_BUILD_TESTS off")
endif()

add_library(topofuzz_warnings INTERFACE)
target_compile_options(topofuzz_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       $<$<BOOL:${TOPOFUZZ_WERROR}>:-Werror>)
# g++ 12 reports -Wrestrict on plain std::string concatenation at -O2/-O3, a known false
# positive (GCC PR 105329); clang has no such warning.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(topofuzz_warnings INTERFACE -Wno-restrict)
endif()

option(TOPOFUZZ_FUZZ "Build the libFuzzer targets (clang)" OFF)
option(TOPOFUZZ_MUTATION "Compile the kernel's named mutation points (the mutants preset)" OFF)
if(TOPOFUZZ_MUTATION)
  add_compile_definitions(TOPOFUZZ_MUTATION=1)
endif()
# Instrumentation of the fuzz build; OSS-Fuzz passes its own in CXXFLAGS and sets this empty.
# The oracles are left out of the coverage instrumentation (fuzz/coverage-ignorelist.txt: their
# checks run, their branches do not guide the engine; measured in fuzz/README.md).
set(TOPOFUZZ_FUZZ_INSTRUMENT
    "-fsanitize=fuzzer-no-link,address,undefined;-fno-sanitize-recover=undefined;-fsanitize-coverage-ignorelist=${PROJECT_SOURCE_DIR}/fuzz/coverage-ignorelist.txt"
    CACHE STRING "compile flags of the fuzz build")
set(TOPOFUZZ_FUZZ_SANITIZERS "-fsanitize=address,undefined"
    CACHE STRING "link flags of the fuzz build's sanitizers (empty for a build without them)")
if(TOPOFUZZ_FUZZ AND TOPOFUZZ_FUZZ_INSTRUMENT)
  add_compile_options(${TOPOFUZZ_FUZZ_INSTRUMENT} -fno-omit-frame-pointer)
  if(TOPOFUZZ_FUZZ_SANITIZERS)
    add_link_options(${TOPOFUZZ_FUZZ_SANITIZERS})
  endif()
endif()

if(TOPOFUZZ_SANITIZE)
  # -O1, as AddressSanitizer's documentation advises "to get reasonable performance": the
  # debug preset keeps its assertions and debug information, and its tests (CGAL's templates
  # above all) run several times faster than at -O0.
  add_compile_options(-O1 -fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined)
endif()

# The static topofuzz libraries are linked into adapter plugins (shared objects), here and by
# consumers of the installed package: compile them position-independent.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

if(TOPOFUZZ_BUILD_TESTS)
  enable_testing()
endif()
add_subdirectory(kernel)
add_subdirectory(composite)
add_subdirectory(schemes)
add_subdirectory(oracles)
add_subdirectory(formats)
add_subdirectory(fuzz)
if(TOPOFUZZ_BUILD_DIFF)
  add_subdirectory(diff)
endif()
if(TOPOFUZZ_BUILD_CLI)
  add_subdirectory(cli)
endif()
if(TOPOFUZZ_BUILD_ADAPTERS)
  add_subdirectory(adapters/cgal)
  add_subdirectory(adapters/cgal-polyhedron)
  add_subdirectory(adapters/cgal-lcc)
  add_subdirectory(adapters/openmesh)
  if(NOT TOPOFUZZ_FUZZ)
    add_subdirectory(bench)
  endif()
endif()
if(TOPOFUZZ_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TOPOFUZZ_FUZZ OR TOPOFUZZ_BUILD_TESTS)
  add_subdirectory(fuzz/targets)
endif()

# ---- the CMake package: cmake --install <build> --prefix <dir>; find_package(topofuzz) -----
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(installed_parts kernel composite schemes oracles formats fuzz)
if(TOPOFUZZ_BUILD_DIFF)
  list(APPEND installed_parts diff)
endif()
set(installed_targets topofuzz_warnings)
foreach(part ${installed_parts})
  set_target_properties(topofuzz_${part} PROPERTIES EXPORT_NAME ${part})
  install(DIRECTORY ${part}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  list(APPEND installed_targets topofuzz_${part})
endforeach()
install(TARGETS ${installed_targets}
        EXPORT topofuzzTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(TOPOFUZZ_BUILD_CLI)
  install(TARGETS topofuzz RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
if(TOPOFUZZ_BUILD_ADAPTERS)  # the CGAL and OpenMesh adapters as plugins (topofuzz diff --adapter)
  install(TARGETS topofuzz_adapter_cgal topofuzz_adapter_openmesh
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/topofuzz/adapters)
endif()
find_package(rapidcheck CONFIG QUIET)  # the fuzz target links it when found; so must consumers
set(topofuzz_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/topofuzz)
install(EXPORT topofuzzTargets NAMESPACE topofuzz:: DESTINATION ${topofuzz_cmake_dir})
configure_package_config_file(cmake/topofuzzConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/topofuzzConfig.cmake
                              INSTALL_DESTINATION ${topofuzz_cmake_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/topofuzzConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/topofuzzConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/topofuzzConfigVersion.cmake
        DESTINATION ${topofuzz_cmake_dir})
