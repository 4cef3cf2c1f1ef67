# The CGAL Polyhedron_3 adapters (GPL-licensed CGAL packages): one translation unit, which
# shares the CGAL::Euler calls and preconditions with the Surface_mesh adapter
# (adapters/cgal/euler_calls.hpp, euler_preconditions.hpp). Depends on CGAL and topofuzz::diff.
add_library(topofuzz_cgal_polyhedron STATIC polyhedron.cpp)
add_library(topofuzz::cgal_polyhedron ALIAS topofuzz_cgal_polyhedron)
target_include_directories(topofuzz_cgal_polyhedron PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           PRIVATE ${PROJECT_SOURCE_DIR}/adapters/cgal)
target_link_libraries(topofuzz_cgal_polyhedron PUBLIC topofuzz::diff
                      PRIVATE CGAL::CGAL topofuzz_warnings)
target_compile_definitions(topofuzz_cgal_polyhedron PRIVATE CGAL_DISABLE_GMP=1)
