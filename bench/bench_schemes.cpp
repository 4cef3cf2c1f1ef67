// One level of Catmull-Clark, Doo-Sabin and Loop on a 10^6-face torus: the schemes' programs
// (schemes/) under the implicit, the balanced and the hybrid policy (and Doo-Sabin by remeshing
// algorithm 2 as well) against CGAL's Subdivision_method_3
// and OpenMesh's subdividers, driven through the adapter API (the library's own call timed,
// its mesh built outside the timing). Positions are carried on both sides.
//
//   build/release/bench/topofuzz_bench_schemes --benchmark_out=reports/bench/schemes.json
//
// Counters: faces (the input's), out_darts (the result's), ns_per_out_dart.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <map>
#include <numbers>

#include "cgal_adapter.hpp"
#include "fixtures.hpp"
#include "openmesh_adapter.hpp"
#include "topofuzz/formats/export.hpp"
#include "topofuzz/schemes/schemes.hpp"

namespace topofuzz::bench {
namespace {

/// The torus of about `faces` faces (quads, or triangles for Loop) with its positions on a
/// torus of revolution.
struct Input {
  RotationSystem rs;
  Positions positions;
  diff::PolygonSoup soup;
};

const Input& input(bool triangles, Index faces) {
  static std::map<std::pair<bool, Index>, Input> cache;
  auto [it, fresh] = cache.try_emplace({triangles, faces});
  if (!fresh) return it->second;
  const Index n = static_cast<Index>(std::lround(std::sqrt(faces / (triangles ? 2.0 : 1.0))));
  Input& in = it->second;
  in.rs = torus_direct(n, triangles);
  for (Index v = 0; v < n * n; ++v) {
    const double a = 2 * std::numbers::pi * (v % n) / n, b = 2 * std::numbers::pi * (v / n) / n;
    in.positions.push_back(
        {(3 + std::cos(b)) * std::cos(a), (3 + std::cos(b)) * std::sin(a), std::sin(b)});
  }
  for (const auto& f : export_polygons(in.rs, PolygonExport{}))
    in.soup.faces.emplace_back(f.begin(), f.end());
  in.soup.positions = in.positions;
  return in;
}

constexpr Index kFaces = 1000000;

void counters(benchmark::State& state, const Input& in, double out_darts, double seconds) {
  state.counters["faces"] = static_cast<double>(count_faces(in.rs));
  state.counters["out_darts"] = out_darts;
  state.counters["ns_per_out_dart"] = seconds * 1e9 / out_darts;
}

template <class P>
void ours(benchmark::State& state, SchemeKind kind) {
  const Input& in = input(scheme_spec(kind).triangles_only, kFaces);
  double out = 0, seconds = 0;
  for (auto _ : state) {
    Mesh<P> m(in.rs);
    Positions pos = in.positions;
    const auto start = std::chrono::steady_clock::now();
    apply_scheme(m, kind, &pos);
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    state.SetIterationTime(s);
    out = static_cast<double>(m.rotations().dart_count());
    seconds = s;
    benchmark::DoNotOptimize(m);
  }
  counters(state, in, out, seconds);
}

void peer(benchmark::State& state, const std::string& library, const std::string& method,
          bool triangles) {
  const Input& in = input(triangles, kFaces);
  auto adapter = library == "cgal" ? cgal::make_adapter() : openmesh::make_adapter();
  double out = 0, seconds = 0;
  for (auto _ : state) {
    const diff::SoupBuild b = adapter->subdivide(method, in.soup, 1);
    state.SetIterationTime(b.seconds);
    out = static_cast<double>(b.mesh.origin.size());
    seconds = b.seconds;
  }
  counters(state, in, out, seconds);
}

void register_all() {
  struct Row {
    const char* scheme;
    SchemeKind kind;
    const char* cgal;      // empty: no CGAL method (doo_sabin_2: compare with doo_sabin's)
    const char* openmesh;  // empty: OpenMesh has no such subdivider
  };
  const Row rows[] = {
      {"catmull_clark", SchemeKind::catmull_clark,
       "CGAL::Subdivision_method_3::CatmullClark_subdivision",
       "OpenMesh::Subdivider::Uniform::CatmullClarkT<PolyMesh>"},
      {"doo_sabin", SchemeKind::doo_sabin, "CGAL::Subdivision_method_3::DooSabin_subdivision", ""},
      {"doo_sabin_2", SchemeKind::doo_sabin_2, "", ""},
      {"loop", SchemeKind::loop, "CGAL::Subdivision_method_3::Loop_subdivision",
       "OpenMesh::Subdivider::Uniform::LoopT<TriMesh>"},
  };
  auto timed = [](benchmark::internal::Benchmark* b) {
    b->UseManualTime()->Iterations(3)->Repetitions(3)->Unit(benchmark::kMillisecond);
  };
  for (const Row& r : rows) {
    const bool tri = scheme_spec(r.kind).triangles_only;
    const std::string base = std::string("scheme/") + r.scheme + "/";
    timed(benchmark::RegisterBenchmark(
        (base + "implicit").c_str(),
        [k = r.kind](benchmark::State& s) { ours<ImplicitFaces>(s, k); }));
    timed(benchmark::RegisterBenchmark(
        (base + "balanced").c_str(),
        [k = r.kind](benchmark::State& s) { ours<BalancedFaces>(s, k); }));
    timed(benchmark::RegisterBenchmark(
        (base + "hybrid").c_str(), [k = r.kind](benchmark::State& s) { ours<HybridFaces>(s, k); }));
    for (const auto& [library, method] :
         {std::pair{"cgal", r.cgal}, std::pair{"openmesh", r.openmesh}})
      if (*method)
        timed(benchmark::RegisterBenchmark((base + library).c_str(),
                                           [lib = std::string(library), m = std::string(method),
                                            tri](benchmark::State& s) { peer(s, lib, m, tri); }));
  }
}

}  // namespace
}  // namespace topofuzz::bench

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  topofuzz::bench::register_all();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
