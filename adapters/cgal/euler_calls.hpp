// The CGAL::Euler functions (CGAL/boost/graph/Euler_operations.h of the installed CGAL) as the
// native operators of an adapter whose mesh is a CGAL FaceGraph: Surface_mesh (cgal.cpp) and
// Polyhedron_3 (adapters/cgal-polyhedron/). Included only by those translation units (it
// includes CGAL); the documented preconditions are in euler_preconditions.hpp.
#pragma once

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/iterator.h>

#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

#include "topofuzz/composite/composite.hpp"
#include "topofuzz/diff/adapter.hpp"
#include "topofuzz/kernel/rotation_system.hpp"

namespace topofuzz::cgal {

/// The catalog entries that CGAL::Euler implements, with the function of each.
inline std::vector<diff::NativeOperator> euler_native_operators() {
  return {
      {CompositeKind::split_face, "CGAL::Euler::split_face"},
      {CompositeKind::join_face, "CGAL::Euler::join_face"},
      {CompositeKind::split_edge, "CGAL::Euler::split_edge"},
      {CompositeKind::collapse_edge, "CGAL::Euler::join_vertex"},
      {CompositeKind::contract_edge, "CGAL::Euler::collapse_edge"},
      {CompositeKind::split_vertex, "CGAL::Euler::split_vertex"},
      {CompositeKind::join_loop, "CGAL::Euler::join_loop"},
      {CompositeKind::split_loop, "CGAL::Euler::split_loop"},
      {CompositeKind::flip_edge, "CGAL::Euler::flip_edge"},
      {CompositeKind::add_center_vertex, "CGAL::Euler::add_center_vertex"},
      {CompositeKind::remove_center_vertex, "CGAL::Euler::remove_center_vertex"},
      {CompositeKind::make_hole, "CGAL::Euler::make_hole"},
      {CompositeKind::fill_hole, "CGAL::Euler::fill_hole"},
      {CompositeKind::remove_face, "CGAL::Euler::remove_face"},
      {CompositeKind::add_face_to_border, "CGAL::Euler::add_face_to_border"},
      {CompositeKind::add_vertex_and_face_to_border, "CGAL::Euler::add_vertex_and_face_to_border"}};
}

/// Repairs what split_loop leaves behind (CGAL::Euler's, and HalfedgeDS_decorator's that it was
/// written after): it moves the halfedges on one side of the cycle to the three copies but sets
/// halfedge() of the copies only, so an old vertex of the cycle may name a halfedge that ends
/// at its copy now. Each such vertex gets a halfedge into it, a border one first (as
/// Surface_mesh keeps them). `cycle`: the three halfedges split_loop was given.
template <class Graph, class H>
void repair_split_loop_halfedges(Graph& g, std::initializer_list<H> cycle) {
  for (H x : cycle) {
    const auto v = target(x, g);
    if (target(halfedge(v, g), g) == v) continue;
    H pick = x;
    for (H y : CGAL::halfedges_around_target(x, g))
      if (is_border(y, g)) pick = y;
    set_halfedge(v, pick, g);
  }
}

/// Applies `op` to `g` with its CGAL::Euler function; `h(d)` is the halfedge_descriptor that
/// plays dart d. Returns the function's name ("" when `op` is none of them). With
/// `workarounds`, repairs what a known CGAL bug leaves behind (split_loop's halfedge(v)).
template <class Graph, class HalfedgeOf>
std::string apply_euler(const CompositeOp& op, const diff::Surface& before, Graph& g,
                        HalfedgeOf&& h, bool workarounds) {
  using H = typename boost::graph_traits<Graph>::halfedge_descriptor;
  std::string route;
  switch (op.kind) {
    case CompositeKind::split_face:  // the new edge runs from target(h1) to target(h2)
      CGAL::Euler::split_face(h(op.args[0].as_corner().dart().rev()),
                              h(op.args[1].as_corner().dart().rev()), g);
      route = "CGAL::Euler::split_face";
      break;
    case CompositeKind::join_face:
      CGAL::Euler::join_face(h(Dart::plus(op.args[0].as_edge())), g);
      route = "CGAL::Euler::join_face";
      break;
    case CompositeKind::split_edge:
      CGAL::Euler::split_edge(h(Dart::plus(op.args[0].as_edge())), g);
      route = "CGAL::Euler::split_edge";
      break;
    case CompositeKind::collapse_edge:  // "removes source(h,g)": h enters origin(d)
      CGAL::Euler::join_vertex(h(op.args[0].as_dart().rev()), g);
      route = "CGAL::Euler::join_vertex";
      break;
    case CompositeKind::contract_edge:  // which end survives is CGAL's choice (rebind)
      CGAL::Euler::collapse_edge(edge(h(op.args[0].as_dart()), g), g);
      route = "CGAL::Euler::collapse_edge";
      break;
    case CompositeKind::flip_edge:
      CGAL::Euler::flip_edge(h(Dart::plus(op.args[0].as_edge())), g);
      route = "CGAL::Euler::flip_edge";
      break;
    case CompositeKind::split_vertex:  // the halfedges after h1 up to h2 go to the new vertex
      CGAL::Euler::split_vertex(h(op.args[0].as_dart()), h(op.args[1].as_dart()), g);
      route = "CGAL::Euler::split_vertex";
      break;
    case CompositeKind::join_loop:  // "The vertices in the cycle of h2 get removed."
      CGAL::Euler::join_loop(h(op.args[0].as_dart()), h(op.args[1].as_dart()), g);
      route = "CGAL::Euler::join_loop";
      break;
    case CompositeKind::split_loop:  // h1, h2, h3 on the first new face, the copies on the second
    {
      const H h1 = h(op.args[0].as_dart()), h2 = h(op.args[1].as_dart()),
              h3 = h(op.args[2].as_dart());
      CGAL::Euler::split_loop(h1, h2, h3, g);
      route = "CGAL::Euler::split_loop";
      // split_loop moves halfedges to the copies but never resets halfedge(v) of the old
      // vertices, which may name one that ends at a copy now: finding
      // cgal-native-disagreement-3917ef70, repaired here with workarounds (a border
      // halfedge into v first, as Surface_mesh keeps them)
      if (workarounds) repair_split_loop_halfedges(g, {h1, h2, h3});
      break;
    }
    case CompositeKind::add_center_vertex:
      CGAL::Euler::add_center_vertex(h(op.args[0].as_dart()), g);
      route = "CGAL::Euler::add_center_vertex";
      break;
    case CompositeKind::remove_center_vertex:  // removes target(h, g)
      CGAL::Euler::remove_center_vertex(h(before.rs.first_dart(op.args[0].as_vertex()).rev()), g);
      route = "CGAL::Euler::remove_center_vertex";
      break;
    case CompositeKind::make_hole:
      CGAL::Euler::make_hole(h(op.args[0].as_dart()), g);
      route = "CGAL::Euler::make_hole";
      break;
    case CompositeKind::fill_hole:
      CGAL::Euler::fill_hole(h(op.args[0].as_dart()), g);
      route = "CGAL::Euler::fill_hole";
      break;
    case CompositeKind::remove_face:
      CGAL::Euler::remove_face(h(op.args[0].as_dart()), g);
      route = "CGAL::Euler::remove_face";
      break;
    case CompositeKind::add_face_to_border:  // joins target(h2) to target(h1); the face on h2
      CGAL::Euler::add_face_to_border(h(op.args[0].as_dart()), h(op.args[1].as_dart()), g);
      route = "CGAL::Euler::add_face_to_border";
      break;
    case CompositeKind::add_vertex_and_face_to_border:
      CGAL::Euler::add_vertex_and_face_to_border(h(op.args[0].as_dart()), h(op.args[1].as_dart()),
                                                 g);
      route = "CGAL::Euler::add_vertex_and_face_to_border";
      break;
    default: return "";
  }
  return route;
}

/// Adapter::native_round with the CGAL::Euler functions on `g`; `h1` and `h2` are the
/// halfedges that play the workload's darts.
template <class Graph, class H>
std::function<void()> euler_round(const std::string& workload, Graph& g, H h1, H h2) {
  // split_edge returns the new halfedge into the new vertex, followed by h1; join_vertex
  // removes its source, the old vertex, so h1 stays and the next round finds it again
  if (workload == "split_collapse")
    return [&g, h1] { CGAL::Euler::join_vertex(CGAL::Euler::split_edge(h1, g), g); };
  // the new edge between the two halves; join_vertex merges them back
  if (workload == "split_vertex_join")
    return [&g, h1, h2] { CGAL::Euler::join_vertex(CGAL::Euler::split_vertex(h1, h2, g), g); };
  // the two diagonals of the quadrilateral of the two triangles: twice is the same edge again
  // churn (bench/bench_churn.cpp): a chord between the targets of h1 and h2, on one face, and
  // its removal; Surface_mesh recycles the removed edge, so the working set stays put
  if (workload == "split_join")
    return [&g, h1, h2] { CGAL::Euler::join_face(CGAL::Euler::split_face(h1, h2, g), g); };
  if (workload == "flip_flip")
    return [&g, h1] {
      CGAL::Euler::flip_edge(h1, g);
      CGAL::Euler::flip_edge(h1, g);
    };
  return {};
}

}  // namespace topofuzz::cgal
