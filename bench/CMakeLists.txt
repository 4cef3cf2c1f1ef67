# Google Benchmark measurements. Depends on the kernel, the formats and the adapters.
find_package(benchmark REQUIRED)
add_executable(topofuzz_bench_import bench_import.cpp)
target_link_libraries(topofuzz_bench_import PRIVATE topofuzz::formats topofuzz::cgal topofuzz::openmesh
                      benchmark::benchmark topofuzz_warnings)
