#include "topofuzz/oracles/known_meshes.hpp"

#include <stdexcept>

#include "topofuzz/kernel/builders.hpp"
#include "topofuzz/kernel/kernel.hpp"

namespace topofuzz {

namespace {

Corner after(Index edge, bool plus) {
  return Corner::after(plus ? Dart::plus(EdgeId{edge}) : Dart::minus(EdgeId{edge}));
}
Corner at(Index v) { return Corner::at_vertex(VertexId{v}); }

Script vertices(Index n) { return Script(n, Op::create_vertex()); }

/// A two-sided n-gon (Fig. 5.3): n point-spheres joined into a path, then closed.
Script two_sided_polygon(Index n) {
  Script s = vertices(n);
  s.push_back(Op::insert_edge(at(0), at(1)));
  for (Index i = 1; i + 1 < n; ++i) s.push_back(Op::insert_edge(after(i - 1, false), at(i + 1)));
  s.push_back(Op::insert_edge(after(n - 2, false), after(0, true)));
  return s;
}

/// One vertex and one face, genus g: the loops a1 b1 a2 b2 … with rotation
/// a1+ b1+ a1- b1- a2+ b2+ a2- b2- …
Script one_vertex_one_face(Index g) {
  RotationTarget t;
  t.edge_count = 2 * g;
  t.rotation.assign(1, {});
  for (Index i = 0; i < g; ++i) {
    const EdgeId a{2 * i}, b{2 * i + 1};
    t.rotation[0].insert(t.rotation[0].end(),
                         {Dart::plus(a), Dart::plus(b), Dart::minus(a), Dart::minus(b)});
  }
  return script_from_rotations(t);
}

/// A corner on face `f` of `mesh` (linear policy): the corner after prev(d) for a dart d on f.
Corner corner_on(const LinearMesh& mesh, FaceId f) {
  return Corner::after(mesh.rotations().prev(mesh.faces().some_dart(f)));
}

/// The cube plus `handles` edges, each between corners of two different faces.
Script cube_with_handles(int handles) {
  Script s = script_from_rotations(rotations_from_polygons(8, platonic_faces("cube")));
  LinearMesh mesh;
  apply_script(mesh, s);
  for (int h = 0; h < handles; ++h) {
    // the first two live faces: distinct faces of one component, so the edge adds a handle
    FaceId first{}, second{};
    for (Index i = 0; i < mesh.faces().face_id_bound() && !second.valid(); ++i) {
      if (!mesh.faces().has_face(FaceId{i})) continue;
      if (!first.valid()) {
        first = FaceId{i};
        continue;
      }
      second = FaceId{i};
    }
    const Op op = Op::insert_edge(corner_on(mesh, first), corner_on(mesh, second));
    apply_op(mesh, op);
    s.push_back(op);
  }
  return s;
}

}  // namespace

std::vector<std::vector<Index>> platonic_faces(const std::string& name) {
  if (name == "tetrahedron") return {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  if (name == "cube")
    return {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  if (name == "octahedron")
    return {{0, 2, 4}, {0, 4, 3}, {0, 3, 5}, {0, 5, 2}, {1, 4, 2}, {1, 3, 4}, {1, 5, 3}, {1, 2, 5}};
  if (name == "icosahedron")
    return {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
            {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
            {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  if (name == "dodecahedron")
    return {{0, 1, 2, 3, 4},      {0, 5, 6, 7, 1},      {1, 7, 8, 9, 2},
            {2, 9, 10, 11, 3},    {3, 11, 12, 13, 4},   {4, 13, 14, 5, 0},
            {15, 16, 17, 18, 19}, {15, 19, 14, 13, 12}, {15, 12, 11, 10, 16},
            {16, 10, 9, 8, 17},   {17, 8, 7, 6, 18},    {18, 6, 5, 14, 19}};
  throw std::invalid_argument("no platonic solid named " + name);
}

std::vector<KnownMesh> known_meshes() {
  std::vector<KnownMesh> out;
  auto add = [&](std::string name, std::string source, Script s, Counts c) {
    out.push_back(KnownMesh{std::move(name), std::move(source), std::move(s), c});
  };
  add("point-sphere", "Fig. 2.3", vertices(1), {1, 0, 1, 1, 0});
  {
    Script s = vertices(1);
    s.push_back(Op::insert_edge(at(0), at(0)));
    add("self-loop", "Fig. 2.3", s, {1, 1, 2, 1, 0});
  }
  {
    Script s = vertices(2);
    s.push_back(Op::insert_edge(at(0), at(1)));
    add("line", "Fig. 2.3, Fig. 5.2", s, {2, 1, 1, 1, 0});
  }
  add("triangle manifold", "Fig. 2.3, Fig. 5.3", two_sided_polygon(3), {3, 3, 2, 1, 0});
  for (Index n : {2u, 4u, 5u, 6u, 8u, 16u})
    add("two-sided " + std::to_string(n) + "-gon", "Fig. 2.4, §2.2.1", two_sided_polygon(n),
        {n, n, 2, 1, 0});
  {
    Script s = vertices(4);
    s.push_back(Op::insert_edge(at(0), at(1)));
    s.push_back(Op::insert_edge(after(0, false), at(2)));
    s.push_back(Op::insert_edge(after(1, false), after(0, true)));
    s.push_back(Op::insert_edge(at(3), after(0, true)));
    s.push_back(Op::insert_edge(after(3, true), after(1, true)));
    s.push_back(Op::insert_edge(after(4, true), after(2, true)));
    add("tetrahedron from point-spheres", "Fig. 5.4", s, {4, 6, 4, 1, 0});
  }
  const struct {
    const char* name;
    Index v, e, f;
  } platonic[] = {{"tetrahedron", 4, 6, 4},
                  {"cube", 8, 12, 6},
                  {"octahedron", 6, 12, 8},
                  {"dodecahedron", 20, 30, 12},
                  {"icosahedron", 12, 30, 20}};
  for (const auto& p : platonic)
    add(p.name, "Fig. 2.5, §2.2.2",
        script_from_rotations(rotations_from_polygons(p.v, platonic_faces(p.name))),
        {p.v, p.e, p.f, 1, 0});
  add("cube with one handle edge", "§3.2.2", cube_with_handles(1), {8, 13, 5, 1, 1});
  add("cube with two handle edges", "§3.2.2", cube_with_handles(2), {8, 14, 4, 1, 2});
  {
    // (6,3): one hexagon on two vertices joined by three edges, the same order at both ends
    RotationTarget t;
    t.edge_count = 3;
    t.rotation = {{Dart::plus(EdgeId{0}), Dart::plus(EdgeId{1}), Dart::plus(EdgeId{2})},
                  {Dart::minus(EdgeId{0}), Dart::minus(EdgeId{1}), Dart::minus(EdgeId{2})}};
    add("regular (6,3) torus", "§2.2.3", script_from_rotations(t), {2, 3, 1, 1, 1});
  }
  {
    // (3,6): two triangles on one vertex with three loops, rotation a+ b+ c+ a- b- c-
    RotationTarget t;
    t.edge_count = 3;
    t.rotation = {{Dart::plus(EdgeId{0}), Dart::plus(EdgeId{1}), Dart::plus(EdgeId{2}),
                   Dart::minus(EdgeId{0}), Dart::minus(EdgeId{1}), Dart::minus(EdgeId{2})}};
    add("regular (3,6) torus", "§2.2.3", script_from_rotations(t), {1, 3, 2, 1, 1});
  }
  add("regular (4,4) torus", "§2.2.3, Fig. 2.8", one_vertex_one_face(1), {1, 2, 1, 1, 1});
  for (Index g = 2; g <= 10; ++g)
    add("regular (" + std::to_string(4 * g) + "," + std::to_string(4 * g) + ") genus " +
            std::to_string(g),
        "§2.2.4", one_vertex_one_face(g), {1, 2 * g, 1, 1, g});
  {
    // (4,6) genus 2: K4 with every edge doubled; edge k and k+6 join the same pair.
    const Index d[4][6] = {{2, 14, 16, 0, 12, 4},
                           {6, 18, 13, 20, 8, 1},
                           {19, 3, 15, 7, 10, 22},
                           {9, 11, 17, 5, 23, 21}};
    RotationTarget t;
    t.edge_count = 12;
    t.rotation.assign(4, {});
    for (Index v = 0; v < 4; ++v)
      for (Index i = 0; i < 6; ++i) t.rotation[v].push_back(Dart{d[v][i]});
    add("regular (4,6) genus 2", "§2.2.4, Fig. 2.9", script_from_rotations(t), {4, 12, 6, 1, 2});
  }
  return out;
}

}  // namespace topofuzz
