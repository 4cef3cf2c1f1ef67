#include "topofuzz/diff/native.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <csignal>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <stdexcept>

#include "internal.hpp"
#include "topofuzz/composite/draw.hpp"
#include "topofuzz/formats/format_error.hpp"
#include "topofuzz/formats/manifold.hpp"
#include "topofuzz/kernel/builders.hpp"
#include "topofuzz/oracles/composite_check.hpp"
#include "worker.hpp"

namespace topofuzz::diff {

void NativeOperatorStats::add(const NativeOperatorStats& o) {
  if (route.empty()) route = o.route;
  applied += o.applied;
  outside_reference += o.outside_reference;
  outside_library += o.outside_library;
  declined += o.declined;
  failures += o.failures;
  outside_applied += o.outside_applied;
  outside_refused += o.outside_refused;
  outside_agreed += o.outside_agreed;
  outside_diverged += o.outside_diverged;
  outside_failed += o.outside_failed;
  for (const auto& [why, n] : o.outside_reasons) outside_reasons[why] += n;
  for (const auto& [call, n] : o.calls) calls[call] += n;
}

namespace {

/// Per dart id: the id of its face (the smallest dart id on it), kNoIndex for dead darts.
std::vector<Index> face_labels(const RotationSystem& rs) {
  std::vector<Index> label(rs.dart_id_bound(), kNoIndex);
  for (Index d = 0; d < rs.dart_id_bound(); ++d) {
    if (!rs.has_dart(Dart{d}) || label[d] != kNoIndex) continue;
    Dart x{d};
    do {
      label[x.value] = d;
      x = rs.phi(x);
    } while (x != Dart{d});
  }
  return label;
}

}  // namespace

std::string polygon_mesh_problem(const RotationSystem& rs, const HoleFlags& holes) {
  std::map<std::pair<Index, Index>, Index> between;
  for (Index e = 0; e < rs.edge_id_bound(); ++e) {
    if (!rs.has_edge(EdgeId{e})) continue;
    const Index a = rs.origin(Dart::plus(EdgeId{e})).value,
                b = rs.origin(Dart::minus(EdgeId{e})).value;
    if (a == b) return fmt::format("a self-loop (edge {})", e);
    const auto [it, fresh] = between.emplace(std::minmax(a, b), e);
    if (!fresh) return fmt::format("parallel edges {} and {}", it->second, e);
  }
  for (Index d = 0; d < rs.dart_id_bound(); ++d)
    if (rs.has_dart(Dart{d}) && face_degree(rs, Dart{d}) < 3)
      return fmt::format("a face of {} sides (through {})", face_degree(rs, Dart{d}),
                         to_string(Dart{d}));
  const std::vector<Index> label = face_labels(rs);
  std::set<std::pair<Index, Index>> face_vertex;
  for (Index d = 0; d < rs.dart_id_bound(); ++d)
    if (rs.has_dart(Dart{d}) && !face_vertex.emplace(label[d], rs.origin(Dart{d}).value).second)
      return fmt::format("a {} that is not a simple polygon: it passes v{} twice (through {})",
                         holes.is_hole(Dart{d}) ? "hole" : "face", rs.origin(Dart{d}).value,
                         to_string(Dart{label[d]}));
  if (!holes.any()) return "";
  for (Index e = 0; e < rs.edge_id_bound(); ++e)
    if (rs.has_edge(EdgeId{e}) && holes.is_hole(Dart::plus(EdgeId{e})) &&
        holes.is_hole(Dart::minus(EdgeId{e})))
      return fmt::format("edge {} with a border on both sides (a dangling edge)", e);
  for (Index v = 0; v < rs.vertex_id_bound(); ++v) {
    if (!rs.has_vertex(VertexId{v}) || rs.is_isolated(VertexId{v})) continue;
    int on_holes = 0;
    rs.for_each_dart_at(VertexId{v}, [&](Dart x) { on_holes += holes.is_hole(x); });
    if (on_holes > 1)
      return fmt::format("v{} on two border loops (a pinched, non-manifold vertex)", v);
  }
  return "";
}

std::size_t face_degree(const RotationSystem& rs, Dart d) {
  std::size_t n = 0;
  Dart x = d;
  do {
    ++n;
    x = rs.phi(x);
  } while (x != d && n <= rs.dart_id_bound());
  return n;
}

std::string triangle_mesh_problem(const RotationSystem& rs, const HoleFlags& holes) {
  for (Index d = 0; d < rs.dart_id_bound(); ++d)
    if (rs.has_dart(Dart{d}) && !holes.is_hole(Dart{d}) && face_degree(rs, Dart{d}) != 3)
      return fmt::format("a face of {} sides (through {})", face_degree(rs, Dart{d}),
                         to_string(Dart{d}));
  return "";
}

std::size_t faces_beyond_star(const RotationSystem& rs, VertexId v) {
  const std::vector<Index> label = face_labels(rs);
  std::set<Index> star, beyond;
  const Dart first = rs.first_dart(v);
  if (!first.valid()) return 0;
  Dart x = first;
  do {
    star.insert(label[x.value]);
    x = rs.next(x);
  } while (x != first);
  for (Index d = 0; d < rs.dart_id_bound(); ++d)
    if (rs.has_dart(Dart{d}) && star.count(label[d]) && !star.count(label[d ^ 1u]))
      beyond.insert(label[d ^ 1u]);
  return beyond.size();
}

namespace {

/// The n × n quadrilaterals (v(i,j), v(i+1,j), v(i+1,j+1), v(i,j+1)) of a grid whose vertex
/// (i, j) is v(i, j), each split into two triangles with `triangulate`.
template <class VertexOf>
std::vector<std::vector<Index>> quads(Index n, bool triangulate, VertexOf v) {
  std::vector<std::vector<Index>> faces;
  for (Index i = 0; i < n; ++i)
    for (Index j = 0; j < n; ++j) {
      const Index a = v(i, j), b = v(i + 1, j), c = v(i + 1, j + 1), d = v(i, j + 1);
      if (triangulate) {
        faces.push_back({a, b, c});
        faces.push_back({a, c, d});
      } else {
        faces.push_back({a, b, c, d});
      }
    }
  return faces;
}

std::vector<std::vector<Index>> quad_torus(Index n, bool triangulate) {
  return quads(n, triangulate, [n](Index i, Index j) { return (i % n) * n + (j % n); });
}

/// An open mesh: the faces, and its border loops as hole polygons (each boundary edge taken
/// the other way round, chained at its vertices; every boundary vertex on one loop).
StartMesh open_mesh(std::string name, Index vertices, std::vector<std::vector<Index>> faces) {
  std::set<std::pair<Index, Index>> directed;
  for (const auto& f : faces)
    for (std::size_t i = 0; i < f.size(); ++i) directed.emplace(f[i], f[(i + 1) % f.size()]);
  std::map<Index, Index> hole_next;  // the border edges reversed: a -> b
  for (const auto& [a, b] : directed)
    if (!directed.count({b, a})) hole_next[b] = a;
  std::vector<std::vector<Index>> holes;
  while (!hole_next.empty()) {
    std::vector<Index> loop;
    Index v = hole_next.begin()->first;
    while (hole_next.count(v)) {
      loop.push_back(v);
      const Index w = hole_next[v];
      hole_next.erase(v);
      v = w;
    }
    holes.push_back(std::move(loop));
  }
  return StartMesh{std::move(name), vertices, std::move(faces), std::move(holes)};
}

std::vector<std::vector<Index>> quad_grid(Index n, bool triangulate) {
  return quads(n, triangulate, [n](Index i, Index j) { return i * (n + 1) + j; });
}

}  // namespace

const std::vector<StartMesh>& native_start_meshes() {
  static const std::vector<StartMesh> meshes = {
      {"tetrahedron", 4, {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}}, {}},
      {"cube",
       8,
       {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}},
       {}},
      {"octahedron",
       6,
       {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}, {5, 2, 1}, {5, 3, 2}, {5, 4, 3}, {5, 1, 4}},
       {}},
      {"triangular prism", 6, {{0, 2, 1}, {3, 4, 5}, {0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}}, {}},
      {"3x3 quadrilateral torus", 9, quad_torus(3, false), {}},
      {"3x3 triangulated torus", 9, quad_torus(3, true), {}},
      // two components: faces far apart, which join_loop glues into one without parallel edges
      {"two tetrahedra (two components)",
       8,
       {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}, {4, 5, 6}, {4, 6, 7}, {4, 7, 5}, {5, 7, 6}},
       {}},
      // open ones: a border loop is a hole of the reference, border half-edges in the library
      open_mesh("two triangles (a disk)", 4, {{0, 1, 2}, {0, 2, 3}}),
      open_mesh("triangulated hexagon (a disk)", 7,
                {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}, {0, 5, 6}, {0, 6, 1}}),
      open_mesh("3x3 quadrilateral grid (a disk)", 16, quad_grid(3, false)),
      open_mesh("2x2 triangulated grid (a disk)", 9, quad_grid(2, true)),
      open_mesh("open cube (one face removed)", 8,
                {{4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}),
      open_mesh("open prism (a tube: two border loops)", 6,
                {{0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}}),
      open_mesh("a cube and an open cube (two components)", 16,
                {{0, 3, 2, 1},
                 {4, 5, 6, 7},
                 {0, 1, 5, 4},
                 {1, 2, 6, 5},
                 {2, 3, 7, 6},
                 {3, 0, 4, 7},
                 {12, 13, 14, 15},
                 {8, 9, 13, 12},
                 {9, 10, 14, 13},
                 {10, 11, 15, 14},
                 {11, 8, 12, 15}}),
  };
  return meshes;
}

Script start_mesh_script(const StartMesh& m) {
  std::vector<std::vector<Index>> polygons = m.faces;
  polygons.insert(polygons.end(), m.holes.begin(), m.holes.end());
  return script_from_rotations(rotations_from_polygons(m.vertices, polygons));
}

/// A dart on each hole of `m` once its start script has run: the one from its first vertex
/// to its second.
std::vector<Dart> start_mesh_holes(const StartMesh& m) {
  if (m.holes.empty()) return {};
  ImplicitMesh scratch;
  apply_script(scratch, start_mesh_script(m));
  const RotationSystem& rs = scratch.rotations();
  std::vector<Dart> out;
  for (const auto& h : m.holes) {
    Dart found;
    for (Index d = 0; d < rs.dart_id_bound() && !found.valid(); ++d)
      if (rs.has_dart(Dart{d}) && rs.origin(Dart{d}).value == h[0] &&
          rs.target(Dart{d}).value == h[1] && rs.phi(Dart{d}) != Dart{d} &&
          rs.origin(rs.phi(Dart{d})).value == h[1] &&
          rs.target(rs.phi(Dart{d})).value == h[2 % h.size()])
        found = Dart{d};
    if (!found.valid()) throw std::logic_error(m.name + ": a border loop has no dart");
    out.push_back(found);
  }
  return out;
}

namespace {

using Rng = std::mt19937_64;

Index pick(Rng& rng, std::size_t n) {
  return static_cast<Index>(std::uniform_int_distribution<std::size_t>(0, n - 1)(rng));
}

/// A reason without its element names ("v3", "4+", "edge 7" become "v#", "#", "edge #"), so
/// that the report counts rules, not instances.
std::string reason_class(const std::string& why) {
  std::string out;
  for (std::size_t i = 0; i < why.size(); ++i) {
    if (std::isdigit(static_cast<unsigned char>(why[i]))) {
      while (i + 1 < why.size() && std::isdigit(static_cast<unsigned char>(why[i + 1]))) ++i;
      if (i + 1 < why.size() && (why[i + 1] == '+' || why[i + 1] == '-')) ++i;
      out += '#';
    } else {
      out += why[i];
    }
  }
  return out;
}

/// Where a run's steps come from: drawn from a seed, or given.
struct StepSource {
  Rng* rng = nullptr;
  const std::vector<CompositeOp>* given = nullptr;
  /// One seed per step (a fuzzer's input): the step's draws come from Rng(seed).
  const std::vector<std::uint64_t>* seeds = nullptr;
};

/// Told each step before the library applies it (`outside`: the documented rule it breaks,
/// empty inside the domain), and again (declined true) if the library declines or refuses it.
using StepHook = std::function<void(const CompositeOp&, bool declined, const std::string& outside)>;

std::string one_line(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text;
}

/// The first event of `found` that shows the library's structure itself broken (not a valid
/// half-edge structure, corner lists that make no sense, or a structure that cannot be read),
/// as opposed to a valid surface other than the reference's.
const Event* broken_structure(const std::vector<Event>& found) {
  for (const Event& e : found)
    if (e.fatal() && (e.check == "structure" || e.check == "corners" || e.check == "view"))
      return &e;
  return nullptr;
}

NativeRun native_lockstep(Adapter& adapter, Script start, std::vector<Dart> holes_at_start,
                          const StepSource& src, const NativeOptions& o,
                          const StepHook& before_step) {
  NativeRun r;
  r.start = std::move(start);
  r.start_holes = std::move(holes_at_start);
  const std::vector<NativeOperator> natives = adapter.native_operators();
  std::map<CompositeKind, std::string> route_of;
  for (const NativeOperator& n : natives) route_of[n.kind] = n.route;
  LinearMesh ref;
  HoleFlags holes;
  apply_script(ref, r.start);
  for (Dart d : r.start_holes) {
    if (!ref.rotations().has_dart(d)) {
      r.stopped = fmt::format("the start marks {} as a hole, which is no dart", to_string(d));
      return r;
    }
    holes.set_face(ref.rotations(), d, true);
  }
  if (holes.any() && !adapter.capabilities().borders) {
    r.stopped = "the start has holes and the adapter holds closed surfaces only";
    return r;
  }
  if (const std::string p = adapter.surface_problem(ref.rotations(), holes); !p.empty()) {
    r.stopped = "the start is outside the library's documented domain: " + p;
    return r;
  }
  if (adapter.capabilities().triangles_only) {
    if (const std::string p = triangle_mesh_problem(ref.rotations(), holes); !p.empty()) {
      r.stopped = "the adapter holds triangle meshes only, and the start has " + p;
      return r;
    }
  }
  adapter.clear();
  std::set<std::string> seen;
  const std::string lib = adapter.name();
  auto emit_all = [&](std::vector<Event> found) {
    for (Event& e : found)
      if (seen.insert(e.signature(lib)).second || e.fatal()) r.events.push_back(std::move(e));
    return r.fatal() != nullptr;
  };
  Event base;
  base.op = "(the start mesh)";
  base.route = "load";
  try {
    adapter.load_with_holes(ref.rotations(), holes);
  } catch (const std::exception& ex) {
    base.kind = "exception";
    base.check = "load";
    base.expected = "the library holds the start mesh";
    base.actual = ex.what();
    r.events.push_back(base);
    return r;
  }
  if (emit_all(check_state(ref.rotations(), adapter, base, o.library_verdicts, holes))) return r;
  if (natives.empty() && !src.given) return r;
  const std::size_t steps = src.given ? src.given->size() : src.seeds ? src.seeds->size() : o.steps;
  std::string left_domain;  // robustness: the first applied step outside the domain
  for (std::size_t step = 0; step < steps; ++step) {
    if (src.seeds) *src.rng = Rng((*src.seeds)[step]);
    const RotationSystem& rs = ref.rotations();
    std::optional<CompositeOp> chosen;
    std::string chosen_outside;  // the documented rule the chosen instance breaks
    LinearMesh next, inside_fallback;
    HoleFlags next_holes, inside_fallback_holes;
    const LiveElements live(rs, holes);  // once per step, for every draw of it
    for (unsigned attempt = 0; attempt < (src.given ? 1u : o.draws_per_step); ++attempt) {
      std::optional<CompositeOp> op =
          src.given
              ? std::optional<CompositeOp>((*src.given)[step])
              : draw_composite(*src.rng, rs, live, natives[pick(*src.rng, natives.size())].kind);
      if (!op) break;
      NativeOperatorStats& st = r.stats[std::string(spec_of(op->kind).name)];
      if (st.route.empty()) st.route = route_of.count(op->kind) ? route_of[op->kind] : "";
      next = ref;
      next_holes = holes;
      try {
        apply_composite(next, *op, next_holes);
      } catch (const TopologyError& e) {
        ++st.outside_reference;
        if (src.given)
          r.stopped = fmt::format("step {} ({}): {}", step + 1, to_string(*op), e.what());
        continue;
      } catch (const OracleFailure& e) {  // the catalog's own program is wrong
        Event ev;
        ev.kind = "reference_failure";
        ev.check = e.violation().oracle;
        ev.rule = e.violation().rule;
        ev.statement = r.steps.size();
        ev.op = to_string(*op);
        ev.route = "the catalog's program";
        ev.expected = "the program does what the composite predicts";
        ev.actual = e.what();
        r.events.push_back(ev);
        return r;
      }
      std::string why = adapter.native_precondition(Surface{rs, holes}, *op,
                                                    Surface{next.rotations(), next_holes});
      // Once a step outside the domain was applied, the state may be outside it too (a
      // precondition reads the state after a step, not before), so every later step is.
      if (why.empty() && !left_domain.empty())
        why = "after an earlier step outside the domain, " + left_domain;
      if (!why.empty()) {
        ++st.outside_library;
        ++st.outside_reasons[reason_class(why)];
        if (o.robustness) {  // what this mode is after: an instance outside the domain
          chosen = op;
          chosen_outside = why;
          break;
        }
        if (src.given) r.stopped = fmt::format("step {} ({}): {}", step + 1, to_string(*op), why);
        continue;
      }
      chosen = op;
      if (!o.robustness || src.given) break;
      // Robustness: an inside instance is kept in case no draw of this step leaves the
      // domain; the sequence then goes on inside it.
      inside_fallback = std::move(next);
      inside_fallback_holes = std::move(next_holes);
    }
    if (!chosen) {
      if (src.given) return r;
      continue;
    }
    if (chosen_outside.empty() && o.robustness && !src.given) {
      next = std::move(inside_fallback);
      next_holes = std::move(inside_fallback_holes);
    }
    const bool outside = !chosen_outside.empty();
    NativeOperatorStats& st = r.stats[std::string(spec_of(chosen->kind).name)];
    if (before_step) before_step(*chosen, false, chosen_outside);
    Event at;
    at.statement = r.steps.size();
    at.op = to_string(*chosen);
    at.route = st.route;
    if (outside) {
      at.expected =
          fmt::format("outside the library's documented domain ({}): a refusal, or a valid mesh",
                      chosen_outside);
      ++st.outside_applied;
    }
    Applied done;
    try {
      done =
          adapter.apply_native(*chosen, Surface{rs, holes}, Surface{next.rotations(), next_holes});
    } catch (const std::exception& ex) {
      if (outside) {
        // A library that checks its preconditions and throws behaves well if its mesh is left
        // as it was (the reference state before the step).
        std::vector<Event> found = check_state(rs, adapter, at, false, holes);
        if (found.empty() || !found.back().fatal()) {
          ++st.outside_refused;
          if (before_step) before_step(*chosen, true, chosen_outside);
          continue;
        }
        r.steps.push_back(*chosen);
        ++st.outside_failed;
        at.kind = "outside_domain_corruption";
        at.check = "exception_safety";
        at.rule = found.back().check + ":" + found.back().rule;
        at.actual = fmt::format("threw \"{}\" and left its mesh changed: {}", one_line(ex.what()),
                                found.back().actual);
        r.events.push_back(at);
        return r;
      }
      r.steps.push_back(*chosen);
      ++st.applied;
      ++st.failures;
      at.kind = "exception";
      at.check = "operator";
      at.expected = "the operator completes";
      at.actual = ex.what();
      r.events.push_back(at);
      return r;
    }
    if (!done.done) {
      ++st.declined;
      if (before_step) before_step(*chosen, true, chosen_outside);
      if (src.given) {
        r.stopped = fmt::format("step {} ({}): declined: {}", step + 1, at.op, done.reason);
        return r;
      }
      continue;
    }
    at.route = done.route;
    ++st.calls[done.route];
    if (!done.then.empty()) ++st.calls[done.then];
    ref = std::move(next);
    holes = std::move(next_holes);
    r.steps.push_back(*chosen);
    if (outside) {
      if (left_domain.empty()) left_domain = fmt::format("{} ({})", at.op, chosen_outside);
      std::vector<Event> found = check_state(ref.rotations(), adapter, at, false, holes);
      if (found.empty() || !found.back().fatal()) {
        ++st.outside_agreed;  // it did what the catalog does: the lockstep goes on
        continue;
      }
      if (const Event* broken = broken_structure(found)) {
        ++st.outside_failed;
        Event e = *broken;
        e.kind = "outside_domain_corruption";
        e.expected = at.expected;
        r.events.push_back(std::move(e));
        return r;
      }
      // A valid surface other than the catalog's: allowed outside the domain, but the
      // reference and the library part here, so the sequence ends.
      ++st.outside_diverged;
      r.stopped = fmt::format("step {} ({}) outside the domain made another valid surface ({} {})",
                              step + 1, at.op, found.back().check, found.back().rule);
      return r;
    }
    ++st.applied;
    if (emit_all(check_state(ref.rotations(), adapter, at, o.library_verdicts, holes))) {
      ++st.failures;
      return r;
    }
  }
  return r;
}

nlohmann::json stats_json(const std::map<std::string, NativeOperatorStats>& stats) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, s] : stats)
    j[name] = {{"route", s.route},
               {"applied", s.applied},
               {"outside_reference", s.outside_reference},
               {"outside_library", s.outside_library},
               {"declined", s.declined},
               {"failures", s.failures},
               {"outside_applied", s.outside_applied},
               {"outside_refused", s.outside_refused},
               {"outside_agreed", s.outside_agreed},
               {"outside_diverged", s.outside_diverged},
               {"outside_failed", s.outside_failed},
               {"outside_reasons", s.outside_reasons},
               {"calls", s.calls}};
  return j;
}

std::map<std::string, NativeOperatorStats> stats_of(const nlohmann::json& j) {
  std::map<std::string, NativeOperatorStats> out;
  for (const auto& [name, s] : j.items()) {
    NativeOperatorStats& x = out[name];
    x.route = s.at("route");
    x.applied = s.at("applied");
    x.outside_reference = s.at("outside_reference");
    x.outside_library = s.at("outside_library");
    x.declined = s.at("declined");
    x.failures = s.at("failures");
    x.outside_applied = s.at("outside_applied");
    x.outside_refused = s.at("outside_refused");
    x.outside_agreed = s.at("outside_agreed");
    x.outside_diverged = s.at("outside_diverged");
    x.outside_failed = s.at("outside_failed");
    x.outside_reasons = s.at("outside_reasons").get<std::map<std::string, std::uint64_t>>();
    x.calls = s.at("calls").get<std::map<std::string, std::uint64_t>>();
  }
  return out;
}

CompositeOp parse_step(const std::string& text) {
  const OpsProgram p = parse_ops("topofuzz-ops 2\n" + text + "\n", "(worker)");
  if (p.statements.size() != 1 || !p.statements[0].is_composite)
    throw std::logic_error("the worker reported a step that is not a composite: " + text);
  return p.statements[0].composite;
}

/// `work(adapter, hook)` in a forked worker (or in-process without o.isolate).
NativeRun isolated(const AdapterFactory& make, const NativeOptions& o, const Script& start,
                   const std::vector<Dart>& holes_at_start,
                   const std::function<NativeRun(Adapter&, const StepHook&)>& work) {
  if (!o.isolate) {
    std::unique_ptr<Adapter> a = make();
    return work(*a, {});
  }
  const WorkerExit w = run_worker(
      [&](int fd) {
        std::unique_ptr<Adapter> a = make();
        const NativeRun r =
            work(*a, [&](const CompositeOp& op, bool declined, const std::string& outside) {
              write_all(fd, nlohmann::json{{declined ? "declined" : "step", to_string(op)},
                                           {"outside", outside}}
                                    .dump() +
                                "\n");
            });
        nlohmann::json events = nlohmann::json::array();
        for (const Event& e : r.events) events.push_back(to_json(e));
        write_all(fd, nlohmann::json{{"done", true},
                                     {"start_name", r.start_name},
                                     {"events", events},
                                     {"stats", stats_json(r.stats)},
                                     {"stopped", r.stopped},
                                     {"applied", r.steps.size()}}
                              .dump() +
                          "\n");
      },
      o.timeout_seconds);
  NativeRun r;
  r.start = start;
  r.start_holes = holes_at_start;
  std::vector<CompositeOp> reached;
  std::vector<std::string> reached_outside;  // per reached step: the rule it breaks, or ""
  bool finished = false;
  std::size_t applied = 0;
  std::size_t from = 0;
  while (from < w.output.size()) {
    std::size_t to = w.output.find('\n', from);
    if (to == std::string::npos) break;  // a line cut short by the worker's death
    const nlohmann::json j = nlohmann::json::parse(w.output.substr(from, to - from));
    from = to + 1;
    if (j.contains("step")) {
      reached.push_back(parse_step(j.at("step")));
      reached_outside.push_back(j.value("outside", std::string()));
    } else if (j.contains("declined")) {
      if (!reached.empty()) reached.pop_back();
      if (!reached_outside.empty()) reached_outside.pop_back();
    } else if (j.contains("done")) {
      r.start_name = j.at("start_name");
      for (const auto& e : j.at("events")) r.events.push_back(event_of(e));
      r.stats = stats_of(j.at("stats"));
      r.stopped = j.at("stopped");
      applied = j.at("applied");
      finished = true;
    }
  }
  if (finished && w.signal == 0 && w.exit_status == 0 && applied == reached.size()) {
    r.steps = std::move(reached);
    return r;
  }
  r.steps = std::move(reached);
  Event e = death_event(w, o.timeout_seconds, "in the step or its comparison");
  e.statement = r.steps.empty() ? 0 : r.steps.size() - 1;
  e.op = r.steps.empty() ? std::string("(the start mesh)") : to_string(r.steps.back());
  if (!reached_outside.empty() && !reached_outside.back().empty()) {
    // A crash, an abort or a hang on an instance outside the documented domain: a lower kind
    // of finding than one inside it, reported apart (docs/native-operators.md, "Robustness").
    e.kind = "precondition_crash";
    e.expected = fmt::format(
        "outside the library's documented domain ({}): a refusal, or a valid mesh, not a {}",
        reached_outside.back(), w.signal == SIGALRM ? "hang" : "crash");
  }
  r.events.push_back(std::move(e));
  return r;
}

}  // namespace

namespace {

/// The start meshes `o` allows (closed ones only without o.open_meshes, triangle ones only
/// with o.triangles_only).
std::vector<const StartMesh*> allowed_starts(const NativeOptions& o) {
  std::vector<const StartMesh*> meshes;
  for (const StartMesh& m : native_start_meshes()) {
    const bool triangles = std::all_of(m.faces.begin(), m.faces.end(),
                                       [](const std::vector<Index>& f) { return f.size() == 3; });
    if ((o.open_meshes || m.holes.empty()) && (triangles || !o.triangles_only))
      meshes.push_back(&m);
  }
  return meshes;
}

/// Sequence `index`'s random stream and its start mesh, drawn first from that stream.
std::pair<Rng, const StartMesh*> sequence_start(std::uint64_t index, const NativeOptions& o) {
  Rng rng(o.seed * 0x9E3779B97F4A7C15ull + index);
  const std::vector<const StartMesh*> meshes = allowed_starts(o);
  const StartMesh* m = meshes[pick(rng, meshes.size())];
  return {rng, m};
}

/// `o` with what the adapter's capabilities ask: its triangle start meshes only.
NativeOptions for_adapter(const NativeOptions& o, const Capabilities& caps) {
  NativeOptions x = o;
  x.triangles_only = o.triangles_only || caps.triangles_only;
  return x;
}

}  // namespace

std::pair<RotationSystem, HoleFlags> random_polygon_surface(std::uint64_t seed, unsigned steps,
                                                            std::string* start,
                                                            bool triangles_only) {
  Rng rng(seed);
  std::vector<const StartMesh*> meshes;
  for (const StartMesh& m : native_start_meshes())
    if (!triangles_only ||
        std::all_of(m.faces.begin(), m.faces.end(), [](const auto& f) { return f.size() == 3; }))
      meshes.push_back(&m);
  const StartMesh& m = *meshes[pick(rng, meshes.size())];
  if (start) *start = m.name;
  LinearMesh ref;
  HoleFlags holes;
  apply_script(ref, start_mesh_script(m));
  for (Dart d : start_mesh_holes(m)) holes.set_face(ref.rotations(), d, true);
  static constexpr CompositeKind kinds[] = {CompositeKind::split_face,
                                            CompositeKind::join_face,
                                            CompositeKind::split_edge,
                                            CompositeKind::collapse_edge,
                                            CompositeKind::flip_edge,
                                            CompositeKind::add_center_vertex,
                                            CompositeKind::remove_center_vertex,
                                            CompositeKind::triangulate_face,
                                            CompositeKind::make_hole,
                                            CompositeKind::fill_hole,
                                            CompositeKind::remove_face,
                                            CompositeKind::add_face_to_border,
                                            CompositeKind::add_vertex_and_face_to_border};
  for (unsigned step = 0; step < steps; ++step) {
    const LiveElements live(ref.rotations(), holes);
    for (unsigned attempt = 0; attempt < 24; ++attempt) {
      const std::optional<CompositeOp> op =
          draw_composite(rng, ref.rotations(), live, kinds[pick(rng, std::size(kinds))]);
      if (!op) continue;
      LinearMesh next = ref;
      HoleFlags next_holes = holes;
      try {
        apply_composite(next, *op, next_holes);
      } catch (const TopologyError&) {
        continue;
      }
      if (!polygon_mesh_problem(next.rotations(), next_holes).empty()) continue;
      if (triangles_only && !triangle_mesh_problem(next.rotations(), next_holes).empty()) continue;
      ref = std::move(next);
      holes = std::move(next_holes);
      break;
    }
  }
  return {ref.rotations(), holes};
}

NativeRun run_native_sequence(Adapter& adapter, std::uint64_t index, const NativeOptions& options) {
  const NativeOptions o = for_adapter(options, adapter.capabilities());
  auto [rng, start] = sequence_start(index, o);
  const StartMesh& m = *start;
  StepSource src;
  src.rng = &rng;
  NativeRun r = native_lockstep(adapter, start_mesh_script(m), start_mesh_holes(m), src, o, {});
  r.start_name = m.name;
  return r;
}

NativeRun replay_native(Adapter& adapter, const Script& start,
                        const std::vector<Dart>& holes_at_start,
                        const std::vector<CompositeOp>& steps, const NativeOptions& o) {
  StepSource src;
  src.given = &steps;
  return native_lockstep(adapter, start, holes_at_start, src, o, {});
}

NativeRun run_native_seeded(Adapter& adapter, std::size_t start,
                            const std::vector<std::uint64_t>& step_seeds, const NativeOptions& o) {
  NativeOptions x = for_adapter(o, adapter.capabilities());
  x.open_meshes = o.open_meshes && adapter.capabilities().borders;
  const std::vector<const StartMesh*> meshes = allowed_starts(x);
  const StartMesh& m = *meshes[start % meshes.size()];
  Rng rng(0);
  StepSource src;
  src.rng = &rng;
  src.seeds = &step_seeds;
  NativeRun r = native_lockstep(adapter, start_mesh_script(m), start_mesh_holes(m), src, x, {});
  r.start_name = m.name;
  return r;
}

NativeRun run_native_sequence_isolated(const AdapterFactory& make, std::uint64_t index,
                                       const NativeOptions& options) {
  const NativeOptions o =
      options.triangles_only ? options : for_adapter(options, make()->capabilities());
  const StartMesh& m = *sequence_start(index, o).second;
  const Script start = start_mesh_script(m);  // once, for the parent and the worker
  const std::vector<Dart> holes = start_mesh_holes(m);
  NativeRun r = isolated(make, o, start, holes, [&](Adapter& a, const StepHook& hook) {
    Rng inner = sequence_start(index, o).first;
    StepSource src;
    src.rng = &inner;
    NativeRun x = native_lockstep(a, start, holes, src, o, hook);
    x.start_name = m.name;
    return x;
  });
  r.start_name = m.name;
  return r;
}

NativeRun replay_native_isolated(const AdapterFactory& make, const Script& start,
                                 const std::vector<Dart>& holes_at_start,
                                 const std::vector<CompositeOp>& steps, const NativeOptions& o) {
  return isolated(make, o, start, holes_at_start, [&](Adapter& a, const StepHook& hook) {
    StepSource src;
    src.given = &steps;
    return native_lockstep(a, start, holes_at_start, src, o, hook);
  });
}

std::string native_ops(const Script& start, const std::vector<Dart>& holes_at_start,
                       const std::vector<CompositeOp>& steps) {
  OpsProgram p;
  p.version = 2;
  for (const Op& op : start) {
    OpsStatement s;
    s.op = op;
    p.statements.push_back(s);
  }
  for (Dart d : holes_at_start) {
    OpsStatement s;
    s.hole = HoleStatement::mark;
    s.hole_dart = d;
    p.statements.push_back(s);
  }
  for (const CompositeOp& c : steps) {
    OpsStatement s;
    s.is_composite = true;
    s.composite = c;
    p.statements.push_back(s);
  }
  return write_ops(p);
}

void split_native_program(const OpsProgram& p, const std::string& file, Script& start,
                          std::vector<Dart>& holes_at_start, std::vector<CompositeOp>& steps) {
  start.clear();
  holes_at_start.clear();
  steps.clear();
  for (const OpsStatement& s : p.statements) {
    if (s.is_expectation) continue;
    if (s.is_compact)
      throw FormatError(file, s.line,
                        "a native program has no 'compact' statement (it runs on libraries that "
                        "renumber by their own rules)");
    if (s.hole == HoleStatement::unmark)
      throw FormatError(file, s.line,
                        "a native program marks its start's holes with H; U (fill_hole) is a step");
    if (s.hole == HoleStatement::mark) {
      if (!steps.empty())
        throw FormatError(file, s.line,
                          "a native program's hole statements (its start mesh's holes) come before "
                          "its first composite statement (make_hole is a step)");
      holes_at_start.push_back(s.hole_dart);
      continue;
    }
    if (s.is_composite) {
      steps.push_back(s.composite);
    } else if (!steps.empty()) {
      throw FormatError(file, s.line,
                        "a native program's minimal operators (its start mesh) come before its "
                        "first composite statement");
    } else {
      start.push_back(s.op);
    }
  }
}

std::optional<NativeProgram> rebase_native_start(
    const NativeProgram& p, const std::function<void(LinearMesh&, HoleFlags&)>& reduce,
    std::size_t steps_into_start) {
  if (steps_into_start >= p.steps.size() && !p.steps.empty()) return std::nullopt;
  LinearMesh m;
  HoleFlags holes;
  try {
    apply_script(m, p.start);
    for (Dart d : p.start_holes) {
      if (!m.rotations().has_dart(d)) return std::nullopt;
      holes.set_face(m.rotations(), d, true);
    }
    for (std::size_t k = 0; k < steps_into_start; ++k) apply_composite(m, p.steps[k], holes);
  } catch (const TopologyError&) {
    return std::nullopt;
  }
  const Index old_vertices = m.rotations().vertex_id_bound();
  const Index old_edges = m.rotations().edge_id_bound();
  try {
    reduce(m, holes);
  } catch (const TopologyError&) {
    return std::nullopt;
  }
  const RotationSystem& rs = m.rotations();
  const DenseIds ids = dense_ids(rs);
  std::vector<Index> reversed;
  NativeProgram out;
  try {
    out.start = script_from_rotations(rotation_target(rs), &reversed);
  } catch (const BuildError&) {
    return std::nullopt;
  }
  std::vector<bool> flipped(ids.edges, false);
  for (Index k : reversed) flipped[k] = true;
  // Old names to new ones; an element a step made keeps its place after the start's.
  auto vertex = [&](Index v) -> std::optional<Index> {
    if (v >= old_vertices) return v - old_vertices + ids.vertices;
    if (!rs.has_vertex(VertexId{v})) return std::nullopt;
    return ids.vertex[v];
  };
  auto edge = [&](Index e) -> std::optional<Index> {
    if (e >= old_edges) return e - old_edges + ids.edges;
    if (!rs.has_edge(EdgeId{e})) return std::nullopt;
    return ids.edge[e];
  };
  // A live dart of the reduced start (whose edge the reduction may have made).
  auto start_dart = [&](Dart d) {
    const EdgeId e{ids.edge[d.edge().value]};
    return d.is_plus() != flipped[e.value] ? Dart::plus(e) : Dart::minus(e);
  };
  // A step's dart: of the start (it must have survived) or of an earlier step.
  auto dart = [&](Dart d) -> std::optional<Dart> {
    if (d.edge().value >= old_edges) {
      const EdgeId e{d.edge().value - old_edges + ids.edges};
      return d.is_plus() ? Dart::plus(e) : Dart::minus(e);
    }
    if (!rs.has_dart(d)) return std::nullopt;
    return start_dart(d);
  };
  // One dart on each hole, in the order of the new dart ids.
  {
    LinearMesh fresh;
    apply_script(fresh, out.start);
    const RotationSystem& nrs = fresh.rotations();
    std::vector<bool> hole(nrs.dart_id_bound(), false), seen(nrs.dart_id_bound(), false);
    for (Index d = 0; d < rs.dart_id_bound(); ++d)
      if (rs.has_dart(Dart{d}) && holes.is_hole(Dart{d})) hole[start_dart(Dart{d}).value] = true;
    for (Index d = 0; d < nrs.dart_id_bound(); ++d) {
      if (!hole[d] || seen[d]) continue;
      out.start_holes.push_back(Dart{d});
      Dart x{d};
      do {
        seen[x.value] = true;
        x = nrs.phi(x);
      } while (x != Dart{d});
    }
  }
  for (std::size_t k = steps_into_start; k < p.steps.size(); ++k) {
    CompositeOp op = p.steps[k];
    const std::size_t arity = spec_of(op.kind).arity();
    for (std::size_t i = 0; i < arity; ++i) {
      Operand& a = op.args[i];
      std::optional<Index> v;
      switch (a.kind) {
        case OperandKind::edge: v = edge(a.value); break;
        case OperandKind::vertex: v = vertex(a.value); break;
        case OperandKind::dart:
          if (auto d = dart(Dart{a.value})) v = d->value;
          break;
        case OperandKind::corner:
          if (a.at_vertex) {
            v = vertex(a.value);
          } else if (auto d = dart(Dart{a.value})) {
            v = d->value;
          }
          break;
      }
      if (!v) return std::nullopt;
      a.value = *v;
    }
    out.steps.push_back(op);
  }
  return out;
}

std::optional<NativeProgram> drop_native_step(const NativeProgram& p, std::size_t i) {
  // The id bounds before and after step i on the reference: what it made is [before, after).
  LinearMesh m;
  HoleFlags holes;
  try {
    apply_script(m, p.start);
    for (Dart d : p.start_holes) holes.set_face(m.rotations(), d, true);
    for (std::size_t k = 0; k < i; ++k) apply_composite(m, p.steps[k], holes);
  } catch (const TopologyError&) {
    return std::nullopt;
  }
  const Index v0 = m.rotations().vertex_id_bound(), e0 = m.rotations().edge_id_bound();
  try {
    apply_composite(m, p.steps[i], holes);
  } catch (const TopologyError&) {
    return std::nullopt;  // the step does not run: the program is no candidate to begin with
  }
  const Index made_v = m.rotations().vertex_id_bound() - v0;
  const Index made_e = m.rotations().edge_id_bound() - e0;
  NativeProgram out = p;
  out.steps.erase(out.steps.begin() + static_cast<std::ptrdiff_t>(i));
  for (std::size_t k = i; k < out.steps.size(); ++k) {
    CompositeOp& op = out.steps[k];
    for (std::size_t a = 0; a < spec_of(op.kind).arity(); ++a) {
      Operand& x = op.args[a];
      const bool is_vertex = x.kind == OperandKind::vertex || x.at_vertex;
      // vertex ids as they are, edge ids for edges, and a dart's edge (two darts per edge)
      const Index id = is_vertex || x.kind == OperandKind::edge ? x.value : x.value / 2;
      const Index from = is_vertex ? v0 : e0, made = is_vertex ? made_v : made_e;
      if (id < from) continue;
      if (id < from + made) return std::nullopt;  // names what the dropped step made
      x.value -= is_vertex || x.kind == OperandKind::edge ? made : 2 * made;
    }
  }
  return out;
}

NativeProgram shrink_native_program(
    NativeProgram p, const std::function<std::optional<Event>(const NativeProgram&)>& fails,
    Event& event, std::size_t max_replays, double max_seconds) {
  using Clock = std::chrono::steady_clock;
  const auto deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(max_seconds));
  std::size_t replays = 0;
  auto accept = [&](const NativeProgram& candidate) {
    if (replays >= max_replays || Clock::now() >= deadline) {
      replays = max_replays;  // out of budget: every loop ends
      return false;
    }
    ++replays;
    if (std::optional<Event> e = fails(candidate)) {
      event = *e;
      return true;
    }
    return false;
  };
  auto drop_steps = [&] {
    bool any = false;
    for (std::size_t i = p.steps.size(); i-- > 0;) {
      if (p.steps.size() <= 1) break;
      std::optional<NativeProgram> c = drop_native_step(p, i);
      if (c && accept(*c)) {
        p = std::move(*c);
        any = true;
      }
    }
    return any;
  };
  // One reduction of the start mesh that still fails, tried from the highest element id down
  // (the start's last elements are the ones the steps name least); when none does, two at once
  // (a finding that needs two parts alike, such as two faces glued by join_loop, shrinks only
  // both together). Returns whether one did.
  using Reduction = std::function<void(LinearMesh&, HoleFlags&)>;
  auto try_reduction = [&](const Reduction& r) {
    std::optional<NativeProgram> c = rebase_native_start(p, r);
    if (!c || c->statements() >= p.statements() || !accept(*c)) return false;
    p = std::move(*c);
    return true;
  };
  auto reduce_start = [&] {
    LinearMesh m;
    apply_script(m, p.start);
    const RotationSystem& rs = m.rotations();
    std::vector<Reduction> reductions;
    for (Index e = rs.edge_id_bound(); e-- > 0;) {
      if (!rs.has_edge(EdgeId{e})) continue;
      const EdgeId id{e};
      reductions.push_back([id](LinearMesh& x, HoleFlags& h) { h.apply(x, Op::delete_edge(id)); });
      // a dangling edge goes with the vertex it leaves isolated
      reductions.push_back([id](LinearMesh& x, HoleFlags& h) {
        if (!x.rotations().has_edge(id))
          throw TopologyError(ErrorCode::no_such_edge, "the edge is gone");
        const VertexId a = x.rotations().origin(Dart::plus(id)),
                       b = x.rotations().target(Dart::plus(id));
        h.apply(x, Op::delete_edge(id));
        for (VertexId v : {a, b})
          if (x.rotations().has_vertex(v) && x.rotations().is_isolated(v)) x.delete_vertex(v);
      });
      for (Dart d : {Dart::plus(id), Dart::minus(id)}) {
        CompositeOp c;
        c.kind = CompositeKind::collapse_edge;
        c.args[0] = Operand::dart(d);
        reductions.push_back([c](LinearMesh& x, HoleFlags& h) {
          if (!x.rotations().has_dart(c.args[0].as_dart()))
            throw TopologyError(ErrorCode::no_such_edge, "the edge is gone");
          apply_composite(x, c, h);
        });
      }
    }
    for (Index v = rs.vertex_id_bound(); v-- > 0;)
      if (rs.has_vertex(VertexId{v}) && rs.is_isolated(VertexId{v}))
        reductions.push_back([v](LinearMesh& x, HoleFlags&) { x.delete_vertex(VertexId{v}); });
    for (Dart d : p.start_holes)
      reductions.push_back([d](LinearMesh& x, HoleFlags& h) {
        if (!x.rotations().has_dart(d) || !h.is_hole(d))
          throw TopologyError(ErrorCode::no_such_edge, "the hole is gone");
        h.set_face(x.rotations(), d, false);
      });
    for (const Reduction& r : reductions)
      if (try_reduction(r)) return true;  // the element ids changed: list the reductions again
    for (std::size_t i = 0; i < reductions.size(); ++i)
      for (std::size_t j = i + 1; j < reductions.size(); ++j)
        if (try_reduction([&a = reductions[i], &b = reductions[j]](LinearMesh& x, HoleFlags& h) {
              a(x, h);
              b(x, h);
            }))
          return true;
    return false;
  };
  // The state after the first k steps as the start, when that is shorter: the steps that
  // built it are gone, and the start reductions can work on what the failure meets.
  auto rebase_later = [&] {
    for (std::size_t k = p.steps.size(); k-- > 1;) {
      std::optional<NativeProgram> c =
          rebase_native_start(p, [](LinearMesh&, HoleFlags&) {}, k);
      if (c && c->statements() < p.statements() && accept(*c)) {
        p = std::move(*c);
        return true;
      }
    }
    return false;
  };
  drop_steps();
  while (replays < max_replays) {
    bool any = rebase_later();
    while (replays < max_replays && reduce_start()) any = true;
    if (!any) break;
    drop_steps();
  }
  return p;
}

bool outside_domain_kind(const std::string& kind) {
  return kind == "precondition_crash" || kind == "outside_domain_corruption";
}

void classify_outside_domain(Finding& f) {
  if (!outside_domain_kind(f.event.kind)) return;
  f.classification = "outside_domain";
  f.explanation = f.event.expected;
}

namespace {

/// Sequences per batch worker (run_native_campaign).
constexpr std::uint64_t kNativeBatch = 256;

/// What a batch worker reports of one sequence that ran to its end.
struct BatchedSequence {
  std::uint64_t index = 0;
  bool fatal = false;
  std::map<std::string, NativeOperatorStats> stats;
};

/// Sequences first, first + 1, … in one forked worker, in-process one after the other (each
/// with its own alarm), until `count` ran, `deadline` passed or one ends in a fatal event
/// whose signature is not among `known` (the findings already shrunk).
/// Returns those that ran to their end, in order; the caller runs the next one alone (the
/// fatal one, or the one the worker died in) with run_native_sequence_isolated. One fork for
/// many sequences: the fork and the adapter's construction cost more than a sequence.
std::vector<BatchedSequence> run_native_batch(const AdapterFactory& make, std::uint64_t first,
                                              std::uint64_t count,
                                              std::chrono::steady_clock::time_point deadline,
                                              const NativeOptions& o,
                                              const std::set<std::string>& known) {
  const WorkerExit w = run_worker(
      [&](int fd) {
        for (std::uint64_t k = first; k < first + count; ++k) {
          if (k > first && std::chrono::steady_clock::now() >= deadline) break;
          ::alarm(o.timeout_seconds);                 // per sequence, as when each runs alone
          const std::unique_ptr<Adapter> a = make();  // a fresh one, as when each runs alone
          const NativeRun r = run_native_sequence(*a, k, o);
          // a failure whose finding is already shrunk is counted and passed, as alone
          const bool fatal = r.fatal() && !known.count(r.fatal()->signature(a->name()));
          write_all(fd,
                    nlohmann::json{{"index", k}, {"fatal", fatal}, {"stats", stats_json(r.stats)}}
                            .dump() +
                        "\n");
          if (fatal) break;
        }
      },
      o.timeout_seconds);
  std::vector<BatchedSequence> out;
  for (std::size_t from = 0; from < w.output.size();) {
    const std::size_t to = w.output.find('\n', from);
    if (to == std::string::npos) break;  // a line cut short by the worker's death
    const nlohmann::json j = nlohmann::json::parse(w.output.substr(from, to - from));
    from = to + 1;
    out.push_back(
        {j.at("index").get<std::uint64_t>(), j.at("fatal").get<bool>(), stats_of(j.at("stats"))});
  }
  return out;
}

}  // namespace

NativeCampaign run_native_campaign(const AdapterFactory& make, const NativeOptions& options,
                                   std::uint64_t sequences, double max_seconds,
                                   const std::vector<FindingRule>& policy) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  NativeCampaign c;
  NativeOptions o = options;
  {
    std::unique_ptr<Adapter> a = make();
    c.adapter = a->name();
    c.version = a->version();
    o.open_meshes = options.open_meshes && a->capabilities().borders;
    o.triangles_only = options.triangles_only || a->capabilities().triangles_only;
  }
  std::set<std::string> signatures;
  const auto deadline = max_seconds > 0 ? t0 + std::chrono::duration_cast<Clock::duration>(
                                                   std::chrono::duration<double>(max_seconds))
                                        : Clock::time_point::max();
  for (std::uint64_t seq = 0; sequences == 0 || seq < sequences; ++seq) {
    if (max_seconds > 0 && elapsed() >= max_seconds) break;
    if (o.isolate) {
      // Many sequences in one worker; only a sequence that fails (or kills the worker) runs
      // alone, exactly as before, for its events and its shrinking.
      const std::uint64_t left =
          sequences == 0 ? kNativeBatch : std::min(kNativeBatch, sequences - seq);
      bool stopped_early = false;
      for (const BatchedSequence& b : run_native_batch(make, seq, left, deadline, o, signatures)) {
        if (b.fatal) {
          stopped_early = true;
          break;
        }
        ++c.sequences;
        for (const auto& [name, s] : b.stats) c.stats[name].add(s);
        ++seq;
      }
      if (!stopped_early && (sequences != 0 && seq >= sequences)) break;
      if (!stopped_early && max_seconds > 0 && elapsed() >= max_seconds) break;
      // `seq` is now the sequence the batch did not finish: run it alone
    }
    const NativeRun r = run_native_sequence_isolated(make, seq, o);
    ++c.sequences;
    for (const auto& [name, s] : r.stats) c.stats[name].add(s);
    const Event* fatal = r.fatal();
    if (!fatal) continue;
    const std::string sig = fatal->signature(c.adapter);
    if (!signatures.insert(sig).second) continue;
    // Shrink: drop the steps after the failing one, then each earlier step and the start mesh's
    // elements while the same signature still comes out (shrink_native_program).
    const auto shrink_start = Clock::now();
    NativeProgram shrunk{r.start, r.start_holes,
                         std::vector<CompositeOp>(
                             r.steps.begin(),
                             r.steps.begin() + std::min(r.steps.size(), fatal->statement + 1))};
    Event event = *fatal;
    shrunk = shrink_native_program(
        std::move(shrunk),
        [&](const NativeProgram& candidate) -> std::optional<Event> {
          const NativeRun x = replay_native_isolated(make, candidate.start, candidate.start_holes,
                                                     candidate.steps, o);
          if (const Event* e = x.fatal(); e && e->signature(c.adapter) == sig) return *e;
          return std::nullopt;
        },
        event);
    Finding f;
    f.signature = sig;
    f.library = c.adapter;
    f.version = c.version;
    f.event = event;
    f.id = fmt::format("{}-native-{}-{}", f.library, f.event.kind, hex8(sig));
    f.sequence = seq;
    f.original_statements = r.start.size() + r.start_holes.size() + r.steps.size();
    f.statements = shrunk.statements();
    f.seconds_to_find = elapsed();
    f.sequences_to_find = c.sequences;
    f.seconds_to_shrink = std::chrono::duration<double>(Clock::now() - shrink_start).count();
    f.ops = fmt::format("# {}: {} {} {}\n# start: {}{}, then {} native steps\n", f.id,
                        f.event.kind, f.event.check, f.event.rule, r.start_name,
                        shrunk.start == r.start ? "" : ", shrunk", shrunk.steps.size()) +
            native_ops(shrunk.start, shrunk.start_holes, shrunk.steps);
    f.replay = "topofuzz native --against " + c.adapter + (o.robustness ? " --robustness" : "") +
               " --replay THIS_FILE";
    classify_finding(f, policy);
    classify_outside_domain(f);  // never mixed up with a bug
    c.findings.push_back(std::move(f));
  }
  c.seconds = elapsed();
  return c;
}

std::string native_report_md(const std::vector<NativeCampaign>& runs, const NativeOptions& o) {
  std::string md = fmt::format(
      "# Native operators\n\nEach library's own composite operators against the catalog's "
      "minimal-operator programs (`topofuzz native`, seed {}, {} steps a sequence, library "
      "checkers {}). A sequence starts from one of {} closed and {} open polygon meshes (an "
      "open one's border loops are holes of the reference and border half-edges of the "
      "library); an instance is applied only inside both the catalog's preconditions and the "
      "library's documented domain, and compared after every step{}.\n",
      o.seed, o.steps, o.library_verdicts ? "on" : "off",
      std::count_if(native_start_meshes().begin(), native_start_meshes().end(),
                    [](const StartMesh& m) { return m.holes.empty(); }),
      std::count_if(native_start_meshes().begin(), native_start_meshes().end(),
                    [](const StartMesh& m) { return !m.holes.empty(); }),
      o.robustness ? "; in robustness mode (`--robustness`) each step prefers an instance outside "
                     "the library's documented domain, given to the library anyway"
                   : "");
  for (const NativeCampaign& c : runs) {
    std::uint64_t applied = 0, outside = 0;
    for (const auto& [name, s] : c.stats) {
      applied += s.applied;
      outside += s.outside_applied;
    }
    md += fmt::format(
        "\n## {} ({})\n\n{} sequences in {:.1f} s: {} native operators applied inside the "
        "documented domain{} ({:.0f} a second), {} findings.\n\n",
        c.adapter, c.version, c.sequences, c.seconds, applied,
        o.robustness ? fmt::format(" and {} outside it", outside) : std::string(),
        c.seconds > 0 ? (applied + outside) / c.seconds : 0.0, c.findings.size());
    md +=
        "| operator | library function | applied | outside the catalog's preconditions | "
        "outside the library's documented domain | declined | failed "
        "|\n|---|---|---|---|---|---|---|\n";
    for (const auto& [name, s] : c.stats)
      md += fmt::format("| `{}` | `{}` | {} | {} | {} | {} | {} |\n", name, s.route, s.applied,
                        s.outside_reference, s.outside_library, s.declined, s.failures);
    for (const auto& [name, s] : c.stats)
      for (const auto& [call, n] : s.calls)
        if (call != s.route)
          md += fmt::format("\n`{}`: `{}` {} times{}.\n", name, call, n,
                            call.find("collect_garbage") != std::string::npos
                                ? " after the operator, the id maps carried through as property "
                                  "values and compared after the step"
                                : "");
    if (o.robustness) {
      md +=
          "\nRobustness mode: instances outside the library's documented domain given to it "
          "anyway. *refused*: it threw and left its mesh as it was; *agreed*: it did what the "
          "catalog does; *diverged*: it made another valid surface (the sequence ends there); "
          "*failed*: a crash, an abort, a hang or a broken structure (a finding classified "
          "`outside_domain`).\n\n| operator | outside instances applied | refused | agreed | "
          "diverged | failed |\n|---|---|---|---|---|---|\n";
      for (const auto& [name, s] : c.stats)
        md +=
            fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", name, s.outside_applied,
                        s.outside_refused, s.outside_agreed, s.outside_diverged, s.outside_failed);
    }
    bool any = false;
    for (const auto& [name, s] : c.stats)
      for (const auto& [why, n] : s.outside_reasons) {
        if (!any) md += "\nWhy instances were outside the library's documented domain:\n\n";
        any = true;
        md += fmt::format("- `{}` ({}×): {}\n", name, n, why);
      }
    // Inside the documented domain first; those outside it apart, as a lower kind.
    for (const bool apart : {false, true}) {
      bool heading = false;
      for (const Finding& f : c.findings) {
        if (outside_domain_kind(f.event.kind) != apart) continue;
        if (apart && !heading)
          md +=
              "\n### Outside the documented domain (a lower kind: the instance breaks the "
              "library's documented preconditions)\n";
        heading = true;
        md += fmt::format(
            "\n### `{}` ({})\n\n{} {} {} at `{}` (route `{}`)\n\n- expected: {}\n- "
            "actual: {}\n\n```\n{}```\n",
            f.id, f.classification, f.event.kind, f.event.check, f.event.rule, f.event.op,
            f.event.route, f.event.expected, f.event.actual, f.ops);
      }
    }
  }
  return md;
}

}  // namespace topofuzz::diff
