#include "topofuzz/formats/soup.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <unordered_map>

namespace topofuzz {

namespace {

// ---- text helpers ----------------------------------------------------------------------

struct Line {
  int number;
  std::vector<std::string_view> words;
};

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

std::vector<std::string_view> words_of(std::string_view s) {
  std::vector<std::string_view> w;
  std::size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && is_space(s[i])) ++i;
    const std::size_t start = i;
    while (i < s.size() && !is_space(s[i])) ++i;
    if (i > start) w.push_back(s.substr(start, i - start));
  }
  return w;
}

/// Walks the non-empty lines (after cutting `#` comments when `comments`), splitting each
/// into words in a reused buffer: no allocation per line.
class LineCursor {
 public:
  LineCursor(std::string_view text, bool comments) : text_(text), comments_(comments) {}

  /// The next line with a word on it, comment cut, not split; false at the end.
  bool next_raw(std::string_view& line, int& number) {
    while (pos_ < text_.size()) {
      std::size_t end = text_.find('\n', pos_);
      if (end == std::string_view::npos) end = text_.size();
      line = text_.substr(pos_, end - pos_);
      pos_ = end + 1;
      ++number_;
      if (comments_)
        if (auto h = line.find('#'); h != std::string_view::npos) line = line.substr(0, h);
      for (char c : line)
        if (!is_space(c)) {
          number = number_;
          return true;
        }
    }
    return false;
  }

  /// The next non-empty line; false at the end.
  bool next(Line& out) {
    while (pos_ < text_.size()) {
      std::size_t end = text_.find('\n', pos_);
      if (end == std::string_view::npos) end = text_.size();
      std::string_view line = text_.substr(pos_, end - pos_);
      pos_ = end + 1;
      ++number_;
      if (comments_)
        if (auto h = line.find('#'); h != std::string_view::npos) line = line.substr(0, h);
      out.words.clear();
      std::size_t i = 0;
      while (i < line.size()) {
        while (i < line.size() && is_space(line[i])) ++i;
        const std::size_t start = i;
        while (i < line.size() && !is_space(line[i])) ++i;
        if (i > start) out.words.push_back(line.substr(start, i - start));
      }
      if (!out.words.empty()) {
        out.number = number_;
        return true;
      }
    }
    return false;
  }
  [[nodiscard]] int line_number() const { return number_; }

 private:
  std::string_view text_;
  bool comments_;
  std::size_t pos_ = 0;
  int number_ = 0;
};

/// All non-empty lines (small inputs: headers, STL).
std::vector<Line> lines_of(std::string_view text, bool comments) {
  std::vector<Line> out;
  LineCursor cursor(text, comments);
  Line l;
  while (cursor.next(l)) out.push_back(l);
  return out;
}

template <class T>
bool parse_number(std::string_view s, T& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size();
}

/// Scans the next whitespace-separated number of `line` from `pos`; false when none is left.
template <class T>
bool scan(std::string_view line, std::size_t& pos, T& out, bool& malformed) {
  while (pos < line.size() && is_space(line[pos])) ++pos;
  if (pos >= line.size()) return false;
  const char* first = line.data() + pos;
  const char* last = line.data() + line.size();
  if (*first == '+') ++first;
  auto [end, ec] = std::from_chars(first, last, out);
  const std::size_t stop = static_cast<std::size_t>(end - line.data());
  malformed = ec != std::errc() || (stop < line.size() && !is_space(line[stop]));
  pos = stop;
  return true;
}

double real(std::string_view s, const std::string& file, int line, const char* what) {
  double v = 0;
  if (!parse_number(s, v))
    throw FormatError(file, line, std::string("'") + std::string(s) + "' is not a number (" + what + ")");
  return v;
}

long long integer(std::string_view s, const std::string& file, int line, const char* what) {
  long long v = 0;
  if (!parse_number(s, v))
    throw FormatError(file, line, std::string("'") + std::string(s) + "' is not an integer (" + what + ")");
  return v;
}

void no_nul(std::string_view bytes, const std::string& file, const char* format) {
  const auto nul = bytes.find('\0');
  if (nul == std::string_view::npos) return;
  const int line = 1 + static_cast<int>(std::count(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(nul), '\n'));
  throw FormatError(file, line, std::string("a NUL byte in an ASCII ") + format + " file");
}

// ---- binary helpers --------------------------------------------------------------------

struct Bytes {
  std::string_view data;
  std::size_t pos = 0;
  const std::string& file;

  [[nodiscard]] std::size_t left() const { return data.size() - pos; }
  void need(std::size_t n, const char* what) const {
    if (left() < n)
      throw FormatError(file, 0, std::string("the file ends inside ") + what + " (truncated)");
  }
  template <class T>
  T get(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, data.data() + pos, sizeof(T));  // the machines are little-endian
    pos += sizeof(T);
    return v;
  }
};

}  // namespace

// ---- OFF -------------------------------------------------------------------------------

Soup read_off(std::string_view bytes, const std::string& file) {
  no_nul(bytes, file, "OFF");
  Soup s;
  s.format = "off";
  LineCursor cursor(bytes, true);
  Line l;
  if (!cursor.next(l)) throw FormatError(file, 0, "empty OFF file");
  std::vector<std::string_view> counts(l.words.begin(), l.words.end());
  int count_line = l.number;
  const std::string_view head = counts.front();
  if (head.size() >= 3 && head.substr(head.size() - 3) == "OFF") {
    if (head.find('4') != std::string_view::npos || head.find('n') != std::string_view::npos)
      throw FormatError(file, l.number, "'" + std::string(head) + "': only 3-D OFF is supported");
    counts.erase(counts.begin());
    if (!counts.empty() && counts.front() == "BINARY")
      throw FormatError(file, l.number, "binary OFF is not supported");
    if (counts.empty()) {
      if (!cursor.next(l)) throw FormatError(file, count_line, "missing the vertex, face and edge counts");
      counts.assign(l.words.begin(), l.words.end());
      count_line = l.number;
    }
  }
  if (counts.size() < 2 || counts.size() > 3)
    throw FormatError(file, count_line, "expected the counts 'vertices faces [edges]'");
  const long long nv = integer(counts[0], file, count_line, "vertex count");
  const long long nf = integer(counts[1], file, count_line, "face count");
  if (counts.size() == 3) (void)integer(counts[2], file, count_line, "edge count");
  if (nv < 0 || nf < 0) throw FormatError(file, count_line, "negative counts");
  // every vertex and face takes at least two bytes: reject impossible counts before reserving
  if (static_cast<unsigned long long>(nv) + static_cast<unsigned long long>(nf) > bytes.size() / 2 + 1)
    throw FormatError(file, count_line, "the counts promise " + std::to_string(nv) + " vertices and " +
                                            std::to_string(nf) + " faces, more than the file can hold");
  auto too_short = [&] {
    return FormatError(file, count_line,
                       "the counts promise " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                           " faces but the file ends before");
  };
  s.positions.reserve(static_cast<std::size_t>(nv));
  std::string_view line;
  int number = 0;
  for (long long i = 0; i < nv; ++i) {
    if (!cursor.next_raw(line, number)) throw too_short();
    std::array<double, 3> p{};
    std::size_t pos = 0;
    for (int c = 0; c < 3; ++c) {
      bool malformed = false;
      if (!scan(line, pos, p[static_cast<std::size_t>(c)], malformed))
        throw FormatError(file, number, "a vertex needs x y z");
      if (malformed) throw FormatError(file, number, "'" + std::string(line) + "' is not a vertex x y z");
    }
    s.positions.push_back(p);  // anything after x y z is a colour, a normal, …
  }
  s.faces.reserve(static_cast<std::size_t>(nf));
  s.face_lines.reserve(static_cast<std::size_t>(nf));
  for (long long i = 0; i < nf; ++i) {
    if (!cursor.next_raw(line, number)) throw too_short();
    std::size_t pos = 0;
    long long n = 0;
    bool malformed = false;
    if (!scan(line, pos, n, malformed) || malformed)
      throw FormatError(file, number, "a face must start with its number of vertices");
    if (n < 0 || static_cast<std::size_t>(n) > line.size())
      throw FormatError(file, number, "the face promises " + std::to_string(n) + " vertices");
    std::vector<long long> face(static_cast<std::size_t>(n));
    for (long long k = 0; k < n; ++k) {
      if (!scan(line, pos, face[static_cast<std::size_t>(k)], malformed))
        throw FormatError(file, number, "the face promises " + std::to_string(n) + " vertices but lists " +
                                            std::to_string(k));
      if (malformed) throw FormatError(file, number, "a vertex index that is not an integer");
    }
    s.faces.push_back(std::move(face));  // anything after the indices is a colour
    s.face_lines.push_back(number);
  }
  return s;
}

// ---- OBJ -------------------------------------------------------------------------------

Soup read_obj(std::string_view bytes, const std::string& file) {
  no_nul(bytes, file, "OBJ");
  Soup s;
  s.format = "obj";
  LineCursor cursor(bytes, true);
  Line l;
  while (cursor.next(l)) {
    const auto& w = l.words;
    if (w[0] == "v") {
      if (w.size() < 4) throw FormatError(file, l.number, "a vertex needs x y z");
      s.positions.push_back({real(w[1], file, l.number, "x"), real(w[2], file, l.number, "y"),
                             real(w[3], file, l.number, "z")});
    } else if (w[0] == "f") {
      if (w.size() < 2) throw FormatError(file, l.number, "a face needs vertex indices");
      std::vector<long long> face;
      for (std::size_t k = 1; k < w.size(); ++k) {
        const std::string_view first = w[k].substr(0, w[k].find('/'));  // i, i/t, i//n, i/t/n
        const long long i = integer(first, file, l.number, "vertex index");
        if (i == 0) throw FormatError(file, l.number, "OBJ vertex indices start at 1; 0 is not one");
        face.push_back(i > 0 ? i - 1 : static_cast<long long>(s.positions.size()) + i);
      }
      s.faces.push_back(std::move(face));
      s.face_lines.push_back(l.number);
    }
    // vt, vn, g, o, s, usemtl, mtllib, l, p, …: not topology
  }
  return s;
}

// ---- PLY -------------------------------------------------------------------------------

namespace {

enum class PlyType { i8, u8, i16, u16, i32, u32, f32, f64 };

bool ply_type(std::string_view n, PlyType& t) {
  static const std::pair<std::string_view, PlyType> names[] = {
      {"char", PlyType::i8},    {"int8", PlyType::i8},     {"uchar", PlyType::u8},
      {"uint8", PlyType::u8},   {"short", PlyType::i16},   {"int16", PlyType::i16},
      {"ushort", PlyType::u16}, {"uint16", PlyType::u16},  {"int", PlyType::i32},
      {"int32", PlyType::i32},  {"uint", PlyType::u32},    {"uint32", PlyType::u32},
      {"float", PlyType::f32},  {"float32", PlyType::f32}, {"double", PlyType::f64},
      {"float64", PlyType::f64}};
  for (const auto& [name, type] : names)
    if (n == name) {
      t = type;
      return true;
    }
  return false;
}

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::f32;
  bool list = false;
  PlyType count_type = PlyType::u8;
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
};

double read_binary(Bytes& b, PlyType t) {
  switch (t) {
    case PlyType::i8: return b.get<std::int8_t>("a value");
    case PlyType::u8: return b.get<std::uint8_t>("a value");
    case PlyType::i16: return b.get<std::int16_t>("a value");
    case PlyType::u16: return b.get<std::uint16_t>("a value");
    case PlyType::i32: return b.get<std::int32_t>("a value");
    case PlyType::u32: return b.get<std::uint32_t>("a value");
    case PlyType::f32: return b.get<float>("a value");
    case PlyType::f64: return b.get<double>("a value");
  }
  return 0;
}

bool integral(PlyType t) { return t != PlyType::f32 && t != PlyType::f64; }

}  // namespace

Soup read_ply(std::string_view bytes, const std::string& file) {
  Soup s;
  s.format = "ply";
  // header: text lines up to end_header
  std::size_t pos = 0;
  int line_no = 0;
  bool ascii = true, magic = false, ended = false;
  std::vector<PlyElement> elements;
  while (pos < bytes.size()) {
    std::size_t end = bytes.find('\n', pos);
    if (end == std::string_view::npos) end = bytes.size();
    const std::string_view line = bytes.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    const auto w = words_of(line);
    if (!magic) {
      if (w.size() != 1 || w[0] != "ply") throw FormatError(file, line_no, "not a PLY file (no 'ply' line)");
      magic = true;
      continue;
    }
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") {
      ended = true;
      break;
    }
    if (w[0] == "format") {
      if (w.size() != 3) throw FormatError(file, line_no, "expected 'format <kind> 1.0'");
      if (w[1] == "ascii") ascii = true;
      else if (w[1] == "binary_little_endian") ascii = false;
      else throw FormatError(file, line_no, "PLY format '" + std::string(w[1]) + "' is not supported (ascii, binary_little_endian)");
    } else if (w[0] == "element") {
      if (w.size() != 3) throw FormatError(file, line_no, "expected 'element <name> <count>'");
      const long long n = integer(w[2], file, line_no, "element count");
      if (n < 0) throw FormatError(file, line_no, "negative element count");
      elements.push_back(PlyElement{std::string(w[1]), n, {}});
    } else if (w[0] == "property") {
      if (elements.empty()) throw FormatError(file, line_no, "a property before any element");
      PlyProperty p;
      if (w.size() == 5 && w[1] == "list") {
        p.list = true;
        if (!ply_type(w[2], p.count_type) || !ply_type(w[3], p.type) || !integral(p.count_type))
          throw FormatError(file, line_no, "bad list property types");
        p.name = std::string(w[4]);
      } else if (w.size() == 3) {
        if (!ply_type(w[1], p.type)) throw FormatError(file, line_no, "unknown property type '" + std::string(w[1]) + "'");
        p.name = std::string(w[2]);
      } else {
        throw FormatError(file, line_no, "expected 'property <type> <name>' or 'property list <type> <type> <name>'");
      }
      elements.back().properties.push_back(p);
    } else {
      throw FormatError(file, line_no, "unknown header line '" + std::string(w[0]) + "'");
    }
  }
  if (!ended) throw FormatError(file, line_no, "the header has no end_header");
  pos = std::min(pos, bytes.size());  // end_header may be the last bytes, with no newline

  // ascii body: a token stream with line numbers
  std::vector<std::pair<std::string_view, int>> tokens;
  std::size_t next_token = 0;
  if (ascii) {
    no_nul(bytes.substr(pos), file, "PLY");
    int body_line = line_no;
    for (const Line& l : lines_of(bytes.substr(pos), false))
      for (auto t : l.words) tokens.emplace_back(t, body_line + l.number);
  }
  Bytes bin{bytes, pos, file};
  auto value = [&](PlyType t, int& where) -> double {
    if (!ascii) return read_binary(bin, t);
    if (next_token >= tokens.size()) throw FormatError(file, line_no, "the file ends before all elements are read");
    const auto [tok, l] = tokens[next_token++];
    where = l;
    return real(tok, file, l, "a property value");
  };
  for (const PlyElement& el : elements) {
    const bool is_vertex = el.name == "vertex", is_face = el.name == "face";
    int xyz[3] = {-1, -1, -1}, list_index = -1;
    for (std::size_t i = 0; i < el.properties.size(); ++i) {
      const auto& p = el.properties[i];
      if (is_vertex && !p.list && (p.name == "x" || p.name == "y" || p.name == "z"))
        xyz[p.name[0] - 'x'] = static_cast<int>(i);
      if (is_face && p.list && (p.name == "vertex_indices" || p.name == "vertex_index"))
        list_index = static_cast<int>(i);
    }
    if (is_vertex && (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0))
      throw FormatError(file, line_no, "element vertex has no x, y and z properties");
    if (is_face && list_index < 0)
      throw FormatError(file, line_no, "element face has no list property vertex_indices");
    if (el.properties.empty()) continue;  // records without properties hold nothing to read
    // every record reads at least one value: a count beyond what is left is a lie
    const std::size_t left = ascii ? tokens.size() - next_token : bin.left();
    if (static_cast<unsigned long long>(el.count) > left)
      throw FormatError(file, ascii ? line_no : 0,
                        "element " + el.name + " promises " + std::to_string(el.count) +
                            " records, more than the file holds (truncated)");
    for (long long r = 0; r < el.count; ++r) {
      std::array<double, 3> position{};
      std::vector<long long> face;
      int where = static_cast<int>(r + 1);
      int first_line = 0;
      for (std::size_t i = 0; i < el.properties.size(); ++i) {
        const auto& p = el.properties[i];
        if (p.list) {
          const double n = value(p.count_type, where);
          if (first_line == 0) first_line = where;
          if (!(n >= 0 && n <= static_cast<double>(bytes.size())))  // NaN fails too
            throw FormatError(file, ascii ? where : 0, "a list of " + std::to_string(n) + " entries");
          for (long long k = 0; k < static_cast<long long>(n); ++k) {
            const double x = value(p.type, where);
            if (static_cast<int>(i) == list_index) {
              // in range before the cast (which is undefined beyond long long), then integral
              if (!(x >= -9.0e18 && x <= 9.0e18) || x != static_cast<double>(static_cast<long long>(x)))
                throw FormatError(file, ascii ? where : 0, "a vertex index that is not an integer");
              face.push_back(static_cast<long long>(x));
            }
          }
        } else {
          const double x = value(p.type, where);
          if (first_line == 0) first_line = where;
          for (int c = 0; c < 3; ++c)
            if (static_cast<int>(i) == xyz[c]) position[static_cast<std::size_t>(c)] = x;
        }
      }
      if (is_vertex) s.positions.push_back(position);
      if (is_face) {
        s.faces.push_back(std::move(face));
        s.face_lines.push_back(ascii ? first_line : static_cast<int>(r + 1));
      }
    }
  }
  s.binary = !ascii;
  return s;
}

// ---- STL -------------------------------------------------------------------------------

namespace {

/// Welds identical coordinates (with -0 and 0 the same) into one vertex.
class Welder {
 public:
  explicit Welder(Soup& s) : soup_(s) {}
  long long index(std::array<double, 3> p) {
    for (double& c : p)
      if (c == 0) c = 0;  // -0 -> 0
    Key k;
    std::memcpy(k.bits.data(), p.data(), sizeof(k.bits));
    auto [it, fresh] = map_.emplace(k, static_cast<long long>(soup_.positions.size()));
    if (fresh) soup_.positions.push_back(p);
    return it->second;
  }

 private:
  struct Key {
    std::array<std::uint64_t, 3> bits{};
    bool operator==(const Key&) const = default;
  };
  struct Hash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = 0x9E3779B97F4A7C15ull;
      for (auto b : k.bits) h = (h ^ b) * 0x100000001B3ull + (h >> 29);
      return static_cast<std::size_t>(h);
    }
  };
  Soup& soup_;
  std::unordered_map<Key, long long, Hash> map_;
};

}  // namespace

Soup read_stl(std::string_view bytes, const std::string& file) {
  Soup s;
  s.format = "stl";
  Welder weld(s);
  if (bytes.size() >= 84) {
    std::uint32_t n;
    std::memcpy(&n, bytes.data() + 80, 4);
    if (bytes.size() == 84 + 50 * static_cast<std::uint64_t>(n)) {
      s.binary = true;
      Bytes b{bytes, 84, file};
      for (std::uint32_t t = 0; t < n; ++t) {
        b.pos += 12;  // normal
        std::vector<long long> face;
        for (int v = 0; v < 3; ++v) {
          std::array<double, 3> p{};
          for (double& c : p) c = b.get<float>("a triangle");
          face.push_back(weld.index(p));
        }
        b.pos += 2;  // attribute byte count
        s.faces.push_back(std::move(face));
        s.face_lines.push_back(static_cast<int>(t + 1));
      }
      return s;
    }
  }
  const auto lines = lines_of(bytes, false);
  if (lines.empty() || lines[0].words[0] != "solid")
    throw FormatError(file, lines.empty() ? 0 : lines[0].number,
                      "neither ASCII STL (no 'solid') nor binary STL (size is not 84 + 50 n)");
  no_nul(bytes, file, "STL");
  bool in_loop = false, ended = false;
  std::vector<long long> face;
  int face_line = 0;
  for (const Line& l : lines) {
    const auto& w = l.words;
    if (w[0] == "outer") {
      if (in_loop) throw FormatError(file, l.number, "'outer loop' inside a loop");
      in_loop = true;
      face.clear();
      face_line = l.number;
    } else if (w[0] == "vertex") {
      if (!in_loop) throw FormatError(file, l.number, "'vertex' outside 'outer loop'");
      if (w.size() != 4) throw FormatError(file, l.number, "expected 'vertex x y z'");
      face.push_back(weld.index({real(w[1], file, l.number, "x"), real(w[2], file, l.number, "y"),
                                 real(w[3], file, l.number, "z")}));
    } else if (w[0] == "endloop") {
      if (!in_loop) throw FormatError(file, l.number, "'endloop' without 'outer loop'");
      in_loop = false;
      s.faces.push_back(face);
      s.face_lines.push_back(face_line);
    } else if (w[0] == "endsolid") {
      ended = true;
      break;
    } else if (w[0] != "solid" && w[0] != "facet" && w[0] != "endfacet") {
      throw FormatError(file, l.number, "unknown STL keyword '" + std::string(w[0]) + "'");
    }
  }
  if (in_loop || !ended) throw FormatError(file, lines.back().number, "the file ends inside the solid (no 'endsolid')");
  return s;
}

// ---- files -----------------------------------------------------------------------------

std::string format_of_path(const std::string& path) {
  const auto dot = path.rfind('.');
  if (dot == std::string::npos) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* f : {"off", "obj", "ply", "stl", "ops"})
    if (ext == f) return ext;
  return "";
}

std::string read_file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw FormatError(path, 0, "cannot open the file");
  const std::streamoff size = in.tellg();
  if (size < 0) throw FormatError(path, 0, "cannot read the file");
  std::string bytes(static_cast<std::size_t>(size), '\0');
  in.seekg(0);
  if (!in.read(bytes.data(), size)) throw FormatError(path, 0, "cannot read the file");
  return bytes;
}

Soup read_soup_file(const std::string& path) {
  const std::string format = format_of_path(path);
  if (format.empty() || format == "ops")
    throw FormatError(path, 0, "unknown polygon format (expected .off, .obj, .ply or .stl)");
  const std::string bytes = read_file_bytes(path);
  if (format == "off") return read_off(bytes, path);
  if (format == "obj") return read_obj(bytes, path);
  if (format == "ply") return read_ply(bytes, path);
  return read_stl(bytes, path);
}

}  // namespace topofuzz
