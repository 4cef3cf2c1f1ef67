#include "topofuzz/fuzz/exhaust.hpp"

#include <chrono>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>

#include "topofuzz/fuzz/shares.hpp"
#include "topofuzz/oracles/canonical.hpp"
#include "topofuzz/oracles/checked_mesh.hpp"
#include "topofuzz/oracles/map_counts.hpp"

namespace topofuzz::exhaust {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

/// Every corner of `rs`: the corner after each live dart, and each point-sphere's one corner.
std::vector<Corner> corners_of(const RotationSystem& rs) {
  std::vector<Corner> out;
  for (Index d = 0; d < rs.dart_id_bound(); ++d)
    if (rs.has_dart(Dart{d})) out.push_back(Corner::after(Dart{d}));
  for (Index v = 0; v < rs.vertex_id_bound(); ++v)
    if (rs.is_isolated(VertexId{v})) out.push_back(Corner::at_vertex(VertexId{v}));
  return out;
}

Map describe(const ImplicitMesh& m, Script build, std::uint64_t automorphisms) {
  Map map;
  map.build = std::move(build);
  map.edges = static_cast<int>(m.edge_count());
  map.vertices = static_cast<int>(m.vertex_count());
  map.faces = static_cast<int>(m.face_count());
  map.genus = (2 - (map.vertices - map.edges + map.faces)) / 2;
  map.automorphisms = automorphisms;
  return map;
}

}  // namespace

std::string expected_cost(int n) {
  // Measured on a 2-core machine with --jobs 2 (docs/exhaust.md): instances and seconds grow
  // about 14 times per edge; 7 and 8 are extrapolated, and so is the memory (the maps of the
  // last level and their codes: about 1 KB each).
  static const char* const kCost[] = {"",
                                      "under a second",
                                      "under a second",
                                      "under a second",
                                      "under a second",
                                      "about 4 seconds",
                                      "about 1 minute",
                                      "about 15 minutes and 200 MB",
                                      "about 3.5 hours and 2 GB",
                                      "about 2 days and 30 GB"};
  return n >= 1 && n <= kMaxEdges + 1 ? kCost[n] : "far more than any machine has";
}

Enumeration enumerate_maps(int max_edges) {
  if (max_edges < 1 || max_edges > kMaxEdges)
    throw std::invalid_argument("max_edges must be 1 … " + std::to_string(kMaxEdges));
  const auto start = Clock::now();
  Enumeration e;
  e.max_edges = max_edges;
  e.by_edges.resize(static_cast<std::size_t>(max_edges) + 1);
  // Level 0 is the point-sphere, the one map without edges (not listed: maps have edges).
  std::vector<Map> level{Map{{Op::create_vertex()}, 0, 1, 1, 0, 1}};
  for (int n = 0; n < max_edges; ++n) {
    std::map<std::vector<std::uint32_t>, std::size_t> seen;
    std::vector<Map>& grown = e.by_edges[static_cast<std::size_t>(n) + 1];
    auto consider = [&](const ImplicitMesh& m, Script build) {
      ++e.candidates;
      ComponentForm form = canonical_component(m.rotations(), Dart::plus(EdgeId{0}));
      const auto [it, fresh] = seen.emplace(std::move(form.code), grown.size());
      if (fresh) grown.push_back(describe(m, std::move(build), form.automorphisms));
    };
    for (const Map& parent : level) {
      ImplicitMesh base;
      apply_script(base, parent.build);
      const std::vector<Corner> corners = corners_of(base.rotations());
      for (std::size_t i = 0; i < corners.size(); ++i) {
        for (std::size_t j = i; j < corners.size(); ++j) {
          ImplicitMesh m = base;
          const Op op = Op::insert_edge(corners[i], corners[j]);
          apply_op(m, op);
          Script build = parent.build;
          build.push_back(op);
          consider(m, std::move(build));
        }
        ImplicitMesh m = base;
        const VertexId v = m.create_vertex();
        const Op op = Op::insert_edge(corners[i], Corner::at_vertex(v));
        apply_op(m, op);
        Script build = parent.build;
        build.push_back(Op::create_vertex());
        build.push_back(op);
        consider(m, std::move(build));
      }
    }
    level = grown;
  }
  e.seconds = since(start);
  return e;
}

std::vector<CountRow> count_rows(const Enumeration& e) {
  std::map<std::tuple<int, int, int>, CountRow> rows;
  for (int n = 1; n <= e.max_edges; ++n) {
    // Every (f, g) the literature counts for n edges: f + v = n + 2 - 2g, f, v >= 1.
    for (int g = 0; 2 * g <= n; ++g)
      for (int f = 1; f <= n + 1 - 2 * g; ++f)
        if (const std::uint64_t x = rooted_maps(n, f, g))
          rows[{n, f, g}] = CountRow{n, f, g, 0, 0, x};
    for (const Map& m : e.by_edges[static_cast<std::size_t>(n)]) {
      CountRow& r = rows[{m.edges, m.faces, m.genus}];
      r.edges = m.edges;
      r.faces = m.faces;
      r.genus = m.genus;
      ++r.unrooted;
      r.rooted += m.rooted();
    }
  }
  std::vector<CountRow> out;
  for (auto& [k, r] : rows) out.push_back(r);
  return out;
}

Instances& Instances::operator+=(const Instances& o) {
  create_vertex += o.create_vertex;
  delete_vertex += o.delete_vertex;
  insert_edge += o.insert_edge;
  delete_edge += o.delete_edge;
  rejected += o.rejected;
  return *this;
}

std::vector<const Map*> all_maps(const Enumeration& e) {
  std::vector<const Map*> out;
  for (const auto& level : e.by_edges)
    for (const Map& m : level) out.push_back(&m);
  return out;
}

Script shifted(const Script& script, Index vertices, Index edges) {
  auto corner = [&](Corner c) {
    if (c.is_vertex()) return Corner::at_vertex(VertexId{c.vertex().value + vertices});
    return Corner::after(Dart{c.dart().value + 2 * edges});
  };
  Script out;
  for (Op op : script) {
    op.vertex = op.vertex.valid() ? VertexId{op.vertex.value + vertices} : op.vertex;
    op.edge = op.edge.valid() ? EdgeId{op.edge.value + edges} : op.edge;
    if (op.kind == OpKind::insert_edge) {
      op.c1 = corner(op.c1);
      op.c2 = corner(op.c2);
    }
    out.push_back(op);
  }
  return out;
}

namespace {

/// The instances on map `i` of `maps`, as (state script, operator, expected to be rejected):
/// the generator shared by the reference check and the differential.
struct Instance {
  const Script* state;  ///< the state it applies to (one of the map's state scripts)
  Op op;
  bool rejected = false;
};

struct MapStates {
  Script alone;               ///< the map's build
  Script with_sphere;         ///< the build and a CREATEVERTEX
  std::vector<Script> joins;  ///< the build, then another map's build shifted beside it
};

/// Calls `f(instance)` for every instance on map `i`; states are built from `maps`.
template <class F>
void for_each_instance(const std::vector<const Map*>& maps, std::size_t i, int max_edges,
                       const CheckOptions& o, MapStates& states, F&& f) {
  const Map& m = *maps[i];
  states.alone = m.build;
  ImplicitMesh base;
  apply_script(base, m.build);
  const RotationSystem& rs = base.rotations();
  const std::vector<Corner> corners = corners_of(rs);
  const auto vertex_bound = rs.vertex_id_bound();
  const auto edge_bound = rs.edge_id_bound();
  // On the map alone: every ordered pair of corners, every edge, a new vertex; rejected:
  // DELETEVERTEX of a vertex with darts, a corner v<i> on a vertex with darts, a dead edge.
  for (Corner a : corners)
    for (Corner b : corners) f(Instance{&states.alone, Op::insert_edge(a, b), false});
  for (Index k = 0; k < edge_bound; ++k)
    f(Instance{&states.alone, Op::delete_edge(EdgeId{k}), false});
  f(Instance{&states.alone, Op::create_vertex(), false});
  for (Index v = 0; v < vertex_bound; ++v) {
    f(Instance{&states.alone, Op::delete_vertex(VertexId{v}), true});
    f(Instance{&states.alone, Op::insert_edge(Corner::at_vertex(VertexId{v}), corners.front()),
               true});
  }
  f(Instance{&states.alone, Op::delete_edge(EdgeId{edge_bound}), true});
  f(Instance{&states.alone, Op::delete_vertex(VertexId{vertex_bound}), true});
  if (o.point_spheres) {
    // Beside a point-sphere p: edges between p and every corner (both orders), a self-loop
    // on p, and DELETEVERTEX p.
    states.with_sphere = m.build;
    states.with_sphere.push_back(Op::create_vertex());
    const Corner p = Corner::at_vertex(VertexId{vertex_bound});
    for (Corner a : corners) {
      f(Instance{&states.with_sphere, Op::insert_edge(a, p), false});
      f(Instance{&states.with_sphere, Op::insert_edge(p, a), false});
    }
    f(Instance{&states.with_sphere, Op::insert_edge(p, p), false});
    f(Instance{&states.with_sphere, Op::delete_vertex(VertexId{vertex_bound}), false});
  }
  if (o.joins) {
    // Beside every map j >= i with at most max_edges edges in all: every corner pair across.
    states.joins.clear();
    std::vector<std::size_t> partners;
    for (std::size_t j = i; j < maps.size(); ++j)
      if (m.edges + maps[j]->edges <= max_edges) partners.push_back(j);
    states.joins.reserve(partners.size());
    for (std::size_t j : partners) {
      Script s = m.build;
      const Script other = shifted(maps[j]->build, vertex_bound, edge_bound);
      s.insert(s.end(), other.begin(), other.end());
      states.joins.push_back(std::move(s));
      ImplicitMesh other_mesh;
      apply_script(other_mesh, maps[j]->build);
      for (Corner b : corners_of(other_mesh.rotations())) {
        const Corner bs = b.is_vertex() ? b : Corner::after(Dart{b.dart().value + 2 * edge_bound});
        for (Corner a : corners) {
          f(Instance{&states.joins.back(), Op::insert_edge(a, bs), false});
          f(Instance{&states.joins.back(), Op::insert_edge(bs, a), false});
        }
      }
    }
  }
}

void count(Instances& t, const Op& op, bool rejected) {
  if (rejected) {
    ++t.rejected;
    return;
  }
  switch (op.kind) {
    case OpKind::create_vertex: ++t.create_vertex; break;
    case OpKind::delete_vertex: ++t.delete_vertex; break;
    case OpKind::insert_edge: ++t.insert_edge; break;
    case OpKind::delete_edge: ++t.delete_edge; break;
  }
}

/// The policy's CheckedMesh after `script`, each statement checked; throws OracleFailure.
template <class P>
CheckedMesh<P> built(const Script& script) {
  CheckedMesh<P> m;
  apply_script(m, script);
  return m;
}

template <class P>
void check_map(const std::vector<const Map*>& maps, std::size_t i, int max_edges,
               const CheckOptions& o, const std::string& policy, CheckResult& r, bool tally) {
  auto fail = [&](Script s, const std::string& msg) {
    if (r.failures.size() < o.max_failures)
      r.failures.push_back(Failure{policy, std::move(s), msg});
  };
  MapStates states;
  const Script* current = nullptr;
  std::optional<CheckedMesh<P>> state;
  bool broken = false;
  for_each_instance(maps, i, max_edges, o, states, [&](const Instance& in) {
    if (tally) count(r.instances, in.op, in.rejected);
    if (current != in.state) {
      current = in.state;
      broken = false;
      try {
        state.emplace(built<P>(*in.state));
      } catch (const std::exception& ex) {
        broken = true;
        fail(*in.state, ex.what());
      }
    }
    if (broken) return;
    CheckedMesh<P> m = *state;
    Script s = *in.state;
    s.push_back(in.op);
    try {
      apply_op(m, in.op);
      if (in.rejected) fail(s, "an invalid instance was accepted");
    } catch (const TopologyError&) {
      if (!in.rejected) fail(s, "a valid instance was rejected");
    } catch (const std::exception& ex) {
      fail(s, ex.what());
    }
  });
  if (!o.dismantle) return;
  // Dismantle: every edge deleted, newest first, then every vertex.
  try {
    CheckedMesh<P> m = built<P>(maps[i]->build);
    Script s = maps[i]->build;
    for (Index k = static_cast<Index>(maps[i]->edges); k-- > 0;) {
      s.push_back(Op::delete_edge(EdgeId{k}));
      if (tally) ++r.instances.delete_edge;
      m.delete_edge(EdgeId{k});
    }
    for (Index v = 0; v < static_cast<Index>(maps[i]->vertices); ++v) {
      s.push_back(Op::delete_vertex(VertexId{v}));
      if (tally) ++r.instances.delete_vertex;
      m.delete_vertex(VertexId{v});
    }
    if (m.mesh().vertex_count() != 0 || m.mesh().edge_count() != 0)
      fail(s, "dismantling did not end at the empty mesh");
  } catch (const std::exception& ex) {
    fail(maps[i]->build, std::string("while dismantling: ") + ex.what());
  }
}

void check_one(const std::vector<const Map*>& maps, std::size_t i, int max_edges,
               const CheckOptions& o, CheckResult& r) {
  bool first = true;
  for (const std::string& p : o.policies) {
    if (p == "implicit")
      check_map<ImplicitFaces>(maps, i, max_edges, o, p, r, first);
    else if (p == "linear")
      check_map<LinearFaces>(maps, i, max_edges, o, p, r, first);
    else if (p == "balanced")
      check_map<BalancedFaces>(maps, i, max_edges, o, p, r, first);
    else if (p == "hybrid")
      check_map<HybridFaces>(maps, i, max_edges, o, p, r, first);
    else
      throw std::invalid_argument("unknown face policy '" + p + "'");
    first = false;
  }
}

// ---- the pipe between a worker and the parent: one line per record -------------------------

std::string encode(const Script& s) {
  std::string out;
  for (const Op& op : s) {
    out += std::to_string(static_cast<int>(op.kind)) + ' ' + std::to_string(op.vertex.value) + ' ' +
           (op.c1.is_vertex() ? "v" : "d") +
           std::to_string(op.c1.is_vertex() ? op.c1.vertex().value : op.c1.dart().value) + ' ' +
           (op.c2.is_vertex() ? "v" : "d") +
           std::to_string(op.c2.is_vertex() ? op.c2.vertex().value : op.c2.dart().value) + ' ' +
           std::to_string(op.edge.value) + ';';
  }
  return out;
}

Script decode(const std::string& text) {
  Script s;
  std::istringstream in(text);
  std::string item;
  auto corner = [](const std::string& w) {
    const Index x = static_cast<Index>(std::stoul(w.substr(1)));
    return w[0] == 'v' ? Corner::at_vertex(VertexId{x}) : Corner::after(Dart{x});
  };
  while (std::getline(in, item, ';')) {
    std::istringstream f(item);
    int kind = 0;
    unsigned long v = 0, e = 0;
    std::string c1, c2;
    f >> kind >> v >> c1 >> c2 >> e;
    Op op;
    op.kind = static_cast<OpKind>(kind);
    op.vertex = VertexId{static_cast<Index>(v)};
    op.c1 = corner(c1);
    op.c2 = corner(c2);
    op.edge = EdgeId{static_cast<Index>(e)};
    s.push_back(op);
  }
  return s;
}

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n') c = ' ';
  return s;
}

}  // namespace

CheckResult check_all(const Enumeration& e, const CheckOptions& o,
                      const std::function<void(std::size_t, std::size_t)>& progress) {
  const auto start = Clock::now();
  const std::vector<const Map*> maps = all_maps(e);
  CheckResult r;
  const unsigned jobs = std::max(1u, o.jobs);
  if (jobs == 1) {
    for (std::size_t i = 0; i < maps.size(); ++i) {
      check_one(maps, i, e.max_edges, o, r);
      if (progress) progress(i + 1, maps.size());
    }
    r.seconds = since(start);
    return r;
  }
  // Forked shares, map i to share i mod jobs; each writes "P" per map done, "F policy\tmsg\t
  // script" per failure and a last "I" line with its instance counts.
  std::vector<bool> finished(jobs, false);
  std::size_t done = 0;
  const std::vector<int> status = shares::run_shares(
      jobs,
      [&](unsigned w, int fd) {
        CheckResult mine;
        for (std::size_t i = w; i < maps.size(); i += jobs) {
          check_one(maps, i, e.max_edges, o, mine);
          shares::write_line(fd, "P\n");
        }
        for (const Failure& f : mine.failures)
          shares::write_line(fd,
                     "F " + f.policy + '\t' + one_line(f.message) + '\t' + encode(f.script) + '\n');
        const Instances& t = mine.instances;
        shares::write_line(fd, "I " + std::to_string(t.create_vertex) + ' ' +
                           std::to_string(t.delete_vertex) + ' ' + std::to_string(t.insert_edge) +
                           ' ' + std::to_string(t.delete_edge) + ' ' + std::to_string(t.rejected) +
                           '\n');
      },
      [&](unsigned w, const std::string& line) {
        if (line == "P") {
          ++done;
          if (progress) progress(done, maps.size());
        } else if (line.rfind("F ", 0) == 0) {
          const auto t1 = line.find('\t'), t2 = line.find('\t', t1 + 1);
          if (r.failures.size() < o.max_failures)
            r.failures.push_back(Failure{line.substr(2, t1 - 2), decode(line.substr(t2 + 1)),
                                         line.substr(t1 + 1, t2 - t1 - 1)});
        } else if (line.rfind("I ", 0) == 0) {
          Instances t;
          std::istringstream in(line.substr(2));
          in >> t.create_vertex >> t.delete_vertex >> t.insert_edge >> t.delete_edge >> t.rejected;
          r.instances += t;
          finished[w] = true;
        }
      });
  for (unsigned w = 0; w < jobs; ++w)
    if (!finished[w] || status[w] != 0)
      r.failures.push_back(Failure{"",
                                   {},
                                   "worker " + std::to_string(w) + " died (status " +
                                       std::to_string(status[w]) + ") before it finished"});
  r.seconds = since(start);
  return r;
}

std::vector<Case> valid_cases(const Enumeration& e, const CheckOptions& o) {
  const std::vector<const Map*> maps = all_maps(e);
  std::vector<Case> out;
  for (std::size_t i = 0; i < maps.size(); ++i) {
    MapStates states;
    for_each_instance(maps, i, e.max_edges, o, states, [&](const Instance& in) {
      if (in.rejected) return;
      Case c;
      c.script = *in.state;
      c.script.push_back(in.op);
      c.map = i;
      out.push_back(std::move(c));
    });
  }
  return out;
}

}  // namespace topofuzz::exhaust
