// Composite operators under every oracle, for the tests and for `topofuzz mutants`: every
// operand instance of every composite on the known meshes and on configurations they lack,
// and random instances on random meshes (a RapidCheck property). Each instance runs in a
// CheckedMesh (every oracle after every minimal operator of its program) and then its own
// postcondition (oracle `composite`); a rejected instance must be a failed precondition that
// changed nothing.
#pragma once

#include <rapidcheck.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "topofuzz/composite/composite.hpp"
#include "topofuzz/composite/draw.hpp"
#include "topofuzz/formats/ops.hpp"
#include "topofuzz/fuzz/random_ops.hpp"
#include "topofuzz/kernel/builders.hpp"
#include "topofuzz/oracles/checked_mesh.hpp"
#include "topofuzz/oracles/composite_check.hpp"
#include "topofuzz/oracles/known_meshes.hpp"

namespace topofuzz::composite_checks {

/// A fixture: a mesh, and a dart on each of its holes (kernel/holes.hpp).
struct Fixture {
  std::string name;
  Script script;
  std::vector<Dart> holes;
};

/// The fixtures: every known mesh, configurations the known meshes lack, and surfaces with
/// holes (a hole next to a 1-gon, a 2-gon, a face on both sides of an edge, a tube, …).
inline std::vector<Fixture> fixtures() {
  std::vector<Fixture> out;
  for (const KnownMesh& km : known_meshes()) out.push_back({km.name, km.script, {}});
  auto add = [&](const char* name, const char* body, std::vector<Dart> holes = {}) {
    out.push_back(
        {name, parse_ops(std::string("topofuzz-ops 1\n") + body, name).script(), std::move(holes)});
  };
  auto script_of = [](const std::string& known) {
    for (const KnownMesh& km : known_meshes())
      if (km.name == known)
        return write_ops(km.script).substr(std::string("topofuzz-ops 1\n").size());
    return std::string();
  };
  const std::string tet = script_of("tetrahedron"), cube = script_of("cube");
  add("tetrahedron with a hole", tet.c_str(), {Dart{0}});
  add("cube with holes on both sides of an edge", cube.c_str(), {Dart{0}, Dart{1}});
  add("2-gon with a hole on one side", "V\nV\nE v0 v1\nE 0+ 0-\n", {Dart{0}});
  add("bouquet of two loops, one 1-gon a hole", "V\nE v0 v0\nE 0+ 0+\n", {Dart{0}});
  add("torus from a square, its face a hole", "V\nE v0 v0\nE 0+ 0-\n", {Dart{0}});
  add("pendant edge in a hole", "V\nV\nV\nE v0 v1\nE 0- v2\nE 1- 0+\nV\nE 0+ v3\n", {Dart{0}});
  add("bouquet of two loops", "V\nE v0 v0\nE 0+ 0+\n");
  add("two loops on two faces", "V\nE v0 v0\nE 0- 0-\n");
  add("2-gon between two vertices", "V\nV\nE v0 v1\nE 0+ 0-\n");
  add("triangle and a point-sphere", "V\nV\nV\nE v0 v1\nE 0- v2\nE 1- 0+\nV\n");
  add("pendant edge on a triangle", "V\nV\nV\nE v0 v1\nE 0- v2\nE 1- 0+\nV\nE 0+ v3\n");
  add("torus from a square", "V\nE v0 v0\nE 0+ 0-\n");
  add("two components", "V\nV\nE v0 v1\nV\nE v2 v2\n");
  {
    // a 3 x 3 triangulated torus: its rows and columns are 3-cycles that bound no face, with
    // six distinct faces beside them (split_loop cuts the torus open along one)
    std::vector<std::vector<Index>> triangles;
    const auto at = [](Index i, Index j) { return (i % 3) * 3 + (j % 3); };
    for (Index i = 0; i < 3; ++i)
      for (Index j = 0; j < 3; ++j) {
        triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
        triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
      }
    out.push_back({"3x3 triangulated torus",
                   script_from_rotations(rotations_from_polygons(9, triangles)),
                   {}});
  }
  return out;
}

/// Every operand instance of `kind` on `rs`: live edges, darts, vertices, corners, and pairs
/// of those (at most `max_pairs` of them, spread evenly).
inline std::vector<CompositeOp> instances(const RotationSystem& rs, CompositeKind kind,
                                          std::size_t max_pairs = 900) {
  std::vector<Operand> edges, darts, vertices, corners;
  for (Index e = 0; e < rs.edge_id_bound(); ++e)
    if (rs.has_edge(EdgeId{e})) edges.push_back(Operand::edge(EdgeId{e}));
  for (Index d = 0; d < rs.dart_id_bound(); ++d)
    if (rs.has_dart(Dart{d})) {
      darts.push_back(Operand::dart(Dart{d}));
      corners.push_back(Operand::corner(Corner::after(Dart{d})));
    }
  for (Index v = 0; v < rs.vertex_id_bound(); ++v)
    if (rs.has_vertex(VertexId{v})) {
      vertices.push_back(Operand::vertex(VertexId{v}));
      if (rs.is_isolated(VertexId{v}))
        corners.push_back(Operand::corner(Corner::at_vertex(VertexId{v})));
    }
  const CompositeSpec& s = spec_of(kind);
  auto pool = [&](OperandKind k) -> const std::vector<Operand>& {
    switch (k) {
      case OperandKind::edge: return edges;
      case OperandKind::dart: return darts;
      case OperandKind::corner: return corners;
      default: return vertices;
    }
  };
  std::vector<CompositeOp> out;
  if (s.arity() == 3) {  // split_loop: the 3-cycles d1 d2 d3 (a triple of darts otherwise
                         // almost never is one), spread as the pairs are
    std::vector<CompositeOp> all;
    for (const Operand& a : darts)
      for (const auto& [d1, d2, d3] : three_cycles_from(rs, a.as_dart()))
        all.push_back(CompositeOp{kind, {Operand::dart(d1), Operand::dart(d2), Operand::dart(d3)}});
    const std::size_t step = all.size() > max_pairs ? all.size() / max_pairs + 1 : 1;
    for (std::size_t i = 0; i < all.size(); i += step) out.push_back(all[i]);
    return out;
  }
  const auto& first = pool(s.operand(0));
  if (s.arity() == 1) {
    for (const Operand& a : first) out.push_back(CompositeOp{kind, {a, Operand{}}});
    return out;
  }
  const auto& second = pool(s.operand(1));
  const std::size_t all = first.size() * second.size();
  const std::size_t step = all > max_pairs ? all / max_pairs + 1 : 1;
  for (std::size_t i = 0; i < all; i += step)
    out.push_back(CompositeOp{kind, {first[i / second.size()], second[i % second.size()]}});
  return out;
}

/// Whether a rejection is `kind`'s own precondition. A composite checks its preconditions
/// before it builds its program, so a composite used inside the program (split_loop's
/// split_vertex and cut, join_loop's create_pipe) that fails means the program is wrong.
inline bool own_precondition(CompositeKind kind, const TopologyError& e) {
  const std::string head = "the precondition of " + std::string(spec_of(kind).name) + " fails";
  return std::string(e.what()).rfind(head, 0) == 0;
}

/// Per kind: instances applied, instances rejected by a precondition.
using Tally = std::map<CompositeKind, std::pair<int, int>>;

/// Applies every instance of every composite to a copy of `script`'s mesh under policy P
/// (CheckedMesh: every oracle after every minimal operator, then the postcondition) and counts
/// them in `tally`. Returns the first problem (an oracle failure, a rejection that is not a
/// failed precondition or that changed the mesh), empty when there is none.
template <class P>
std::string every_instance(const Fixture& fixture, Tally& tally, std::size_t max_pairs) {
  CheckedMesh<P> base(CheckOptions{true, false});
  apply_script(base, fixture.script);
  HoleFlags base_holes;
  for (Dart d : fixture.holes) base_holes.set_face(base.mesh().rotations(), d, true);
  for (const CompositeSpec& spec : composite_catalog())
    for (const CompositeOp& op : instances(base.mesh().rotations(), spec.kind, max_pairs)) {
      CheckedMesh<P> m = base;
      HoleFlags holes = base_holes;
      const std::string where =
          fixture.name + " (" + std::string(P::name) + "): " + to_string(op) + ": ";
      try {
        apply_composite(m, op, holes);
        ++tally[spec.kind].first;
      } catch (const TopologyError& e) {
        if (e.code() != ErrorCode::precondition_failed) return where + "rejected: " + e.what();
        if (!own_precondition(spec.kind, e))
          return where + "rejected by a step of its own program: " + e.what();
        if (!(m.mesh() == base.mesh())) return where + "a rejection changed the mesh";
        if (holes.per_dart() != base_holes.per_dart())
          return where + "a rejection changed the hole flags";
        ++tally[spec.kind].second;
      } catch (const OracleFailure& e) {
        return where + e.what();
      }
    }
  return {};
}

/// every_instance on every fixture (pairs spread to at most `max_pairs` per composite).
template <class P>
std::string sweep(Tally& tally, std::size_t max_pairs, std::size_t max_statements = SIZE_MAX) {
  for (const Fixture& f : fixtures()) {
    if (f.script.size() > max_statements) continue;
    if (std::string problem = every_instance<P>(f, tally, max_pairs); !problem.empty())
      return problem;
  }
  return {};
}

/// The RapidCheck property: a random mesh from (seed, length), then a composite instance
/// per pick, each under every oracle and its postcondition; the hole flags are carried, so
/// make_hole and remove_face make holes for fill_hole and add_face_to_border.
template <class P>
void random_instances(std::uint64_t seed, std::uint8_t length,
                      const std::vector<std::uint16_t>& picks) {
  CheckedMesh<P> m(CheckOptions{true, false});
  gen::RandomOps ops(seed);  // a random mesh: valid operators only
  for (int i = 0; i < length; ++i) {
    bool invalid = false;
    const Op op = ops.next(m.mesh().rotations(), &invalid);
    if (!invalid) apply_op(m, op);
  }
  HoleFlags holes;
  for (std::uint16_t pick : picks) {
    const CompositeSpec& s = composite_catalog()[pick % kCompositeKinds];
    const std::vector<CompositeOp> all = instances(m.mesh().rotations(), s.kind, 400);
    if (all.empty()) continue;
    const CompositeOp& op = all[(pick / kCompositeKinds) % all.size()];
    try {
      apply_composite(m, op, holes);
    } catch (const TopologyError& e) {
      RC_ASSERT(e.code() == ErrorCode::precondition_failed);
      if (!own_precondition(op.kind, e)) RC_FAIL(to_string(op) + ": " + e.what());
    } catch (const OracleFailure& e) {
      RC_FAIL(to_string(op) + ": " + e.what());
    }
  }
}

}  // namespace topofuzz::composite_checks
