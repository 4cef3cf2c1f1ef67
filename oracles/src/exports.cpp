#include "topofuzz/oracles/exports.hpp"

#include "topofuzz/kernel/rotation_system.hpp"

namespace topofuzz {

namespace {

std::size_t at(int i) { return static_cast<std::size_t>(i); }

/// Dense renumbering of the live ids, and the polygon faces in Facing order (a face's number
/// is given at its first dart in id order, so faces are numbered in the order of their first
/// darts).
void number(const RotationSystem& rs, ExportNumbering& num) {
  num.vertex.assign(rs.vertex_id_bound(), -1);
  num.edge.assign(rs.edge_id_bound(), -1);
  num.face_of_dart.assign(rs.dart_id_bound(), -1);
  num.vertices = num.edges = num.faces = 0;
  for (Index i = 0; i < rs.vertex_id_bound(); ++i)
    if (rs.has_vertex(VertexId{i})) num.vertex[i] = num.vertices++;
  for (Index i = 0; i < rs.edge_id_bound(); ++i)
    if (rs.has_edge(EdgeId{i})) num.edge[i] = num.edges++;
  for (Index i = 0; i < rs.dart_id_bound(); ++i) {
    if (!rs.has_dart(Dart{i}) || num.face_of_dart[i] != -1) continue;
    rs.for_each_dart_of_face(Dart{i}, [&](Dart d) { num.face_of_dart[d.value] = num.faces; });
    ++num.faces;
  }
}

/// Dense half-edge index of a dart.
int half_edge_of(const ExportNumbering& num, Dart d) {
  return 2 * num.edge[d.edge().value] + (d.is_plus() ? 0 : 1);
}

void fill_winged_edge(const RotationSystem& rs, const ExportNumbering& num, WingedEdgeTable& t) {
  t.face_count = num.faces;
  t.edges.resize(at(num.edges));
  t.vertices.resize(at(num.vertices));
  auto ref = [&](Dart d) { return WingedRef{num.edge[d.edge().value], d.is_plus()}; };
  for (Index i = 0; i < rs.edge_id_bound(); ++i) {
    const EdgeId e{i};
    if (!rs.has_edge(e)) continue;
    const Dart p = Dart::plus(e), m = Dart::minus(e);
    auto& r = t.edges[at(num.edge[i])];  // every field assigned: reused records keep nothing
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
    t.vertices[at(num.vertex[i])] = d.valid() ? ref(d) : WingedRef{-1, true};
  }
}

void fill_dlfl(const RotationSystem& rs, const ExportNumbering& num, DlflStructure& D) {
  // resized, not rebuilt: the faces' and vertices' lists keep their storage between calls
  D.faces.resize(at(num.faces));
  for (DlflFace& f : D.faces) {
    f.boundary.clear();
    f.point_sphere = -1;
  }
  D.edges.resize(at(num.edges));
  D.vertices.resize(at(num.vertices));
  for (auto& list : D.vertices) list.clear();
  int traced = 0;  // faces are numbered at their first dart: face `traced` starts at dart i
  for (Index i = 0; i < rs.dart_id_bound(); ++i) {
    if (!rs.has_dart(Dart{i}) || num.face_of_dart[i] != traced) continue;
    const int f = traced++;
    auto& boundary = D.faces[at(f)].boundary;
    rs.for_each_dart_of_face(Dart{i}, [&](Dart d) {
      const DlflPointer here{f, static_cast<int>(boundary.size())};
      const int e = num.edge[d.edge().value], v = num.vertex[rs.origin(d).value];
      boundary.push_back(DlflItem{e, d.is_plus(), v});
      D.edges[at(e)][d.is_plus() ? 0 : 1] = here;
      D.vertices[at(v)].push_back(here);
    });
  }
  for (Index i = 0; i < rs.vertex_id_bound(); ++i) {
    const VertexId v{i};
    if (!rs.has_vertex(v) || !rs.is_isolated(v)) continue;
    const int dv = num.vertex[i];
    D.vertices[at(dv)].push_back(DlflPointer{static_cast<int>(D.faces.size()), -1});
    D.faces.push_back(DlflFace{{}, dv});
  }
}

void fill_half_edge(const RotationSystem& rs, const ExportNumbering& num, HalfEdgeStructure& H) {
  const auto nh = at(2 * num.edges);
  H.next.resize(nh);  // every entry of a live half-edge assigned below
  H.prev.resize(nh);
  H.twin.resize(nh);
  H.origin.resize(nh);
  H.face.resize(nh);
  H.vertex_halfedge.assign(at(num.vertices), -1);
  H.face_halfedge.assign(at(num.faces), -1);
  for (Index i = 0; i < rs.dart_id_bound(); ++i) {
    const Dart d{i};
    if (!rs.has_dart(d)) continue;
    const auto h = at(half_edge_of(num, d));
    H.next[h] = half_edge_of(num, rs.phi(d));
    H.prev[h] = half_edge_of(num, rs.phi_inverse(d));
    H.twin[h] = half_edge_of(num, d.rev());
    H.origin[h] = num.vertex[rs.origin(d).value];
    H.face[h] = num.face_of_dart[i];
    if (H.face_halfedge[at(H.face[h])] == -1) H.face_halfedge[at(H.face[h])] = static_cast<int>(h);
  }
  for (Index i = 0; i < rs.vertex_id_bound(); ++i) {
    const VertexId v{i};
    if (rs.has_vertex(v) && !rs.is_isolated(v))
      H.vertex_halfedge[at(num.vertex[i])] = half_edge_of(num, rs.first_dart(v));
  }
}

/// One export on a numbering of its own.
template <class Structure, class Fill>
Structure export_one(const RotationSystem& rs, Fill fill) {
  ExportNumbering num;
  number(rs, num);
  Structure out;
  fill(rs, num, out);
  return out;
}

}  // namespace

WingedEdgeTable to_winged_edge(const RotationSystem& rs) {
  return export_one<WingedEdgeTable>(rs, fill_winged_edge);
}

DlflStructure to_dlfl(const RotationSystem& rs) { return export_one<DlflStructure>(rs, fill_dlfl); }

HalfEdgeStructure to_half_edge(const RotationSystem& rs) {
  return export_one<HalfEdgeStructure>(rs, fill_half_edge);
}

void export_all(const RotationSystem& rs, ExportBuffers& out) {
  number(rs, out.numbering);
  fill_winged_edge(rs, out.numbering, out.winged_edge);
  fill_dlfl(rs, out.numbering, out.dlfl);
  fill_half_edge(rs, out.numbering, out.half_edge);
}

}  // namespace topofuzz
