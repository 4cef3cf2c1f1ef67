# The `topofuzz` command line. Depends on the kernel, the oracles and the engines.
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
# The commands as a library (topofuzz::cli::run), so the command-line fuzz target and the
# tests run them in-process; the executable is main.cpp around it.
add_library(topofuzz_cli STATIC app.cpp bench.cpp builders.cpp check.cpp convert.cpp demo.cpp diff.cpp exhaust.cpp fuzz.cpp
            load.cpp mutants.cpp native.cpp remesh.cpp replay.cpp source_mutants.cpp source_mutants_gen.cpp)
target_include_directories(topofuzz_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(topofuzz_cli PUBLIC topofuzz::oracles topofuzz::formats topofuzz::fuzz topofuzz::diff
                      CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json PRIVATE topofuzz_warnings)
if(TOPOFUZZ_BUILD_ADAPTERS)
  target_link_libraries(topofuzz_cli PUBLIC topofuzz::cgal topofuzz::cgal_polyhedron topofuzz::cgal_lcc topofuzz::openmesh)
  target_compile_definitions(topofuzz_cli PRIVATE TOPOFUZZ_HAVE_ADAPTERS=1)
endif()
target_compile_definitions(topofuzz_cli PRIVATE TOPOFUZZ_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(topofuzz main.cpp)
target_link_libraries(topofuzz PRIVATE topofuzz_cli topofuzz_warnings)
# -rdynamic: a crashing worker's stack is named from the dynamic symbol table (diff/src/worker.cpp)
set_target_properties(topofuzz PROPERTIES ENABLE_EXPORTS ON)
