// RapidCheck properties. Stateful: the adjacency-list model against each face policy, with
// commands for the four operators whose corners are drawn from the current mesh (isolated
// vertices, every dart gap, same-gap pairs, same-face and different-face pairs); every command
// asserts every oracle after it runs, and preconditions live in checkPreconditions so that
// shrinking stays valid. A failure prints RapidCheck's RC_PARAMS reproduce string and the
// shrunk command sequence, which reads as .ops statements.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>
#include <rapidcheck/state.h>

#include "topofuzz/fuzz/properties.hpp"

#include "topofuzz/formats/manifold.hpp"
#include "topofuzz/formats/ops.hpp"
#include "topofuzz/fuzz/random_ops.hpp"
#include "topofuzz/oracles/checked_mesh.hpp"

namespace topofuzz {
namespace {

using namespace properties;

RC_GTEST_PROP(Stateful, ImplicitPolicyAgainstTheModel, ()) { stateful<ImplicitFaces>(); }
RC_GTEST_PROP(Stateful, LinearPolicyAgainstTheModel, ()) { stateful<LinearFaces>(); }
RC_GTEST_PROP(Stateful, BalancedPolicyAgainstTheModel, ()) { stateful<BalancedFaces>(); }
RC_GTEST_PROP(Stateful, HybridPolicyAgainstTheModel, ()) { stateful<HybridFaces>(); }
RC_GTEST_PROP(Stateful, HybridThreshold4PolicyAgainstTheModel, ()) { stateful<HybridFaces4>(); }

// ---- properties beyond single steps -----------------------------------------------------

/// A random mesh from a generated seed and length (RandomOps, valid operators only), with
/// at least one edge.
LinearMesh random_mesh(std::uint64_t seed, int length) {
  gen::RandomOps ops(seed);
  LinearMesh m;
  for (int i = 0; i < length; ++i) {
    bool invalid = false;
    const Op op = ops.next(m.rotations(), &invalid);
    if (!invalid) apply_op(m, op);
  }
  if (m.edge_count() == 0) {
    const VertexId v = m.create_vertex();
    m.insert_edge(Corner::at_vertex(v), Corner::at_vertex(v));
  }
  return m;
}

RC_GTEST_PROP(Properties, InsertThenDeleteRestores, (std::uint64_t seed, std::uint8_t length, std::uint16_t pick)) {
  LinearMesh m = random_mesh(seed, length);
  std::vector<Corner> corners;
  const auto& rs = m.rotations();
  for (Index v = 0; v < rs.vertex_id_bound(); ++v)
    if (rs.is_isolated(VertexId{v})) corners.push_back(Corner::at_vertex(VertexId{v}));
  for (Index d = 0; d < rs.dart_id_bound(); ++d)
    if (rs.has_dart(Dart{d})) corners.push_back(Corner::after(Dart{d}));
  RC_PRE(!corners.empty());
  const auto before = snapshot(rs);
  const Corner a = corners[pick % corners.size()], b = corners[(pick / 7u) % corners.size()];
  const EdgeId e = m.insert_edge(a, b).edge;
  m.delete_edge(e);
  RC_ASSERT(snapshot(m.rotations()) == before);
}

RC_GTEST_PROP(Properties, DeleteThenReinsertAtTheRecordedCornersRestores,
              (std::uint64_t seed, std::uint8_t length, std::uint16_t pick)) {
  LinearMesh m = random_mesh(seed, length);
  std::vector<EdgeId> edges;
  for (Index e = 0; e < m.rotations().edge_id_bound(); ++e)
    if (m.rotations().has_edge(EdgeId{e})) edges.push_back(EdgeId{e});
  const EdgeId e = edges[pick % edges.size()];
  const RotationSystem& rs = m.rotations();
  const Dart p = Dart::plus(e), q = Dart::minus(e);
  const bool reversed_loop = rs.origin(p) == rs.origin(q) && rs.next(q) == p && rs.valence(rs.origin(p)) > 2;
  const auto before = snapshot(rs);
  const auto left = m.delete_edge(e);
  const EdgeId again = m.insert_edge(left.left_plus, left.left_minus).edge;
  RC_ASSERT(rename_edge(snapshot(m.rotations()), again.value, e.value, reversed_loop) == before);
}

RC_GTEST_PROP(Properties, BulkAndOperatorOnlyBuildersAgree, (std::uint64_t seed, std::uint8_t length)) {
  const LinearMesh m = random_mesh(seed, length);
  const RotationTarget target = rotation_target(m.rotations());
  std::vector<Index> origin(2 * std::size_t{target.edge_count}), next(origin.size());
  for (Index v = 0; v < target.rotation.size(); ++v) {
    const auto& rot = target.rotation[v];
    for (std::size_t i = 0; i < rot.size(); ++i) {
      origin[rot[i].value] = v;
      next[rot[i].value] = rot[(i + 1) % rot.size()].value;
    }
  }
  const RotationSystem bulk =
      RotationSystem::from_arrays(static_cast<Index>(target.rotation.size()), origin, next);
  std::vector<Index> reversed;
  ImplicitMesh ops;
  apply_script(ops, script_from_rotations(target, &reversed));
  RotationSnapshot expected = snapshot(bulk);
  for (Index k : reversed) expected = rename_edge(expected, k, k, true);
  RC_ASSERT(snapshot(ops.rotations()) == expected);
}

RC_GTEST_PROP(Properties, OpsWriteReadRoundTrip, (std::uint64_t seed, std::uint8_t length)) {
  gen::RandomOps ops(seed);
  LinearMesh m;
  Script script;
  for (int i = 0; i < length; ++i) {
    bool invalid = false;
    const Op op = ops.next(m.rotations(), &invalid);
    if (!invalid) apply_op(m, op);
    // invalid statements round-trip too, as long as .ops can name their ids
    const bool nameable = op.kind == OpKind::delete_vertex ? op.vertex.valid()
                          : op.kind == OpKind::delete_edge ? op.edge.valid()
                          : op.kind == OpKind::insert_edge
                              ? (op.c1.is_vertex() ? op.c1.vertex().valid() : op.c1.dart().valid()) &&
                                    (op.c2.is_vertex() ? op.c2.vertex().valid() : op.c2.dart().valid())
                              : true;
    if (nameable) script.push_back(op);
  }
  RC_ASSERT(parse_ops(write_ops(script), "p.ops").script() == script);
}

RC_GTEST_PROP(Properties, GenusNeverNegativeEulerIntegral, (std::uint64_t seed, std::uint8_t length)) {
  const LinearMesh m = random_mesh(seed, length);
  const EulerSummary s = euler_summary(m.rotations());
  RC_ASSERT(!check_euler(s).has_value());
  for (const auto& c : s.components) {
    RC_ASSERT(c.genus >= 0);
    RC_ASSERT((2 - c.chi) % 2 == 0);
  }
}

}  // namespace
}  // namespace topofuzz
