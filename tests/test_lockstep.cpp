// The shared lockstep (oracles/lockstep.hpp): every policy and the model in one run, the
// non-throwing rejection path, whole-mesh checks every K operators, and the complexity gate of
// its incremental checks (O(valence + touched face size), not O(mesh), on a counter).
#include <gtest/gtest.h>

#include <stdexcept>

#include "topofuzz/fuzz/campaign.hpp"
#include "topofuzz/oracles/lockstep.hpp"

namespace topofuzz {
namespace {

const std::vector<std::string> kAll = {"implicit", "linear", "balanced", "hybrid"};

/// A triangle on three new vertices; returns the dart of its first edge.
Dart add_triangle(Lockstep& l) {
  const VertexId a = l.create_vertex(), b = l.create_vertex(), c = l.create_vertex();
  const EdgeId ab = l.insert_edge(Corner::at_vertex(a), Corner::at_vertex(b)).edge;
  const EdgeId bc = l.insert_edge(Corner::after(Dart::minus(ab)), Corner::at_vertex(c)).edge;
  l.insert_edge(Corner::after(Dart::minus(bc)), Corner::after(Dart::plus(ab)));
  return Dart::plus(ab);
}

TEST(Lockstep, NamesItsPoliciesAndRefusesUnknownOnes) {
  EXPECT_THROW(Lockstep({"implicit", "quadtree"}), std::invalid_argument);
  EXPECT_THROW(Lockstep(std::vector<std::string>{}), std::invalid_argument);
  Lockstep l({"balanced"});
  EXPECT_EQ(l.create_vertex(), VertexId{0});
}

TEST(Lockstep, ARejectionGoesThroughTheNonThrowingPathAndChangesNothing) {
  Lockstep l(kAll);
  const Dart d = add_triangle(l);
  const RotationSystem before = l.rotations();
  const VertexId busy = l.rotations().origin(d);
  EXPECT_EQ(l.rejection(Op::delete_vertex(busy)), ErrorCode::vertex_not_isolated);
  EXPECT_EQ(l.rejection(Op::delete_edge(EdgeId{99})), ErrorCode::no_such_edge);
  EXPECT_EQ(l.rejection(Op::insert_edge(Corner::at_vertex(busy), Corner::after(d))),
            ErrorCode::corner_not_isolated);
  EXPECT_EQ(l.rejection(Op::delete_edge(d.edge())), std::nullopt);  // valid: not applied
  EXPECT_EQ(l.rotations(), before);
  // the throwing API gives the kernel's message, naming the element
  try {
    l.delete_vertex(busy);
    FAIL() << "DELETEVERTEX on a vertex with darts was accepted";
  } catch (const TopologyError& e) {
    EXPECT_EQ(e.code(), ErrorCode::vertex_not_isolated);
    EXPECT_NE(std::string(e.what()).find(to_string(busy)), std::string::npos) << e.what();
  }
  EXPECT_EQ(l.rotations(), before);
  l.finish();
}

TEST(Lockstep, WholeMeshChecksRunEveryKOperatorsAndAtTheEnd) {
  for (unsigned k : {1u, 3u, 8u}) {
    LockstepOptions o;
    o.check_every = k;
    Lockstep l(kAll, o);
    for (int i = 0; i < 4; ++i) add_triangle(l);  // 24 operators
    EXPECT_EQ(l.operators(), 24u);
    EXPECT_EQ(l.full_checks(), 24u / k) << "K = " << k;
    l.finish();  // one more: every oracle (at K = 1 the implied set comparison waits for it)
    EXPECT_EQ(l.full_checks(), 24u / k + 1u) << "K = " << k;
    l.finish();  // nothing changed since: no other check
    EXPECT_EQ(l.full_checks(), 24u / k + 1u) << "K = " << k;
  }
  LockstepOptions never;
  never.check_every = 0;
  Lockstep l(kAll, never);
  add_triangle(l);
  EXPECT_EQ(l.full_checks(), 0u);
  l.finish();
  EXPECT_EQ(l.full_checks(), 1u);
}

TEST(Lockstep, UncheckedRunsThePoliciesOnly) {
  LockstepOptions o;
  o.checked = false;
  Lockstep l(kAll, o);
  add_triangle(l);
  l.finish();
  EXPECT_EQ(l.full_checks(), 0u);
  EXPECT_EQ(l.local_visits(), 0u);
  EXPECT_EQ(l.rotations().edge_count(), 3u);
}

// The campaign's engines agree: every K, and the per-policy CheckedMesh engine of before,
// run the same sequences without a failure on the correct kernel.
TEST(Lockstep, TheCampaignHoldsAtEveryKAndWithTheEngineOfBefore) {
  for (unsigned k : {0u, 1u, 8u, 32u}) {
    gen::CampaignOptions o;
    o.check_every = k;
    for (std::uint64_t seq = 0; seq < 6; ++seq) {
      const auto choices = gen::random_choices(gen::sequence_seed(5, seq), 150);
      const auto f = gen::run_choices(choices, o);
      EXPECT_FALSE(f) << "K = " << k << ": " << f->oracle << ": " << f->message;
    }
  }
  gen::CampaignOptions old;
  old.per_policy_oracles = true;
  EXPECT_FALSE(gen::run_choices(gen::random_choices(gen::sequence_seed(5, 0), 150), old));
}

/// Incremental-check visits of one chord inserted into a triangle and deleted again, and of
/// one edge joining two triangles and deleted again, on a mesh of `triangles` triangles.
std::uint64_t local_visits_on(int triangles) {
  LockstepOptions o;
  o.check_every = 0;  // no whole-mesh check in between: only the incremental ones are counted
  Lockstep l(kAll, o);
  Dart first{}, last{};
  for (int i = 0; i < triangles; ++i) {
    const Dart d = add_triangle(l);
    if (i == 0) first = d;
    last = d;
  }
  l.reset_local_visits();
  const EdgeId chord = l.insert_edge(Corner::after(first), Corner::after(first)).edge;  // a 1-gon
  l.delete_edge(chord);
  const EdgeId join = l.insert_edge(Corner::after(first), Corner::after(last)).edge;
  l.delete_edge(join);
  const std::uint64_t visits = l.local_visits();
  l.finish();
  return visits;
}

TEST(ComplexityGate, IncrementalChecksCostTheTouchedElementsNotTheMesh) {
  const std::uint64_t small = local_visits_on(4);
  EXPECT_GT(small, 0u);
  for (int t : {64, 1024}) EXPECT_EQ(local_visits_on(t), small) << t << " triangles";
}

}  // namespace
}  // namespace topofuzz
