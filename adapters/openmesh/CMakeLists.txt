# The OpenMesh adapter. Depends on OpenMesh only. find_package(OpenMesh CONFIG): CGAL ships a
# FindOpenMesh module that would shadow the real package.
find_package(OpenMesh CONFIG REQUIRED)
add_library(topofuzz_openmesh STATIC openmesh_io.cpp)
add_library(topofuzz::openmesh ALIAS topofuzz_openmesh)
target_include_directories(topofuzz_openmesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(topofuzz_openmesh PRIVATE OpenMeshCore topofuzz_warnings)
