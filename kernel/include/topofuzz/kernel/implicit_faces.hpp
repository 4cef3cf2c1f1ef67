// ImplicitFaces: no face storage at all (Theorem 6.2.1, the winged-edge structure without
// fcw/fccw). INSERTEDGE and DELETEEDGE are O(1); face queries trace the boundary, and the
// operators cannot tell a split from a merge, so they report InsertCase::unknown.
#pragma once

#include <string_view>

#include "topofuzz/kernel/face_policy.hpp"

namespace topofuzz {

class ImplicitFaces {
 public:
  static constexpr std::string_view name = "implicit";
  static constexpr bool stores_faces = false;
  struct InsertPlan {};
  struct DeletePlan {};

  void rebuild(const RotationSystem&) {}
  void prepare_vertex(const RotationSystem&) {}
  void after_create_vertex(const RotationSystem&, VertexId) noexcept {}
  void before_delete_vertex(const RotationSystem&, VertexId) noexcept {}
  InsertPlan prepare_insert(const RotationSystem&, Corner, Corner) { return {}; }
  void before_insert(const RotationSystem&, InsertPlan&) noexcept {}
  InsertCase after_insert(const RotationSystem&, EdgeId, InsertPlan&) noexcept {
    return InsertCase::unknown;
  }
  DeletePlan prepare_delete(const RotationSystem&, const DeleteContext&) { return {}; }
  void before_delete(const RotationSystem&, const DeleteContext&, DeletePlan&) noexcept {}
  DeleteCase after_delete(const RotationSystem&, const DeleteContext&, DeletePlan&) noexcept {
    return DeleteCase::unknown;
  }

  void prepare_compact(const RotationSystem&, const Renaming&) {}
  void after_compact(const RotationSystem&, const Renaming&) noexcept {}

  bool operator==(const ImplicitFaces&) const = default;
};

}  // namespace topofuzz
