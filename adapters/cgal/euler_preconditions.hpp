// The documented preconditions of the CGAL::Euler functions (CGAL/boost/graph/Euler_operations.h,
// CGAL 5.5) as predicates on the reference, shared by the adapters that call them: Surface_mesh
// (cgal.cpp) and Polyhedron_3 as a FaceGraph (adapters/cgal-polyhedron/). No CGAL header: the
// one check that needs the library's mesh (collapse_edge's link condition) is a callback.
#pragma once

#include <initializer_list>
#include <string>

#include "topofuzz/composite/composite.hpp"
#include "topofuzz/diff/adapter.hpp"
#include "topofuzz/diff/native.hpp"
#include "topofuzz/kernel/rotation_system.hpp"

namespace topofuzz::cgal {

/// "" when `op` is inside its CGAL::Euler function's documented preconditions on `before`, else
/// the rule it breaks, quoted. `link_condition(d)`: CGAL::Euler::does_satisfy_link_condition on
/// the edge of dart d. With `workarounds`, the calls of known CGAL bugs count as outside
/// (reports/findings/findings.md).
template <class LinkCondition>
std::string euler_precondition(const diff::Surface& before, const CompositeOp& op, bool workarounds,
                               LinkCondition&& link_condition) {
  const RotationSystem& rs = before.rs;
  const Dart d = op.args[0].as_dart();
  // the functions that speak of "the faces incident to h": a border half-edge has none
  auto on_border = [&](std::initializer_list<Dart> ds) {
    for (Dart x : ds)
      if (before.hole(x)) return true;
    return false;
  };
  switch (op.kind) {
    case CompositeKind::split_face: {
      // "\pre h1 and h2 are incident to the same face", "\pre next(h1,g) != h2 and
      // next(h2,g) != h1 (no loop)", h1, h2 the half-edges entering the two corners.
      const Dart in1 = op.args[0].as_corner().dart().rev(),
                 in2 = op.args[1].as_corner().dart().rev();
      if (on_border({in1}))
        return "split_face: \"\\pre h1 and h2 are incident to the same face\" (a border loop is no "
               "face)";
      if (in1 == in2 || rs.phi(in1) == in2 || rs.phi(in2) == in1)
        return "split_face: \"\\pre h1 != h2\" and \"next(h1,g) != h2 and next(h2,g) != h1 (no "
               "loop)\"";
      return "";
    }
    case CompositeKind::join_face: {
      const EdgeId e = op.args[0].as_edge();
      if (on_border({Dart::plus(e), Dart::minus(e)}))
        return "join_face: \"joins the two faces incident to h and opposite(h,g)\" (a border "
               "half-edge has none)";
      if (rs.valence(rs.origin(Dart::plus(e))) < 3 || rs.valence(rs.origin(Dart::minus(e))) < 3)
        return "join_face: \"\\pre out_degree(source(h,g)), g)) >= 3\" and "
               "\"out_degree(target(h,g)) >= 3\"";
      return "";
    }
    case CompositeKind::collapse_edge:
      if (on_border({d, d.rev()}) || diff::face_degree(rs, d) < 4 ||
          diff::face_degree(rs, d.rev()) < 4)
        return "join_vertex: \"\\pre The size of the faces incident to h and opposite(h,g) is at "
               "least 4.\" (a border half-edge has none)";
      return "";
    case CompositeKind::contract_edge: {
      // "\pre g must be a triangulated graph", "\pre does_satisfy_link_condition(e,g) == true";
      // border half-edges are handled ("If h is not a border halfedge, ...").
      for (Index x = 0; x < rs.dart_id_bound(); ++x)
        if (rs.has_dart(Dart{x}) && !before.hole(Dart{x}) && diff::face_degree(rs, Dart{x}) != 3)
          return "collapse_edge: \"\\pre g must be a triangulated graph\"";
      if (!link_condition(d))
        return "collapse_edge: \"\\pre does_satisfy_link_condition(e,g) == true\"";
      return "";
    }
    case CompositeKind::flip_edge: {
      const EdgeId e = op.args[0].as_edge();
      if (on_border({Dart::plus(e), Dart::minus(e)}) || diff::face_degree(rs, Dart::plus(e)) != 3 ||
          diff::face_degree(rs, Dart::minus(e)) != 3)
        return "flip_edge: \"\\pre Both faces incident to h are triangles.\"";
      return "";
    }
    case CompositeKind::remove_center_vertex: {
      // "\pre None of the incident faces of target(h,g) is a hole. There are at least two
      // distinct faces incident to the faces that are incident to target(h,g)."
      bool hole = false;
      rs.for_each_dart_at(op.args[0].as_vertex(), [&](Dart x) { hole = hole || before.hole(x); });
      if (hole)
        return "remove_center_vertex: \"\\pre None of the incident faces of target(h,g) is a "
               "hole.\"";
      if (diff::faces_beyond_star(rs, op.args[0].as_vertex()) < 2)
        return "remove_center_vertex: \"\\pre ... There are at least two distinct faces incident "
               "to "
               "the faces that are incident to target(h,g).\"";
      return "";
    }
    case CompositeKind::add_center_vertex:
      if (on_border({d})) return "add_center_vertex: \"\\pre h is not a border halfedge.\"";
      return "";
    case CompositeKind::split_edge:  // no precondition documented; border edges are fine
      return "";
    case CompositeKind::split_vertex:
      // "\pre target(h1, g) == target(h2, g)", "\pre h1 != h2, that is no antennas": the
      // reference's own; border halfedges are not excluded.
      return "";
    case CompositeKind::join_loop:
      // "\pre The faces incident to h and g are different and have equal number of edges."
      // (and CGAL_precondition(is_border(h1,g) || face(h1, g) != face(h2, g))): the
      // reference's own, which also asks the two loops to share no vertex. A border beside
      // h2's loop is allowed by the documentation but crashes: finding
      // cgal-native-crash-26bfac80, avoided with workarounds
      if (workarounds) {
        bool border = false;
        rs.for_each_dart_of_face(op.args[1].as_dart(),
                                 [&](Dart x) { border = border || before.hole(x.rev()); });
        if (border)
          return "join_loop with a border beside h2's loop: a known CGAL bug, avoided "
                 "(workarounds)";
      }
      return "";
    case CompositeKind::split_loop:
      // "\pre h1, h2, and h3 denote distinct, consecutive halfedges of the graph and form a
      // cycle", "\pre The six faces incident to h1, h2, and h3 are all distinct.": the
      // reference's own, but a border half-edge has no face (null faces are not distinct)
      for (const Operand& x : op.args)
        if (on_border({x.as_dart(), x.as_dart().rev()}))
          return "split_loop: \"\\pre The six faces incident to h1, h2, and h3 are all distinct.\" "
                 "(a border half-edge has none)";
      return "";
    case CompositeKind::make_hole: {
      bool border = false;
      rs.for_each_dart_of_face(d, [&](Dart x) { border = border || before.hole(x.rev()); });
      if (border)
        return "make_hole: \"\\pre None of the incident edges of the face is a border edge.\"";
      return "";
    }
    case CompositeKind::fill_hole:    // "\pre h must be a border halfedge": the reference's own
    case CompositeKind::remove_face:  // "\pre h is not a border halfedge": the reference's own
      return "";
    case CompositeKind::add_face_to_border:
      // "\pre h1 and h2 are border halfedges, h1 != h2, next(h1,g) != h2, h1 and h2 are on the
      // same border": all but next(h1) != h2 are the reference's own
      if (rs.phi(d) == op.args[1].as_dart())
        return "add_face_to_border: \"\\pre next(h1,g) != h2\"";
      return "";
    case CompositeKind::add_vertex_and_face_to_border:
      // "\pre h1 and h2 are border halfedges, h1 != h2, h1 and h2 are on the same border"
      return "";
    default: return "not a native operator of this adapter";
  }
}

}  // namespace topofuzz::cgal
