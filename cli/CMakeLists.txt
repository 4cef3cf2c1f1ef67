# The `topofuzz` command line. Depends on the kernel, the oracles and the engines.
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt REQUIRED)
add_executable(topofuzz main.cpp demo.cpp)
target_link_libraries(topofuzz PRIVATE topofuzz::oracles topofuzz::fuzz CLI11::CLI11 fmt::fmt
                      topofuzz_warnings)
