// The differential engine's report and its validator survey without CGAL or OpenMesh:
// write_findings (stale reproducers of earlier runs go, the worker's log is cut at 30
// lines) and judge_corruptions on a library whose checker crashes (the finding names the
// library and what the worker said). Mutants of diff/src/campaign.cpp that the rest of the
// suite missed (reports/source-mutants/) are killed here.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "topofuzz/diff/adapter.hpp"
#include "topofuzz/diff/campaign.hpp"
#include "topofuzz/diff/compare.hpp"
#include "topofuzz/kernel/mesh.hpp"

// Outside any anonymous namespace, so that the worker names it from the dynamic symbol table.
namespace crashing_checker {
[[gnu::noinline]] void abort_in_judge() { std::abort(); }
}  // namespace crashing_checker

namespace topofuzz::diff {
namespace {

namespace fs = std::filesystem;

struct Scratch {
  fs::path dir = fs::temp_directory_path() /
                 ("topofuzz-diff-report-" + std::to_string(::getpid()) + "-" +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name());
  Scratch() { fs::create_directories(dir); }
  ~Scratch() { fs::remove_all(dir); }
};

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Finding finding(const std::string& library, const std::string& log) {
  Finding f;
  f.library = library;
  f.version = library + " 1.0";
  f.id = library + "-crash-0000000" + std::to_string(log.size() % 10);
  f.signature = library + "|crash|" + std::to_string(log.size());
  f.event.kind = "crash";
  f.event.check = "a check";
  f.event.op = "INSERTEDGE v0 v0";
  f.event.log = log;
  f.ops = "topofuzz-ops 1\nV\n";
  f.statements = 1;
  f.original_statements = 3;
  f.classification = "bug";
  f.explanation = "planted";
  return f;
}

DiffResult result_with(std::vector<Finding> findings) {
  DiffResult r;
  AdapterStats a;
  a.name = "planted";
  a.version = "planted 1.0";
  r.adapters.push_back(a);
  r.findings = std::move(findings);
  return r;
}

TEST(DiffReport, ReproducersOfEarlierRunsGoAndOtherFilesStay) {
  Scratch s;
  fs::create_directories(s.dir / "planted");
  std::ofstream(s.dir / "planted" / "old-finding.ops") << "topofuzz-ops 1\nV\n";
  std::ofstream(s.dir / "planted" / "old-finding.json") << "{}";
  std::ofstream(s.dir / "planted" / "notes.txt") << "kept";
  DiffResult r = result_with({});
  write_findings(s.dir.string(), r, {}, "topofuzz diff");
  EXPECT_FALSE(fs::exists(s.dir / "planted" / "old-finding.ops"));
  EXPECT_FALSE(fs::exists(s.dir / "planted" / "old-finding.json"));
  EXPECT_TRUE(fs::exists(s.dir / "planted" / "notes.txt"));
  EXPECT_TRUE(fs::exists(s.dir / "findings.md"));
  EXPECT_TRUE(fs::exists(s.dir / "index.json"));
}

TEST(DiffReport, TheWorkersLogIsShownWholeUpTo30Lines) {
  Scratch s;
  std::string long_log;
  for (int i = 0; i < 40; ++i) long_log += "line " + std::to_string(i) + "\n";
  DiffResult r = result_with({finding("planted", "first\nsecond"), finding("other", long_log)});
  r.findings[1].library = "planted";
  write_findings(s.dir.string(), r, {}, "topofuzz diff");
  const std::string md = read(s.dir / "findings.md");
  // a short log as it is, with its last line ended
  EXPECT_NE(md.find("- what the worker printed:\n\n```\nfirst\nsecond\n```\n"), std::string::npos) << md;
  // a long one: its first 30 lines
  EXPECT_NE(md.find("line 29\n```\n"), std::string::npos) << md;
  EXPECT_EQ(md.find("line 30"), std::string::npos) << md;
}

/// A library whose checker crashes on every structure it is made to hold.
class CrashingChecker : public Adapter {
 public:
  std::string name() const override { return "crashjudge"; }
  std::string version() const override { return "crashjudge 0.1"; }
  Capabilities capabilities() const override { return {}; }
  void clear() override { m_ = ImplicitMesh{}; }
  void load(const RotationSystem& rs) override { m_ = ImplicitMesh(rs); }
  Applied create_vertex(VertexId) override {
    m_.create_vertex();
    return Applied::by("kernel");
  }
  Applied delete_vertex(VertexId v) override {
    m_.delete_vertex(v);
    return Applied::by("kernel");
  }
  Applied insert_edge(EdgeId, Corner c1, Corner c2) override {
    m_.insert_edge(c1, c2);
    return Applied::by("kernel");
  }
  Applied delete_edge(EdgeId e) override {
    m_.delete_edge(e);
    return Applied::by("kernel");
  }
  HalfEdgeView view() const override { return reference_view(m_.rotations()); }
  RawJudgement judge(const HalfEdgeView&) const override {
    crashing_checker::abort_in_judge();
    return {};
  }

 private:
  ImplicitMesh m_;
};

TEST(DiffReport, ACheckerThatCrashesIsAFindingNamingItsLibrary) {
  const AdapterFactory make = [] { return std::unique_ptr<Adapter>(new CrashingChecker); };
  auto meshes = corruption_meshes();
  ASSERT_FALSE(meshes.empty());
  meshes.resize(1);
  std::vector<Finding> findings;
  const auto rows = judge_corruptions({make}, meshes, 5, &findings);
  ASSERT_FALSE(rows.empty());
  for (const JudgeRow& row : rows) {
    ASSERT_EQ(row.libraries.size(), 1u);
    EXPECT_EQ(row.libraries[0].first, "crashjudge");
    EXPECT_EQ(row.libraries[0].second.rfind("crash", 0), 0u) << row.libraries[0].second;
  }
  // one finding per corruption kind, each naming the library and what the worker said
  ASSERT_FALSE(findings.empty());
  for (const Finding& f : findings) {
    EXPECT_EQ(f.library, "crashjudge");
    EXPECT_EQ(f.version, "crashjudge 0.1");
    EXPECT_EQ(f.event.kind, "validator_crash");
    EXPECT_EQ(f.event.actual.rfind("crash", 0), 0u) << f.event.actual;
    EXPECT_EQ(f.signature.rfind("crashjudge|validator_crash|", 0), 0u) << f.signature;
  }
}

}  // namespace
}  // namespace topofuzz::diff
