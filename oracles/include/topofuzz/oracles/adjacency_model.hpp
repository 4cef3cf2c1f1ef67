// AdjacencyModel: the simple reference model (book §4.2.1 and §6.1). Every vertex holds a
// plain cyclic list of the directed edges leaving it; INSERTEDGE and DELETEEDGE search those
// lists, so they cost O(valence). It shares no code (and no types) with the dart kernel on
// purpose: property tests and fuzzers drive both and compare them.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace topofuzz::model {

/// A directed edge: the end of `edge` that is its first end (`plus`) or its second end.
struct End {
  int edge = -1;
  bool plus = true;
  bool operator==(const End&) const = default;
};

/// A corner: an isolated vertex, or the gap after a directed edge.
struct Gap {
  bool isolated = true;
  int vertex = -1;  // when isolated
  End after;        // otherwise
  bool operator==(const Gap&) const = default;
};

/// The raw lists, for the §4.2.1 validity check (tests corrupt them by hand).
struct AdjacencyLists {
  /// Per vertex id: its cyclic list, or nullopt when the vertex was deleted.
  std::vector<std::optional<std::vector<End>>> lists;
  /// Per edge id: {vertex of the first end, vertex of the second end}, {-1, -1} if deleted.
  std::vector<std::pair<int, int>> ends;
};

/// Thrown when an operator's precondition does not hold; the model is left unchanged.
class ModelError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class AdjacencyModel {
 public:
  int create_vertex();
  void delete_vertex(int v);
  /// The new edge's first end goes right after `a` in a's list, its second end right after
  /// `b` (after the first end when a and b are the same gap).
  int insert_edge(Gap a, Gap b);
  void delete_edge(int e);
  /// Per old id, the id after compact(); -1 for an id that was deleted.
  struct Renumbering {
    std::vector<int> vertex, edge;
  };
  /// Collects garbage: the live vertices and edges numbered 0, 1, … in their old order, each
  /// edge keeping its ends in order; the lists keep their cyclic order. Its own code, as
  /// everything here: the kernel's compaction is compared with it.
  Renumbering compact();

  [[nodiscard]] bool has_vertex(int v) const;
  [[nodiscard]] bool has_edge(int e) const;
  [[nodiscard]] int vertex_bound() const { return static_cast<int>(data_.lists.size()); }
  [[nodiscard]] int edge_bound() const { return static_cast<int>(data_.ends.size()); }
  [[nodiscard]] int vertex_count() const { return vertices_; }
  [[nodiscard]] int edge_count() const { return edges_; }
  [[nodiscard]] int origin(End d) const;
  /// The list of directed edges leaving `v`, in cyclic order.
  [[nodiscard]] const std::vector<End>& rotation(int v) const;
  /// The directed edge after `d` at its origin: O(valence).
  [[nodiscard]] End next(End d) const;
  /// Faces: boundary walks (each starting at its smallest directed edge), then one
  /// empty walk per isolated vertex. `point_spheres` gets those vertices.
  [[nodiscard]] std::vector<std::vector<End>> faces(std::vector<int>* point_spheres = nullptr) const;
  [[nodiscard]] int face_count() const;
  [[nodiscard]] int component_count() const;
  [[nodiscard]] const AdjacencyLists& lists() const { return data_; }

 private:
  std::vector<End>& list_of(int v) { return *data_.lists[static_cast<std::size_t>(v)]; }
  [[nodiscard]] std::size_t position(End d) const;
  void check_gap(const Gap& g, const char* which) const;

  AdjacencyLists data_;
  int vertices_ = 0;
  int edges_ = 0;
};

}  // namespace topofuzz::model
