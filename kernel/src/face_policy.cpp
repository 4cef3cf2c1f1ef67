#include "topofuzz/kernel/face_policy.hpp"

namespace topofuzz {

std::string_view to_string(InsertCase c) {
  switch (c) {
    case InsertCase::unknown: return "unknown";
    case InsertCase::split_face: return "split_face";
    case InsertCase::merge_faces: return "merge_faces";
    case InsertCase::add_handle: return "add_handle";
    case InsertCase::join_components: return "join_components";
  }
  return "?";
}

std::string_view to_string(DeleteCase c) {
  switch (c) {
    case DeleteCase::unknown: return "unknown";
    case DeleteCase::merge_faces: return "merge_faces";
    case DeleteCase::split_face: return "split_face";
    case DeleteCase::remove_handle: return "remove_handle";
    case DeleteCase::split_component: return "split_component";
  }
  return "?";
}

bool compatible(InsertCase reported, InsertCase truth) {
  if (reported == InsertCase::unknown || reported == truth) return true;
  return reported == InsertCase::merge_faces &&
         (truth == InsertCase::add_handle || truth == InsertCase::join_components);
}

bool compatible(DeleteCase reported, DeleteCase truth) {
  if (reported == DeleteCase::unknown || reported == truth) return true;
  return reported == DeleteCase::split_face &&
         (truth == DeleteCase::remove_handle || truth == DeleteCase::split_component);
}

}  // namespace topofuzz
