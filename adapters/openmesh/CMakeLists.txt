# The OpenMesh adapter. Depends on OpenMesh and topofuzz::diff. find_package(OpenMesh CONFIG):
# CGAL ships a FindOpenMesh module that would shadow the real package.
find_package(OpenMesh CONFIG REQUIRED)
add_library(topofuzz_openmesh STATIC openmesh.cpp)
add_library(topofuzz::openmesh ALIAS topofuzz_openmesh)
target_include_directories(topofuzz_openmesh PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(topofuzz_openmesh PUBLIC topofuzz::diff PRIVATE OpenMeshCore OpenMeshTools topofuzz_warnings)
