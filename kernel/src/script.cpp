#include "topofuzz/kernel/script.hpp"

namespace topofuzz {

std::string to_string(const Op& op) {
  switch (op.kind) {
    case OpKind::create_vertex: return "V";
    case OpKind::delete_vertex: return "X " + to_string(op.vertex);
    case OpKind::insert_edge: return "E " + to_string(op.c1) + " " + to_string(op.c2);
    case OpKind::delete_edge: return "D " + std::to_string(op.edge.value);
  }
  return "?";
}

}  // namespace topofuzz
