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
set(TOPOFUZZ_FUZZ_INSTRUMENT "-fsanitize=fuzzer-no-link,address,undefined;-fno-sanitize-recover=undefined"
    CACHE STRING "compile flags of the fuzz build")
if(TOPOFUZZ_FUZZ AND TOPOFUZZ_FUZZ_INSTRUMENT)
  add_compile_options(${TOPOFUZZ_FUZZ_INSTRUMENT} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(TOPOFUZZ_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined)
endif()

add_subdirectory(kernel)
add_subdirectory(oracles)
add_subdirectory(formats)
add_subdirectory(fuzz)
add_subdirectory(diff)
if(TOPOFUZZ_BUILD_CLI)
  add_subdirectory(cli)
endif()
if(TOPOFUZZ_BUILD_ADAPTERS)
  add_subdirectory(adapters/cgal)
  add_subdirectory(adapters/openmesh)
  add_subdirectory(bench)
endif()
if(TOPOFUZZ_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TOPOFUZZ_FUZZ OR TOPOFUZZ_BUILD_TESTS)
  add_subdirectory(fuzz/targets)
endif()
