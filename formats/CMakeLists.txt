# Readers and writers: .ops, OFF, OBJ, PLY, STL; strict validation and the builders.
# Depends on the kernel and composite/ (the composite statements of .ops version 2), and fmt.
find_package(fmt REQUIRED)
add_library(topofuzz_formats STATIC
  src/export.cpp
  src/file_source.cpp
  src/manifold.cpp
  src/ops.cpp
  src/output.cpp
  src/repair.cpp
  src/soup.cpp)
add_library(topofuzz::formats ALIAS topofuzz_formats)
target_include_directories(topofuzz_formats PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(topofuzz_formats PUBLIC topofuzz::kernel topofuzz::composite PRIVATE fmt::fmt topofuzz_warnings)
