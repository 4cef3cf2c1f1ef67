// Random composite instances: operands drawn from the live elements of a state so that the
// catalog's preconditions hold often (two corners of one face for split_face, two darts into
// one vertex for split_vertex and vertex_split, a 3-cycle for split_loop, faces far apart for
// join_loop, darts on one hole for the border operators). The native lockstep, the in-process
// campaign and the exhaustive sweeps draw or enumerate with these pieces.
#pragma once

#include <array>
#include <optional>
#include <random>
#include <vector>

#include "topofuzz/composite/composite.hpp"
#include "topofuzz/kernel/holes.hpp"
#include "topofuzz/kernel/rotation_system.hpp"

namespace topofuzz {

/// The live darts and vertices of a state, which the draws of one step pick from.
struct LiveElements {
  std::vector<Dart> darts;
  std::vector<Dart> hole_darts;  ///< the darts on holes
  std::vector<VertexId> vertices;
  LiveElements(const RotationSystem& rs, const HoleFlags& holes);
};

/// An instance of `kind` with operands drawn from `live`, the live elements of `rs`; nullopt
/// when there is nothing to draw from. The catalog's preconditions may still fail (expand()
/// tells). Cost: O(1) for most kinds; O(darts × valence²) for split_loop; join_loop reads
/// every face once (O(darts × valence)).
[[nodiscard]] std::optional<CompositeOp> draw_composite(std::mt19937_64& rng,
                                                        const RotationSystem& rs,
                                                        const LiveElements& live,
                                                        CompositeKind kind);

/// True when `op` on `rs` with `holes` fails one of the catalog's cheap preconditions (a
/// self-loop where an edge with two ends is asked for, one face on both sides of an edge, a
/// face that is a hole already or not one, pipe faces of different degrees, ...): each test
/// here is one that expand() makes too, so a true answer means expand() throws, and a false
/// one decides nothing (expand() stays the judge). The draws use it to drop most
/// inapplicable instances without building a program or throwing. Operands that are not live
/// or of the wrong kind are left to expand(). Cost: O(the faces and stars of the operands).
[[nodiscard]] bool fails_cheap_precondition(const RotationSystem& rs, const HoleFlags& holes,
                                            const CompositeOp& op);

/// draw_composite(), kept only when the catalog's preconditions hold (expand() succeeds on
/// `rs` with `holes`) and the result has at most `max_vertices` vertices and `max_edges`
/// edges (the prediction's counts): an instance a generator can apply as it is.
[[nodiscard]] std::optional<CompositeOp> draw_applicable(std::mt19937_64& rng,
                                                         const RotationSystem& rs,
                                                         const HoleFlags& holes, CompositeKind kind,
                                                         Index max_vertices, Index max_edges,
                                                         Expansion* program = nullptr,
                                                         CompositePrediction* prediction = nullptr);

/// The 3-cycles d1 d2 d3 that start with `d1`: d2 leaves target(d1), d3 leaves target(d2)
/// and ends at origin(d1) (split_loop's operands; the catalog then asks more of them).
[[nodiscard]] std::vector<std::array<Dart, 3>> three_cycles_from(const RotationSystem& rs, Dart d1);

}  // namespace topofuzz
