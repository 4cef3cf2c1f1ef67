// OpenMesh's uniform subdividers (OpenMesh/Tools/Subdivider/Uniform), each on a fresh mesh
// built from a soup, for the schemes' differential comparison (docs/schemes.md).
// The mesh headers first: the subdividers' headers do not include what they use.
// clang-format off
#include "openmesh_mesh.hpp"
#include <OpenMesh/Tools/Subdivider/Uniform/CatmullClarkT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/LoopT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/MidpointT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/ModifiedButterFlyT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/Sqrt3InterpolatingSubdividerLabsikGreinerT.hh>
#include <OpenMesh/Tools/Subdivider/Uniform/Sqrt3T.hh>
// clang-format on

#include <chrono>

namespace topofuzz::openmesh::detail {

namespace {

namespace U = OpenMesh::Subdivider::Uniform;

struct Method {
  const char* name;
  const char* scheme;
  bool triangles;  // the subdivider is written for TriMesh
};

// CompositeLoopT and CompositeSqrt3T are left out: they need a mesh type with OpenMesh's
// CompositeTraits (vertex and face positions of their own), not the PolyMesh and TriMesh the
// other subdividers and the adapter use.
constexpr Method kMethods[] = {
    {"OpenMesh::Subdivider::Uniform::CatmullClarkT<PolyMesh>", "catmull_clark", false},
    {"OpenMesh::Subdivider::Uniform::MidpointT<PolyMesh>", "mid_edge", false},
    {"OpenMesh::Subdivider::Uniform::LoopT<TriMesh>", "loop", true},
    {"OpenMesh::Subdivider::Uniform::ModifiedButterflyT<TriMesh>", "loop", true},
    {"OpenMesh::Subdivider::Uniform::Sqrt3T<TriMesh>", "sqrt3", true},
    {"OpenMesh::Subdivider::Uniform::InterpolatingSqrt3LGT<TriMesh>", "sqrt3", true},
};

const Method& method_named(const std::string& name) {
  for (const Method& m : kMethods)
    if (name == m.name) return m;
  throw std::invalid_argument("OpenMesh has no subdivision method " + name);
}

template <class Subdivider, class Mesh>
diff::SoupBuild run(const diff::PolygonSoup& soup, unsigned levels) {
  Mesh m;
  request_status(m);
  diff::SoupBuild b;
  b.added = add_soup(m, soup);
  if (std::find(b.added.begin(), b.added.end(), false) != b.added.end()) return b;  // not built
  Subdivider s;
  const auto start = std::chrono::steady_clock::now();
  s.attach(m);
  b.read = s(levels);  // the subdivider's own success flag
  s.detach();
  b.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  m.garbage_collection();
  b.mesh = view_of(m);
  b.verdicts = verdicts_of(m);
  return b;
}

}  // namespace

std::vector<diff::SubdivisionMethod> om_subdivision_methods() {
  std::vector<diff::SubdivisionMethod> r;
  for (const Method& m : kMethods) r.push_back({m.name, m.scheme});
  return r;
}

std::string om_subdivision_precondition(const std::string& method, const diff::PolygonSoup& soup) {
  const Method& m = method_named(method);
  if (!m.triangles) return "";
  for (std::size_t i = 0; i < soup.faces.size(); ++i)
    if (soup.faces[i].size() != 3)
      return "face " + std::to_string(i) + " has " + std::to_string(soup.faces[i].size()) +
             " sides: the subdivider is written for TriMesh (LoopT: \"Smooth Subdivision Surfaces "
             "Based on Triangles\"; Sqrt3T: Kobbelt's sqrt(3) subdivision of triangle meshes)";
  return "";
}

diff::SoupBuild om_subdivide(const std::string& method, const diff::PolygonSoup& soup,
                             unsigned levels) {
  const std::string& n = method_named(method).name;
  if (n == kMethods[0].name) return run<U::CatmullClarkT<PolyMesh>, PolyMesh>(soup, levels);
  if (n == kMethods[1].name) return run<U::MidpointT<PolyMesh>, PolyMesh>(soup, levels);
  if (n == kMethods[2].name) return run<U::LoopT<TriMesh>, TriMesh>(soup, levels);
  if (n == kMethods[3].name) return run<U::ModifiedButterflyT<TriMesh>, TriMesh>(soup, levels);
  if (n == kMethods[4].name) return run<U::Sqrt3T<TriMesh>, TriMesh>(soup, levels);
  return run<U::InterpolatingSqrt3LGT<TriMesh>, TriMesh>(soup, levels);
}

}  // namespace topofuzz::openmesh::detail
