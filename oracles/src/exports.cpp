#include "topofuzz/oracles/exports.hpp"

#include "topofuzz/kernel/rotation_system.hpp"

namespace topofuzz {

namespace {

/// Dense renumbering of the live ids, and the polygon faces in Facing order.
struct Numbering {
  std::vector<int> vertex, edge, face_of_dart;
  int vertices = 0, edges = 0, faces = 0;

  explicit Numbering(const RotationSystem& rs)
      : vertex(rs.vertex_id_bound(), -1),
        edge(rs.edge_id_bound(), -1),
        face_of_dart(rs.dart_id_bound(), -1) {
    for (Index i = 0; i < rs.vertex_id_bound(); ++i)
      if (rs.has_vertex(VertexId{i})) vertex[i] = vertices++;
    for (Index i = 0; i < rs.edge_id_bound(); ++i)
      if (rs.has_edge(EdgeId{i})) edge[i] = edges++;
    for (Index i = 0; i < rs.dart_id_bound(); ++i) {
      if (!rs.has_dart(Dart{i}) || face_of_dart[i] != -1) continue;
      rs.for_each_dart_of_face(Dart{i}, [&](Dart d) { face_of_dart[d.value] = faces; });
      ++faces;
    }
  }
  /// Dense half-edge index of a dart.
  [[nodiscard]] int half_edge(Dart d) const { return 2 * edge[d.edge().value] + (d.is_plus() ? 0 : 1); }
};

}  // namespace

WingedEdgeTable to_winged_edge(const RotationSystem& rs) {
  const Numbering num(rs);
  WingedEdgeTable t;
  t.face_count = num.faces;
  t.edges.resize(static_cast<std::size_t>(num.edges));
  t.vertices.resize(static_cast<std::size_t>(num.vertices));
  auto ref = [&](Dart d) { return WingedRef{num.edge[d.edge().value], d.is_plus()}; };
  for (Index i = 0; i < rs.edge_id_bound(); ++i) {
    const EdgeId e{i};
    if (!rs.has_edge(e)) continue;
    const Dart p = Dart::plus(e), m = Dart::minus(e);
    auto& r = t.edges[static_cast<std::size_t>(num.edge[i])];
    r.vstart = num.vertex[rs.origin(p).value];
    r.vend = num.vertex[rs.origin(m).value];
    r.nccw = ref(rs.next(p));
    r.pcw = ref(rs.prev(p));
    r.ncw = ref(rs.next(m));
    r.pccw = ref(rs.prev(m));
    r.fccw = num.face_of_dart[p.value];
    r.fcw = num.face_of_dart[m.value];
  }
  for (Index i = 0; i < rs.vertex_id_bound(); ++i) {
    const VertexId v{i};
    if (!rs.has_vertex(v)) continue;
    const Dart d = rs.first_dart(v);
    t.vertices[static_cast<std::size_t>(num.vertex[i])] = d.valid() ? ref(d) : WingedRef{-1, true};
  }
  return t;
}

DlflStructure to_dlfl(const RotationSystem& rs) {
  const Numbering num(rs);
  DlflStructure D;
  D.faces.resize(static_cast<std::size_t>(num.faces));
  D.edges.resize(static_cast<std::size_t>(num.edges));
  D.vertices.resize(static_cast<std::size_t>(num.vertices));
  std::vector<bool> done(static_cast<std::size_t>(num.faces), false);
  for (Index i = 0; i < rs.dart_id_bound(); ++i) {
    if (!rs.has_dart(Dart{i})) continue;
    const int f = num.face_of_dart[i];
    if (done[static_cast<std::size_t>(f)]) continue;
    done[static_cast<std::size_t>(f)] = true;
    auto& boundary = D.faces[static_cast<std::size_t>(f)].boundary;
    rs.for_each_dart_of_face(Dart{i}, [&](Dart d) {
      const DlflPointer here{f, static_cast<int>(boundary.size())};
      const int e = num.edge[d.edge().value], v = num.vertex[rs.origin(d).value];
      boundary.push_back(DlflItem{e, d.is_plus(), v});
      D.edges[static_cast<std::size_t>(e)][d.is_plus() ? 0 : 1] = here;
      D.vertices[static_cast<std::size_t>(v)].push_back(here);
    });
  }
  for (Index i = 0; i < rs.vertex_id_bound(); ++i) {
    const VertexId v{i};
    if (!rs.has_vertex(v) || !rs.is_isolated(v)) continue;
    const int dv = num.vertex[i];
    D.vertices[static_cast<std::size_t>(dv)].push_back(
        DlflPointer{static_cast<int>(D.faces.size()), -1});
    D.faces.push_back(DlflFace{{}, dv});
  }
  return D;
}

HalfEdgeStructure to_half_edge(const RotationSystem& rs) {
  const Numbering num(rs);
  HalfEdgeStructure H;
  const auto nh = static_cast<std::size_t>(2 * num.edges);
  H.next.resize(nh);
  H.prev.resize(nh);
  H.twin.resize(nh);
  H.origin.resize(nh);
  H.face.resize(nh);
  H.vertex_halfedge.assign(static_cast<std::size_t>(num.vertices), -1);
  H.face_halfedge.assign(static_cast<std::size_t>(num.faces), -1);
  for (Index i = 0; i < rs.dart_id_bound(); ++i) {
    const Dart d{i};
    if (!rs.has_dart(d)) continue;
    const auto h = static_cast<std::size_t>(num.half_edge(d));
    H.next[h] = num.half_edge(rs.phi(d));
    H.prev[h] = num.half_edge(rs.phi_inverse(d));
    H.twin[h] = num.half_edge(d.rev());
    H.origin[h] = num.vertex[rs.origin(d).value];
    H.face[h] = num.face_of_dart[i];
    if (H.face_halfedge[static_cast<std::size_t>(H.face[h])] == -1)
      H.face_halfedge[static_cast<std::size_t>(H.face[h])] = static_cast<int>(h);
  }
  for (Index i = 0; i < rs.vertex_id_bound(); ++i) {
    const VertexId v{i};
    if (rs.has_vertex(v) && !rs.is_isolated(v))
      H.vertex_halfedge[static_cast<std::size_t>(num.vertex[i])] = num.half_edge(rs.first_dart(v));
  }
  return H;
}

}  // namespace topofuzz
