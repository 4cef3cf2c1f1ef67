# The reference kernel: depends on nothing but the C++ standard library.
add_library(topofuzz_kernel STATIC
  src/builders.cpp
  src/face_policy.cpp
  src/linear_faces.cpp
  src/queries.cpp
  src/rotation_system.cpp
  src/script.cpp
  src/tree_faces.cpp)
add_library(topofuzz::kernel ALIAS topofuzz_kernel)
target_include_directories(topofuzz_kernel PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(topofuzz_kernel PRIVATE topofuzz_warnings)
