// Import of a large polygon soup (a quad grid of about a million faces, written to an OFF
// file once): topofuzz's strict reader with each builder against OpenMesh's and CGAL's
// readers on the same file, in the same run. Run: build/release/bench/topofuzz_bench_import
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "cgal_io.hpp"
#include "openmesh_io.hpp"
#include "topofuzz/formats/manifold.hpp"

namespace {

/// An n x n grid of quads as OFF, written once per process.
const std::string& grid_file(int n) {
  static std::string path;
  if (!path.empty()) return path;
  path = (std::filesystem::temp_directory_path() / ("topofuzz-grid-" + std::to_string(n) + ".off"))
             .string();
  std::ofstream out(path);
  const int v = n + 1;
  out << "OFF\n" << v * v << " " << n * n << " 0\n";
  for (int y = 0; y < v; ++y)
    for (int x = 0; x < v; ++x) out << x << " " << y << " 0\n";
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const int a = y * v + x;
      out << "4 " << a << " " << a + 1 << " " << a + v + 1 << " " << a + v << "\n";
    }
  return path;
}

constexpr int kGrid = 1000;  // 1,000,000 quads, 1,002,001 vertices

void report(benchmark::State& state, std::size_t faces) {
  state.counters["faces"] = static_cast<double>(faces);
  state.counters["faces_per_s"] =
      benchmark::Counter(static_cast<double>(faces), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_Import_Topofuzz_Bulk(benchmark::State& state) {
  const std::string& path = grid_file(kGrid);
  std::size_t faces = 0;
  for (auto _ : state) {
    const topofuzz::Soup soup = topofuzz::read_soup_file(path);
    topofuzz::SoupManifold m = topofuzz::analyse_soup(soup);
    topofuzz::RotationSystem rs = topofuzz::bulk_build(std::move(m));
    faces = soup.faces.size();
    benchmark::DoNotOptimize(rs.edge_count());
  }
  report(state, faces);
}

void BM_Import_Topofuzz_Bulk_LinearFaces(benchmark::State& state) {
  const std::string& path = grid_file(kGrid);
  std::size_t faces = 0;
  for (auto _ : state) {
    const topofuzz::Soup soup = topofuzz::read_soup_file(path);
    topofuzz::SoupManifold m = topofuzz::analyse_soup(soup);
    const topofuzz::LinearMesh mesh(topofuzz::bulk_build(std::move(m)));
    faces = soup.faces.size();
    benchmark::DoNotOptimize(mesh.face_count());
  }
  report(state, faces);
}

void BM_Import_Topofuzz_OperatorsOnly(benchmark::State& state) {
  const std::string& path = grid_file(kGrid);
  std::size_t faces = 0;
  for (auto _ : state) {
    const topofuzz::Soup soup = topofuzz::read_soup_file(path);
    const topofuzz::SoupManifold m = topofuzz::analyse_soup(soup);
    topofuzz::ImplicitMesh mesh;
    topofuzz::apply_script(mesh, topofuzz::operator_build_script(m));
    faces = soup.faces.size();
    benchmark::DoNotOptimize(mesh.edge_count());
  }
  report(state, faces);
}

void BM_Import_OpenMesh(benchmark::State& state) {
  const std::string& path = grid_file(kGrid);
  std::size_t faces = 0;
  for (auto _ : state) {
    const auto c = topofuzz::openmesh::read_poly_mesh(path);
    if (!c.ok) state.SkipWithError("OpenMesh could not read the grid");
    faces = c.faces;
  }
  report(state, faces);
}

void BM_Import_CGAL(benchmark::State& state) {
  const std::string& path = grid_file(kGrid);
  std::size_t faces = 0;
  for (auto _ : state) {
    const auto c = topofuzz::cgal::read_surface_mesh(path);
    if (!c.ok) state.SkipWithError("CGAL could not read the grid");
    faces = c.faces;
  }
  report(state, faces);
}

}  // namespace

BENCHMARK(BM_Import_Topofuzz_Bulk)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Import_Topofuzz_Bulk_LinearFaces)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Import_Topofuzz_OperatorsOnly)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Import_OpenMesh)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Import_CGAL)->Unit(benchmark::kMillisecond)->Iterations(3);

int main(int argc, char** argv) {
  benchmark::AddCustomContext("peers",
                              topofuzz::cgal::version() + ", " + topofuzz::openmesh::version());
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::remove(grid_file(kGrid).c_str());
  return 0;
}
