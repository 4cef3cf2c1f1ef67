// Typed handles of the rotation-system kernel: vertices, edges, darts, faces and corners.
//
// Conventions (docs/conventions.md, contracts §1): edge k has two darts, k+ (id 2k) leaving
// the edge's first end and k- (id 2k+1) leaving its second end; rev(k+) = k-.
#pragma once

#include <compare>
#include <cstdint>
#include <functional>
#include <string>

namespace topofuzz {

/// The integer behind every handle.
using Index = std::uint32_t;

/// The value of a handle that names nothing.
inline constexpr Index kNoIndex = 0xFFFFFFFFu;

/// A typed index; `Tag` keeps vertex, edge, dart and face handles apart.
template <class Tag>
struct Handle {
  Index value = kNoIndex;

  constexpr Handle() = default;
  constexpr explicit Handle(Index v) : value(v) {}

  /// True unless this is the null handle.
  [[nodiscard]] constexpr bool valid() const { return value != kNoIndex; }
  constexpr auto operator<=>(const Handle&) const = default;
};

struct VertexTag {};
struct EdgeTag {};
struct FaceTag {};

/// A vertex id: 0, 1, 2, … in creation order, never reused.
using VertexId = Handle<VertexTag>;
/// An edge id: 0, 1, 2, … in creation order, never reused.
using EdgeId = Handle<EdgeTag>;
/// A face id of a face policy that stores faces; ids of dead faces may be reused.
using FaceId = Handle<FaceTag>;

/// A directed edge: edge k's dart k+ has id 2k, k- has id 2k+1.
struct Dart {
  Index value = kNoIndex;

  constexpr Dart() = default;
  constexpr explicit Dart(Index v) : value(v) {}

  /// The dart k+ of edge k, leaving the edge's first end.
  [[nodiscard]] static constexpr Dart plus(EdgeId e) { return Dart{e.value * 2u}; }
  /// The dart k- of edge k, leaving the edge's second end.
  [[nodiscard]] static constexpr Dart minus(EdgeId e) { return Dart{e.value * 2u + 1u}; }

  [[nodiscard]] constexpr bool valid() const { return value != kNoIndex; }
  [[nodiscard]] constexpr EdgeId edge() const { return EdgeId{value >> 1}; }
  [[nodiscard]] constexpr bool is_plus() const { return (value & 1u) == 0u; }
  /// The other dart of the same edge.
  [[nodiscard]] constexpr Dart rev() const { return Dart{value ^ 1u}; }

  constexpr auto operator<=>(const Dart&) const = default;
};

/// A gap between two consecutive darts in a vertex's rotation, or the single corner of an
/// isolated vertex. The corner after dart d lies between d and next(d), on the face that
/// contains next(d) and rev(d).
class Corner {
 public:
  constexpr Corner() = default;

  /// The only corner of the isolated vertex `v` (written `v<i>` in .ops).
  [[nodiscard]] static constexpr Corner at_vertex(VertexId v) { return Corner{true, v.value}; }
  /// The corner after dart `d` (written `<k>+` or `<k>-` in .ops).
  [[nodiscard]] static constexpr Corner after(Dart d) { return Corner{false, d.value}; }

  [[nodiscard]] constexpr bool is_vertex() const { return is_vertex_; }
  [[nodiscard]] constexpr VertexId vertex() const {
    return is_vertex_ ? VertexId{value_} : VertexId{};
  }
  [[nodiscard]] constexpr Dart dart() const { return is_vertex_ ? Dart{} : Dart{value_}; }

  constexpr bool operator==(const Corner&) const = default;

 private:
  constexpr Corner(bool is_vertex, Index value) : is_vertex_(is_vertex), value_(value) {}
  bool is_vertex_ = true;
  Index value_ = kNoIndex;
};

/// `v3`, `e5`, `f2`.
std::string to_string(VertexId v);
std::string to_string(EdgeId e);
std::string to_string(FaceId f);
/// `5+` or `5-`, as in .ops.
std::string to_string(Dart d);
/// `v3` or `5+`, as in .ops.
std::string to_string(Corner c);

}  // namespace topofuzz

template <class Tag>
struct std::hash<topofuzz::Handle<Tag>> {
  std::size_t operator()(topofuzz::Handle<Tag> h) const noexcept { return h.value; }
};
template <>
struct std::hash<topofuzz::Dart> {
  std::size_t operator()(topofuzz::Dart d) const noexcept { return d.value; }
};
