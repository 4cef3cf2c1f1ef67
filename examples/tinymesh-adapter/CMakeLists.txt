# A third-party library's differential test: an adapter plugin for `topofuzz diff`, built
# against the installed topofuzz package:
#   cmake --install <topofuzz build> --prefix <prefix>
#   cmake -S examples/tinymesh-adapter -B build -DCMAKE_PREFIX_PATH=<prefix> && cmake --build build
#   <prefix>/bin/topofuzz diff --adapter build/libtinymesh_adapter.so[:plant-bug]
# (scripts/diff-gate.sh does all three.)
cmake_minimum_required(VERSION 3.25)
project(tinymesh_adapter LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(topofuzz 0.1 CONFIG REQUIRED)
# A MODULE library: a shared object only ever dlopen()ed. CMake names it with the usual
# "lib" prefix: libtinymesh_adapter.so, in the top level of the build folder, where
# scripts/diff-gate.sh looks for it.
add_library(tinymesh_adapter MODULE tinymesh_adapter.cpp)
target_link_libraries(tinymesh_adapter PRIVATE topofuzz::diff)
target_compile_options(tinymesh_adapter PRIVATE -Wall -Wextra)
