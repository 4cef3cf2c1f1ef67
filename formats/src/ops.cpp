#include "topofuzz/formats/ops.hpp"

#include "topofuzz/formats/manifold.hpp"
#include "topofuzz/formats/text.hpp"
#include "topofuzz/kernel/holes.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>

namespace topofuzz {

namespace {

constexpr std::string_view kHeader = "topofuzz-ops";

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

/// A decimal number that fits `T`, or nullopt.
template <class T>
std::optional<T> number(std::string_view s) {
  if (s.empty() || s.front() == '+') return std::nullopt;
  T value{};
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
  return value;
}

/// An id below kNoIndex (and, for edges, below 2^31 so both dart ids fit).
std::optional<Index> id(std::string_view s, Index limit) {
  auto v = number<std::uint64_t>(s);
  if (!v || *v >= limit) return std::nullopt;
  return static_cast<Index>(*v);
}

constexpr Index kVertexLimit = 0xFFFFFFFEu;
constexpr Index kEdgeLimit = 0x7FFFFFFFu;

struct LineParser {
  const std::string& file;
  int line;

  [[noreturn]] void fail(const std::string& msg) const { throw FormatError(file, line, msg); }
  /// A piece of input as it may appear in a message: clipped, invalid UTF-8 escaped.
  static std::string quoted(std::string_view w) { return printable(w, 40); }

  VertexId vertex(std::string_view w) const {
    if (w.size() < 2 || w.front() != 'v') fail("'" + quoted(w) + "' is not a vertex (v<i>)");
    auto i = id(w.substr(1), kVertexLimit);
    if (!i) fail("'" + quoted(w) + "' is not a vertex id");
    return VertexId{*i};
  }

  EdgeId edge(std::string_view w) const {
    auto i = id(w, kEdgeLimit);
    if (!i) fail("'" + quoted(w) + "' is not an edge id");
    return EdgeId{*i};
  }

  Corner corner(std::string_view w) const {
    if (!w.empty() && w.front() == 'v') return Corner::at_vertex(vertex(w));
    if (w.size() < 2 || (w.back() != '+' && w.back() != '-'))
      fail("'" + quoted(w) + "' is not a corner (v<i>, <k>+ or <k>-)");
    const EdgeId e = edge(w.substr(0, w.size() - 1));
    return Corner::after(w.back() == '+' ? Dart::plus(e) : Dart::minus(e));
  }

  void arity(const std::vector<std::string_view>& words, std::size_t n, const char* usage) const {
    if (words.size() < n) fail(std::string("missing fields: expected '") + usage + "'");
    if (words.size() > n) fail(std::string("extra fields: expected '") + usage + "'");
  }

  Expectation expectation(const std::vector<std::string_view>& words, int version) const {
    if (words.size() < 2) fail("'?' needs at least one KEY=VALUE (keys V E F C G chi)");
    Expectation x;
    for (std::size_t i = 1; i < words.size(); ++i) {
      const auto eq = words[i].find('=');
      if (eq == std::string_view::npos) fail("'" + quoted(words[i]) + "' is not KEY=VALUE");
      const auto key = words[i].substr(0, eq);
      const auto value = number<long long>(words[i].substr(eq + 1));
      if (!value) fail("'" + quoted(words[i].substr(eq + 1)) + "' is not an integer");
      std::optional<long long>* slot = key == "V"   ? &x.V
                                       : key == "E" ? &x.E
                                       : key == "F" ? &x.F
                                       : key == "C" ? &x.C
                                       : key == "G" ? &x.G
                                       : key == "chi" ? &x.chi
                                       : key == "holes" && version >= 2 ? &x.holes
                                                      : nullptr;
      if (!slot)
        fail("unknown key '" + quoted(key) + "' (keys are V E F C G chi" +
             (version >= 2 ? std::string(" holes)") : std::string("; holes in version 2)")));
      if (*slot) fail("key '" + quoted(key) + "' given twice");
      if (key != "chi" && *value < 0) fail("'" + quoted(key) + "' cannot be negative");
      *slot = *value;
    }
    return x;
  }
};

/// The operands of a composite for a usage message: `<k>`, `<k>+|<k>-`, `<corner>`, `v<i>`.
std::string operand_usage(const CompositeSpec& spec) {
  std::string out;
  for (std::size_t i = 0; i < spec.arity(); ++i) {
    if (i) out += ' ';
    switch (spec.operand(i)) {
      case OperandKind::edge: out += "<k>"; break;
      case OperandKind::dart: out += "<k>+|<k>-"; break;
      case OperandKind::corner: out += "<corner>"; break;
      case OperandKind::vertex: out += "v<i>"; break;
    }
  }
  return out;
}

/// `k+` or `k-`.
std::string dart_word(Dart d) { return std::to_string(d.edge().value) + (d.is_plus() ? "+" : "-"); }

void append_expectation(std::string& out, const Expectation& x) {
  out += "?";
  auto put = [&](const char* k, const std::optional<long long>& v) {
    if (v) out += std::string(" ") + k + "=" + std::to_string(*v);
  };
  put("V", x.V);
  put("E", x.E);
  put("F", x.F);
  put("C", x.C);
  put("G", x.G);
  put("chi", x.chi);
  put("holes", x.holes);
  out += "\n";
}

}  // namespace

bool OpsProgram::has_composites() const {
  return std::any_of(statements.begin(), statements.end(),
                     [](const OpsStatement& st) { return st.is_composite; });
}

bool OpsProgram::has_compactions() const {
  return std::any_of(statements.begin(), statements.end(),
                     [](const OpsStatement& st) { return st.is_compact; });
}

namespace {

/// The ids of a mesh that compacts, translated to the ids the same elements have in a mesh
/// that never does (creation order, never reused). An id the mesh does not have (a statement
/// that will be rejected) becomes an id the other does not have either.
class Uncompacted {
 public:
  void created_vertex() { vertex_.push_back(vertex_bound_++); }
  void created_edge() { edge_.push_back(edge_bound_++); }
  void compacted(const Renaming& r) {
    std::vector<Index> v(r.vertex.size() - std::count(r.vertex.begin(), r.vertex.end(), kNoIndex));
    std::vector<Index> e(r.edge.size() - std::count(r.edge.begin(), r.edge.end(), kNoIndex));
    for (std::size_t i = 0; i < r.vertex.size(); ++i)
      if (r.vertex[i] != kNoIndex) v[r.vertex[i]] = vertex_[i];
    for (std::size_t i = 0; i < r.edge.size(); ++i)
      if (r.edge[i] != kNoIndex) e[r.edge[i]] = edge_[i];
    vertex_ = std::move(v);
    edge_ = std::move(e);
  }
  [[nodiscard]] VertexId operator()(VertexId v) const {
    return VertexId{map(vertex_, vertex_bound_, v.value)};
  }
  [[nodiscard]] EdgeId operator()(EdgeId e) const {
    return EdgeId{map(edge_, edge_bound_, e.value)};
  }
  [[nodiscard]] Corner operator()(Corner c) const {
    if (c.is_vertex()) return Corner::at_vertex((*this)(c.vertex()));
    const EdgeId e = (*this)(c.dart().edge());
    return Corner::after(c.dart().is_plus() ? Dart::plus(e) : Dart::minus(e));
  }
  [[nodiscard]] Op operator()(const Op& o) const {
    switch (o.kind) {
      case OpKind::create_vertex: return o;
      case OpKind::delete_vertex: return Op::delete_vertex((*this)(o.vertex));
      case OpKind::insert_edge: return Op::insert_edge((*this)(o.c1), (*this)(o.c2));
      case OpKind::delete_edge: return Op::delete_edge((*this)(o.edge));
    }
    return o;
  }

 private:
  static Index map(const std::vector<Index>& ids, Index bound, Index id) {
    if (id == kNoIndex) return id;
    if (id < ids.size()) return ids[id];
    const Index past = id - static_cast<Index>(ids.size());  // beyond what exists: keep it so
    return past > kNoIndex - 1 - bound ? id : bound + past;
  }
  std::vector<Index> vertex_, edge_;
  Index vertex_bound_ = 0, edge_bound_ = 0;
};

}  // namespace

Script OpsProgram::script(std::vector<int>* lines) const {
  Script s;
  if (lines) lines->clear();
  if (!has_composites() && !has_compactions()) {
    for (const auto& st : statements)
      if (st.is_op()) {
        s.push_back(st.op);
        if (lines) lines->push_back(st.line);
      }
    return s;
  }
  ImplicitMesh scratch;
  HoleFlags holes;  // carried, as composites read them (fill_hole), but not part of a script
  Uncompacted original;  // the ids of a mesh that never compacts
  bool rejected = false;
  const auto applied = [&](const Op& o) {  // after `o` ran on the scratch mesh
    if (o.kind == OpKind::create_vertex) original.created_vertex();
    if (o.kind == OpKind::insert_edge) original.created_edge();
  };
  for (const auto& st : statements) {
    if (st.is_op()) {
      s.push_back(rejected ? st.op : original(st.op));
      if (lines) lines->push_back(st.line);
      if (!rejected) {
        try {
          holes.apply(scratch, st.op);
          applied(st.op);
        } catch (const TopologyError&) {
          rejected = true;
        }
      }
    } else if (st.is_compact) {
      if (rejected) continue;
      const Renaming r = scratch.compact();
      holes.rename(r);
      original.compacted(r);
    } else if (st.hole != HoleStatement::none) {
      if (!rejected && scratch.rotations().has_edge(st.hole_dart.edge()))
        holes.set_face(scratch.rotations(), st.hole_dart, st.hole == HoleStatement::mark);
    } else if (st.is_composite) {
      if (rejected) break;
      Expansion x;
      try {
        x = expand(scratch.rotations(), st.composite, holes);
      } catch (const TopologyError& e) {
        throw TopologyError(e.code(), "line " + std::to_string(st.line) + ": " + e.what());
      }
      run_program(
          x, holes, [&]() -> const RotationSystem& { return scratch.rotations(); },
          [&](const Op& o) {
            s.push_back(original(o));
            holes.apply(scratch, o);
            applied(o);
          });
      if (lines) lines->insert(lines->end(), x.ops.size(), st.line);
    }
  }
  return s;
}

OpsProgram parse_ops(std::string_view text, const std::string& file) {
  OpsProgram program;
  bool header = false;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (line.find('\0') != std::string_view::npos)
      throw FormatError(file, line_no, "a NUL byte: this is not a text file");
    if (auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    const auto words = split_words(line);
    if (words.empty()) {
      if (end == text.size()) break;
      continue;
    }
    const LineParser p{file, line_no};
    if (!header) {
      if (words[0] != kHeader)
        p.fail("the first statement must be the header 'topofuzz-ops 1' (or 2), not '" +
               p.quoted(words[0]) + "'");
      p.arity(words, 2, "topofuzz-ops 1");
      if (words[1] != "1" && words[1] != "2")
        p.fail("unsupported .ops version '" + p.quoted(words[1]) + "' (this reads 1 and 2)");
      program.version = words[1] == "2" ? 2 : 1;
      header = true;
      continue;
    }
    OpsStatement st;
    st.line = line_no;
    const std::string_view w = words[0];
    if (w == "V") {
      p.arity(words, 1, "V");
      st.op = Op::create_vertex();
    } else if (w == "X") {
      p.arity(words, 2, "X v<i>");
      st.op = Op::delete_vertex(p.vertex(words[1]));
    } else if (w == "E") {
      p.arity(words, 3, "E <corner> <corner>");
      st.op = Op::insert_edge(p.corner(words[1]), p.corner(words[2]));
    } else if (w == "D") {
      p.arity(words, 2, "D <k>");
      st.op = Op::delete_edge(p.edge(words[1]));
    } else if (w == "?") {
      st.is_expectation = true;
      st.expect = p.expectation(words, program.version);
    } else if (w == "H" || w == "U") {
      if (program.version < 2)
        p.fail("'" + std::string(w) + "' is a version 2 statement; the header says 'topofuzz-ops 1'");
      p.arity(words, 2, w == "H" ? "H <k>+|<k>-" : "U <k>+|<k>-");
      const Corner c = p.corner(words[1]);
      if (c.is_vertex()) p.fail("'" + p.quoted(words[1]) + "' is not a dart (<k>+ or <k>-): a point-sphere cannot be a hole");
      st.hole = w == "H" ? HoleStatement::mark : HoleStatement::unmark;
      st.hole_dart = c.dart();
    } else if (w == "compact") {
      if (program.version < 2)
        p.fail("'compact' is a version 2 statement; the header says 'topofuzz-ops 1'");
      p.arity(words, 1, "compact");
      st.is_compact = true;
    } else if (const CompositeSpec* spec = find_composite(w)) {
      if (program.version < 2)
        p.fail("'" + std::string(w) +
               "' is a composite statement of version 2; the header says 'topofuzz-ops 1'");
      p.arity(words, 1 + spec->arity(),
              (std::string(spec->name) + " " + operand_usage(*spec)).c_str());
      st.is_composite = true;
      st.composite.kind = spec->kind;
      for (std::size_t i = 0; i < spec->arity(); ++i) {
        const std::string_view a = words[1 + i];
        switch (spec->operand(i)) {
          case OperandKind::edge: st.composite.args[i] = Operand::edge(p.edge(a)); break;
          case OperandKind::vertex: st.composite.args[i] = Operand::vertex(p.vertex(a)); break;
          case OperandKind::corner: st.composite.args[i] = Operand::corner(p.corner(a)); break;
          case OperandKind::dart: {
            const Corner c = p.corner(a);
            if (c.is_vertex())
              p.fail("'" + p.quoted(a) + "' is not a dart (<k>+ or <k>-), as operand " +
                     std::to_string(i + 1) + " of " + std::string(spec->name) + " must be");
            st.composite.args[i] = Operand::dart(c.dart());
            break;
          }
        }
      }
    } else {
      p.fail("unknown statement '" + p.quoted(w) + "' (statements are V X E D ?" +
             (program.version >= 2 ? " H U compact and the composites of docs/composites.md)"
                                   : "; H U compact and composites in version 2)"));
    }
    program.statements.push_back(st);
    if (end == text.size()) break;
  }
  if (!header) throw FormatError(file, 0, "no header 'topofuzz-ops 1': the file has no statements");
  return program;
}

OpsProgram read_ops_file(const std::string& path) {
  // mapped (a regular file) or read to its end (a pipe); a directory, a missing path, a FIFO
  // without a writer: a FormatError naming the reason (file_source.hpp)
  const FileSource source(path);
  std::string_view text = source.bytes();
  if (text.empty()) throw FormatError(path, 0, source.empty_message());
  const std::string_view bom = "\xEF\xBB\xBF";  // a UTF-8 byte order mark, as editors write it
  const std::size_t start = text.substr(0, bom.size()) == bom ? bom.size() : 0;
  text.remove_prefix(start);
  // parse_ops stops at the first NUL byte. Ending the text right after it changes no outcome
  // and spares a file that is invalid there from being read (and held) whole: the search
  // goes a piece at a time, handing the pages it passed back.
  constexpr std::size_t kPiece = std::size_t{4} << 20;
  for (std::size_t from = 0; from < text.size(); from += kPiece) {
    const std::size_t nul = text.substr(from, kPiece).find('\0');
    if (nul != std::string_view::npos) {
      text = text.substr(0, from + nul + 1);
      break;
    }
    source.release_before(start + from);
  }
  return parse_ops(text, path);
}

std::string write_ops(const OpsProgram& program) {
  const bool v2 =
      program.version >= 2 ||
      std::any_of(program.statements.begin(), program.statements.end(), [](const OpsStatement& st) {
        return st.hole != HoleStatement::none || st.is_composite || st.is_compact ||
               st.expect.holes.has_value();
      });
  std::string out = v2 ? "topofuzz-ops 2\n" : "topofuzz-ops 1\n";
  for (const auto& st : program.statements) {
    if (st.is_expectation)
      append_expectation(out, st.expect);
    else if (st.hole != HoleStatement::none)
      out += std::string(st.hole == HoleStatement::mark ? "H " : "U ") + dart_word(st.hole_dart) + "\n";
    else if (st.is_composite)
      out += to_string(st.composite) + "\n";
    else if (st.is_compact)
      out += "compact\n";
    else
      out += to_string(st.op) + "\n";
  }
  return out;
}

std::string write_ops(const Script& script, const std::optional<Expectation>& final_check) {
  OpsProgram p;
  for (const Op& op : script) {
    OpsStatement st;
    st.op = op;
    p.statements.push_back(st);
  }
  if (final_check) {
    OpsStatement st;
    st.is_expectation = true;
    st.expect = *final_check;
    p.statements.push_back(st);
  }
  return write_ops(p);
}

Expectation expectation_of(const RotationSystem& rs) {
  Expectation x;
  x.V = static_cast<long long>(rs.vertex_count());
  x.E = static_cast<long long>(rs.edge_count());
  x.F = static_cast<long long>(count_faces(rs));
  x.C = static_cast<long long>(count_components(rs));
  x.chi = *x.V - *x.E + *x.F;
  x.G = *x.C - *x.chi / 2;
  return x;
}

std::string expectation_mismatch(const Expectation& expected, const Expectation& actual) {
  std::string out;
  auto cmp = [&](const char* k, const std::optional<long long>& want, const std::optional<long long>& got) {
    if (want && want != got) {
      if (!out.empty()) out += ", ";
      out += std::string(k) + "=" + std::to_string(*want) + " (got " +
             (got ? std::to_string(*got) : std::string("?")) + ")";
    }
  };
  cmp("V", expected.V, actual.V);
  cmp("E", expected.E, actual.E);
  cmp("F", expected.F, actual.F);
  cmp("C", expected.C, actual.C);
  cmp("G", expected.G, actual.G);
  cmp("chi", expected.chi, actual.chi);
  cmp("holes", expected.holes, actual.holes);
  return out;
}

std::string write_rebuild_ops(const RotationSystem& rs, std::vector<Index>* vertex_map,
                              std::vector<Index>* edge_map, std::vector<Index>* reversed,
                              const std::vector<bool>* hole_dart) {
  const DenseIds ids = dense_ids(rs);
  const std::vector<Index>&vmap = ids.vertex, &emap = ids.edge;
  const Index nv = ids.vertices, ne = ids.edges;
  const RotationTarget target = rotation_target(rs);  // numbered by the same dense_ids
  std::vector<Index> flipped;
  const Script script = script_from_rotations(target, &flipped);

  // one dart per hole face, in the new numbering
  std::vector<Dart> hole_marks;
  if (hole_dart) {
    std::vector<bool> seen(rs.dart_id_bound(), false);
    std::vector<bool> is_flipped(ne, false);
    for (Index k : flipped) is_flipped[k] = true;
    for (Index i = 0; i < rs.dart_id_bound() && i < hole_dart->size(); ++i) {
      const Dart d{i};
      if (!(*hole_dart)[i] || seen[i] || !rs.has_edge(d.edge())) continue;
      Dart x = d;
      do {
        seen[x.value] = true;
        x = rs.phi(x);
      } while (x != d);
      const EdgeId k{emap[d.edge().value]};
      hole_marks.push_back(d.is_plus() != is_flipped[k.value] ? Dart::plus(k) : Dart::minus(k));
    }
  }
  std::string out = std::string(hole_marks.empty() ? "topofuzz-ops 1" : "topofuzz-ops 2") +
                    "\n# rebuilds a mesh of V=" + std::to_string(nv) + " E=" +
                    std::to_string(ne) + " from point-spheres, every rotation as it was\n";
  bool renumbered = nv != rs.vertex_id_bound() || ne != rs.edge_id_bound();
  if (renumbered) {
    out += "# deleted ids are dropped; renamed here:";
    for (Index v = 0; v < vmap.size(); ++v)
      if (vmap[v] != kNoIndex && vmap[v] != v)
        out += " v" + std::to_string(v) + "->v" + std::to_string(vmap[v]);
    for (Index e = 0; e < emap.size(); ++e)
      if (emap[e] != kNoIndex && emap[e] != e)
        out += " e" + std::to_string(e) + "->e" + std::to_string(emap[e]);
    out += "\n";
  }
  std::vector<Index> old_of_new(ne);
  for (Index e = 0; e < emap.size(); ++e)
    if (emap[e] != kNoIndex) old_of_new[emap[e]] = e;
  for (Index k : flipped)
    out += "# edge " + std::to_string(k) + " (was " + std::to_string(old_of_new[k]) +
           ") is written reversed: its + dart is the original's - dart\n";
  for (const Op& op : script) out += to_string(op) + "\n";
  if (!hole_marks.empty()) out += "# hole faces (borders of the input), one dart each\n";
  for (Dart d : hole_marks) out += "H " + dart_word(d) + "\n";
  Expectation counts = expectation_of(rs);
  if (!hole_marks.empty()) counts.holes = static_cast<long long>(hole_marks.size());
  append_expectation(out, counts);
  if (vertex_map) *vertex_map = vmap;
  if (edge_map) *edge_map = emap;
  if (reversed) {
    reversed->clear();
    for (Index k : flipped) reversed->push_back(old_of_new[k]);
  }
  return out;
}

}  // namespace topofuzz
