// The canonical form, the literature's map counts and the bounded-exhaustive enumeration.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>

#include "test_helpers.hpp"
#include "topofuzz/fuzz/exhaust.hpp"
#include "topofuzz/fuzz/random_ops.hpp"
#include "topofuzz/oracles/canonical.hpp"
#include "topofuzz/oracles/known_meshes.hpp"
#include "topofuzz/oracles/map_counts.hpp"

using namespace topofuzz;
using namespace topofuzz::test_names;

namespace {

/// A random valid mesh: `steps` operators of the seeded generator (invalid ones left out).
RotationSystem random_mesh(std::uint64_t seed, int steps, gen::RandomOpsLimits limits = {}) {
  gen::RandomOps ops(seed, limits);
  LinearMesh m;
  for (int i = 0; i < steps; ++i) {
    bool invalid = false;
    const Op op = ops.next(m.rotations(), &invalid);
    if (!invalid) apply_op(m, op);
  }
  return m.rotations();
}

RotationSystem built(const Script& s) {
  LinearMesh m;
  apply_script(m, s);
  return m.rotations();
}

/// `rs` with its live vertices and edges renumbered densely in a random order, each edge's two
/// darts swapped at random: the same map, labelled differently.
RotationSystem relabelled(const RotationSystem& rs, std::mt19937_64& rng) {
  std::vector<Index> vertices, edges;
  for (Index v = 0; v < rs.vertex_id_bound(); ++v)
    if (rs.has_vertex(VertexId{v})) vertices.push_back(v);
  for (Index e = 0; e < rs.edge_id_bound(); ++e)
    if (rs.has_edge(EdgeId{e})) edges.push_back(e);
  std::shuffle(vertices.begin(), vertices.end(), rng);
  std::shuffle(edges.begin(), edges.end(), rng);
  std::vector<Index> new_vertex(rs.vertex_id_bound(), kNoIndex),
      new_dart(rs.dart_id_bound(), kNoIndex);
  for (Index i = 0; i < vertices.size(); ++i) new_vertex[vertices[i]] = i;
  for (Index i = 0; i < edges.size(); ++i) {
    const bool flip = (rng() & 1u) != 0;
    new_dart[2 * edges[i]] = 2 * i + (flip ? 1 : 0);
    new_dart[2 * edges[i] + 1] = 2 * i + (flip ? 0 : 1);
  }
  std::vector<Index> origin(2 * edges.size()), next(2 * edges.size());
  for (Index d = 0; d < rs.dart_id_bound(); ++d) {
    if (!rs.has_dart(Dart{d})) continue;
    origin[new_dart[d]] = new_vertex[rs.origin(Dart{d}).value];
    next[new_dart[d]] = new_dart[rs.next(Dart{d}).value];
  }
  return RotationSystem::from_arrays(static_cast<Index>(vertices.size()), origin, next);
}

/// The mirror image: every rotation reversed.
RotationSystem mirrored(const RotationSystem& rs) {
  std::vector<Index> origin(rs.dart_id_bound()), next(rs.dart_id_bound());
  for (Index d = 0; d < rs.dart_id_bound(); ++d) {
    origin[d] = rs.origin(Dart{d}).value;
    next[d] = rs.prev(Dart{d}).value;
  }
  return RotationSystem::from_arrays(rs.vertex_id_bound(), origin, next);
}

const KnownMesh& known(const std::string& name) {
  static const std::vector<KnownMesh> all = known_meshes();
  for (const KnownMesh& k : all)
    if (k.name == name) return k;
  throw std::invalid_argument(name);
}

std::uint64_t genus0(int n) {  // 2 * 3^n * (2n)! / (n! (n+2)!), exact for n <= 10
  __extension__ typedef unsigned __int128 Big;
  auto factorial = [](int k) {
    Big f = 1;
    for (int i = 2; i <= k; ++i) f *= static_cast<unsigned>(i);
    return f;
  };
  Big x = 2;
  for (int i = 0; i < n; ++i) x *= 3;
  return static_cast<std::uint64_t>(x * factorial(2 * n) / (factorial(n) * factorial(n + 2)));
}

}  // namespace

// ---- canonical form -------------------------------------------------------------------------

RC_GTEST_PROP(Canonical, InvariantUnderRelabelling, ()) {
  const auto seed = *rc::gen::arbitrary<std::uint64_t>();
  const RotationSystem rs = random_mesh(seed, 60);
  std::mt19937_64 rng(seed);
  const RotationSystem other = relabelled(rs, rng);
  RC_ASSERT(canonical_form(rs) == canonical_form(other));
  RC_ASSERT(canonical_form(rs).digest() == canonical_form(other).digest());
  RC_ASSERT(isomorphic(rs, other));
}

TEST(Canonical, KnownMeshesThatDifferHaveDifferentCodes) {
  // Meshes with different counts never share a code; the two tetrahedra (Fig. 5.4 built from
  // point-spheres, and the platonic one) are the same surface and do.
  std::map<std::string, std::vector<const KnownMesh*>> by_digest;
  const auto all = known_meshes();
  std::mt19937_64 rng(7);
  for (const KnownMesh& k : all) {
    const RotationSystem rs = built(k.script);
    const std::string d = canonical_form(rs).digest();
    EXPECT_EQ(d, canonical_form(relabelled(rs, rng)).digest()) << k.name;
    EXPECT_EQ(d.size(), 32u);
    by_digest[d].push_back(&k);
  }
  for (const auto& [d, same] : by_digest)
    for (const KnownMesh* k : same) EXPECT_EQ(k->expected, same.front()->expected) << k->name;
  EXPECT_EQ(canonical_form(built(known("tetrahedron").script)),
            canonical_form(built(known("tetrahedron from point-spheres").script)));
  EXPECT_GE(by_digest.size(), all.size() - 1);
}

TEST(Canonical, PlatonicAutomorphismsAreTheRotationGroups) {
  const std::pair<const char*, std::uint64_t> groups[] = {{"tetrahedron", 12},
                                                          {"cube", 24},
                                                          {"octahedron", 24},
                                                          {"dodecahedron", 60},
                                                          {"icosahedron", 60}};
  for (const auto& [name, order] : groups) {
    const CanonicalForm f = canonical_form(built(known(name).script));
    ASSERT_EQ(f.components.size(), 1u) << name;
    EXPECT_EQ(f.components[0].automorphisms, order) << name;
  }
}

TEST(Canonical, MirrorImagesDifferUnlessReflexible) {
  // The tetrahedron is its own mirror image; some map with 4 edges is not (a chiral map).
  const RotationSystem tet = built(known("tetrahedron").script);
  EXPECT_TRUE(isomorphic(tet, mirrored(tet)));
  const exhaust::Enumeration e = exhaust::enumerate_maps(4);
  std::size_t chiral = 0;
  for (const exhaust::Map& m : e.by_edges[4]) {
    const RotationSystem rs = built(m.build);
    if (!isomorphic(rs, mirrored(rs))) ++chiral;
    EXPECT_TRUE(isomorphic(rs, mirrored(mirrored(rs))));
  }
  EXPECT_GT(chiral, 0u);
}

TEST(Canonical, PointSpheresAndHolesArePartOfTheForm) {
  const RotationSystem loop = built({Op::create_vertex(), Op::insert_edge(at(0), at(0))});
  const RotationSystem loop_and_sphere =
      built({Op::create_vertex(), Op::insert_edge(at(0), at(0)), Op::create_vertex()});
  EXPECT_FALSE(isomorphic(loop, loop_and_sphere));
  EXPECT_EQ(canonical_form(loop_and_sphere).components.size(), 2u);
  HoleFlags holes;
  holes.set_face(loop, P(0), true);
  EXPECT_NE(canonical_form(loop).digest(), canonical_form(loop, holes).digest());
  // The two faces of a loop are exchanged by an automorphism: either one as the hole is the same.
  HoleFlags other;
  other.set_face(loop, M(0), true);
  EXPECT_EQ(canonical_form(loop, holes).digest(), canonical_form(loop, other).digest());
}

TEST(Canonical, LargeMeshesCodeFewRootsAndStayInvariant) {
  // Above kAllRootsUpTo darts the roots are one class of the colour refinement: on an
  // irregular mesh a handful, and the form is still invariant.
  const RotationSystem big = random_mesh(11, 3000, {4, 400});
  ASSERT_GT(big.dart_count(), kAllRootsUpTo);
  std::uint64_t roots = 0;
  const CanonicalForm f = canonical_form(big, HoleFlags{}, &roots);
  EXPECT_LT(roots, big.dart_count() / 20) << roots << " roots of " << big.dart_count();
  std::mt19937_64 rng(3);
  EXPECT_EQ(f, canonical_form(relabelled(big, rng)));
  // Up to kAllRootsUpTo darts every dart is a root; the cube's rotation group acts regularly on
  // its 24 darts, so every root gives the least code.
  const RotationSystem cube = built(known("cube").script);
  roots = 0;
  const CanonicalForm c = canonical_form(cube, HoleFlags{}, &roots);
  EXPECT_EQ(roots, cube.dart_count());
  EXPECT_EQ(c.components[0].automorphisms, cube.dart_count());
}

// ---- the literature ------------------------------------------------------------------------

TEST(MapCounts, RecurrenceAgreesWithTheGenus0FormulaAndA000698) {
  for (int n = 1; n <= 10; ++n) {
    std::uint64_t planar = 0;
    for (int f = 1; f <= n + 1; ++f) planar += rooted_maps(n, f, 0);
    EXPECT_EQ(planar, genus0(n)) << n;
  }
  // OEIS A000698 (shifted): rooted maps with n edges on all orientable surfaces.
  const std::uint64_t all_genera[] = {1, 2, 10, 74, 706, 8162, 110410, 1708394, 29752066};
  for (int n = 0; n <= 8; ++n) {
    std::uint64_t total = 0;
    for (int g = 0; 2 * g <= n; ++g)
      for (int f = 1; f <= n + 1; ++f) total += rooted_maps(n, f, g);
    EXPECT_EQ(total, all_genera[n]) << n;
  }
  // Genus 1 by edges (A006300) and one refined value (A288084: 7 edges, 4 faces, genus 2).
  const std::uint64_t torus[] = {0, 0, 1, 20, 307, 4280, 56914};
  for (int n = 0; n <= 6; ++n) {
    std::uint64_t t = 0;
    for (int f = 1; f <= n; ++f) t += rooted_maps(n, f, 1);
    EXPECT_EQ(t, torus[n]) << n;
  }
  EXPECT_EQ(rooted_maps(7, 4, 2), 66066u);
}

// ---- the enumeration -------------------------------------------------------------------------

TEST(Exhaust, EnumerationEqualsTheLiteratureUpTo6Edges) {
  const exhaust::Enumeration e = exhaust::enumerate_maps(6);
  std::map<std::tuple<int, int, int>, std::uint64_t> rooted;
  std::set<std::string> digests;
  for (int n = 1; n <= 6; ++n)
    for (const exhaust::Map& m : e.by_edges[static_cast<std::size_t>(n)]) {
      rooted[{m.edges, m.faces, m.genus}] += m.rooted();
      ASSERT_EQ(m.edges, n);
      ASSERT_EQ(2 * static_cast<unsigned>(n) % m.automorphisms, 0u);
      if (n <= 5) {
        const RotationSystem rs = built(m.build);
        ASSERT_TRUE(std::all_of(m.build.begin(), m.build.end(), [](const Op& op) {
          return op.kind == OpKind::create_vertex || op.kind == OpKind::insert_edge;
        }));
        ASSERT_EQ(rs.edge_count(), static_cast<std::size_t>(n));
        ASSERT_EQ(count_components(rs), 1u);
        ASSERT_TRUE(digests.insert(canonical_form(rs).digest()).second) << "two isomorphic maps";
      }
    }
  for (int n = 1; n <= 6; ++n)
    for (int g = 0; 2 * g <= n; ++g)
      for (int f = 1; f <= n + 1; ++f) {
        const auto it = rooted.find({n, f, g});
        EXPECT_EQ(it == rooted.end() ? 0u : it->second, rooted_maps(n, f, g))
            << n << " edges, " << f << " faces, genus " << g;
      }
  for (const auto& row : exhaust::count_rows(e)) EXPECT_EQ(row.rooted, row.expected);
}

TEST(Exhaust, EveryInstanceHoldsAndWorkersAgree) {
  const exhaust::Enumeration e = exhaust::enumerate_maps(3);
  exhaust::CheckOptions one;
  one.jobs = 1;
  exhaust::CheckOptions two = one;
  two.jobs = 2;
  const exhaust::CheckResult a = exhaust::check_all(e, one), b = exhaust::check_all(e, two);
  EXPECT_TRUE(a.failures.empty()) << a.failures.front().message;
  EXPECT_TRUE(b.failures.empty());
  EXPECT_EQ(a.instances.insert_edge, b.instances.insert_edge);
  EXPECT_EQ(a.instances.rejected, b.instances.rejected);
  EXPECT_EQ(a.instances.applied(), b.instances.applied());
  // On the maps alone, every ordered pair of corners is an instance: at least sum (2n)^2.
  std::uint64_t pairs = 0;
  for (const auto& level : e.by_edges)
    for (const exhaust::Map& m : level) pairs += 4u * static_cast<unsigned>(m.edges * m.edges);
  EXPECT_GT(a.instances.insert_edge, pairs);
  EXPECT_GT(a.instances.rejected, 0u);
  // The valid cases the libraries get are the applied instances, dismantling aside.
  std::uint64_t dismantle = 0;
  for (const auto& level : e.by_edges)
    for (const exhaust::Map& m : level) dismantle += static_cast<unsigned>(m.edges + m.vertices);
  EXPECT_EQ(exhaust::valid_cases(e, one).size(), a.instances.applied() - dismantle);
}

TEST(Exhaust, ShiftedScriptsBuildBesideEachOther) {
  const Script tri = known("tetrahedron").script;
  Script both = tri;
  const Script second = exhaust::shifted(tri, 4, 6);
  both.insert(both.end(), second.begin(), second.end());
  const RotationSystem rs = built(both);
  EXPECT_EQ(count_components(rs), 2u);
  EXPECT_EQ(rs.edge_count(), 12u);
}

TEST(Exhaust, BadBoundsAreRefused) {
  EXPECT_THROW(exhaust::enumerate_maps(0), std::invalid_argument);
  EXPECT_THROW(exhaust::enumerate_maps(exhaust::kMaxEdges + 1), std::invalid_argument);
}
