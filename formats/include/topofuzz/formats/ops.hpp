// The .ops text format, versions 1 and 2 (docs/ops-format.md). Version 2 adds the hole
// statements `H <dart>` and `U <dart>` (formats/holes.hpp) and the composite statements of
// composite/composite.hpp (`split_edge 3`).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "topofuzz/composite/composite.hpp"
#include "topofuzz/formats/format_error.hpp"
#include "topofuzz/kernel/kernel.hpp"

namespace topofuzz {

/// The keys a `?` line may check, in their canonical order.
inline constexpr std::string_view kExpectationKeys[] = {"V", "E", "F", "C", "G", "chi"};

/// A `?` line: any subset of V E F C G chi, and in version 2 `holes` (faces marked as holes).
struct Expectation {
  std::optional<long long> V, E, F, C, G, chi, holes;
  bool operator==(const Expectation&) const = default;
};

/// A hole statement of version 2: `H d` marks the face of dart d as a hole, `U d` unmarks it.
enum class HoleStatement : std::uint8_t { none, mark, unmark };

/// One statement with the line it came from: an operator, a `?` expectation, a hole mark or
/// (version 2) a composite operator.
struct OpsStatement {
  bool is_expectation = false;
  Op op;
  Expectation expect;
  int line = 0;
  HoleStatement hole = HoleStatement::none;
  Dart hole_dart;  ///< the dart of `H` / `U`
  bool is_composite = false;
  CompositeOp composite;  ///< a composite statement (`split_edge 3`)
  /// `compact` (version 2): Mesh::compact(); the statements after it use the new ids.
  bool is_compact = false;
  /// A minimal operator statement (not `?`, `H`, `U`, a composite or `compact`).
  [[nodiscard]] bool is_op() const {
    return !is_expectation && hole == HoleStatement::none && !is_composite && !is_compact;
  }
  bool operator==(const OpsStatement&) const = default;
};

struct OpsProgram {
  int version = 1;  ///< the header's version: 1, or 2 when hole or composite statements may appear
  std::vector<OpsStatement> statements;
  /// The minimal operators in order, each composite replaced by its expansion. A program
  /// with composites is run from the empty mesh on a scratch copy to expand them (O(length ×
  /// mesh size)); a composite whose precondition fails there throws TopologyError naming its
  /// line. After a minimal operator that the kernel rejects, the minimal operators that
  /// follow are kept as written and the first composite after it ends the script: a run
  /// stops at the rejected operator anyway. Hole flags (H and U statements, and the marks of
  /// composites such as make_hole) are carried on the scratch copy, as composites read them,
  /// but a script holds none. `compact` statements are not in the script either: every id
  /// after one is translated back to the id the element has without compaction (vertex and
  /// edge ids in creation order, never reused), so the script builds the same surface with
  /// the ids of a mesh that never compacts.
  [[nodiscard]] Script script() const { return script(nullptr); }
  /// The same, and per operator of the script the line of the statement it comes from.
  [[nodiscard]] Script script(std::vector<int>* lines) const;
  /// True when some statement is a composite.
  [[nodiscard]] bool has_composites() const;
  /// True when some statement is `compact`.
  [[nodiscard]] bool has_compactions() const;
};

/// Parses .ops text. Syntax errors (no header, unknown word, missing or extra fields, a
/// malformed corner or number) throw FormatError naming `file` and the line. Whether an id
/// exists is checked when the program runs, not here.
OpsProgram parse_ops(std::string_view text, const std::string& file);

/// Reads and parses a file; an unreadable file is a FormatError at line 0.
OpsProgram read_ops_file(const std::string& path);

/// The text of `program`: the header (version 2 when it has hole statements), then one
/// statement per line. parse_ops(write_ops(p)) gives p again, line numbers aside.
std::string write_ops(const OpsProgram& program);
/// A script as .ops text, optionally ending with an expectation.
std::string write_ops(const Script& script, const std::optional<Expectation>& final_check = {});

/// The counts of a mesh as an expectation with every key but `holes` (holes.hpp has the
/// overload that counts them).
Expectation expectation_of(const RotationSystem& rs);
/// Names every key where `actual` differs from what `expected` asks, e.g. "F=3 (got 2)".
std::string expectation_mismatch(const Expectation& expected, const Expectation& actual);

/// An .ops program that rebuilds `rs` from point-spheres with CREATEVERTEX and INSERTEDGE
/// only: the same rotation at every vertex. Live vertices and edges keep their order but are
/// renumbered densely (ids are kept when nothing was deleted); a self-loop whose darts sit as
/// k-, k+ side by side is written reversed, the one shape INSERTEDGE cannot make in id order.
/// Comments record every renaming. `vertex_map` / `edge_map` (if given) receive, per old id,
/// the new id (kNoIndex for deleted ids); `reversed` the old ids of reversed edges. With
/// `hole_dart` (per dart id, true on hole faces), each hole face gets an `H` statement and
/// the header says version 2.
std::string write_rebuild_ops(const RotationSystem& rs, std::vector<Index>* vertex_map = nullptr,
                              std::vector<Index>* edge_map = nullptr,
                              std::vector<Index>* reversed = nullptr,
                              const std::vector<bool>* hole_dart = nullptr);

}  // namespace topofuzz
