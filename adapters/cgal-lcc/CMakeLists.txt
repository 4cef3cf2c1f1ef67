# The CGAL combinatorial-map adapter (Linear_cell_complex_for_combinatorial_map<2,2>; GPL-licensed
# CGAL packages): one translation unit. Depends on CGAL and topofuzz::diff.
find_package(fmt REQUIRED)
add_library(topofuzz_cgal_lcc STATIC lcc.cpp)
add_library(topofuzz::cgal_lcc ALIAS topofuzz_cgal_lcc)
target_include_directories(topofuzz_cgal_lcc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           PRIVATE ${PROJECT_SOURCE_DIR}/adapters/cgal)
target_link_libraries(topofuzz_cgal_lcc PUBLIC topofuzz::diff
                      PRIVATE CGAL::CGAL fmt::fmt topofuzz_warnings)
target_compile_definitions(topofuzz_cgal_lcc PRIVATE CGAL_DISABLE_GMP=1)
