# The CGAL adapter (GPL-licensed CGAL packages): the only target that compiles CGAL, in one
# translation unit. Depends on CGAL and topofuzz::diff.
find_package(CGAL REQUIRED)
# Another CGAL: -DCGAL_DIR=<its lib/cmake/CGAL or source root> (docs/native-operators.md). A
# CGAL_DIR without a CGALConfig.cmake falls back to the system CGAL, so say which one it is.
message(STATUS "topofuzz: CGAL ${CGAL_VERSION} from ${CGAL_DIR}")
add_library(topofuzz_cgal STATIC cgal.cpp)
add_library(topofuzz::cgal ALIAS topofuzz_cgal)
target_include_directories(topofuzz_cgal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(topofuzz_cgal PUBLIC topofuzz::diff PRIVATE CGAL::CGAL topofuzz_warnings)
target_compile_definitions(topofuzz_cgal PRIVATE CGAL_DISABLE_GMP=1)

# The same adapter as a plugin for `topofuzz diff --adapter` (libtopofuzz_adapter_cgal.so,
# options "workarounds"); plugin.cpp includes no CGAL header.
add_library(topofuzz_adapter_cgal MODULE plugin.cpp)
target_link_libraries(topofuzz_adapter_cgal PRIVATE topofuzz::cgal topofuzz_warnings)

# Standalone reproducers of cgal behaviours found by topofuzz (reports/findings/standalone/: the
# bugs and the behaviours outside the documented domain that the findings report keeps): each
# uses the library alone and exits 1 while the behaviour is present. The test expects that; when
# it starts failing, the library changed: update reports/findings and diff/src/known_findings.inc.
if(TOPOFUZZ_BUILD_TESTS)
  file(GLOB standalone ${PROJECT_SOURCE_DIR}/reports/findings/standalone/cgal-*.cpp)
  foreach(src ${standalone})
    get_filename_component(id ${src} NAME_WE)
    add_executable(standalone_${id} ${src})
    target_link_libraries(standalone_${id} PRIVATE CGAL::CGAL)
    target_compile_definitions(standalone_${id} PRIVATE CGAL_DISABLE_GMP=1)
    add_test(NAME standalone_${id}_still_reproduces COMMAND standalone_${id})
    set_tests_properties(standalone_${id}_still_reproduces PROPERTIES WILL_FAIL TRUE LABELS library-behaviour)
  endforeach()
endif()
