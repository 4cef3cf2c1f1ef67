# Oracles: depend on the kernel (and composite/ and schemes/, whose postconditions live here).
add_library(topofuzz_oracles STATIC
  src/adjacency_model.cpp
  src/canonical.cpp
  src/check_shared.cpp
  src/compaction.cpp
  src/composite_check.cpp
  src/euler.cpp
  src/exports.cpp
  src/facing.cpp
  src/known_meshes.cpp
  src/lockstep.cpp
  src/map_counts.cpp
  src/postconditions.cpp
  src/scheme_reference.cpp
  src/snapshot.cpp
  src/validity.cpp)
add_library(topofuzz::oracles ALIAS topofuzz_oracles)
target_include_directories(topofuzz_oracles PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(topofuzz_oracles PUBLIC topofuzz::kernel topofuzz::composite topofuzz::schemes PRIVATE topofuzz_warnings)
