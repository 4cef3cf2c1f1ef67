# Composite operators: each a program of the four minimal operators, with its preconditions
# and an independent prediction of its effect. Depends on the kernel only.
add_library(topofuzz_composite STATIC src/composite.cpp src/draw.cpp)
add_library(topofuzz::composite ALIAS topofuzz_composite)
target_include_directories(topofuzz_composite PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(topofuzz_composite PUBLIC topofuzz::kernel PRIVATE topofuzz_warnings)
