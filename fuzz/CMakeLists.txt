# Engines that drive the kernel and the oracles. Depends on kernel/ and oracles/.
add_library(topofuzz_fuzz INTERFACE)
add_library(topofuzz::fuzz ALIAS topofuzz_fuzz)
target_include_directories(topofuzz_fuzz INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(topofuzz_fuzz INTERFACE topofuzz::oracles)
