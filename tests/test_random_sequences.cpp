// Seeded random sequences: at least 10^5 operators per face policy against the adjacency
// model, with every oracle after every operator (CheckedMesh), covering every case of
// INSERTEDGE and DELETEEDGE and every kind of rejection.
#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <optional>

#include "test_helpers.hpp"
#include "topofuzz/fuzz/random_ops.hpp"
#include "topofuzz/oracles/checked_mesh.hpp"

namespace topofuzz {
namespace {

// 10^5 operators per policy; a quarter of that under ASan + UBSan (the debug preset), where
// every operator costs about 30 times more and the release and clang runs cover the rest.
constexpr std::uint64_t kOperators = test_scale::kSanitized ? 25000 : 100000;
/// Each case must occur at least this often: 1000 in 10^5 operators.
constexpr std::uint64_t kEachCase = kOperators / 100;
// Ids are never reused, so arrays grow with a mesh's history; sequences restart from the
// empty mesh after this many operators, as fuzz inputs do.
constexpr std::uint64_t kPerSequence = 1000;

struct Tally {
  std::map<InsertCase, std::uint64_t> inserts;
  std::map<DeleteCase, std::uint64_t> deletes;
  std::uint64_t same_gap = 0, self_loops = 0, rejected = 0, vertex_ops = 0, accepted = 0;
};

template <class P>
Tally run(std::uint64_t seed, std::uint64_t operators) {
  Tally t;
  std::optional<CheckedMesh<P>> fresh;
  gen::RandomOps ops(seed);
  std::vector<Op> history;
  fresh.emplace();
  for (std::uint64_t i = 0; i < operators; ++i) {
    if (i % kPerSequence == 0 && i > 0) {
      fresh.emplace();
      history.clear();
    }
    CheckedMesh<P>& checked = *fresh;
    const RotationSystem& rs = checked.mesh().rotations();
    bool invalid = false;
    const Op op = ops.next(rs, &invalid);
    if (op.kind == OpKind::insert_edge && !invalid) {
      t.inserts[predict_insert(rs, op.c1, op.c2).kind]++;
      if (op.c1 == op.c2) ++t.same_gap;
      if (rs.corner_vertex(op.c1) == rs.corner_vertex(op.c2)) ++t.self_loops;
    } else if (op.kind == OpKind::delete_edge && !invalid) {
      t.deletes[predict_delete(rs, op.edge).kind]++;
    } else if (!invalid) {
      ++t.vertex_ops;
    }
    try {
      apply_op(checked, op);
      if (invalid) ADD_FAILURE() << "accepted invalid " << to_string(op) << " at step " << i;
      ++t.accepted;
    } catch (const TopologyError&) {
      if (!invalid) ADD_FAILURE() << "rejected valid " << to_string(op) << " at step " << i;
      ++t.rejected;
    } catch (const OracleFailure& f) {
      std::string trail;
      for (std::size_t k = history.size() > 30 ? history.size() - 30 : 0; k < history.size(); ++k)
        trail += "  " + to_string(history[k]) + "\n";
      ADD_FAILURE() << "seed " << seed << " step " << i << ": " << to_string(op) << "\n"
                    << f.what() << "\nstatements of this sequence so far (last 30):\n"
                    << trail;
      return t;
    }
    if (!invalid) history.push_back(op);
  }
  return t;
}

template <class P>
void run_policy() {
  const Tally t = run<P>(20261213, kOperators);
  EXPECT_GE(t.accepted + t.rejected, kOperators);
  // the sequence really exercised every case
  for (auto c : {InsertCase::split_face, InsertCase::add_handle, InsertCase::join_components})
    EXPECT_GT(t.inserts.count(c) ? t.inserts.at(c) : 0, kEachCase) << to_string(c);
  for (auto c : {DeleteCase::merge_faces, DeleteCase::remove_handle, DeleteCase::split_component})
    EXPECT_GT(t.deletes.count(c) ? t.deletes.at(c) : 0, kEachCase) << to_string(c);
  EXPECT_GT(t.same_gap, kEachCase);
  EXPECT_GT(t.self_loops, kEachCase);
  EXPECT_GT(t.rejected, kEachCase);
  EXPECT_GT(t.vertex_ops, kEachCase);
}

TEST(RandomSequences, ImplicitPolicy100kOperators) { run_policy<ImplicitFaces>(); }
TEST(RandomSequences, LinearPolicy100kOperators) { run_policy<LinearFaces>(); }
TEST(RandomSequences, BalancedPolicy100kOperators) { run_policy<BalancedFaces>(); }
TEST(RandomSequences, HybridPolicy100kOperators) { run_policy<HybridFaces>(); }
TEST(RandomSequences, HybridThreshold4Policy100kOperators) { run_policy<HybridFaces4>(); }

TEST(RandomSequences, ManySeedsShortRuns) {
  for (std::uint64_t seed = 1; seed <= (test_scale::kSanitized ? 5u : 40u); ++seed) {
    run<LinearFaces>(seed, 500);
    run<ImplicitFaces>(seed, 500);
    run<BalancedFaces>(seed, 500);
    run<HybridFaces>(seed, 500);
  }
}

}  // namespace
}  // namespace topofuzz
