# A third-party library's differential test, built against the installed topofuzz package:
#   cmake --install <topofuzz build> --prefix <prefix>
#   cmake -S examples/tinymesh-adapter -B build -DCMAKE_PREFIX_PATH=<prefix> && cmake --build build
cmake_minimum_required(VERSION 3.25)
project(tinymesh_diff LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(topofuzz 0.1 CONFIG REQUIRED)
add_executable(tinymesh_diff tinymesh_diff.cpp)
target_link_libraries(tinymesh_diff PRIVATE topofuzz::diff)
target_compile_options(tinymesh_diff PRIVATE -Wall -Wextra)
