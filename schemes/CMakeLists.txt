# Remeshing schemes (chapters 11 to 16), each a program of the four minimal operators.
# Depends on the kernel only.
add_library(topofuzz_schemes STATIC src/schemes.cpp)
add_library(topofuzz::schemes ALIAS topofuzz_schemes)
target_include_directories(topofuzz_schemes PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(topofuzz_schemes PUBLIC topofuzz::kernel PRIVATE topofuzz_warnings)
