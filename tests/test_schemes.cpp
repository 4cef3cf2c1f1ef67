// The remeshing schemes (schemes/): every scheme's program against its count formula and its
// reference construction, on the known meshes, on random rotation systems with every unusual
// configuration, under every face policy with every oracle after every operator, over
// several levels; the two corner-cutting algorithms against each other; the domain errors;
// and the rules of oracle `scheme` (docs/oracle-rules.md).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "test_helpers.hpp"
#include "topofuzz/diff/compare.hpp"
#include "topofuzz/diff/subdivision.hpp"
#include "topofuzz/formats/export.hpp"
#include "topofuzz/formats/manifold.hpp"
#include "topofuzz/formats/soup.hpp"
#include "topofuzz/fuzz/random_ops.hpp"
#include "topofuzz/fuzz/random_polygon_mesh.hpp"
#include "topofuzz/kernel/kernel.hpp"
#include "topofuzz/oracles/canonical.hpp"
#include "topofuzz/oracles/checked_mesh.hpp"
#include "topofuzz/oracles/known_meshes.hpp"
#include "topofuzz/oracles/lockstep.hpp"
#include "topofuzz/oracles/scheme_reference.hpp"
#include "topofuzz/schemes/schemes.hpp"

namespace topofuzz {
namespace {

using namespace test_names;

bool in_domain(const RotationSystem& rs, SchemeKind k) {
  try {
    require_scheme_domain(rs, k);
    return true;
  } catch (const SchemeDomainError&) {
    return false;
  }
}

template <class P = ImplicitFaces>
Mesh<P> built(const Script& s) {
  Mesh<P> m;
  apply_script(m, s);
  return m;
}

/// A random rotation system of `steps` random operators from `seed` (loops, multi-edges,
/// point-spheres, handles and one face on both sides of an edge all occur).
Script random_script(std::uint64_t seed, int steps, Index max_edges = 14) {
  gen::RandomOps ops(seed, {8, max_edges});
  ImplicitMesh m;
  Script s;
  for (int i = 0; i < steps; ++i) {
    bool invalid = false;
    const Op op = ops.next(m.rotations(), &invalid);
    if (invalid) continue;
    apply_op(m, op);
    s.push_back(op);
  }
  return s;
}

/// The known mesh called `name`.
Script known(const std::string& name) {
  for (const KnownMesh& km : known_meshes())
    if (km.name == name) return km.script;
  ADD_FAILURE() << "no known mesh " << name;
  return {};
}

/// The scheme applied to a copy; the copy's rotations.
RotationSystem schemed(const RotationSystem& rs, SchemeKind k, unsigned levels = 1) {
  ImplicitMesh m(rs);
  for (unsigned i = 0; i < levels; ++i) apply_scheme(m, k);
  return m.rotations();
}

/// The mirror image: every rotation reversed.
RotationSystem mirror(const RotationSystem& rs) {
  std::vector<Index> origin = rs.raw_origin(), next = rs.raw_prev();
  return RotationSystem::from_arrays(rs.vertex_id_bound(), std::move(origin), std::move(next));
}

/// Compacted (dense ids) copy, so that from_arrays-based helpers see no dead slot.
RotationSystem dense(const RotationSystem& rs) {
  ImplicitMesh m(rs);
  m.compact();
  return m.rotations();
}

std::string context(const std::string& mesh, SchemeKind k) {
  return mesh + " / " + std::string(scheme_spec(k).name);
}

TEST(Schemes, CatalogNamesAreUniqueAndFound) {
  EXPECT_EQ(scheme_catalog().size(), kSchemeKinds);
  for (const SchemeSpec& s : scheme_catalog()) {
    ASSERT_NE(find_scheme(s.name), nullptr);
    EXPECT_EQ(find_scheme(s.name)->kind, s.kind);
    EXPECT_EQ(&scheme_spec(s.kind), &s);
  }
  EXPECT_EQ(find_scheme("catmull-clark"), nullptr);
}

// Every known mesh of the book (platonic solids, the unusual manifolds of Fig. 2.3, two-sided
// n-gons, regular tori and genus-g meshes), every scheme in its domain: the counts of the
// formula, the surface kept, the result isomorphic to the reference construction.
TEST(Schemes, KnownMeshesGiveTheFormulaAndTheReference) {
  std::size_t checked = 0;
  for (const KnownMesh& km : known_meshes()) {
    const ImplicitMesh m = built(km.script);
    for (const SchemeSpec& s : scheme_catalog()) {
      if (!in_domain(m.rotations(), s.kind)) continue;
      const RotationSystem after = schemed(m.rotations(), s.kind);
      const Verdict v = check_scheme(m.rotations(), after, s.kind, 1, after.dart_count() < 4000);
      EXPECT_FALSE(v) << context(km.name, s.kind) << ": " << v->to_string();
      ++checked;
    }
  }
  EXPECT_GT(checked, 150u);
}

// Random rotation systems: self-loops, 1-gons and 2-gons, multi-edges, point-spheres, an edge
// with one face on both sides, handles, several components.
TEST(Schemes, RandomRotationSystemsGiveTheFormulaAndTheReference) {
  std::size_t loops = 0, same_face = 0, point_spheres = 0, checked = 0;
  for (std::uint64_t seed = 1; seed <= 300; ++seed) {
    const ImplicitMesh m = built(random_script(seed, 40));
    const RotationSystem& rs = m.rotations();
    for (Index e = 0; e < rs.edge_id_bound(); ++e) {
      if (!rs.has_edge(EdgeId{e})) continue;
      loops += rs.origin(Dart::plus(EdgeId{e})) == rs.target(Dart::plus(EdgeId{e}));
      Dart x = Dart::plus(EdgeId{e});
      bool same = false;
      rs.for_each_dart_of_face(x, [&](Dart y) { same |= y == Dart::minus(EdgeId{e}); });
      same_face += same;
    }
    point_spheres += rs.isolated_vertex_count();
    for (const SchemeSpec& s : scheme_catalog()) {
      if (!in_domain(rs, s.kind)) continue;
      const RotationSystem after = schemed(rs, s.kind);
      const Verdict v = check_scheme(rs, after, s.kind);
      ASSERT_FALSE(v) << "seed " << seed << " / " << s.name << ": " << v->to_string();
      ++checked;
    }
  }
  // the configurations the schemes are meant to survive did occur
  EXPECT_GT(loops, 50u);
  EXPECT_GT(same_face, 50u);
  EXPECT_GT(point_spheres, 20u);
  EXPECT_GT(checked, 1500u);
}

template <class P>
void every_oracle_after_every_operator() {
  for (std::uint64_t seed = 1; seed <= 25; ++seed) {
    const Script script = random_script(seed, 30, 10);
    const RotationSystem before = built(script).rotations();
    for (const SchemeSpec& s : scheme_catalog()) {
      if (!in_domain(before, s.kind)) continue;
      CheckedMesh<P> cm;
      apply_script(cm, script);
      ASSERT_NO_THROW(apply_scheme(cm, s.kind)) << "seed " << seed << " / " << s.name;
      const Verdict v = check_scheme(before, cm.mesh().rotations(), s.kind);
      ASSERT_FALSE(v) << "seed " << seed << " / " << s.name << ": " << v->to_string();
    }
  }
}
TEST(Schemes, EveryOracleHoldsAfterEveryOperatorImplicit) {
  every_oracle_after_every_operator<ImplicitFaces>();
}
TEST(Schemes, EveryOracleHoldsAfterEveryOperatorLinear) {
  every_oracle_after_every_operator<LinearFaces>();
}
TEST(Schemes, EveryOracleHoldsAfterEveryOperatorBalanced) {
  every_oracle_after_every_operator<BalancedFaces>();
}
TEST(Schemes, EveryOracleHoldsAfterEveryOperatorHybrid) {
  every_oracle_after_every_operator<HybridFaces>();
}

// The campaign's engine: the four policies and the model in lockstep, whole-mesh oracles
// every 8 operators and at the end, through every scheme's program.
TEST(Schemes, EveryOracleHoldsInTheLockstepOfTheFourPolicies) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Script script = random_script(seed, 30, 10);
    const RotationSystem before = built(script).rotations();
    for (const SchemeSpec& s : scheme_catalog()) {
      if (!in_domain(before, s.kind)) continue;
      LockstepOptions o;
      o.check_every = 8;
      Lockstep lock({"implicit", "linear", "balanced", "hybrid"}, o);
      apply_script(lock, script);
      ASSERT_NO_THROW(apply_scheme(lock, s.kind)) << "seed " << seed << " / " << s.name;
      ASSERT_NO_THROW(lock.finish()) << "seed " << seed << " / " << s.name;
      const Verdict v = check_scheme(before, lock.rotations(), s.kind);
      ASSERT_FALSE(v) << "seed " << seed << " / " << s.name << ": " << v->to_string();
    }
  }
}

// Both remeshing algorithms of §11.5 give the same mesh (the book's claim), with the back
// corner chosen as the reading guide says; the tetrahedron gives F = 14 and genus 0.
TEST(Schemes, TheTwoCornerCuttingAlgorithmsAgree) {
  for (const KnownMesh& km : known_meshes()) {
    const RotationSystem rs = built(km.script).rotations();
    EXPECT_TRUE(
        isomorphic(schemed(rs, SchemeKind::doo_sabin), schemed(rs, SchemeKind::doo_sabin_2)))
        << km.name;
  }
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    const RotationSystem rs = built(random_script(seed, 40)).rotations();
    EXPECT_TRUE(
        isomorphic(schemed(rs, SchemeKind::doo_sabin), schemed(rs, SchemeKind::doo_sabin_2)))
        << "seed " << seed;
  }
  const RotationSystem r =
      schemed(built(known("tetrahedron")).rotations(), SchemeKind::doo_sabin_2);
  EXPECT_EQ(r.vertex_count(), 12u);
  EXPECT_EQ(count_faces(r), 14u);
  EXPECT_EQ(genus(r), 0u);
}

// k levels: the closed form equals k one-level predictions, and the program's result after
// k levels is what the formula and the reference iterated k times give.
TEST(Schemes, IteratedLevelsFollowTheClosedForm) {
  for (const SchemeSpec& s : scheme_catalog())
    for (std::uint64_t seed = 1; seed <= 60; ++seed) {
      const RotationSystem rs = built(random_script(seed, 30, 8)).rotations();
      if (!in_domain(rs, s.kind)) continue;
      const EulerSummary e = euler_summary(rs);
      const long long p = static_cast<long long>(rs.isolated_vertex_count());
      Counts stepwise = e.totals;
      for (unsigned k = 1; k <= 6; ++k) {
        stepwise = predict_scheme_counts(s.kind, stepwise, p, 1);
        EXPECT_EQ(predict_scheme_counts(s.kind, e.totals, p, k), stepwise) << s.name << " k=" << k;
      }
      const unsigned levels = rs.dart_count() < 12 ? 3 : 2;
      const RotationSystem after = schemed(rs, s.kind, levels);
      const Verdict v = check_scheme(rs, after, s.kind, levels, after.dart_count() < 3000);
      EXPECT_FALSE(v) << "seed " << seed << ": " << v->to_string();
    }
}

// The references against each other by Conway's identities: Catmull-Clark is the dual of
// Doo-Sabin (o = daa), kis of the dual twice is the dual of truncation... and the dual is an
// involution.
TEST(Schemes, TheReferencesAgreeWithConwaysIdentities) {
  for (std::uint64_t seed = 1; seed <= 150; ++seed) {
    const RotationSystem rs = dense(built(random_script(seed, 40)).rotations());
    EXPECT_TRUE(isomorphic(reference_dual(reference_dual(rs)), rs)) << seed;
    EXPECT_TRUE(isomorphic(reference_scheme(rs, SchemeKind::catmull_clark),
                           reference_dual(reference_scheme(rs, SchemeKind::doo_sabin))))
        << seed;
    // ambo of the dual is ambo (a = ad)
    EXPECT_TRUE(isomorphic(reference_ambo(reference_dual(rs)), reference_ambo(rs))) << seed;
  }
}

TEST(Schemes, LoopAndSqrt3RejectAFaceThatIsNoTriangleAndChangeNothing) {
  {
    ImplicitMesh m = built(known("cube"));
    const ImplicitMesh before = m;
    for (SchemeKind k : {SchemeKind::loop, SchemeKind::sqrt3}) {
      try {
        apply_scheme(m, k);
        ADD_FAILURE() << "a cube is not a triangle mesh";
      } catch (const SchemeDomainError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("needs triangles"), std::string::npos) << what;
        EXPECT_NE(what.find("has 4 sides"), std::string::npos) << what;
        EXPECT_NE(what.find("the face of dart"), std::string::npos) << what;
      }
      EXPECT_TRUE(m == before);
    }
  }
}

TEST(Schemes, PositionsFollowTheNewVertices) {
  {
    for (const SchemeSpec& s : scheme_catalog()) {
      if (s.triangles_only) continue;
      ImplicitMesh m = built(known("cube"));
      Positions pos;
      for (Index v = 0; v < m.rotations().vertex_id_bound(); ++v)
        pos.push_back({double(v & 1), double((v >> 1) & 1), double((v >> 2) & 1)});
      apply_scheme(m, s.kind, &pos);
      ASSERT_GE(pos.size(), m.rotations().vertex_id_bound()) << s.name;
      // every live vertex has a finite position inside the old hull [0, 1]^3
      for (Index v = 0; v < m.rotations().vertex_id_bound(); ++v) {
        if (!m.rotations().has_vertex(VertexId{v})) continue;
        for (double x : pos[v]) {
          EXPECT_GE(x, -1e-9) << s.name << " v" << v;
          EXPECT_LE(x, 1 + 1e-9) << s.name << " v" << v;
        }
      }
    }
  }
}

// High genus from real data: cheese.off of the CGAL data set (genus 133, holes none), every
// scheme its domain allows, counts and surface, and (outside the sanitizers) the reference.
TEST(Schemes, CheeseOfGenus133) {
  const char* dir = std::getenv("TOPOFUZZ_CGAL_MESHES");
  if (!dir)
    GTEST_SKIP() << "TOPOFUZZ_CGAL_MESHES is not set (ctest sets it to the unpacked data/meshes of "
                    "libcgal-demo; make test fails on any skip)";
  auto m = analyse_soup(read_soup_file(std::string(dir) + "/cheese.off"));
  ASSERT_TRUE(m.valid);
  ASSERT_EQ(m.holes, 0u);
  const RotationSystem rs = bulk_build(std::move(m));
  ASSERT_EQ(genus(rs), 133u);
  for (const SchemeSpec& s : scheme_catalog()) {
    if (!in_domain(rs, s.kind)) continue;
    const RotationSystem after = schemed(rs, s.kind);
    const Verdict v = check_scheme(rs, after, s.kind, 1, !test_scale::kSanitized);
    EXPECT_FALSE(v) << s.name << ": " << v->to_string();
    EXPECT_EQ(genus(after), 133u) << s.name;
  }
}

// ---- oracle `scheme`: each rule's negative test ---------------------------------------

TEST(SchemeRules, Counts) {
  const RotationSystem rs = built(known("tetrahedron")).rotations();
  const Verdict v = check_scheme(rs, rs, SchemeKind::catmull_clark);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->rule, "counts");
}

TEST(SchemeRules, Surface) {
  // a two-sided 2-gon (V E F = 2 2 2, a sphere) against a one-vertex torus plus a
  // point-sphere: the dual's counts (2 2 2), another surface
  ImplicitMesh two_gon;
  two_gon.create_vertex();
  two_gon.create_vertex();
  two_gon.insert_edge(at(0), at(1));
  two_gon.insert_edge(after(P(0)), after(M(0)));
  ImplicitMesh torus;
  torus.create_vertex();
  torus.insert_edge(at(0), at(0));
  torus.insert_edge(after(P(0)), after(M(0)));
  torus.create_vertex();
  ASSERT_EQ(genus(torus.rotations()), 1u);
  const Verdict v = check_scheme(two_gon.rotations(), torus.rotations(), SchemeKind::dual);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->rule, "surface");
}

TEST(SchemeRules, Reference) {
  // the mirror image of a chiral result: the same counts and surface, not isomorphic
  bool found = false;
  for (std::uint64_t seed = 1; seed <= 50 && !found; ++seed) {
    const RotationSystem rs = built(random_script(seed, 40)).rotations();
    const RotationSystem r = dense(schemed(rs, SchemeKind::catmull_clark));
    const RotationSystem mirrored = mirror(r);
    if (isomorphic(r, mirrored)) continue;
    found = true;
    ASSERT_FALSE(check_scheme(rs, r, SchemeKind::catmull_clark));
    const Verdict v = check_scheme(rs, mirrored, SchemeKind::catmull_clark);
    ASSERT_TRUE(v);
    EXPECT_EQ(v->rule, "reference");
  }
  EXPECT_TRUE(found);
}

// Random mesh -> scheme -> counts, surface and reference; shrinks to a short operator list.
RC_GTEST_PROP(SchemeProperties, RandomMeshSchemeGivesTheFormulaAndTheReference,
              (std::uint64_t seed, std::uint8_t steps)) {
  const RotationSystem rs = built(random_script(seed, steps % 48)).rotations();
  for (const SchemeSpec& s : scheme_catalog()) {
    if (!in_domain(rs, s.kind)) continue;
    const Verdict v = check_scheme(rs, schemed(rs, s.kind), s.kind);
    RC_ASSERT(!v);
  }
}

// ---- the differential engine of the schemes (diff/subdivision.hpp) --------------------

/// A planted library: its "subdivision" is the topofuzz scheme itself, or that with a defect:
/// the result mirrored, one face's edge deleted, a crash.
class PlantedSubdivider final : public diff::NativeOnlyAdapter {
 public:
  explicit PlantedSubdivider(std::string defect)
      : NativeOnlyAdapter("planted"), defect_(std::move(defect)) {}
  std::string name() const override { return "planted"; }
  std::string version() const override { return "planted " + defect_; }
  diff::Capabilities capabilities() const override { return {}; }
  void clear() override {}
  void load(const RotationSystem&) override {}
  std::vector<diff::SubdivisionMethod> subdivision_methods() const override {
    return {{"planted::catmull_clark", "catmull_clark"}};
  }
  diff::SoupBuild subdivide(const std::string&, const diff::PolygonSoup& soup,
                            unsigned levels) override {
    Soup s;
    s.positions = soup.positions;
    s.faces = soup.faces;
    s.face_lines.assign(s.faces.size(), 0);
    s.format = "off";
    ImplicitMesh m(bulk_build(analyse_soup(s)));
    for (unsigned k = 0; k < levels; ++k) apply_scheme(m, SchemeKind::catmull_clark);
    m.compact();
    if (defect_ == "crash") std::abort();
    RotationSystem r = m.rotations();
    if (defect_ == "mirror") r = mirror(r);
    if (defect_ == "lost_edge") {
      ImplicitMesh broken(r);
      broken.delete_edge(EdgeId{0});
      broken.compact();
      r = broken.rotations();
    }
    diff::SoupBuild b;
    b.added.assign(soup.faces.size(), true);
    b.mesh = diff::reference_view(r);
    return b;
  }

 private:
  std::string defect_;
};

diff::PolygonSoup soup_of(const RotationSystem& rs) {
  diff::PolygonSoup soup;
  for (const auto& f : export_polygons(rs, PolygonExport{}))
    soup.faces.emplace_back(f.begin(), f.end());
  for (Index v = 0; v < rs.vertex_count(); ++v) soup.positions.push_back({double(v), 0, 0});
  return soup;
}

TEST(SchemeDifferential, PlantedDefectsAreTold) {
  const RotationSystem cube = dense(built(known("cube")).rotations());
  const diff::PolygonSoup soup = soup_of(cube);
  const diff::SubdivisionMethod method{"planted::catmull_clark", "catmull_clark"};
  auto outcome = [&](const std::string& defect, unsigned levels) {
    diff::SubdivisionOptions o;
    o.levels = levels;
    o.timeout_seconds = 30;
    return diff::compare_subdivision(
        [defect] { return std::make_unique<PlantedSubdivider>(defect); }, method, "cube", cube,
        soup, o);
  };
  const auto good = outcome("none", 2);
  EXPECT_EQ(good.outcome, "agrees") << good.detail;
  EXPECT_EQ(good.got, good.expected);
  EXPECT_EQ(good.expected.F, 96);
  EXPECT_FALSE(good.outside);
  // the mirror image of a chiral result (the cube's is reflexible): a polygon mesh found among
  // random ones
  bool chiral = false;
  for (std::uint64_t seed = 1; seed <= 300 && !chiral; ++seed) {
    const RotationSystem rs = gen::random_polygon_mesh(seed, 30, false);
    ASSERT_EQ(polygon_mesh_problem(rs), "") << seed;
    const RotationSystem cc = dense(schemed(rs, SchemeKind::catmull_clark));
    if (isomorphic(cc, mirror(cc))) continue;
    chiral = true;
    diff::SubdivisionOptions o;
    o.timeout_seconds = 30;
    const auto mirrored =
        diff::compare_subdivision([] { return std::make_unique<PlantedSubdivider>("mirror"); },
                                  method, "chiral", rs, soup_of(rs), o);
    EXPECT_EQ(mirrored.outcome, "differs");
    EXPECT_NE(mirrored.detail.find("mirror image"), std::string::npos) << mirrored.detail;
  }
  EXPECT_TRUE(chiral);
  const auto lost = outcome("lost_edge", 1);
  EXPECT_EQ(lost.outcome, "differs");
  EXPECT_NE(lost.detail.find("counts"), std::string::npos) << lost.detail;
  const auto crash = outcome("crash", 1);
  EXPECT_EQ(crash.outcome, "crash");
  EXPECT_NE(crash.detail.find("Abort"), std::string::npos) << crash.detail;
}

}  // namespace
}  // namespace topofuzz
