// Every rejected call: the right error code, a message naming the element, and a mesh left
// bit-for-bit as it was — under every policy, and through CheckedMesh (the model must reject
// the same call).
#include <gtest/gtest.h>

#include <functional>
#include <optional>
#include <string>

#include "test_helpers.hpp"
#include "topofuzz/fuzz/random_ops.hpp"
#include "topofuzz/kernel/kernel.hpp"
#include "topofuzz/oracles/checked_mesh.hpp"

namespace topofuzz {
namespace {

using namespace test_names;

/// v0 -e0- v1 (a line), v2 isolated, v3 deleted, e1 (a self-loop at v1) deleted.
template <class AnyMesh>
void build(AnyMesh& m) {
  for (int i = 0; i < 4; ++i) m.create_vertex();
  m.insert_edge(at(0), at(1));
  m.insert_edge(after(M(0)), after(M(0)));
  m.delete_edge(EdgeId{1});
  m.delete_vertex(VertexId{3});
}

struct Rejection {
  const char* name;
  ErrorCode code;
  const char* names;  // the element the message must name
  std::function<void(Mesh<LinearFaces>&)> linear;
  std::function<void(Mesh<ImplicitFaces>&)> implicit;
  std::function<void(CheckedMesh<LinearFaces>&)> checked;
};

#define CALL(expr)                                                                          \
  [](Mesh<LinearFaces>& m) { (void)m.expr; }, [](Mesh<ImplicitFaces>& m) { (void)m.expr; }, \
      [](CheckedMesh<LinearFaces>& m) { (void)m.expr; }

const Rejection kRejections[] = {
    {"delete a vertex never created", ErrorCode::no_such_vertex, "v9",
     CALL(delete_vertex(VertexId{9}))},
    {"delete the null vertex", ErrorCode::no_such_vertex, "v?", CALL(delete_vertex(VertexId{}))},
    {"delete a deleted vertex", ErrorCode::vertex_deleted, "v3", CALL(delete_vertex(VertexId{3}))},
    {"delete a vertex with darts", ErrorCode::vertex_not_isolated, "v0",
     CALL(delete_vertex(VertexId{0}))},
    {"delete an edge never created", ErrorCode::no_such_edge, "edge 7",
     CALL(delete_edge(EdgeId{7}))},
    {"delete the null edge", ErrorCode::no_such_edge, "edge", CALL(delete_edge(EdgeId{}))},
    {"delete a deleted edge", ErrorCode::edge_deleted, "edge 1", CALL(delete_edge(EdgeId{1}))},
    {"corner at a vertex never created", ErrorCode::no_such_vertex, "v8",
     CALL(insert_edge(at(8), at(2)))},
    {"corner at a deleted vertex", ErrorCode::vertex_deleted, "v3",
     CALL(insert_edge(at(2), at(3)))},
    {"vertex corner on a vertex with darts", ErrorCode::corner_not_isolated, "v1",
     CALL(insert_edge(at(2), at(1)))},
    {"vertex corner on a vertex with darts, first", ErrorCode::corner_not_isolated, "v0",
     CALL(insert_edge(at(0), after(P(0))))},
    {"corner after a dart of an edge never created", ErrorCode::no_such_edge, "5+",
     CALL(insert_edge(after(P(5)), at(2)))},
    {"corner after a dart of a deleted edge", ErrorCode::edge_deleted, "1-",
     CALL(insert_edge(after(P(0)), after(M(1))))},
    {"corner after the null dart", ErrorCode::no_such_edge, "?",
     CALL(insert_edge(after(Dart{}), at(2)))},
    {"corner after a dart id far out of range", ErrorCode::no_such_edge, "2147483646-",
     CALL(insert_edge(at(2), after(Dart{0xFFFFFFFDu})))},
};

template <class MeshT, class Call>
void expect_rejected(const Rejection& r, Call&& call) {
  MeshT m;
  build(m);
  const MeshT before = m;
  try {
    call(m);
    ADD_FAILURE() << r.name << ": was accepted";
  } catch (const TopologyError& e) {
    EXPECT_EQ(e.code(), r.code) << r.name << ": " << e.what();
    EXPECT_NE(std::string(e.what()).find(r.names), std::string::npos)
        << r.name << ": the message '" << e.what() << "' does not name " << r.names;
  }
  EXPECT_TRUE(m == before) << r.name << ": the mesh changed";
}

TEST(Errors, EveryRejectionLeavesTheMeshUnchanged) {
  for (const auto& r : kRejections) {
    expect_rejected<Mesh<LinearFaces>>(r, r.linear);
    expect_rejected<Mesh<ImplicitFaces>>(r, r.implicit);
  }
}

TEST(Errors, TheModelRejectsTheSameCalls) {
  for (const auto& r : kRejections) {
    CheckedMesh<LinearFaces> m;
    build(m);
    const auto before = m.mesh();
    // CheckedMesh throws OracleFailure if the model accepted what the kernel rejected, or if
    // the rejection changed the mesh; otherwise it rethrows the kernel's error.
    EXPECT_THROW(r.checked(m), TopologyError) << r.name;
    EXPECT_TRUE(m.mesh() == before) << r.name;
    EXPECT_NO_THROW(m.check_now()) << r.name;
  }
}

TEST(Errors, ErrorCodesHaveStableNames) {
  EXPECT_EQ(error_code_name(ErrorCode::no_such_vertex), "no_such_vertex");
  EXPECT_EQ(error_code_name(ErrorCode::vertex_deleted), "vertex_deleted");
  EXPECT_EQ(error_code_name(ErrorCode::no_such_edge), "no_such_edge");
  EXPECT_EQ(error_code_name(ErrorCode::edge_deleted), "edge_deleted");
  EXPECT_EQ(error_code_name(ErrorCode::vertex_not_isolated), "vertex_not_isolated");
  EXPECT_EQ(error_code_name(ErrorCode::corner_not_isolated), "corner_not_isolated");
  EXPECT_EQ(error_code_name(ErrorCode::id_space_exhausted), "id_space_exhausted");
  EXPECT_EQ(error_code_name(ErrorCode::precondition_failed), "precondition_failed");
}

/// The same operator through the non-throwing API: its error code, or nullopt.
template <class P>
std::optional<ErrorCode> try_op(Mesh<P>& m, const Op& op) {
  switch (op.kind) {
    case OpKind::create_vertex: m.create_vertex(); return std::nullopt;
    case OpKind::delete_vertex: return m.try_delete_vertex(op.vertex);
    case OpKind::insert_edge: return m.try_insert_edge(op.c1, op.c2);
    case OpKind::delete_edge: return m.try_delete_edge(op.edge);
  }
  return std::nullopt;
}

template <class P>
void try_agrees_with_throwing() {
  // Every operator of a random sequence (about 4% meant to be rejected) through both APIs on
  // two copies: the same verdict, the same code, the same mesh after it, bit for bit.
  gen::RandomOps ops(17);
  Mesh<P> thrown, tried;
  std::size_t rejected = 0;
  for (int i = 0; i < 4000; ++i) {
    bool invalid = false;
    const Op op = ops.next(thrown.rotations(), &invalid);
    std::optional<ErrorCode> code;
    try {
      apply_op(thrown, op);
    } catch (const TopologyError& e) {
      code = e.code();
    }
    const Mesh<P> before = tried;
    const std::optional<ErrorCode> got = try_op(tried, op);
    ASSERT_EQ(got, code) << i << ": " << to_string(op);
    if (got) {
      ++rejected;
      ASSERT_TRUE(tried == before) << i << ": a rejected try_ call changed the mesh";
    }
    ASSERT_TRUE(tried == thrown) << i;
  }
  EXPECT_GT(rejected, 50u);
}

TEST(Errors, TheNonThrowingApiAgreesWithTheThrowingOne) {
  try_agrees_with_throwing<LinearFaces>();
  try_agrees_with_throwing<ImplicitFaces>();
  try_agrees_with_throwing<BalancedFaces>();
  try_agrees_with_throwing<HybridFaces>();
  // Each listed rejection gives its code through try_ too.
  Mesh<LinearFaces> m;
  build(m);
  const Mesh<LinearFaces> before = m;
  EXPECT_EQ(m.try_delete_vertex(VertexId{9}), ErrorCode::no_such_vertex);
  EXPECT_EQ(m.try_delete_vertex(VertexId{3}), ErrorCode::vertex_deleted);
  EXPECT_EQ(m.try_delete_vertex(VertexId{0}), ErrorCode::vertex_not_isolated);
  EXPECT_EQ(m.try_delete_edge(EdgeId{7}), ErrorCode::no_such_edge);
  EXPECT_EQ(m.try_delete_edge(EdgeId{1}), ErrorCode::edge_deleted);
  EXPECT_EQ(m.try_insert_edge(at(2), at(1)), ErrorCode::corner_not_isolated);
  EXPECT_EQ(m.try_insert_edge(after(P(0)), after(M(1))), ErrorCode::edge_deleted);
  EXPECT_EQ(m.try_insert_edge(after(Dart{}), at(2)), ErrorCode::no_such_edge);
  EXPECT_TRUE(m == before);
  InsertResult r;
  EXPECT_EQ(m.try_insert_edge(at(2), after(P(0)), &r), std::nullopt);
  EXPECT_EQ(r.edge, EdgeId{2});
}

TEST(Errors, AMeshStaysUsableAfterRejections) {
  Mesh<LinearFaces> m;
  build(m);
  for (const auto& r : kRejections) EXPECT_THROW(r.linear(m), TopologyError);
  const auto e = m.insert_edge(at(2), after(P(0))).edge;
  EXPECT_EQ(e, EdgeId{2});
  EXPECT_EQ(m.face_count(), 1u);
}

}  // namespace
}  // namespace topofuzz

namespace topofuzz {
namespace {

// Queries are total: dead, null and out-of-range arguments give null handles, never UB
// (the sanitizer build turns any out-of-bounds read into a failure).
TEST(TotalQueries, BadArgumentsGiveNullHandles) {
  LinearMesh m;
  build(m);
  const auto& rs = m.rotations();
  for (Dart d : {Dart{}, Dart{0xFFFFFFFEu}, Dart::plus(EdgeId{1}), Dart::minus(EdgeId{99})}) {
    EXPECT_FALSE(rs.next(d).valid());
    EXPECT_FALSE(rs.prev(d).valid());
    EXPECT_FALSE(rs.phi(d).valid());
    EXPECT_FALSE(rs.phi_inverse(d).valid());
    EXPECT_FALSE(rs.origin(d).valid());
    EXPECT_FALSE(rs.target(d).valid());
    EXPECT_FALSE(rs.has_dart(d));
    EXPECT_EQ(rs.face_degree_by_tracing(d), 0u);
    EXPECT_FALSE(m.faces().face_of(d).valid());
    int visits = 0;
    rs.for_each_dart_of_face(d, [&](Dart) { ++visits; });
    EXPECT_EQ(visits, 0);
  }
  for (VertexId v : {VertexId{}, VertexId{3}, VertexId{1000}}) {
    EXPECT_FALSE(rs.first_dart(v).valid());
    EXPECT_FALSE(rs.is_isolated(v));
    EXPECT_EQ(rs.valence(v), 0u);
    EXPECT_FALSE(m.faces().point_sphere_face(v).valid());
    int visits = 0;
    rs.for_each_dart_at(v, [&](Dart) { ++visits; });
    EXPECT_EQ(visits, 0);
  }
  for (FaceId f : {FaceId{}, FaceId{500}}) {
    EXPECT_FALSE(m.faces().has_face(f));
    EXPECT_EQ(m.faces().degree(f), 0u);
    EXPECT_FALSE(m.faces().some_dart(f).valid());
    EXPECT_FALSE(m.faces().point_sphere_vertex(f).valid());
    EXPECT_FALSE(m.faces().is_point_sphere(f));
  }
  EXPECT_FALSE(rs.has_edge(EdgeId{}));
  EXPECT_FALSE(rs.has_vertex(VertexId{}));
}

}  // namespace
}  // namespace topofuzz
