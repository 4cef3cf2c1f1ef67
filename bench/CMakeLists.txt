# Google Benchmark measurements. Depends on the kernel, the oracles, the formats and the
# adapters (peers are driven through the adapter API, so CGAL stays in its adapters' folders).
find_package(benchmark REQUIRED)
add_executable(topofuzz_bench_import bench_import.cpp)
target_link_libraries(topofuzz_bench_import PRIVATE topofuzz::formats topofuzz::cgal topofuzz::openmesh
                      benchmark::benchmark topofuzz_warnings)
add_executable(topofuzz_bench_faces bench_faces.cpp)
target_link_libraries(topofuzz_bench_faces PRIVATE topofuzz::oracles topofuzz::diff topofuzz::cgal
                      topofuzz::openmesh benchmark::benchmark topofuzz_warnings)
add_executable(topofuzz_bench_churn bench_churn.cpp)
target_link_libraries(topofuzz_bench_churn PRIVATE topofuzz::oracles topofuzz::diff topofuzz::cgal
                      topofuzz::openmesh topofuzz_warnings)
add_executable(topofuzz_bench_native bench_native.cpp)
target_link_libraries(topofuzz_bench_native PRIVATE topofuzz::oracles topofuzz::diff topofuzz::cgal
                      topofuzz::cgal_polyhedron topofuzz::cgal_lcc topofuzz::openmesh benchmark::benchmark
                      topofuzz_warnings)
add_executable(topofuzz_bench_schemes bench_schemes.cpp)
target_link_libraries(topofuzz_bench_schemes PRIVATE topofuzz::oracles topofuzz::diff topofuzz::cgal
                      topofuzz::openmesh benchmark::benchmark topofuzz_warnings)
