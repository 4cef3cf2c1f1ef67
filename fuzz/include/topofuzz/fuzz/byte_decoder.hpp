// Bytes as a sequence of choices: every input decodes to a valid operator sequence, so the
// fuzzer spends its time on meshes, not on rejected syntax. A choice reads one or two bytes
// and is taken modulo what exists; an exhausted input reads zeros.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "topofuzz/kernel/kernel.hpp"

namespace topofuzz::gen {

class ByteDecoder {
 public:
  ByteDecoder(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  [[nodiscard]] bool empty() const { return pos_ >= size_; }
  /// How many bytes have been read (the start of the next statement, between statements).
  [[nodiscard]] std::size_t position() const { return pos_; }
  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  std::uint16_t word() { return static_cast<std::uint16_t>(byte() | (byte() << 8)); }

  /// The next operator for `rs`: create (while below `max_vertices`), delete an isolated
  /// vertex, insert between two corners (any isolated vertex or any dart gap; the same gap,
  /// or a corner on the same face, by choice), or delete an edge.
  Op next_op(const RotationSystem& rs, Index max_vertices = 16, Index max_edges = 48) {
    const int kind = byte() % 8;
    corners_.clear();  // the buffers are kept between calls: no allocation once large enough
    isolated_.clear();
    for (Index v = 0; v < rs.vertex_id_bound(); ++v)
      if (rs.is_isolated(VertexId{v})) {
        isolated_.push_back(VertexId{v});
        corners_.push_back(Corner::at_vertex(VertexId{v}));
      }
    for (Index d = 0; d < rs.dart_id_bound(); ++d)
      if (rs.has_dart(Dart{d})) corners_.push_back(Corner::after(Dart{d}));
    if (corners_.empty() || (kind == 0 && rs.vertex_count() < max_vertices))
      return Op::create_vertex();
    if (kind == 1 && !isolated_.empty())
      return Op::delete_vertex(isolated_[byte() % isolated_.size()]);
    if ((kind == 2 || rs.edge_count() >= max_edges) && rs.edge_count() > 0) {
      edges_.clear();
      for (Index e = 0; e < rs.edge_id_bound(); ++e)
        if (rs.has_edge(EdgeId{e})) edges_.push_back(EdgeId{e});
      return Op::delete_edge(edges_[word() % edges_.size()]);
    }
    const Corner c1 = corners_[word() % corners_.size()];
    const int how = byte() % 4;
    if (how == 0) return Op::insert_edge(c1, c1);  // the same gap
    if (how == 1 && !c1.is_vertex()) {            // a corner on the same face
      Dart x = rs.next(c1.dart());
      for (int k = byte() % 16; k > 0; --k) x = rs.phi(x);
      return Op::insert_edge(c1, Corner::after(rs.prev(x)));
    }
    return Op::insert_edge(c1, corners_[word() % corners_.size()]);
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  std::vector<Corner> corners_;
  std::vector<VertexId> isolated_;
  std::vector<EdgeId> edges_;
};

}  // namespace topofuzz::gen
