// Renaming: what Mesh::compact() did to the ids. Compaction drops the slots of deleted
// vertices and edges and numbers the live ones densely, in their old order (a live id's new
// id is its rank among the live ids), as CGAL's collect_garbage does; face ids, which the
// face-storing policies already reuse, do not change.
#pragma once

#include <cstddef>
#include <vector>

#include "topofuzz/kernel/handles.hpp"

namespace topofuzz {

struct Renaming {
  /// Per old vertex id: its new id, or kNoIndex for an id that was dead.
  std::vector<Index> vertex;
  /// Per old edge id: its new id, or kNoIndex for an id that was dead. An edge keeps its
  /// orientation: old k+ becomes new k'+.
  std::vector<Index> edge;

  /// The new id of a live old vertex; a null handle for a dead or unknown one.
  [[nodiscard]] VertexId operator()(VertexId v) const {
    return VertexId{v.value < vertex.size() ? vertex[v.value] : kNoIndex};
  }
  [[nodiscard]] EdgeId operator()(EdgeId e) const {
    return EdgeId{e.value < edge.size() ? edge[e.value] : kNoIndex};
  }
  [[nodiscard]] Dart operator()(Dart d) const {
    const EdgeId e = (*this)(d.edge());
    if (!e.valid()) return Dart{};
    return d.is_plus() ? Dart::plus(e) : Dart::minus(e);
  }
  [[nodiscard]] Corner operator()(Corner c) const {
    return c.is_vertex() ? Corner::at_vertex((*this)(c.vertex())) : Corner::after((*this)(c.dart()));
  }
  /// True when no id moved (nothing had been deleted).
  [[nodiscard]] bool identity() const {
    for (std::size_t i = 0; i < vertex.size(); ++i)
      if (vertex[i] != i) return false;
    for (std::size_t i = 0; i < edge.size(); ++i)
      if (edge[i] != i) return false;
    return true;
  }
  bool operator==(const Renaming&) const = default;
};

}  // namespace topofuzz
