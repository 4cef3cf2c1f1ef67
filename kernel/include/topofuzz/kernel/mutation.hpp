// Named mutation points: bugs a real implementer could write, compiled in only when the
// build sets TOPOFUZZ_MUTATION (the `mutants` preset). Otherwise TOPOFUZZ_MUTANT(id) is the
// constant false and the compiler removes every mutated branch: zero cost.
#pragma once

#include <string_view>

namespace topofuzz::mutation {

struct Mutant {
  int id;
  std::string_view name;
  std::string_view what;
};

/// Every mutation point in the kernel and its policies.
inline constexpr Mutant kMutants[] = {
    {1, "same_gap_order", "same gap: k- goes right after the naming dart, not after k+"},
    {2, "splice_stale_prev", "splice: the old successor's prev is not pointed at the new dart"},
    {3, "splice_off_by_one", "splice: the new dart goes after next(d) instead of after d"},
    {4, "isolated_count_on_link",
     "the isolated-vertex count is not lowered when a point-sphere gets a dart"},
    {5, "first_dart_stale", "unlink: a vertex keeps the deleted dart as its first dart"},
    {6, "isolated_not_restored", "unlink: a vertex losing its last dart is not marked isolated"},
    {7, "valence_on_unlink", "unlink: the valence is not lowered"},
    {8, "loop_one_end",
     "a self-loop between two corners of one vertex: k- spliced after c1's dart"},
    {9, "delete_plus_only", "DELETEEDGE unlinks k+ only"},
    {10, "edge_count_on_delete", "DELETEEDGE does not lower the edge count"},
    {11, "vertex_count_on_delete", "DELETEVERTEX does not lower the vertex count"},
    {12, "left_corner_no_skip", "the corner k+ leaves is taken before k- even when k- precedes it"},
    {13, "delete_vertex_with_darts", "DELETEVERTEX does not check that the vertex is isolated"},
    {14, "vertex_corner_with_darts", "INSERTEDGE accepts a vertex corner on a vertex with darts"},
    {15, "split_relabel_larger",
     "linear split: the larger side gets the fresh id (degrees swapped)"},
    {16, "merge_relabel_wrong_run", "linear merge: the kept face's own darts are relabelled"},
    {17, "merge_degree_off_by_one", "linear merge: degree d1 + d2 + 1"},
    {18, "split_degree_off_by_one", "linear split: the larger side's degree is one too many"},
    {19, "point_sphere_not_freed", "DELETEVERTEX leaves its point-sphere face alive"},
    {20, "point_sphere_dropped", "CREATEVERTEX makes no point-sphere face"},
    {21, "point_sphere_doubled", "CREATEVERTEX makes two point-sphere faces"},
    {22, "one_gon_as_point_sphere",
     "linear delete-merge: a merged 1-gon is taken for a point-sphere"},
    {23, "vertex_face_stale",
     "linear insert: a vertex that gets a dart keeps its point-sphere face id"},
    {24, "join_reported_as_handle", "linear insert: a join is reported as add_handle"},
    {25, "split_reported_as_merge", "linear delete: a split is reported as merge_faces"},
    {26, "representative_stale",
     "linear delete-merge: the face keeps the deleted dart as representative"},
    {27, "face_count_on_free", "linear: freeing a face does not lower the face count"},
    {28, "delete_split_wrong_seed",
     "linear delete-split: both sides seeded from the corner k+ left"},
    {29, "tree_split_wrong_piece", "tree split: k+ closes the first piece instead of the second"},
    {30, "tree_merge_order", "tree merge: the second face's darts go before k+"},
    {31, "tree_position_off_by_one", "tree position: a right child does not count its parent"},
    {32, "tree_fresh_id_to_larger", "tree split: the larger piece gets the fresh id"},
    {33, "tree_size_not_pulled", "tree join: the new root's size is not recomputed"},
    {34, "hybrid_flatten_unlabelled",
     "hybrid: a tree face flattened to a cycle keeps its darts marked as in a tree"},
    // planted faults for the campaign's crash and hang isolation (fuzz/README.md)
    {35, "tree_join_nil_write",
     "tree join: a point-sphere joining a face of 12+ darts writes to its empty part's root (nil): "
     "an out-of-range write"},
    {36, "tree_run_walk_no_end",
     "tree merge: a plain cycle's run (merged face of 9+ darts) is walked to the reverse of its "
     "first dart, often on another face: the walk never ends"},
    // composite operators (composite/src/composite.cpp): programs and predictions
    {37, "split_edge_one_gap_late",
     "split_edge: the second new edge goes after the dart after e-, not before e- (after e- would "
     "be equivalent: the same rotations once e goes)"},
    {38, "collapse_anchor_stays",
     "collapse_edge: every moved dart is placed right after d (their order reversed)"},
    {39, "collapse_keeps_vertex", "collapse_edge: the isolated target vertex is not deleted"},
    {40, "flip_wrong_corner",
     "flip_edge: the new edge's second end goes after phi(e-) instead of after its reverse"},
    {41, "center_spokes_at_the_rim",
     "add_center_vertex: spokes 2..s start after a0+ at the rim, not after a0- at the center"},
    {42, "triangulate_skips_a_chord", "triangulate_face: the first chord is not inserted"},
    {43, "pipe_misaligned",
     "create_pipe: the i-th pipe edge ends one corner further on the second face"},
    {44, "collapse_predicts_no_rename",
     "collapse_edge prediction: the removed vertex is not renamed to its survivor"},
    {45, "pipe_predicts_a_handle",
     "create_pipe prediction: a join of two components is predicted as a handle"},
    {46, "center_removal_keeps_an_edge", "remove_center_vertex: the last edge at v is not deleted"},
    {47, "remove_face_keeps_a_vertex",
     "remove_face: the first vertex left without edges is not deleted"},
    {48, "remove_face_keeps_an_edge",
     "remove_face: the last edge with a hole on its other side is not deleted"},
    {49, "remove_face_deletes_a_face_edge",
     "remove_face: an edge with a face on its other side is deleted too"},
    {50, "border_face_wrong_corner",
     "add_face_to_border: the new edge ends after d2 instead of after rev(d2)"},
    {51, "border_vertex_wrong_corner",
     "add_vertex_and_face_to_border: the second edge ends after a+ at target(d1), not after a- at "
     "the new vertex"},
    {52, "remove_face_predicts_unmasked",
     "remove_face prediction: the merged holes are traced without masking the removed edges"},
    {53, "remove_face_predicts_no_split",
     "remove_face prediction: the number of components never changes"},
    {54, "border_face_predicts_a_short_face",
     "add_face_to_border prediction: the new face misses target(d2)"},
    {55, "hole_marks_dropped",
     "expand: the marks that give each face the composite's hole flag are left out"},
    {56, "contract_edge_contracts_a_hole",
     "contract_edge: a hole of three sides on the edge is merged away like a triangle"},
    {57, "split_vertex_anchor_stays",
     "split_vertex: every moved edge is placed after the new edge at the new vertex (their order "
     "reversed)"},
    {58, "split_vertex_keeps_d2",
     "split_vertex: the program stops before rev(d2), which stays at v"},
    {59, "split_vertex_predicts_d2_face_unchanged",
     "split_vertex prediction: the face of d2 does not gain the new vertex"},
    {60, "join_loop_keeps_a_rung", "join_loop: the last rung of the pipe is not collapsed"},
    {61, "cut_keeps_a_rung", "cut: the first rung of the ring is not deleted"},
    {62, "contract_face_keeps_an_edge",
     "contract_face: the last edge of the face is not collapsed"},
    {63, "join_loop_predicts_no_handle",
     "join_loop prediction: gluing two faces of one component adds no handle"},
    {64, "cut_predicts_a_split",
     "cut prediction: every cut is predicted to cut the component in two"},
    {65, "contract_face_predicts_faces_unshortened",
     "contract_face prediction: the faces beyond keep the darts on the contracted edges"},
    {66, "split_loop_copy_from_the_start",
     "split_loop: each copy of a cycle edge ends after the connector it starts from, not after the "
     "one it should reach"},
    {67, "split_loop_predicts_no_copies",
     "split_loop prediction: no corner of a face is read as a copy of its vertex"},
    {68, "split_edge_and_faces_one_step",
     "split_edge_and_faces: each new edge ends one step along the face, not two"},
    {69, "vertex_split_one_triangle",
     "vertex_split: the face of d2 is not cut (only one triangle beside the new edge)"},
    {70, "split_edge_and_faces_predicts_no_cuts",
     "split_edge_and_faces prediction: the faces beside the edge are predicted uncut"},
    {71, "vertex_split_predicts_the_wrong_cut",
     "vertex_split prediction: the face of d2 is cut at its first corner after vr"},
    // corruption away from what an operator touches, or that a later operator heals: what the
    // incremental checks cannot see and the whole-mesh checks every K operators must
    // (oracles/lockstep.hpp; their latency in reports/mutants.md)
    {72, "free_face_twice",
     "linear DELETEVERTEX: the point-sphere's face id goes on the free list twice (two later "
     "faces share it)"},
    {73, "merge_id_leaked",
     "linear merge by INSERTEDGE: the merged-away face id is never put on the free list"},
    {74, "isolated_count_on_delete_vertex",
     "DELETEVERTEX does not lower the isolated-vertex count"},
    {75, "isolated_count_minus_end",
     "unlink: a vertex isolated by losing a k- dart is not counted as isolated"},
    {76, "unlink_stale_prev",
     "unlink: the successor's prev keeps pointing at the removed dart (next is right)"},
    {77, "hybrid_grows_as_cycle",
     "tree merge by INSERTEDGE: a merged face past the threshold stays a plain cycle (healed when "
     "it is split small again)"},
    {78, "tree_join_ignores_priority",
     "treap join: the left tree's root always stays the root (boundary order right, heap order "
     "broken)"},
    {79, "tree_free_face_not_listed",
     "tree policies: a freed face id is not put on the free list (ids drift from the linear "
     "policy's)"},
    {80, "tree_dead_dart_links_kept",
     "tree DELETEEDGE: the deleted darts keep their tree links (a dead slot not cleared)"},
    {81, "isolated_count_on_link_loop",
     "a self-loop on an isolated vertex lowers the isolated-vertex count twice"},
    {82, "compact_prev_not_moved",
     "compact(): each dart's prev is copied with its old id (next is renamed right)"},
    {83, "compact_first_dart_not_moved",
     "compact(): each vertex keeps its first dart's old id"},
    {84, "linear_compact_rep_not_moved",
     "compact(): the linear policy keeps each polygon face's representative dart under its old "
     "id (point-spheres renamed right)"},
    {85, "tree_compact_keeps_shape",
     "compact(): the tree policies rename the nodes but keep each tree's shape, whose heap "
     "order rests on the old ids' priorities"},
    {86, "holes_compact_not_moved",
     "compact(): the hole flags stay at the old dart ids"},
};

/// The active mutant (0: none). Set by `topofuzz mutants`; read only in mutation builds.
inline int active = 0;

#ifdef TOPOFUZZ_MUTATION
#define TOPOFUZZ_MUTANT(id) (::topofuzz::mutation::active == (id))
inline constexpr bool kEnabled = true;
#else
#define TOPOFUZZ_MUTANT(id) false
inline constexpr bool kEnabled = false;
#endif

}  // namespace topofuzz::mutation
