# The OpenMesh adapter. Depends on OpenMesh and topofuzz::diff. find_package(OpenMesh CONFIG):
# CGAL ships a FindOpenMesh module that would shadow the real package.
find_package(OpenMesh CONFIG REQUIRED)
# Another OpenMesh: -DOpenMesh_DIR=<the folder with its OpenMeshConfig.cmake>.
message(STATUS "topofuzz: OpenMesh from ${OpenMesh_DIR} (its version, from OM_VERSION, heads every report)")
add_library(topofuzz_openmesh STATIC openmesh.cpp openmesh_tri.cpp subdivision.cpp)
add_library(topofuzz::openmesh ALIAS topofuzz_openmesh)
target_include_directories(topofuzz_openmesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(topofuzz_openmesh PUBLIC topofuzz::diff PRIVATE OpenMeshCore OpenMeshTools topofuzz_warnings)

# The same adapter as a plugin for `topofuzz diff --adapter` (libtopofuzz_adapter_openmesh.so,
# options "workarounds").
add_library(topofuzz_adapter_openmesh MODULE plugin.cpp)
target_link_libraries(topofuzz_adapter_openmesh PRIVATE topofuzz::openmesh topofuzz_warnings)

# Standalone reproducers of openmesh behaviours found by topofuzz (reports/findings/standalone/: the
# bugs and the behaviours outside the documented domain that the findings report keeps): each
# uses the library alone and exits 1 while the behaviour is present. The test expects that; when
# it starts failing, the library changed: update reports/findings and diff/src/known_findings.inc.
if(TOPOFUZZ_BUILD_TESTS)
  file(GLOB standalone ${PROJECT_SOURCE_DIR}/reports/findings/standalone/openmesh-*.cpp)
  foreach(src ${standalone})
    get_filename_component(id ${src} NAME_WE)
    add_executable(standalone_${id} ${src})
    target_link_libraries(standalone_${id} PRIVATE OpenMeshCore OpenMeshTools)
    
    add_test(NAME standalone_${id}_still_reproduces COMMAND standalone_${id})
    set_tests_properties(standalone_${id}_still_reproduces PROPERTIES WILL_FAIL TRUE LABELS library-behaviour)
  endforeach()
endif()
