// Polygon soups: OFF, OBJ, PLY and STL readers, each a pure function of the bytes. A
// reader only parses; whether the faces form a manifold is decided by manifold.hpp, which
// reports problems with the lines the readers record here.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "topofuzz/formats/format_error.hpp"

namespace topofuzz {

struct Soup {
  std::vector<std::array<double, 3>> positions;
  /// Per face: 0-based vertex indices as written (after OBJ's relative indices are resolved);
  /// they may be out of range, which validation reports.
  std::vector<std::vector<long long>> faces;
  /// Per face: the text line it was read from, or for binary files its 1-based record number.
  std::vector<int> face_lines;
  /// "off", "obj", "ply" or "stl".
  std::string format;
  /// Binary formats name records, not lines, in face_lines.
  bool binary = false;
};

/// OFF: an optional header keyword (OFF, COFF, NOFF, CNOFF, STOFF, …), counts on the header
/// line or the next, `#` comments anywhere, per-vertex and per-face colours ignored.
Soup read_off(std::string_view bytes, const std::string& file);

/// OBJ: `v` and `f` statements; index forms i, i/t, i//n, i/t/n; negative (relative)
/// indices; comments, groups, materials and every other statement ignored.
Soup read_obj(std::string_view bytes, const std::string& file);

/// PLY: ascii and binary_little_endian; element `vertex` (x, y, z of any numeric type, other
/// properties skipped) and element `face` with a list property vertex_indices (or
/// vertex_index); other elements skipped.
Soup read_ply(std::string_view bytes, const std::string& file);

/// STL, ascii or binary (told apart by the binary size rule); vertices with identical
/// coordinates are welded into one.
Soup read_stl(std::string_view bytes, const std::string& file);

/// By the file's extension (.off .obj .ply .stl, any case). Unreadable or unknown: FormatError.
Soup read_soup_file(const std::string& path);

/// The format name of a path's extension ("off", "obj", "ply", "stl", "ops") or "".
std::string format_of_path(const std::string& path);

/// The whole file, or FormatError at line 0.
std::string read_file_bytes(const std::string& path);

}  // namespace topofuzz
