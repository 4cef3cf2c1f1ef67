# Readers and writers: .ops, OFF, OBJ, PLY, STL; strict validation and the builders.
# Depends on the kernel only.
add_library(topofuzz_formats STATIC
  src/manifold.cpp
  src/ops.cpp
  src/soup.cpp)
add_library(topofuzz::formats ALIAS topofuzz_formats)
target_include_directories(topofuzz_formats PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(topofuzz_formats PUBLIC topofuzz::kernel PRIVATE topofuzz_warnings)
