# The CGAL adapter (GPL-licensed CGAL packages). Depends on CGAL only.
find_package(CGAL REQUIRED)
add_library(topofuzz_cgal STATIC cgal_io.cpp)
add_library(topofuzz::cgal ALIAS topofuzz_cgal)
target_include_directories(topofuzz_cgal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(topofuzz_cgal PRIVATE CGAL::CGAL topofuzz_warnings)
target_compile_definitions(topofuzz_cgal PRIVATE CGAL_DISABLE_GMP=1)
