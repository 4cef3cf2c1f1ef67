// The generator of `topofuzz mutants --source`: which code it mutates, how, and what it
// never touches (comments, literals, preprocessor lines, template brackets).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "source_mutants.hpp"

namespace {

using topofuzz::cli::mutants_of_text;
using topofuzz::cli::SourceMutant;

std::vector<std::string> afters(const std::vector<SourceMutant>& ms, const std::string& op) {
  std::vector<std::string> out;
  for (const SourceMutant& m : ms)
    if (m.op == op) out.push_back(m.after);
  return out;
}

bool has(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

TEST(SourceMutants, RelationalArithmeticAndLogicalOperators) {
  const auto ms = mutants_of_text("a.cpp", "  if (a < b && c != d) x = y + z;\n");
  const auto ror = afters(ms, "ror");
  EXPECT_TRUE(has(ror, "  if (a <= b && c != d) x = y + z;"));
  EXPECT_TRUE(has(ror, "  if (a < b && c == d) x = y + z;"));
  EXPECT_TRUE(has(afters(ms, "lcr"), "  if (a < b || c != d) x = y + z;"));
  EXPECT_TRUE(has(afters(ms, "aor"), "  if (a < b && c != d) x = y - z;"));
  EXPECT_TRUE(has(afters(ms, "neg"), "  if (!(a < b && c != d)) x = y + z;"));
  for (const SourceMutant& m : ms) {
    EXPECT_EQ(m.line, 1);
    EXPECT_EQ(m.before, "  if (a < b && c != d) x = y + z;");
    EXPECT_NE(m.after, m.before);
  }
}

TEST(SourceMutants, CommentsLiteralsTemplatesAndPreprocessorAreLeftAlone) {
  const std::string text =
      "#include <vector>  // a < b\n"
      "#define X(a) (a + 1)\n"
      "std::vector<int> v;  // x == y\n"
      "/* a < b\n"
      "   c == d */\n"
      "const char* s = \"a < b == c\";\n"
      "static_assert(sizeof(int) == 4);\n"
      "auto r = R\"(a < b\n"
      "c == d)\";\n";
  const auto ms = mutants_of_text("b.cpp", text);
  for (const SourceMutant& m : ms) {
    // only the two declarations' constants and names may change, never a masked part
    EXPECT_TRUE(m.line == 3 || m.line == 6 || m.line == 8) << m.line << ": " << m.after;
    EXPECT_EQ(m.op == "ror" || m.op == "aor" || m.op == "lcr", false) << m.line << ": " << m.after;
  }
}

TEST(SourceMutants, ConstantsNamesArgumentsAndStatements) {
  const std::string text =
      "void f() {\n"
      "  std::size_t n = 0;\n"
      "  d = rs.next(d);\n"
      "  g(first, second);\n"
      "  count += 1;\n"
      "  if (done) return;\n"
      "  for (int i = 0x10; i < n; ++i) continue;\n"
      "}\n";
  const auto ms = mutants_of_text("c.cpp", text);
  const auto c = afters(ms, "const");
  EXPECT_TRUE(has(c, "  std::size_t n = 1;"));
  EXPECT_TRUE(has(c, "  count += 0;"));
  for (const std::string& s : c) EXPECT_EQ(s.find("0x1"), std::string::npos) << s;  // no hex digits
  EXPECT_TRUE(has(afters(ms, "swap-call"), "  d = rs.prev(d);"));
  EXPECT_TRUE(has(afters(ms, "swap-args"), "  g(second, first);"));
  const auto del = afters(ms, "del-assign");
  EXPECT_TRUE(has(del, "  (void)0;"));  // d = rs.next(d); and count += 1;
  EXPECT_EQ(std::count(del.begin(), del.end(), "  (void)0;"), 2);
  EXPECT_TRUE(has(afters(ms, "del-exit"), "  (void)0;"));
  // a declaration is not deleted: `std::size_t n = 0;` has a type before its name
  for (const SourceMutant& m : ms) {
    if (m.op == "del-assign") {
      EXPECT_NE(m.line, 2);
    }
  }
}

TEST(SourceMutants, IdsAreStableAndDistinct) {
  const std::string text = "x = a < b;\nx = a < b;\n";
  const auto one = mutants_of_text("d.cpp", text), two = mutants_of_text("d.cpp", text);
  ASSERT_EQ(one.size(), two.size());
  std::set<std::string> ids;
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].id, two[i].id);
    ids.insert(one[i].id);
  }
  EXPECT_EQ(ids.size(), one.size());  // the same change on two equal lines: two ids
  EXPECT_NE(mutants_of_text("e.cpp", text).front().id, one.front().id);
}

TEST(SourceMutants, SampleIsASeededSubsetInOrder) {
  std::string text;
  for (int i = 0; i < 50; ++i) text += "x" + std::to_string(i) + " = a < b;\n";
  const auto all = mutants_of_text("f.cpp", text);
  const auto s1 = topofuzz::cli::sample_mutants(all, 10, 7), s2 = topofuzz::cli::sample_mutants(all, 10, 7);
  const auto s3 = topofuzz::cli::sample_mutants(all, 10, 8);
  ASSERT_EQ(s1.size(), 10u);
  for (std::size_t i = 0; i < s1.size(); ++i) EXPECT_EQ(s1[i].id, s2[i].id);
  bool differs = false;
  for (std::size_t i = 0; i < s1.size(); ++i) differs = differs || s1[i].id != s3[i].id;
  EXPECT_TRUE(differs);
  for (std::size_t i = 1; i < s1.size(); ++i) EXPECT_LE(s1[i - 1].line, s1[i].line);
  EXPECT_EQ(topofuzz::cli::sample_mutants(all, 0, 7).size(), all.size());
}

}  // namespace
