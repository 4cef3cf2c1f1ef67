// Op and Script: an operator sequence in memory, the in-memory form of an .ops file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "topofuzz/kernel/handles.hpp"

namespace topofuzz {

enum class OpKind : std::uint8_t { create_vertex, delete_vertex, insert_edge, delete_edge };

/// One of the four minimal operators with its arguments.
struct Op {
  OpKind kind = OpKind::create_vertex;
  VertexId vertex;  ///< DELETEVERTEX
  Corner c1, c2;    ///< INSERTEDGE
  EdgeId edge;      ///< DELETEEDGE

  [[nodiscard]] static Op create_vertex() { return Op{}; }
  [[nodiscard]] static Op delete_vertex(VertexId v) { return Op{OpKind::delete_vertex, v, {}, {}, {}}; }
  [[nodiscard]] static Op insert_edge(Corner a, Corner b) { return Op{OpKind::insert_edge, {}, a, b, {}}; }
  [[nodiscard]] static Op delete_edge(EdgeId e) { return Op{OpKind::delete_edge, {}, {}, {}, e}; }
  bool operator==(const Op&) const = default;
};

using Script = std::vector<Op>;

/// The .ops statement: `V`, `X v3`, `E 0+ v2`, `D 5`.
std::string to_string(const Op& op);

/// Applies `op` to anything with the four operator methods (Mesh, CheckedMesh, …).
template <class M>
void apply_op(M& mesh, const Op& op) {
  switch (op.kind) {
    case OpKind::create_vertex: mesh.create_vertex(); break;
    case OpKind::delete_vertex: mesh.delete_vertex(op.vertex); break;
    case OpKind::insert_edge: mesh.insert_edge(op.c1, op.c2); break;
    case OpKind::delete_edge: mesh.delete_edge(op.edge); break;
  }
}

template <class M>
void apply_script(M& mesh, const Script& script) {
  for (const Op& op : script) apply_op(mesh, op);
}

}  // namespace topofuzz
