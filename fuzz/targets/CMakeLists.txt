# The fuzz targets. With TOPOFUZZ_FUZZ (the `fuzz` preset, clang) they link a fuzzing engine:
# -fsanitize=fuzzer by default, $LIB_FUZZING_ENGINE under OSS-Fuzz / ClusterFuzzLite
# (fuzz/oss-fuzz-build.sh). Otherwise each is linked with replay_main.cpp as <name>_replay,
# and ctest replays the seed corpora and every regression reproducer through it.
set(TOPOFUZZ_FUZZ_ENGINE "-fsanitize=fuzzer" CACHE STRING "link flags of the fuzzing engine")
separate_arguments(fuzz_engine UNIX_COMMAND "${TOPOFUZZ_FUZZ_ENGINE}")

function(topofuzz_fuzz_target name source format)
  if(TOPOFUZZ_FUZZ)
    add_executable(${name} ${source})
    target_link_options(${name} PRIVATE ${fuzz_engine})
  else()
    set(name ${name}_replay)
    add_executable(${name} ${source} replay_main.cpp)
  endif()
  target_link_libraries(${name} PRIVATE topofuzz::fuzz topofuzz::formats topofuzz::oracles topofuzz_warnings)
  if(NOT "${format}" STREQUAL "")
    target_compile_definitions(${name} PRIVATE TOPOFUZZ_FORMAT=${format})
  endif()
  if(NOT TOPOFUZZ_FUZZ AND TOPOFUZZ_BUILD_TESTS)
    set(dirs "")
    foreach(d seeds regressions)
      set(folder ${PROJECT_SOURCE_DIR}/corpus/${d}/${ARGN})
      if(EXISTS ${folder})
        list(APPEND dirs ${folder})
      endif()
    endforeach()
    add_test(NAME ${name}_corpus COMMAND ${name} ${dirs})
  endif()
endfunction()

topofuzz_fuzz_target(ops_fuzzer ops_fuzzer.cpp "" ops_fuzzer)
foreach(format ops off obj ply stl)
  topofuzz_fuzz_target(parse_${format}_fuzzer parse_fuzzer.cpp ${format} ${format})
endforeach()

# The differential target needs the CGAL and OpenMesh adapters.
if(TARGET topofuzz_cgal AND TARGET topofuzz_openmesh)
  topofuzz_fuzz_target(diff_fuzzer diff_fuzzer.cpp "" diff_fuzzer)
  if(TOPOFUZZ_FUZZ)
    target_link_libraries(diff_fuzzer PRIVATE topofuzz::diff topofuzz::cgal topofuzz::openmesh)
  else()
    target_link_libraries(diff_fuzzer_replay PRIVATE topofuzz::diff topofuzz::cgal topofuzz::openmesh)
  endif()
endif()

# The native lockstep needs every adapter with native operators.
if(TARGET topofuzz_cgal AND TARGET topofuzz_openmesh AND TARGET topofuzz_cgal_polyhedron AND TARGET topofuzz_cgal_lcc)
  topofuzz_fuzz_target(native_fuzzer native_fuzzer.cpp "" native_fuzzer)
  set(native_target native_fuzzer_replay)
  if(TOPOFUZZ_FUZZ)
    set(native_target native_fuzzer)
  endif()
  target_link_libraries(${native_target} PRIVATE topofuzz::diff topofuzz::cgal topofuzz::openmesh
                                                 topofuzz::cgal_polyhedron topofuzz::cgal_lcc)
endif()

# The command line itself, in-process (needs the CLI library: CLI11 and nlohmann-json).
if(TARGET topofuzz_cli)
  topofuzz_fuzz_target(cli_fuzzer cli_fuzzer.cpp "" cli_fuzzer)
  if(TOPOFUZZ_FUZZ)
    target_link_libraries(cli_fuzzer PRIVATE topofuzz_cli)
  else()
    target_link_libraries(cli_fuzzer_replay PRIVATE topofuzz_cli)
  endif()
endif()
