# Engines that drive the kernel, the oracles and the readers. Depends on kernel/, oracles/ and
# formats/.
add_library(topofuzz_fuzz STATIC src/campaign.cpp src/crash_names.cpp src/exhaust.cpp src/random_polygon_mesh.cpp src/shares.cpp)
add_library(topofuzz::fuzz ALIAS topofuzz_fuzz)
target_include_directories(topofuzz_fuzz PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
find_package(rapidcheck CONFIG)  # properties.hpp and `topofuzz mutants` need it
target_link_libraries(topofuzz_fuzz PUBLIC topofuzz::oracles topofuzz::formats PRIVATE topofuzz_warnings)
if(rapidcheck_FOUND)
  target_link_libraries(topofuzz_fuzz PUBLIC rapidcheck)
endif()
