// The native lockstep: the libraries' own composite operators (CGAL::Euler::split_edge,
// OpenMesh's collapse, …) against the catalog's minimal-operator programs. A sequence starts
// from a closed polygon mesh that the adapter loads, then draws composite instances among the
// adapter's native operators; each instance whose reference preconditions hold and which the
// adapter says is inside the library's documented domain is applied to the reference as its
// program (with the composite oracle) and to the library by its own function, and the two are
// compared as in the lockstep (up to a renaming of what the operator touched, IdMaps::rebind).
// Anything that goes wrong inside the documented domain is a finding.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <map>
#include <string>
#include <vector>

#include "topofuzz/diff/adapter.hpp"
#include "topofuzz/diff/campaign.hpp"
#include "topofuzz/diff/engine.hpp"
#include "topofuzz/formats/ops.hpp"

namespace topofuzz::diff {

struct NativeOptions {
  std::uint64_t seed = 1;
  unsigned steps = 16;           ///< composite operators applied per sequence
  unsigned draws_per_step = 24;  ///< draws for one step until one is inside both domains
  bool library_verdicts = true;  ///< run the library's own checkers after every step
  bool isolate = true;           ///< run each sequence in a forked worker
  /// Start sequences from open meshes too (run_native_campaign clears it for an adapter
  /// without Capabilities::borders).
  bool open_meshes = true;
  /// Start sequences only from the start meshes whose faces are all triangles (set for an
  /// adapter with Capabilities::triangles_only by every run_native_* function).
  bool triangles_only = false;
  unsigned timeout_seconds = 20;
  /// Robustness mode: each step prefers an instance inside the catalog's preconditions but
  /// outside the library's documented domain, and gives it to the library. A refusal (an
  /// exception that leaves the mesh as it was), the catalog's result, or another valid surface
  /// (which ends the sequence) are fine there; a crash, an abort or a hang is a
  /// `precondition_crash` finding, a broken structure an `outside_domain_corruption` one, both
  /// classified `outside_domain` and reported apart from the findings inside the domain.
  bool robustness = false;
};

/// What happened to the draws of one native operator.
struct NativeOperatorStats {
  std::string route;                    ///< the library function
  std::uint64_t applied = 0;            ///< applied by the library and compared
  std::uint64_t outside_reference = 0;  ///< the catalog's own precondition fails
  std::uint64_t outside_library = 0;    ///< outside the library's documented domain
  std::uint64_t declined = 0;           ///< the adapter declined it after all
  std::uint64_t failures = 0;           ///< applied, and a fatal event followed
  // Robustness mode (NativeOptions::robustness): instances outside the documented domain.
  std::uint64_t outside_applied = 0;   ///< given to the library
  std::uint64_t outside_refused = 0;   ///< it threw and left its mesh as it was
  std::uint64_t outside_agreed = 0;    ///< it did what the catalog does
  std::uint64_t outside_diverged = 0;  ///< it made another valid surface (the sequence ends)
  std::uint64_t outside_failed = 0;    ///< a crash, an abort, a hang or a broken structure
  /// Per library call: how often it was made (the operator's function, and calls made after it
  /// in the same step, Applied::then).
  std::map<std::string, std::uint64_t> calls;
  /// The documented rule each was outside, element names blanked ("v#"), with its count.
  std::map<std::string, std::uint64_t> outside_reasons;
  void add(const NativeOperatorStats& o);
};

// ---- for adapters' native_precondition ------------------------------------------------
/// What makes `rs` something other than a polygon mesh of simple faces without parallel
/// edges (CGAL's HalfedgeGraph "does not allow parallel edges", polygon meshes and OpenMesh's
/// faces have at least three sides, and a face is a simple polygon: no vertex twice on it, so
/// no edge with one face on both sides): "a self-loop (edge 3)", "parallel edges 2 and 5", "a
/// face of 2 sides (through 4+)", "a face that is not a simple polygon …"; "" when none.
/// With holes (the libraries' borders), also: "edge 4 with a border on both sides (a dangling
/// edge)", "v3 on two border loops (a pinched, non-manifold vertex)"; a hole is a simple
/// polygon as a face is. So the domain is a 2-manifold with boundary.
std::string polygon_mesh_problem(const RotationSystem& rs, const HoleFlags& holes = HoleFlags{});
/// "" when every face of `rs` that is not a hole is a triangle (what a TriMesh holds), else
/// the first other one: "a face of 4 sides (through 3+)".
std::string triangle_mesh_problem(const RotationSystem& rs, const HoleFlags& holes = HoleFlags{});
/// The number of darts on the face of `d`.
std::size_t face_degree(const RotationSystem& rs, Dart d);
/// How many distinct faces outside the faces around `v` share an edge with one of them.
std::size_t faces_beyond_star(const RotationSystem& rs, VertexId v);

/// A closed polygon mesh a sequence starts from: inside CGAL's and OpenMesh's documented
/// domains (no self-loops, no parallel edges, every face at least a triangle).
struct StartMesh {
  std::string name;
  Index vertices = 0;
  std::vector<std::vector<Index>> faces;
  /// Border loops, as polygons that close the surface: the reference marks them as holes and
  /// the library holds border half-edges there (empty: a closed mesh).
  std::vector<std::vector<Index>> holes;
};
const std::vector<StartMesh>& native_start_meshes();
/// The minimal operators that build `m` (its holes as faces), and after them a dart on each of
/// its holes.
Script start_mesh_script(const StartMesh& m);
std::vector<Dart> start_mesh_holes(const StartMesh& m);

/// A random polygon mesh with boundary: one of the start meshes, then up to `steps` composite
/// instances drawn as the native campaign draws them (every catalog entry that keeps a polygon
/// mesh), each kept only when its result is inside polygon_mesh_problem(). `start` receives
/// the start mesh's name. With `triangles_only`, a triangle start mesh and triangle results
/// only (what a TriMesh holds).
std::pair<RotationSystem, HoleFlags> random_polygon_surface(std::uint64_t seed, unsigned steps,
                                                            std::string* start = nullptr,
                                                            bool triangles_only = false);

struct NativeRun {
  Script start;                    ///< the start mesh's program
  std::vector<Dart> start_holes;   ///< after it, a dart on each hole (`H d` in .ops)
  std::string start_name;          ///< which start mesh (empty for a replayed program)
  std::vector<CompositeOp> steps;  ///< the composite operators applied, in order
  std::vector<Event> events;       ///< non-fatal ones first, at most one fatal event, last
  std::map<std::string, NativeOperatorStats> stats;  ///< by composite name
  std::string stopped;  ///< a replay that stopped early: why (a step outside a domain)
  [[nodiscard]] const Event* fatal() const {
    return !events.empty() && events.back().fatal() ? &events.back() : nullptr;
  }
};

/// Sequence `index` of the campaign seeded by o.seed: a start mesh, then up to o.steps
/// composite instances drawn among the adapter's native operators.
NativeRun run_native_sequence(Adapter& adapter, std::uint64_t index, const NativeOptions& o);
/// A given program: the start, then each step as written; a step outside a domain (or whose
/// operands are gone) ends the run, and `stopped` says why.
NativeRun replay_native(Adapter& adapter, const Script& start, const std::vector<Dart>& start_holes,
                        const std::vector<CompositeOp>& steps, const NativeOptions& o);
/// A sequence a fuzzer drives, in-process: start mesh `start` (modulo the ones the adapter
/// holds), then one step per seed, each step's draws from its own seed (so a mutated seed
/// changes that step and what follows, not what came before).
NativeRun run_native_seeded(Adapter& adapter, std::size_t start,
                            const std::vector<std::uint64_t>& step_seeds, const NativeOptions& o);
/// The same two in a forked worker (with o.isolate): a crash, an abort, a sanitizer report or
/// a timeout becomes the fatal event of the step it happened in.
NativeRun run_native_sequence_isolated(const AdapterFactory& make, std::uint64_t index,
                                       const NativeOptions& o);
NativeRun replay_native_isolated(const AdapterFactory& make, const Script& start,
                                 const std::vector<Dart>& start_holes,
                                 const std::vector<CompositeOp>& steps, const NativeOptions& o);

/// The .ops version 2 program of a run: the start's minimal operators, an `H` statement per
/// start hole, then one composite statement per step.
std::string native_ops(const Script& start, const std::vector<Dart>& start_holes,
                       const std::vector<CompositeOp>& steps);
/// Reads such a program back: the minimal operators and `H` statements before the first
/// composite statement are the start, the composite statements after it the steps. Throws
/// FormatError (naming `file` and the line) on a minimal operator or a hole statement after a
/// composite, or on a `U` statement.
void split_native_program(const OpsProgram& p, const std::string& file, Script& start,
                          std::vector<Dart>& start_holes, std::vector<CompositeOp>& steps);

/// A native program: the start mesh (minimal operators, then a dart on each hole), then the
/// composite steps the library applies natively. What a reproducer holds.
struct NativeProgram {
  Script start;
  std::vector<Dart> start_holes;
  std::vector<CompositeOp> steps;
  /// The statements its .ops file holds (a composite counts as one).
  [[nodiscard]] std::size_t statements() const {
    return start.size() + start_holes.size() + steps.size();
  }
};

/// The program on a smaller start: runs the start, then `reduce` on it (minimal operators or
/// composites that carry the hole flags, on the start mesh only), and writes the result as a
/// dense start program (script_from_rotations: vertex and edge ids renumbered in order, a
/// self-loop's darts swapped where INSERTEDGE needs it) with one `H` per hole; every step
/// operand is renamed to match (an element the steps create keeps its place after the start's).
/// nullopt when `reduce` throws or a step names an element the reduction removed. With a
/// `reduce` that does nothing it only renumbers: the steps run on the same surface.
/// With `steps_into_start` k > 0, the first k steps run on the start before `reduce` and
/// become part of it (re-basing onto a later state: the steps left name its elements).
std::optional<NativeProgram> rebase_native_start(
    const NativeProgram& p, const std::function<void(LinearMesh&, HoleFlags&)>& reduce,
    std::size_t steps_into_start = 0);

/// `p` without step `i`, the later steps' operands renamed: what step i made is gone (nullopt
/// when a later step names it) and what came after it moves down by as many ids.
std::optional<NativeProgram> drop_native_step(const NativeProgram& p, std::size_t i);

/// Shrinks `p` while `fails` (which replays a candidate and gives its fatal event when the same
/// finding comes out) holds: removes steps one at a time (drop_native_step), takes the state
/// after the first k steps as the start when that is shorter, shrinks the start mesh itself
/// (rebase_native_start with: deleting an edge, with an end it leaves isolated or not,
/// collapsing an edge, deleting an isolated vertex, filling a hole; two at once when no single
/// one keeps the finding), and again
/// until neither helps, `max_replays` candidates have been tried or `max_seconds` have passed (a
/// hang costs its timeout per candidate). `event` receives the last failing candidate's event.
/// Returns the smallest failing program found.
NativeProgram shrink_native_program(
    NativeProgram p, const std::function<std::optional<Event>(const NativeProgram&)>& fails,
    Event& event, std::size_t max_replays = 4000, double max_seconds = 120);

/// Whether an event kind is one of robustness mode's, outside the documented domain
/// (precondition_crash, outside_domain_corruption).
bool outside_domain_kind(const std::string& kind);
/// For a finding of such a kind: classification "outside_domain" (never a bug), the
/// explanation the event's expectation (which names the documented rule broken).
void classify_outside_domain(Finding& f);

/// A native campaign on one adapter.
struct NativeCampaign {
  std::string adapter, version;
  std::uint64_t sequences = 0;
  double seconds = 0;
  std::map<std::string, NativeOperatorStats> stats;
  std::vector<Finding> findings;  ///< each with a shrunk .ops v2 reproducer (Finding::ops)
};
/// Runs sequences 0, 1, … until `sequences` (0: no limit) or `max_seconds` (0: no limit).
/// A fatal event with a new signature is shrunk (steps removed while it still happens) and
/// classified with `policy` and the built-in table.
NativeCampaign run_native_campaign(const AdapterFactory& make, const NativeOptions& o,
                                   std::uint64_t sequences, double max_seconds,
                                   const std::vector<FindingRule>& policy = {});
/// The report: per adapter and native operator, what was applied, what fell outside the
/// library's documented domain and why, and the findings with their reproducers.
std::string native_report_md(const std::vector<NativeCampaign>& runs, const NativeOptions& o);

}  // namespace topofuzz::diff
