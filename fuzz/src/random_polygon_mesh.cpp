#include "topofuzz/fuzz/random_polygon_mesh.hpp"

#include <random>
#include <string>
#include <vector>

#include "topofuzz/composite/composite.hpp"
#include "topofuzz/formats/export.hpp"
#include "topofuzz/kernel/kernel.hpp"
#include "topofuzz/oracles/known_meshes.hpp"

namespace topofuzz::gen {

namespace {

bool valences_at_least_3(const RotationSystem& rs) {
  for (Index v = 0; v < rs.vertex_id_bound(); ++v)
    if (rs.has_vertex(VertexId{v}) && rs.valence(VertexId{v}) < 3) return false;
  return true;
}

}  // namespace

RotationSystem random_polygon_mesh(std::uint64_t seed, unsigned moves, bool triangles) {
  std::mt19937_64 rng(seed);
  auto pick = [&](std::size_t n) {
    return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
  };
  static const char* const kTriangleBases[] = {"tetrahedron", "octahedron", "icosahedron"};
  static const char* const kBases[] = {"tetrahedron", "cube", "octahedron", "dodecahedron",
                                       "icosahedron"};
  const std::string base = triangles ? kTriangleBases[pick(3)] : kBases[pick(5)];
  ImplicitMesh m;
  for (const KnownMesh& km : known_meshes())
    if (km.name == base) apply_script(m, km.script);
  for (unsigned i = 0; i < moves; ++i) {
    const RotationSystem& rs = m.rotations();
    std::vector<EdgeId> edges;
    for (Index e = 0; e < rs.edge_id_bound(); ++e)
      if (rs.has_edge(EdgeId{e})) edges.push_back(EdgeId{e});
    const EdgeId e = edges[pick(edges.size())];
    const Dart d = pick(2) ? Dart::plus(e) : Dart::minus(e);
    CompositeOp op;
    switch (pick(triangles ? 3 : 5)) {
      case 0: op = {CompositeKind::flip_edge, {Operand::edge(e)}}; break;
      case 1: op = {CompositeKind::split_edge_and_faces, {Operand::edge(e)}}; break;
      case 2: op = {CompositeKind::add_center_vertex, {Operand::dart(d)}}; break;
      case 3: {  // a chord between d's origin and a corner two or more steps along its face
        Dart x = rs.phi(rs.phi(d));
        for (std::size_t k = pick(3); k > 0; --k) x = rs.phi(x);
        op = {CompositeKind::split_face,
              {Operand::corner(Corner::after(rs.prev(d))),
               Operand::corner(Corner::after(rs.prev(x)))}};
        break;
      }
      default: op = {CompositeKind::join_face, {Operand::edge(e)}}; break;
    }
    Script program;
    try {
      program = expand(rs, op);
    } catch (const std::exception&) {
      continue;  // its preconditions do not hold here
    }
    ImplicitMesh next = m;
    apply_script(next, program);
    if (!valences_at_least_3(next.rotations()) || !polygon_mesh_problem(next.rotations()).empty())
      continue;
    if (triangles) {
      bool all = true;
      for (Index x = 0; x < next.rotations().dart_id_bound() && all; ++x)
        if (next.rotations().has_dart(Dart{x}))
          all = next.rotations().face_degree_by_tracing(Dart{x}) == 3;
      if (!all) continue;
    }
    m = std::move(next);
  }
  m.compact();
  return m.rotations();
}

}  // namespace topofuzz::gen
