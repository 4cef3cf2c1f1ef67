# The differential engine and the adapter API. Depends on kernel/, oracles/, formats/ and
# fuzz/ (the choice decoder and the shrinker), fmt and nlohmann-json; never on a mesh
# library: adapters live in adapters/<library>/ and in users' own projects.
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
add_library(topofuzz_diff STATIC src/builders.cpp src/campaign.cpp src/compare.cpp src/engine.cpp src/exhaust.cpp src/native.cpp src/plugin.cpp
            src/shrink.cpp src/subdivision.cpp src/worker.cpp)
add_library(topofuzz::diff ALIAS topofuzz_diff)
set_target_properties(topofuzz_diff PROPERTIES EXPORT_NAME diff)
target_include_directories(topofuzz_diff PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(topofuzz_diff PUBLIC topofuzz::fuzz topofuzz::oracles topofuzz::formats
                      PRIVATE fmt::fmt nlohmann_json::nlohmann_json topofuzz_warnings ${CMAKE_DL_LIBS})
# The version adapter plugins record (plugin.hpp); exported, so consumers of the installed
# package compile their plugins with the version of the topofuzz they were built against.
target_compile_definitions(topofuzz_diff PUBLIC TOPOFUZZ_VERSION="${PROJECT_VERSION}")
