// The libraries' own composite operators against the catalog's programs on the topofuzz face
// policies: collapse_edge, split_edge, split_vertex and flip_edge on large faces and at
// high-valence vertices (bench/native_rounds.hpp):
//   split_collapse/<structure>/<s>      split_edge + collapse_edge on the two-sided s-gon
//   split_vertex_join/<structure>/<k>   split_vertex + collapse_edge at a vertex of valence k
//   flip_flip/<structure>/<k>           flip_edge twice at a vertex of valence k
// Time per composite operator is real_time / 2 (a round is two). A policy replays the catalog's
// minimal-operator programs, computed once outside the timing; `visits` = darts plus tree nodes
// it stepped over per composite operator and `minimal_ops` the program length (deterministic;
// tests/test_complexity.cpp gates them). A library calls its own functions
// (Adapter::native_round): CGAL::Euler on Surface_mesh and on Polyhedron_3, Polyhedron_3's own
// operators, OpenMesh's split_edge + collapse on a PolyMesh and flip on a TriMesh.
//   topofuzz_bench_native [--quick] [Google Benchmark flags]
#include <benchmark/benchmark.h>

#include <cstring>
#include <map>
#include <string>
#include <utility>

#include "cgal_adapter.hpp"
#include "lcc_adapter.hpp"
#include "native_rounds.hpp"
#include "openmesh_adapter.hpp"
#include "polyhedron_adapter.hpp"

namespace {

using namespace topofuzz;

/// The libraries, through the adapter API (CGAL stays in its adapters' translation units).
const std::vector<std::pair<std::string, diff::AdapterFactory>>& peers() {
  static const std::vector<std::pair<std::string, diff::AdapterFactory>> p = {
      {"cgal", [] { return cgal::make_adapter(); }},
      {"cgal-polyhedron", [] { return cgal_polyhedron::make_adapter(); }},
      {"cgal-polyhedron-euler", [] { return cgal_polyhedron::make_euler_adapter(); }},
      {"openmesh", [] { return openmesh::make_adapter(); }},
      {"openmesh-tri", [] { return openmesh::make_tri_adapter(); }},
      {"cgal-lcc", [] { return cgal_lcc::make_adapter(); }},
  };
  return p;
}

/// Rounds a policy replays: the benchmark runs exactly this many minus one (the first is
/// applied outside the timing).
std::size_t rounds_for(const std::string& workload) {
  return workload == "split_collapse" ? 2000 : 300;
}

const bench::NativeWorkload& workload_at(const std::string& workload, Index size) {
  static std::map<std::pair<std::string, Index>, bench::NativeWorkload> cache;
  auto it = cache.find({workload, size});
  if (it == cache.end())
    it = cache
             .emplace(std::make_pair(workload, size),
                      bench::native_workload(workload, size, rounds_for(workload)))
             .first;
  return it->second;
}

void per_composite(benchmark::State& state, double visits, double minimal_ops) {
  const double composites = 2.0 * static_cast<double>(state.iterations());
  state.counters["visits"] = visits / composites;
  state.counters["minimal_ops"] = minimal_ops / composites;
  state.counters["size"] = static_cast<double>(state.range(0));
  state.SetItemsProcessed(static_cast<std::int64_t>(composites));
}

template <class P>
void rounds_on_policy(benchmark::State& state, const std::string& workload) {
  const bench::NativeWorkload& w = workload_at(workload, static_cast<Index>(state.range(0)));
  Mesh<P> m{RotationSystem(w.mesh)};
  for (const Op& o : w.rounds[0]) apply_op(m, o);  // the first round outside the timing
  m.reset_cost_counters_if_any();
  std::size_t i = 1;
  double ops = 0;
  for (auto _ : state) {
    for (const Op& o : w.rounds[i]) apply_op(m, o);
    ops += static_cast<double>(w.rounds[i].size());
    ++i;
  }
  per_composite(state, bench::visits_of(m), ops);
}

void rounds_on_peer(benchmark::State& state, const diff::AdapterFactory& make,
                    const std::string& workload) {
  const bench::NativeWorkload w =
      bench::native_workload(workload, static_cast<Index>(state.range(0)), 1);
  auto a = make();
  a->load(w.mesh);
  const std::function<void()> round = a->native_round(workload, w.a, w.b);
  round();  // the first round outside the timing
  for (auto _ : state) round();
  per_composite(state, 0, 0);
}

/// Whether `make`'s adapter offers `workload` (it loads a small instance to ask).
bool offers(const diff::AdapterFactory& make, const std::string& workload) {
  const bench::NativeWorkload w = bench::native_workload(workload, 8, 1);
  auto a = make();
  a->load(w.mesh);
  return static_cast<bool>(a->native_round(workload, w.a, w.b));
}

template <class P>
void register_policy(const std::string& name, const std::string& workload, Index max_size) {
  benchmark::RegisterBenchmark(
      (workload + "/" + name).c_str(),
      [workload](benchmark::State& st) { rounds_on_policy<P>(st, workload); })
      ->RangeMultiplier(2)
      ->Range(4, max_size)
      ->Iterations(static_cast<benchmark::IterationCount>(rounds_for(workload) - 1));
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0)
      quick = true;
    else
      args.push_back(argv[i]);
  }
  benchmark::AddCustomContext("topofuzz_mode", quick ? "quick" : "full");
  const double min_time = quick ? 0.01 : 0.05;
  for (const std::string workload : bench::kNativeWorkloads) {
    const bool faces = workload == "split_collapse";  // large faces, or high valence
    const Index max_size = faces ? (quick ? 1u << 10 : 1u << 16) : (quick ? 1u << 8 : 1u << 12);
    register_policy<ImplicitFaces>("implicit", workload, max_size);
    register_policy<LinearFaces>("linear", workload, max_size);
    register_policy<BalancedFaces>("balanced", workload, max_size);
    register_policy<HybridFaces>("hybrid", workload, max_size);
    for (const auto& [name, make] : peers())
      if (offers(make, workload))
        benchmark::RegisterBenchmark(
            (workload + "/" + name).c_str(),
            [make = make, workload](benchmark::State& st) { rounds_on_peer(st, make, workload); })
            ->RangeMultiplier(2)
            ->Range(4, max_size)
            ->MinTime(min_time);
  }
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
