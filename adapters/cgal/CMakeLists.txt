# The CGAL adapter (GPL-licensed CGAL packages): the only target that compiles CGAL, in one
# translation unit. Depends on CGAL and topofuzz::diff.
find_package(CGAL REQUIRED)
add_library(topofuzz_cgal STATIC cgal.cpp)
add_library(topofuzz::cgal ALIAS topofuzz_cgal)
target_include_directories(topofuzz_cgal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(topofuzz_cgal PUBLIC topofuzz::diff PRIVATE CGAL::CGAL topofuzz_warnings)
target_compile_definitions(topofuzz_cgal PRIVATE CGAL_DISABLE_GMP=1)
