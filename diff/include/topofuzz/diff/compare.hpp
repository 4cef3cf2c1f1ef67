// Comparing a library's structure with the reference kernel, converting between the neutral
// half-edge form and a rotation system, and deriving corrupt structures from valid ones.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "topofuzz/diff/adapter.hpp"
#include "topofuzz/kernel/holes.hpp"
#include "topofuzz/kernel/rotation_system.hpp"
#include "topofuzz/oracles/validity.hpp"

namespace topofuzz::diff {

/// The first way a library's state differs from the reference.
struct Mismatch {
  /// "structure", "corners", "counts", "reported_counts", "mapping", "faces", "rotation"
  std::string check;
  /// Which rule of that check: the half-edge validator's rule, the count that differs
  /// ("F"), "vertex_map", "dart_map", "origin", "twin", "face_cycle", "rotation", …
  std::string rule;
  std::string expected;  ///< what the reference says
  std::string actual;    ///< what the library has
};

/// The reference rotation system in neutral form: half-edge i is the i-th live dart in id
/// order, faces numbered as Facing finds them, vertices dense in id order; the id maps are
/// filled in. The darts on the faces `holes` marks are border half-edges (face kBorder), and
/// those faces are not listed.
HalfEdgeView reference_view(const RotationSystem& rs, const HoleFlags& holes = HoleFlags{});

/// The view as the structure topofuzz's half-edge validator reads (prev computed from next;
/// an index out of range becomes -1 and is reported by the validator).
HalfEdgeStructure to_structure(const HalfEdgeView& v);

/// Compares everything, in this order: the library's structure is a valid half-edge
/// structure; V, E, F, C and genus; the library's own counts; the dart and vertex maps;
/// every face as a cyclic vertex sequence; every vertex's rotation. nullopt when all agree.
/// Without holes a border half-edge is a mismatch (rule "closed"); with `holes`, a dart is a
/// border half-edge exactly when it lies on a hole (rule "border"), a border loop counting as
/// a face of the surface and not among the library's own faces.
std::optional<Mismatch> compare(const RotationSystem& reference, const HalfEdgeView& library,
                                const HoleFlags& holes = HoleFlags{});

/// The same for a corner-based library: first the corner lists themselves (check
/// "corners": every corner in exactly one vertex list, its own vertex's; every edge-end at
/// exactly one corner; a point-sphere's corner alone at its vertex; corner_next and
/// face_corner consistent with the lists), then their half-edge form as above.
std::optional<Mismatch> compare(const RotationSystem& reference, const CornerView& library,
                                const HoleFlags& holes = HoleFlags{});

/// The half-edge form of a corner view (half-edge 2e + end leaves the corner at that end of
/// edge e; rotations from the vertex lists). Indices the lists do not make sense of become
/// kNone, which compare() reports.
HalfEdgeView half_edge_view(const CornerView& v);

/// The reference rotation system as a corner-based library would store it (for tests and
/// as an example of the contract).
CornerView reference_corner_view(const RotationSystem& rs);

/// Conversion neutral form → topofuzz. Edge k pairs the k-th half-edge h with twin(h) (h the
/// lower index, playing k+); border loops become faces like any other. Throws
/// std::invalid_argument when the view is not a valid structure.
RotationSystem rotation_from_view(const HalfEdgeView& v);

/// Small pointer mutations that make a valid structure invalid.
enum class Corruption : std::uint8_t {
  stale_face,           ///< one half-edge names a face other than its cycle's
  broken_next,          ///< next(h) points into another cycle: next is no longer a valid cycle set
  two_fans,             ///< two vertices merged into one: one vertex with two fans
  twin_not_involution,  ///< twin(twin(h)) != h
  wrong_origin,         ///< a half-edge leaves a vertex its predecessor does not enter
  stale_vertex_halfedge,  ///< a vertex's half-edge does not leave it
};
inline constexpr Corruption kCorruptions[] = {
    Corruption::stale_face,          Corruption::broken_next,  Corruption::two_fans,
    Corruption::twin_not_involution, Corruption::wrong_origin, Corruption::stale_vertex_halfedge};
std::string_view to_string(Corruption c);

/// `valid` with one corruption applied, the element chosen by `seed`; nullopt when the
/// structure has nothing to corrupt that way (for example two_fans needs two vertices with
/// half-edges).
std::optional<HalfEdgeView> corrupt(const HalfEdgeView& valid, Corruption c, std::uint64_t seed);

}  // namespace topofuzz::diff
