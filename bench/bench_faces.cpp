// Operator cost against face size, every topofuzz face policy against CGAL Surface_mesh and
// OpenMesh PolyMesh in the same run (Theorems 6.2.1 and 6.3.1 measured):
//   split_merge/<structure>/<s>   insert a chord between two corners of an s-gon, delete it
//   handle/<structure>/<s>        insert an edge between corners of two s-gon faces, delete it
//   small_faces/<tri|quad>/<structure>/<F>  random delete + re-insert of edges on a closed
//                                 triangle or quad torus of F faces
//   validate/<checker>/<F>        one validity check of a quad torus of F faces (darts/s)
// Per operator time is real_time / 2 for the first three (two operators per iteration).
// Deterministic counters: `visits` = darts plus tree nodes a topofuzz policy stepped over per
// operator (ctest's complexity gate fits those, never time).
//   topofuzz_bench_faces [--quick] [Google Benchmark flags]
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "cgal_adapter.hpp"
#include "fixtures.hpp"
#include "openmesh_adapter.hpp"
#include "topofuzz/oracles/exports.hpp"
#include "topofuzz/oracles/validity.hpp"

namespace {

using namespace topofuzz;

bool g_quick = false;

/// The peers, through the adapter API (so CGAL stays in adapters/cgal's one translation
/// unit). Add a library here to benchmark it on the same workloads.
const std::vector<std::pair<std::string, diff::AdapterFactory>>& peers() {
  static const std::vector<std::pair<std::string, diff::AdapterFactory>> p = {
      {"cgal", [] { return cgal::make_adapter(false, /*collect_at_random=*/false); }},
      {"openmesh", [] { return openmesh::make_adapter(); }},
  };
  return p;
}

void per_op(benchmark::State& state, double visits, Index s) {
  const double ops = 2.0 * static_cast<double>(state.iterations());
  state.counters["visits"] = visits / ops;
  state.counters["s"] = s;
  state.SetItemsProcessed(static_cast<std::int64_t>(ops));
}

// ---- workloads 1 and 2 on topofuzz policies and on peers --------------------------------

template <class P>
void pair_on_policy(benchmark::State& state, bool handle) {
  const Index s = static_cast<Index>(state.range(0));
  Mesh<P> m{bench::two_sided_polygon(s)};
  const auto [c1, c2] =
      handle ? bench::handle_corners(m.rotations()) : bench::chord_corners(m.rotations());
  // A first pair outside the timing: the bulk-built arrays are full, and their one
  // reallocation (ids are never reused, so every insert appends two darts) is not an operator cost.
  m.delete_edge(m.insert_edge(c1, c2).edge);
  // Steady state: the mesh compacts whenever half its edge ids are dead, inside the timing (an
  // amortised O(1) per operator, the cost a long-lived mesh pays); the working set stays at
  // twice the live edges however many iterations the run takes (issue 17). The corners name
  // darts of the polygon, whose ids compaction keeps (every id below theirs is live).
  const std::size_t live = m.rotations().edge_count();
  m.reset_cost_counters_if_any();
  for (auto _ : state) {
    const InsertResult r = m.insert_edge(c1, c2);
    benchmark::DoNotOptimize(r);
    m.delete_edge(r.edge);
    if (m.rotations().edge_id_bound() >= 2 * live) (void)m.compact();
  }
  per_op(state, bench::visits_of(m), s);
}

void pair_on_peer(benchmark::State& state, const diff::AdapterFactory& make, bool handle) {
  const Index s = static_cast<Index>(state.range(0));
  const RotationSystem rs = bench::two_sided_polygon(s);
  auto a = make();
  a->load(rs);
  const auto [c1, c2] = handle ? bench::handle_corners(rs) : bench::chord_corners(rs);
  // One id for every new edge: the adapter's id map stays put, as the library's storage does
  // (Surface_mesh recycles what it removes; OpenMesh only marks it, see bench/README.md).
  const EdgeId e{rs.edge_id_bound()};
  a->insert_edge(e, c1, c2);  // a first pair outside the timing (see pair_on_policy)
  a->delete_edge(e);
  std::size_t pairs = 0;
  for (auto _ : state) {
    a->insert_edge(e, c1, c2);
    a->delete_edge(e);
    // as many dead edges as live ones: the library's reclamation, inside the timing (as the
    // topofuzz meshes compact)
    if (++pairs == rs.edge_count()) {
      a->collect_garbage();
      pairs = 0;
    }
  }
  per_op(state, 0, s);
}

// ---- workload 3: small faces --------------------------------------------------------------

Index side_for(Index faces, bool triangles) {
  return static_cast<Index>(
      std::lround(std::sqrt(static_cast<double>(faces) / (triangles ? 2.0 : 1.0))));
}

constexpr std::size_t kPairs = 20000;

/// The torus of a workload-3 benchmark, built once per size (repetitions reuse it).
const RotationSystem& cached_torus(Index faces, bool triangles) {
  static std::map<std::pair<Index, bool>, RotationSystem> cache;
  auto it = cache.find({faces, triangles});
  if (it == cache.end())
    it = cache
             .emplace(std::make_pair(faces, triangles),
                      bench::torus(side_for(faces, triangles), triangles))
             .first;
  return it->second;
}

const Script& small_faces_script(const RotationSystem& rs, Index key) {
  static std::map<Index, Script> cache;
  auto it = cache.find(key);
  if (it == cache.end())
    it = cache.emplace(key, bench::delete_reinsert_script(rs, kPairs, 7)).first;
  return it->second;
}

template <class P>
void small_faces_on_policy(benchmark::State& state, bool triangles) {
  const RotationSystem& rs = cached_torus(static_cast<Index>(state.range(0)), triangles);
  const Script& script = small_faces_script(rs, static_cast<Index>(state.range(0)) * 2 + triangles);
  Mesh<P> m{RotationSystem(rs)};
  // Steady state, as in pair_on_policy: the mesh compacts whenever half its edge ids are
  // dead. The script names edges by the ids of a mesh that never compacts; `now` maps them to
  // the mesh's (one array read per id, as the peers' adapters read their id maps).
  std::vector<Index> now(rs.edge_id_bound() + script.size(), kNoIndex);
  for (Index e = 0; e < rs.edge_id_bound(); ++e) now[e] = e;
  Index next = rs.edge_id_bound();
  const auto dart = [&](Dart d) {
    const EdgeId e{now[d.edge().value]};
    return d.is_plus() ? Dart::plus(e) : Dart::minus(e);
  };
  const auto corner = [&](Corner c) { return c.is_vertex() ? c : Corner::after(dart(c.dart())); };
  const std::size_t live = rs.edge_count();
  const auto pair = [&](std::size_t i) {
    m.delete_edge(EdgeId{now[script[i].edge.value]});
    now[next++] = m.insert_edge(corner(script[i + 1].c1), corner(script[i + 1].c2)).edge.value;
    if (m.rotations().edge_id_bound() >= 2 * live) {
      const Renaming r = m.compact();
      for (Index& e : now)
        if (e != kNoIndex) e = r.edge[e];
    }
  };
  pair(0);  // a first pair outside the timing (see pair_on_policy)
  m.reset_cost_counters_if_any();
  std::size_t i = 2;
  for (auto _ : state) {
    pair(i);
    i += 2;
  }
  per_op(state, bench::visits_of(m), 4);
}

void small_faces_on_peer(benchmark::State& state, const diff::AdapterFactory& make,
                         bool triangles) {
  const RotationSystem& rs = cached_torus(static_cast<Index>(state.range(0)), triangles);
  const Script& script = small_faces_script(rs, static_cast<Index>(state.range(0)) * 2 + triangles);
  auto a = make();
  a->load(rs);
  Index next = rs.edge_id_bound();
  a->delete_edge(script[0].edge);  // a first pair outside the timing (see pair_on_policy)
  a->insert_edge(EdgeId{next++}, script[1].c1, script[1].c2);
  std::size_t i = 2, pairs = 0;
  for (auto _ : state) {
    a->delete_edge(script[i].edge);
    a->insert_edge(EdgeId{next++}, script[i + 1].c1, script[i + 1].c2);
    i += 2;
    if (++pairs == rs.edge_count()) {  // the library's reclamation (see pair_on_peer)
      a->collect_garbage();
      pairs = 0;
    }
  }
  per_op(state, 0, 4);
}

// ---- workload 4: validators ---------------------------------------------------------------

void report_darts(benchmark::State& state, const RotationSystem& rs) {
  state.counters["darts"] = static_cast<double>(rs.dart_count());
  state.counters["darts_per_s"] = benchmark::Counter(static_cast<double>(rs.dart_count()),
                                                     benchmark::Counter::kIsIterationInvariantRate);
}

void validate_half_edge_bench(benchmark::State& state) {
  const RotationSystem rs =
      bench::torus(side_for(static_cast<Index>(state.range(0)), false), false);
  const HalfEdgeStructure he = to_half_edge(rs);
  for (auto _ : state) {
    const Verdict v = validate_half_edge(he);
    if (v) state.SkipWithError(v->to_string().c_str());
  }
  report_darts(state, rs);
}

void validate_rotation_system_bench(benchmark::State& state) {
  const RotationSystem rs =
      bench::torus(side_for(static_cast<Index>(state.range(0)), false), false);
  for (auto _ : state) {
    const Verdict v = check_rotation_system(rs);
    if (v) state.SkipWithError(v->to_string().c_str());
  }
  report_darts(state, rs);
}

void validate_peer_bench(benchmark::State& state, const diff::AdapterFactory& make,
                         const std::string& check) {
  const RotationSystem rs =
      bench::torus(side_for(static_cast<Index>(state.range(0)), false), false);
  auto a = make();
  a->load(rs);
  for (auto _ : state) {
    const auto v = a->verdict(check);
    if (!v || !v->valid) state.SkipWithError((check + " said invalid").c_str());
  }
  report_darts(state, rs);
}

// ---- registration -----------------------------------------------------------------------

template <class P>
void register_policy(const std::string& name, Index max_s, const std::vector<Index>& face_counts,
                     double min_time) {
  for (const bool handle : {false, true})
    benchmark::RegisterBenchmark(((handle ? "handle/" : "split_merge/") + name).c_str(),
                                 [handle](benchmark::State& st) { pair_on_policy<P>(st, handle); })
        ->RangeMultiplier(2)
        ->Range(4, max_s)
        ->MinTime(min_time);
  for (const bool tri : {true, false}) {
    auto* b = benchmark::RegisterBenchmark(
        ("small_faces/" + std::string(tri ? "tri/" : "quad/") + name).c_str(),
        [tri](benchmark::State& st) { small_faces_on_policy<P>(st, tri); });
    for (Index f : face_counts) b->Arg(f);
    b->Iterations(kPairs / 2);
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0)
      g_quick = true;
    else
      args.push_back(argv[i]);
  }
  const Index max_s = g_quick ? (1u << 12) : (1u << 20);
  const std::vector<Index> faces =
      g_quick ? std::vector<Index>{1000, 10000} : std::vector<Index>{1000, 10000, 100000, 1000000};
  const double min_time = g_quick ? 0.01 : 0.05;
  register_policy<ImplicitFaces>("implicit", max_s, faces, min_time);
  register_policy<LinearFaces>("linear", max_s, faces, min_time);
  register_policy<BalancedFaces>("balanced", max_s, faces, min_time);
  register_policy<HybridFaces>("hybrid", max_s, faces, min_time);
  for (const auto& [name, make] : peers()) {
    for (const bool handle : {false, true})
      benchmark::RegisterBenchmark(
          ((handle ? "handle/" : "split_merge/") + name).c_str(),
          [make = make, handle](benchmark::State& st) { pair_on_peer(st, make, handle); })
          ->RangeMultiplier(2)
          ->Range(4, max_s)
          ->MinTime(min_time);
    for (const bool tri : {true, false}) {
      auto* b = benchmark::RegisterBenchmark(
          ("small_faces/" + std::string(tri ? "tri/" : "quad/") + name).c_str(),
          [make = make, tri](benchmark::State& st) { small_faces_on_peer(st, make, tri); });
      for (Index f : faces) b->Arg(f);
      b->Iterations(kPairs / 2);
    }
  }
  auto* v1 = benchmark::RegisterBenchmark("validate/topofuzz_half_edge", validate_half_edge_bench);
  auto* v2 = benchmark::RegisterBenchmark("validate/topofuzz_rotation_system",
                                          validate_rotation_system_bench);
  auto* v3 =
      benchmark::RegisterBenchmark("validate/cgal_is_valid_polygon_mesh", [](benchmark::State& st) {
        validate_peer_bench(st, peers()[0].second, "CGAL::is_valid_polygon_mesh");
      });
  auto* v4 =
      benchmark::RegisterBenchmark("validate/openmesh_MeshChecker", [](benchmark::State& st) {
        validate_peer_bench(st, peers()[1].second, "OpenMesh::MeshCheckerT::check");
      });
  for (auto* b : {v1, v2, v3, v4}) {
    for (Index f : faces) b->Arg(f);
    b->MinTime(min_time)->Unit(benchmark::kMillisecond);
  }
  // A rejected operator (DELETEVERTEX of a vertex with darts, a corner v<i> on a vertex with
  // darts): the throwing API builds an exception and its message, try_ returns the code.
  const auto line = [] {
    LinearMesh m;
    m.create_vertex();
    m.create_vertex();
    m.insert_edge(Corner::at_vertex(VertexId{0}), Corner::at_vertex(VertexId{1}));
    return m;
  };
  auto* r1 = benchmark::RegisterBenchmark("reject/throwing", [line](benchmark::State& st) {
    LinearMesh m = line();
    for (auto _ : st) {
      try {
        m.delete_vertex(VertexId{0});
      } catch (const TopologyError& e) {
        benchmark::DoNotOptimize(e.code());
      }
      try {
        m.insert_edge(Corner::at_vertex(VertexId{1}), Corner::at_vertex(VertexId{0}));
      } catch (const TopologyError& e) {
        benchmark::DoNotOptimize(e.code());
      }
    }
    st.counters["rejections"] =
        benchmark::Counter(2, benchmark::Counter::kIsIterationInvariantRate);
  });
  auto* r2 = benchmark::RegisterBenchmark("reject/try", [line](benchmark::State& st) {
    LinearMesh m = line();
    for (auto _ : st) {
      benchmark::DoNotOptimize(m.try_delete_vertex(VertexId{0}));
      benchmark::DoNotOptimize(
          m.try_insert_edge(Corner::at_vertex(VertexId{1}), Corner::at_vertex(VertexId{0})));
    }
    st.counters["rejections"] =
        benchmark::Counter(2, benchmark::Counter::kIsIterationInvariantRate);
  });
  for (auto* b : {r1, r2}) b->MinTime(min_time)->Unit(benchmark::kNanosecond);
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
