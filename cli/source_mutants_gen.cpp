// The mutant generator of `topofuzz mutants --source` (source_mutants.hpp): textual operators
// on lines whose comments and literals are masked, so that only code is ever changed. It
// relies on the tree's clang-format layout: binary operators stand between spaces, template
// brackets and unary operators do not.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "source_mutants.hpp"

namespace topofuzz::cli {

namespace {

constexpr char kMask = '\x01';

std::uint64_t fnv1a(const std::string& s, std::uint64_t h = 1469598103934665603ull) {
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

bool ident_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

/// Masks comments and string and character literals of `lines` (kMask in their place),
/// carrying block comments and raw strings from line to line.
std::vector<std::string> mask(const std::vector<std::string>& lines) {
  std::vector<std::string> out;
  bool in_block = false;
  std::string raw_end;  // inside a raw string: its closing sequence
  for (const std::string& s : lines) {
    std::string m = s;
    for (std::size_t i = 0; i < s.size();) {
      if (in_block) {
        const std::size_t end = s.find("*/", i);
        const std::size_t stop = end == std::string::npos ? s.size() : end + 2;
        std::fill(m.begin() + static_cast<long>(i), m.begin() + static_cast<long>(stop), kMask);
        in_block = end == std::string::npos;
        i = stop;
      } else if (!raw_end.empty()) {
        const std::size_t end = s.find(raw_end, i);
        const std::size_t stop = end == std::string::npos ? s.size() : end + raw_end.size();
        std::fill(m.begin() + static_cast<long>(i), m.begin() + static_cast<long>(stop), kMask);
        if (end != std::string::npos) raw_end.clear();
        i = stop;
      } else if (s.compare(i, 2, "//") == 0) {
        std::fill(m.begin() + static_cast<long>(i), m.end(), kMask);
        break;
      } else if (s.compare(i, 2, "/*") == 0) {
        in_block = true;
      } else if (s[i] == 'R' && i + 1 < s.size() && s[i + 1] == '"' &&
                 (i == 0 || !ident_char(s[i - 1]))) {
        const std::size_t open = s.find('(', i + 2);
        if (open == std::string::npos) {
          ++i;
          continue;
        }
        raw_end = ")" + s.substr(i + 2, open - i - 2) + "\"";
        std::fill(m.begin() + static_cast<long>(i), m.begin() + static_cast<long>(open) + 1, kMask);
        i = open + 1;
      } else if (s[i] == '"' || (s[i] == '\'' && !(i > 0 && std::isxdigit(static_cast<unsigned char>(s[i - 1])) &&
                                                   i + 1 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1]))))) {
        // a literal ('\'' between two digits is a digit separator)
        const char q = s[i];
        std::size_t j = i + 1;
        while (j < s.size() && s[j] != q) j += s[j] == '\\' ? 2 : 1;
        const std::size_t stop = std::min(j + 1, s.size());
        std::fill(m.begin() + static_cast<long>(i), m.begin() + static_cast<long>(stop), kMask);
        i = stop;
      } else {
        ++i;
      }
    }
    out.push_back(std::move(m));
  }
  return out;
}

std::string trim(const std::string& s) {
  const std::size_t a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  const std::size_t b = s.find_last_not_of(" \t");
  return s.substr(a, b - a + 1);
}

/// The masked line without masked characters at its end (a trailing comment).
std::string code_of(const std::string& m) {
  std::string c = m;
  while (!c.empty() && (c.back() == kMask || c.back() == ' ')) c.pop_back();
  return c;
}

/// The position of the ')' closing the '(' at `open`, if it is on the line.
std::size_t closing_paren(const std::string& m, std::size_t open) {
  int depth = 0;
  for (std::size_t i = open; i < m.size(); ++i) {
    if (m[i] == '(') ++depth;
    if (m[i] == ')' && --depth == 0) return i;
  }
  return std::string::npos;
}

bool balanced(const std::string& m) {
  int depth = 0;
  for (char c : m) {
    if (c == '(') ++depth;
    if (c == ')' && --depth < 0) return false;
  }
  return depth == 0;
}

/// A simple operand: a name with member accesses ("a", "a.b", "p->c", "x_").
bool simple_operand(const std::string& a) {
  if (a.empty() || !(std::isalpha(static_cast<unsigned char>(a[0])) || a[0] == '_')) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (ident_char(a[i])) continue;
    if (a[i] == '.' && i + 1 < a.size() && !std::isdigit(static_cast<unsigned char>(a[i + 1]))) continue;
    if (a.compare(i, 2, "->") == 0) {
      ++i;
      continue;
    }
    return false;
  }
  return a != "true" && a != "false" && a != "nullptr";
}

struct Site {
  std::size_t column;  // 0-based
  std::string op, after;
};

void replace_at(std::vector<Site>& out, const std::string& s, std::size_t at, std::size_t len,
                const std::string& with, const char* op) {
  out.push_back({at, op, s.substr(0, at) + with + s.substr(at + len)});
}

/// The whole line replaced by a no-op statement, keeping its indentation.
std::string deleted(const std::string& s) {
  return s.substr(0, s.find_first_not_of(" \t")) + "(void)0;";
}

bool starts_with_keyword(const std::string& t) {
  for (const char* k : {"return", "auto", "const", "static", "constexpr", "using", "typedef", "case",
                        "default", "throw", "delete", "new", "goto", "namespace", "struct", "class",
                        "enum", "template", "inline", "friend", "public", "private", "protected",
                        "unsigned", "signed", "virtual", "explicit", "extern", "if", "for", "while",
                        "else", "do", "switch", "try", "catch"}) {
    const std::size_t n = std::char_traits<char>::length(k);
    if (t.compare(0, n, k) == 0 && (t.size() == n || !ident_char(t[n]))) return true;
  }
  return false;
}

std::vector<Site> sites_of(const std::string& s, const std::string& m, const std::string& prev_code) {
  std::vector<Site> out;
  const std::string code = code_of(m);
  const std::string t = trim(code);
  if (t.empty() || t[0] == '#' || t[0] == kMask) return out;
  for (const char* skip : {"static_assert", "template <", "operator", "#include", "TEST(", "TEST_F(",
                           "namespace", "extern \"C\""})
    if (code.find(skip) != std::string::npos) return out;

  // relational, arithmetic and logical operators between spaces
  struct Swap {
    const char* from;
    const char* to;
    const char* op;
  };
  static const Swap swaps[] = {
      {" < ", " <= ", "ror"},   {" <= ", " < ", "ror"},   {" > ", " >= ", "ror"},
      {" >= ", " > ", "ror"},   {" == ", " != ", "ror"},  {" != ", " == ", "ror"},
      {" + ", " - ", "aor"},    {" - ", " + ", "aor"},    {" += ", " -= ", "aor"},
      {" -= ", " += ", "aor"},  {" && ", " || ", "lcr"},  {" || ", " && ", "lcr"},
  };
  for (const Swap& w : swaps) {
    const std::string from = w.from;
    for (std::size_t at = code.find(from); at != std::string::npos; at = code.find(from, at + 1))
      replace_at(out, s, at + 1, from.size() - 2, std::string(w.to).substr(1, std::string(w.to).size() - 2), w.op);
  }

  // a negated condition
  for (const char* kw : {"if (", "while ("}) {
    const std::string k = kw;
    for (std::size_t at = code.find(k); at != std::string::npos; at = code.find(k, at + 1)) {
      if (at > 0 && ident_char(code[at - 1])) continue;
      const std::size_t open = at + k.size() - 1, close = closing_paren(code, open);
      if (close == std::string::npos) continue;
      out.push_back({open + 1, "neg",
                     s.substr(0, open + 1) + "!(" + s.substr(open + 1, close - open - 1) + ")" +
                         s.substr(close)});
    }
  }

  // the constants 0 and 1 (with an integer suffix)
  for (std::size_t i = 0; i < code.size(); ++i) {
    if (code[i] != '0' && code[i] != '1') continue;
    if (i > 0 && (ident_char(code[i - 1]) || code[i - 1] == '.' || code[i - 1] == '\'')) continue;
    std::size_t j = i + 1;
    while (j < code.size() && std::strchr("uUlLzZ", code[j]) != nullptr) ++j;
    if (j < code.size() && (ident_char(code[j]) || code[j] == '.' || code[j] == '\'')) continue;
    replace_at(out, s, i, 1, code[i] == '0' ? "1" : "0", "const");
  }

  // exchanged names: next/prev, phi/phi_inverse, plus/minus, origin/target, min/max
  static const std::pair<const char*, const char*> names[] = {
      {"next", "prev"},   {"prev", "next"},     {"next_", "prev_"},  {"prev_", "next_"},
      {"phi", "phi_inverse"}, {"phi_inverse", "phi"}, {"plus", "minus"}, {"minus", "plus"},
      {"origin", "target"}, {"target", "origin"}, {"min", "max"},     {"max", "min"}};
  for (const auto& [from, to] : names) {
    const std::string f = from;
    for (std::size_t at = code.find(f); at != std::string::npos; at = code.find(f, at + 1)) {
      if (at > 0 && ident_char(code[at - 1])) continue;
      const std::size_t end = at + f.size();
      if (end < code.size() && ident_char(code[end])) continue;
      // a call or an index: not a declaration's name after a type
      if (end >= code.size() || (code[end] != '(' && code[end] != '[')) continue;
      replace_at(out, s, at, f.size(), to, "swap-call");
    }
  }

  // swapped arguments of a two-argument call
  for (std::size_t open = code.find('('); open != std::string::npos; open = code.find('(', open + 1)) {
    if (open == 0 || !ident_char(code[open - 1])) continue;
    const std::size_t close = closing_paren(code, open);
    if (close == std::string::npos) continue;
    const std::string inside = code.substr(open + 1, close - open - 1);
    const std::size_t comma = inside.find(", ");
    if (comma == std::string::npos || inside.find(',', comma + 1) != std::string::npos) continue;
    const std::string a = inside.substr(0, comma), b = inside.substr(comma + 2);
    if (!simple_operand(a) || !simple_operand(b) || a == b) continue;
    // the name before '(' must not be a declaration (a type then a name)
    std::size_t name = open;
    while (name > 0 && (ident_char(code[name - 1]) || code[name - 1] == ':')) --name;
    if (name > 0 && code[name - 1] == ' ' && name >= 2 && ident_char(code[name - 2]) &&
        !starts_with_keyword(trim(code.substr(0, name))) &&
        trim(code.substr(0, name)).find_first_of("=(,") == std::string::npos)
      continue;
    out.push_back({open + 1, "swap-args", s.substr(0, open + 1) + b + ", " + a + s.substr(close)});
  }

  // whole statements: a deleted assignment, increment or early exit
  const bool statement_start =
      prev_code.empty() || std::strchr(";{}):", prev_code.back()) != nullptr;
  if (statement_start && !t.empty() && t.back() == ';' && balanced(t)) {
    if (t == "return;" || t == "continue;" || t == "break;") {
      out.push_back({code.find(t), "del-exit", deleted(s)});
    } else if (t.rfind("if (", 0) == 0) {
      const std::size_t close = closing_paren(t, 3);
      if (close != std::string::npos) {
        const std::string rest = trim(t.substr(close + 1));
        if (rest.rfind("return", 0) == 0 || rest == "continue;" || rest == "break;")
          out.push_back({code.find(t), "del-exit", deleted(s)});
      }
    } else if (!starts_with_keyword(t)) {
      bool assignment = false;
      for (const char* a : {" = ", " += ", " -= ", " |= ", " &= ", " *= ", " ^= "}) {
        const std::size_t at = t.find(a);
        if (at == std::string::npos) continue;
        const std::string lhs = t.substr(0, at);
        assignment = lhs.find(' ') == std::string::npos && balanced(lhs);
        break;
      }
      const bool step = (t.rfind("++", 0) == 0 || t.rfind("--", 0) == 0) && t.find(' ') == std::string::npos;
      if (assignment || step) out.push_back({code.find(t), "del-assign", deleted(s)});
    }
  }
  return out;
}

}  // namespace

std::vector<SourceMutant> mutants_of_text(const std::string& file, const std::string& text) {
  std::vector<std::string> lines;
  {
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  const std::vector<std::string> masked = mask(lines);
  std::vector<SourceMutant> out;
  std::map<std::string, int> seen;
  std::string prev_code;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    for (const Site& site : sites_of(lines[i], masked[i], prev_code)) {
      if (site.after == lines[i]) continue;
      SourceMutant m;
      m.file = file;
      m.line = static_cast<int>(i) + 1;
      m.column = static_cast<int>(site.column) + 1;
      m.op = site.op;
      m.before = lines[i];
      m.after = site.after;
      // the same change of the same text elsewhere in the file is told apart by its rank
      const std::string key = file + "\n" + m.before + "\n" + std::to_string(m.column) + m.op + "\n" + m.after;
      const int rank = seen[key]++;
      char id[17];
      std::snprintf(id, sizeof id, "%012llx",
                    static_cast<unsigned long long>(fnv1a(key + "#" + std::to_string(rank)) & 0xffffffffffffull));
      m.id = id;
      out.push_back(std::move(m));
    }
    const std::string t = trim(code_of(masked[i]));
    if (!t.empty() && t[0] != kMask) prev_code = t;
  }
  return out;
}

std::vector<SourceMutant> generate_source_mutants(const std::filesystem::path& root,
                                                  const std::vector<std::string>& folders,
                                                  bool headers) {
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (const std::string& folder : folders) {
    const fs::path dir = root / folder;
    if (!fs::is_directory(dir)) throw std::runtime_error(dir.string() + ": not a folder of the tree");
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
      if (!e.is_regular_file()) continue;
      const std::string ext = e.path().extension().string();
      if (ext == ".cpp" || (headers && ext == ".hpp")) files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  std::vector<SourceMutant> out;
  for (const fs::path& p : files) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    const std::string rel = fs::relative(p, root).generic_string();
    for (SourceMutant& m : mutants_of_text(rel, text.str())) out.push_back(std::move(m));
  }
  return out;
}

std::vector<SourceMutant> sample_mutants(const std::vector<SourceMutant>& all, std::size_t n,
                                         std::uint64_t seed) {
  if (n == 0 || n >= all.size()) return all;
  std::vector<std::pair<std::uint64_t, std::size_t>> keyed;
  for (std::size_t i = 0; i < all.size(); ++i)
    keyed.emplace_back(fnv1a(all[i].id, 1469598103934665603ull ^ (seed * 0x9e3779b97f4a7c15ull)), i);
  std::sort(keyed.begin(), keyed.end());
  keyed.resize(n);
  std::vector<std::size_t> chosen;
  for (const auto& k : keyed) chosen.push_back(k.second);
  std::sort(chosen.begin(), chosen.end());
  std::vector<SourceMutant> out;
  for (std::size_t i : chosen) out.push_back(all[i]);
  return out;
}

}  // namespace topofuzz::cli
