// The face-policy interface. A Mesh<Policy> owns a RotationSystem (which alone defines the
// surface) and a policy that keeps whatever face bookkeeping it wants in step with it.
// All policies have the same observable semantics; they differ in cost and in what they
// know (Theorem 6.2.1: O(1) operators without face records, O(s) with them; Theorem 6.3.1:
// O(log s) with balanced face trees).
//
// Protocol of one operator, as driven by Mesh (kernel/include/topofuzz/kernel/mesh.hpp):
//   1. Mesh validates the arguments (throws TopologyError; nothing changed).
//   2. policy.prepare_*(…)  may allocate and may throw, but changes nothing observable.
//   3. policy.before_*(…)   noexcept, sees the rotations before the change.
//   4. the RotationSystem is spliced (noexcept).
//   5. policy.after_*(…)    noexcept, sees the rotations after the change; reports the case.
// A policy also rebuilds itself from scratch for a bulk-built RotationSystem (rebuild).
// A new policy (for example the balanced DLFL) implements these hooks and nothing else
// has to change.
#pragma once

#include <concepts>
#include <cstdint>
#include <string_view>

#include "topofuzz/kernel/handles.hpp"
#include "topofuzz/kernel/rotation_system.hpp"

namespace topofuzz {

/// What an INSERTEDGE did, as far as the policy knows.
enum class InsertCase : std::uint8_t {
  unknown,          ///< the policy does not track faces
  split_face,       ///< both corners on one face: F + 1
  merge_faces,      ///< two different faces: F - 1; handle or join not tracked
  add_handle,       ///< two faces of one component: F - 1, genus + 1
  join_components,  ///< faces of two components: F - 1, C - 1
};

/// What a DELETEEDGE did, as far as the policy knows.
enum class DeleteCase : std::uint8_t {
  unknown,          ///< the policy does not track faces
  merge_faces,      ///< two different faces on the sides: F - 1
  split_face,       ///< the same face on both sides: F + 1; handle or split not tracked
  remove_handle,    ///< same face on both sides, still connected: F + 1, genus - 1
  split_component,  ///< same face on both sides, now disconnected: F + 1, C + 1
};

std::string_view to_string(InsertCase c);
std::string_view to_string(DeleteCase c);

/// True when `reported` (what a policy said) does not contradict `truth` (the full case).
bool compatible(InsertCase reported, InsertCase truth);
bool compatible(DeleteCase reported, DeleteCase truth);

/// What Mesh tells a policy about an edge about to be deleted.
struct DeleteContext {
  EdgeId edge;
  /// Where the edge's darts will leave a gap: the corner after the dart that precedes
  /// k+ (resp. k-) once both darts are gone, or the vertex corner when the end becomes
  /// isolated. Inserting an edge between them restores the rotations (see DeleteResult).
  Corner left_plus, left_minus;
};

/// The hooks a face policy provides (see the protocol above).
template <class P>
concept FacePolicy =
    std::default_initializable<P> && std::equality_comparable<P> &&
    requires(P p, const RotationSystem& rs, VertexId v, EdgeId e, Corner c,
             typename P::InsertPlan& ip, typename P::DeletePlan& dp, const DeleteContext& ctx) {
      { P::name } -> std::convertible_to<std::string_view>;
      { P::stores_faces } -> std::convertible_to<bool>;
      p.rebuild(rs);
      p.prepare_vertex(rs);
      p.after_create_vertex(rs, v);
      p.before_delete_vertex(rs, v);
      { p.prepare_insert(rs, c, c) } -> std::same_as<typename P::InsertPlan>;
      p.before_insert(rs, ip);
      { p.after_insert(rs, e, ip) } -> std::same_as<InsertCase>;
      { p.prepare_delete(rs, ctx) } -> std::same_as<typename P::DeletePlan>;
      p.before_delete(rs, ctx, dp);
      { p.after_delete(rs, ctx, dp) } -> std::same_as<DeleteCase>;
    };

    /// A policy that follows Mesh::compact(): prepare_compact(rs, r) on the state before (it may
    /// allocate and throw), after_compact(rs, r) on the renumbered rotations (noexcept), which
    /// moves every per-dart and per-vertex record to its new id and keeps every face id.
    template <class P>
    concept CompactablePolicy = FacePolicy<P> &&
        requires(P p, const RotationSystem& rs, const Renaming& r) {
      p.prepare_compact(rs, r);
      p.after_compact(rs, r);
    };

}  // namespace topofuzz
