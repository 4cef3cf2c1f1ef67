// The .ops text format, version 1 (contracts §2; docs/ops-format.md).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "topofuzz/formats/format_error.hpp"
#include "topofuzz/kernel/kernel.hpp"

namespace topofuzz {

/// The keys a `?` line may check, in their canonical order.
inline constexpr std::string_view kExpectationKeys[] = {"V", "E", "F", "C", "G", "chi"};

/// A `?` line: any subset of V E F C G chi.
struct Expectation {
  std::optional<long long> V, E, F, C, G, chi;
  bool operator==(const Expectation&) const = default;
};

/// One statement with the line it came from.
struct OpsStatement {
  bool is_expectation = false;
  Op op;
  Expectation expect;
  int line = 0;
  bool operator==(const OpsStatement&) const = default;
};

struct OpsProgram {
  std::vector<OpsStatement> statements;
  /// Only the operators, in order.
  [[nodiscard]] Script script() const;
};

/// Parses .ops text. Syntax errors (no header, unknown word, missing or extra fields, a
/// malformed corner or number) throw FormatError naming `file` and the line. Whether an id
/// exists is checked when the program runs, not here.
OpsProgram parse_ops(std::string_view text, const std::string& file);

/// Reads and parses a file; an unreadable file is a FormatError at line 0.
OpsProgram read_ops_file(const std::string& path);

/// The text of `program`: the header, then one statement per line. parse_ops(write_ops(p))
/// gives p again, line numbers aside.
std::string write_ops(const OpsProgram& program);
/// A script as .ops text, optionally ending with an expectation.
std::string write_ops(const Script& script, const std::optional<Expectation>& final_check = {});

/// The counts of a mesh as an expectation with every key.
Expectation expectation_of(const RotationSystem& rs);
/// Names every key where `actual` differs from what `expected` asks, e.g. "F=3 (got 2)".
std::string expectation_mismatch(const Expectation& expected, const Expectation& actual);

/// An .ops program that rebuilds `rs` from point-spheres with CREATEVERTEX and INSERTEDGE
/// only: the same rotation at every vertex. Live vertices and edges keep their order but are
/// renumbered densely (ids are kept when nothing was deleted); a self-loop whose darts sit as
/// k-, k+ side by side is written reversed, the one shape INSERTEDGE cannot make in id order.
/// Comments record every renaming. `vertex_map` / `edge_map` (if given) receive, per old id,
/// the new id (kNoIndex for deleted ids); `reversed` the old ids of reversed edges.
std::string write_rebuild_ops(const RotationSystem& rs, std::vector<Index>* vertex_map = nullptr,
                              std::vector<Index>* edge_map = nullptr,
                              std::vector<Index>* reversed = nullptr);

}  // namespace topofuzz
