// Mesh::compact(): the same sequence of operators on a mesh that is never compacted and on
// one compacted at random points gives the same surface, the rotations equal up to the
// reported renamings, the same face ids, the same operator results; every policy's records
// pass their oracles after each compaction; the ids are dense after it; and a mesh under
// insert/delete churn that compacts when half its slots are dead keeps a bounded working set.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "topofuzz/formats/ops.hpp"
#include "topofuzz/fuzz/random_ops.hpp"
#include "topofuzz/kernel/kernel.hpp"
#include "topofuzz/oracles/checked_mesh.hpp"
#include "topofuzz/oracles/facing.hpp"
#include "topofuzz/oracles/lockstep.hpp"
#include "topofuzz/oracles/validity.hpp"

namespace topofuzz {
namespace {

template <class P>
class CompactionTest : public ::testing::Test {};
using Policies = ::testing::Types<ImplicitFaces, LinearFaces, BalancedFaces, HybridFaces, HybridFaces4>;
TYPED_TEST_SUITE(CompactionTest, Policies);

/// The ids of the never-compacted mesh, and for each the id of the same element in the
/// compacted one.
struct IdMap {
  std::vector<Index> vertex, edge;
  void follow(const Renaming& r) {
    for (Index& v : vertex)
      if (v != kNoIndex) v = r.vertex[v];
    for (Index& e : edge)
      if (e != kNoIndex) e = r.edge[e];
  }
  [[nodiscard]] VertexId operator()(VertexId v) const { return VertexId{vertex[v.value]}; }
  [[nodiscard]] EdgeId operator()(EdgeId e) const { return EdgeId{edge[e.value]}; }
  [[nodiscard]] Dart operator()(Dart d) const {
    return d.is_plus() ? Dart::plus((*this)(d.edge())) : Dart::minus((*this)(d.edge()));
  }
  [[nodiscard]] Corner operator()(Corner c) const {
    return c.is_vertex() ? Corner::at_vertex((*this)(c.vertex())) : Corner::after((*this)(c.dart()));
  }
};

/// "" when `b` is `a` renamed by `map`: rotations, origins, counts and, for policies that
/// store faces, every face id; else the first difference.
template <class P>
std::string same_up_to(const Mesh<P>& a, const Mesh<P>& b, const IdMap& map) {
  const RotationSystem &x = a.rotations(), &y = b.rotations();
  if (x.vertex_count() != y.vertex_count() || x.edge_count() != y.edge_count() ||
      x.isolated_vertex_count() != y.isolated_vertex_count())
    return "counts differ";
  for (Index v = 0; v < x.vertex_id_bound(); ++v) {
    if (!x.has_vertex(VertexId{v})) continue;
    const VertexId w = map(VertexId{v});
    if (!y.has_vertex(w) || x.valence(VertexId{v}) != y.valence(w))
      return "vertex " + std::to_string(v) + " is not live with its valence";
    if constexpr (P::stores_faces)
      if (a.faces().point_sphere_face(VertexId{v}) != b.faces().point_sphere_face(w))
        return "vertex " + std::to_string(v) + ": another point-sphere face id";
  }
  for (Index d = 0; d < x.dart_id_bound(); ++d) {
    const Dart p{d};
    if (!x.has_dart(p)) continue;
    const Dart q = map(p);
    if (!y.has_dart(q) || y.next(q) != map(x.next(p)) || y.origin(q) != map(x.origin(p)))
      return "dart " + to_string(p) + " has another rotation or origin";
    if constexpr (P::stores_faces)
      if (a.faces().face_of(p) != b.faces().face_of(q))
        return "dart " + to_string(p) + ": another face id";
  }
  if constexpr (P::stores_faces)
    if (a.faces().face_count() != b.faces().face_count()) return "face counts differ";
  return "";
}

template <class P>
std::string oracles_on(const Mesh<P>& m) {
  if (auto v = check_rotation_system(m.rotations())) return v->message;
  if constexpr (P::stores_faces)
    if (auto v = check_stored_faces(m.rotations(), m.faces())) return v->message;
  return "";
}

TYPED_TEST(CompactionTest, TheSameSequenceGivesTheSameSurfaceWithCompactionsAnywhere) {
  using P = TypeParam;
  int compactions = 0, moved = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    gen::RandomOps ops(seed, {12, 30});
    std::mt19937_64 when(seed * 7919);
    Mesh<P> plain, compacted;
    IdMap map;
    OpsProgram program;  // the statements as the compacted mesh saw them
    program.version = 2;
    const auto record = [&](const Op& o) {
      OpsStatement st;
      st.op = o;
      program.statements.push_back(st);
    };
    for (int step = 0; step < 300; ++step) {
      bool invalid = false;
      const Op op = ops.next(plain.rotations(), &invalid);
      if (invalid) continue;
      switch (op.kind) {
        case OpKind::create_vertex:
          (void)plain.create_vertex();
          map.vertex.push_back(compacted.create_vertex().value);
          record(op);
          break;
        case OpKind::delete_vertex:
          plain.delete_vertex(op.vertex);
          compacted.delete_vertex(map(op.vertex));
          record(Op::delete_vertex(map(op.vertex)));
          break;
        case OpKind::insert_edge: {
          record(Op::insert_edge(map(op.c1), map(op.c2)));
          const InsertResult r1 = plain.insert_edge(op.c1, op.c2);
          const InsertResult r2 = compacted.insert_edge(map(op.c1), map(op.c2));
          ASSERT_EQ(r1.kind, r2.kind) << "seed " << seed << " step " << step;
          map.edge.push_back(r2.edge.value);
          break;
        }
        case OpKind::delete_edge: {
          record(Op::delete_edge(map(op.edge)));
          const DeleteResult r1 = plain.delete_edge(op.edge);
          const DeleteResult r2 = compacted.delete_edge(map(op.edge));
          ASSERT_EQ(r1.kind, r2.kind) << "seed " << seed << " step " << step;
          ASSERT_EQ(map(r1.left_plus), r2.left_plus);
          ASSERT_EQ(map(r1.left_minus), r2.left_minus);
          break;
        }
      }
      if (std::uniform_int_distribution<int>(0, 9)(when) == 0) {
        const std::size_t v = compacted.rotations().vertex_count(),
                          e = compacted.rotations().edge_count();
        const Renaming r = compacted.compact();
        OpsStatement st;
        st.is_compact = true;
        program.statements.push_back(st);
        ++compactions;
        moved += r.identity() ? 0 : 1;
        map.follow(r);
        const RotationSystem& rs = compacted.rotations();
        ASSERT_EQ(rs.vertex_id_bound(), v) << "vertex ids are not dense after compact()";
        ASSERT_EQ(rs.edge_id_bound(), e) << "edge ids are not dense after compact()";
        // the live ids keep their order: the new ids of live vertices and edges are 0, 1, …
        for (const std::vector<Index>* ids : {&r.vertex, &r.edge}) {
          Index expected = 0;
          for (Index id : *ids) {
            if (id == kNoIndex) continue;
            ASSERT_EQ(id, expected++) << "a live id moved out of order";
          }
        }
        ASSERT_EQ(oracles_on(compacted), "") << "seed " << seed << " step " << step;
      }
      ASSERT_EQ(same_up_to(plain, compacted, map), "") << "seed " << seed << " step " << step;
    }
    // the .ops program with its compact statements, written and read back, flattens to the
    // script of the mesh that never compacted: the same mesh, bit for bit
    const OpsProgram reread = parse_ops(write_ops(program), "compacting.ops");
    ASSERT_TRUE(reread.has_compactions());
    Mesh<P> rebuilt;
    apply_script(rebuilt, reread.script());
    EXPECT_TRUE(rebuilt == plain) << "seed " << seed;
    // a second compaction right after one changes nothing
    (void)compacted.compact();
    const Mesh<P> again = compacted;
    EXPECT_TRUE(compacted.compact().identity());
    EXPECT_TRUE(compacted == again);
  }
  EXPECT_GT(compactions, 100);
  EXPECT_GT(moved, 50) << "the sequences rarely deleted anything before a compaction";
}

TYPED_TEST(CompactionTest, NewIdsAfterACompactionFollowTheLiveOnes) {
  Mesh<TypeParam> m;
  for (int i = 0; i < 4; ++i) (void)m.create_vertex();
  const EdgeId a = m.insert_edge(Corner::at_vertex(VertexId{0}), Corner::at_vertex(VertexId{1})).edge;
  const EdgeId b = m.insert_edge(Corner::at_vertex(VertexId{2}), Corner::at_vertex(VertexId{3})).edge;
  m.delete_edge(a);
  m.delete_vertex(VertexId{0});
  const Renaming r = m.compact();
  EXPECT_EQ(r(VertexId{0}), VertexId{});
  EXPECT_EQ(r(VertexId{1}), VertexId{0});
  EXPECT_EQ(r(VertexId{3}), VertexId{2});
  EXPECT_EQ(r(a), EdgeId{});
  EXPECT_EQ(r(b), EdgeId{0});
  EXPECT_EQ(r(Dart::minus(b)), Dart::minus(EdgeId{0}));
  EXPECT_EQ(m.create_vertex(), VertexId{3});
  EXPECT_EQ(m.insert_edge(Corner::at_vertex(VertexId{3}), Corner::after(Dart::plus(EdgeId{0}))).edge,
            EdgeId{1});
  EXPECT_EQ(oracles_on(m), "");
}

// Churn on one mesh: insert and delete edges across a face 10^4 times, compacting whenever
// half the edge slots are dead. The id bounds stay within twice the live counts (the working
// set is fixed); without compaction they grow with the number of operators.
TYPED_TEST(CompactionTest, ChurnWithCompactionKeepsTheWorkingSetBounded) {
  Mesh<TypeParam> m, never;
  for (Mesh<TypeParam>* x : {&m, &never}) {
    for (int i = 0; i < 16; ++i) (void)x->create_vertex();
    for (Index i = 0; i < 16; ++i)  // a 16-gon: a cycle through every vertex
      (void)x->insert_edge(i == 0 ? Corner::at_vertex(VertexId{0})
                                  : Corner::after(Dart::minus(EdgeId{i - 1})),
                           i == 15 ? Corner::after(Dart::minus(EdgeId{0}).rev())
                                   : Corner::at_vertex(VertexId{i + 1}));
  }
  ASSERT_EQ(oracles_on(m), "");
  std::size_t peak = 0;
  for (int round = 0; round < 10000; ++round) {
    for (Mesh<TypeParam>* x : {&m, &never}) {
      const RotationSystem& rs = x->rotations();
      // a chord between the corners after two darts of the first live edge's face
      Index first = 0;
      while (!rs.has_edge(EdgeId{first})) ++first;
      const Dart d = Dart::plus(EdgeId{first});
      const Dart far = rs.phi(rs.phi(rs.phi(d)));
      const EdgeId chord = x->insert_edge(Corner::after(rs.prev(d)), Corner::after(rs.prev(far))).edge;
      x->delete_edge(chord);
    }
    if (m.rotations().edge_id_bound() >= 2 * m.rotations().edge_count()) (void)m.compact();
    peak = std::max<std::size_t>(peak, m.rotations().dart_id_bound());
  }
  EXPECT_LE(peak, 4 * m.rotations().edge_count() + 2);
  EXPECT_GE(never.rotations().edge_id_bound(), 10000u);
  EXPECT_EQ(oracles_on(m), "");
  EXPECT_EQ(m.rotations().edge_count(), never.rotations().edge_count());
}

// The same under every oracle: a CheckedMesh (the model compacts by its own code and every
// oracle runs after each compaction) and the four-policy Lockstep, with operators whose ids
// are translated through the renamings.
template <class Engine>
void random_compactions(Engine& engine, std::uint64_t seed, int* compactions) {
  gen::RandomOps ops(seed, {10, 26});
  std::mt19937_64 when(seed);
  const auto rotations = [&]() -> const RotationSystem& {
    if constexpr (requires { engine.mesh(); })
      return engine.mesh().rotations();
    else
      return engine.rotations();
  };
  for (int step = 0; step < 200; ++step) {
    bool invalid = false;
    const Op op = ops.next(rotations(), &invalid);
    if (invalid) continue;
    switch (op.kind) {
      case OpKind::create_vertex: (void)engine.create_vertex(); break;
      case OpKind::delete_vertex: engine.delete_vertex(op.vertex); break;
      case OpKind::insert_edge: (void)engine.insert_edge(op.c1, op.c2); break;
      case OpKind::delete_edge: (void)engine.delete_edge(op.edge); break;
    }
    if (std::uniform_int_distribution<int>(0, 7)(when) == 0) {
      (void)engine.compact();
      ++*compactions;
    }
  }
}

TYPED_TEST(CompactionTest, EveryOracleHoldsAfterEachCompaction) {
  int compactions = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    CheckedMesh<TypeParam> m;
    ASSERT_NO_THROW(random_compactions(m, seed, &compactions)) << "seed " << seed;
  }
  EXPECT_GT(compactions, 100);
}

TEST(Compaction, TheLockstepCompactsEveryPolicyAlike) {
  int compactions = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    for (std::size_t k : {1u, 8u}) {
      LockstepOptions options;
      options.check_every = k;
      Lockstep l({"implicit", "linear", "balanced", "hybrid"}, options);
      ASSERT_NO_THROW(random_compactions(l, seed, &compactions)) << "seed " << seed;
      l.finish();
    }
  }
  EXPECT_GT(compactions, 200);
}

TEST(Compaction, TheOpsStatement) {
  const std::string text =
      "topofuzz-ops 2\nV\nV\nV\nE v0 v1\nX v2\nE 0+ 0-\nD 0\ncompact  # v0 v1, edge 0\n"
      "V\nE 0+ v2\n? V=3 E=2\n";
  const OpsProgram p = parse_ops(text, "t.ops");
  ASSERT_EQ(p.statements.size(), 11u);
  EXPECT_TRUE(p.statements[7].is_compact);
  EXPECT_FALSE(p.statements[7].is_op());
  EXPECT_NE(write_ops(p).find("\ncompact\n"), std::string::npos);
  EXPECT_EQ(write_ops(parse_ops(write_ops(p), "again.ops")), write_ops(p));
  // the script is in the ids of a mesh that never compacts: edge 1 was 0, vertex v2 was v3
  const Script s = p.script();
  ASSERT_EQ(s.size(), 9u);
  EXPECT_EQ(s[7], Op::create_vertex());
  EXPECT_EQ(s[8], Op::insert_edge(Corner::after(Dart::plus(EdgeId{1})), Corner::at_vertex(VertexId{3})));
  LinearMesh m;
  apply_script(m, s);
  EXPECT_EQ(m.rotations().vertex_count(), 3u);
  EXPECT_EQ(m.rotations().edge_count(), 2u);
  // version 1 has no compact statement; it takes no operand
  try {
    (void)parse_ops("topofuzz-ops 1\nV\ncompact\n", "v1.ops");
    ADD_FAILURE() << "compact accepted in version 1";
  } catch (const FormatError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("version 2"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)parse_ops("topofuzz-ops 2\ncompact 3\n", "x.ops"), FormatError);
}

TEST(Compaction, HoleFlagsFollowTheirDarts) {
  ImplicitMesh m;
  HoleFlags holes;
  for (int i = 0; i < 3; ++i) (void)m.create_vertex();
  const EdgeId a = m.insert_edge(Corner::at_vertex(VertexId{0}), Corner::at_vertex(VertexId{1})).edge;
  const EdgeId b = m.insert_edge(Corner::after(Dart::plus(a)), Corner::after(Dart::minus(a))).edge;
  (void)m.insert_edge(Corner::after(Dart::plus(b)), Corner::at_vertex(VertexId{2}));
  (void)m.insert_edge(Corner::after(Dart::minus(b)), Corner::after(Dart::minus(b)));
  holes.set_face(m.rotations(), Dart::minus(b), true);
  holes.apply(m, Op::delete_edge(a));
  std::vector<std::pair<Dart, bool>> before;
  int flagged = 0;
  for (Index d = 0; d < m.rotations().dart_id_bound(); ++d)
    if (m.rotations().has_dart(Dart{d})) {
      before.emplace_back(Dart{d}, holes.is_hole(Dart{d}));
      flagged += holes.is_hole(Dart{d}) ? 1 : 0;
    }
  ASSERT_GT(flagged, 0);
  ASSERT_LT(flagged, static_cast<int>(before.size()));
  const Renaming r = m.compact();
  holes.rename(r);
  for (const auto& [d, flag] : before) EXPECT_EQ(holes.is_hole(r(d)), flag) << to_string(d);
}

}  // namespace
}  // namespace topofuzz
