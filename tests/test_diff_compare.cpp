// The differential engine's judgement without CGAL or OpenMesh: how compare() names a
// library's wrong counts and id maps, what shapes_of and classify say of a state and an
// operator, and in which phase a crashing library is reported. Each test was written for a
// source mutant of diff/ that the rest of the suite missed (reports/source-mutants/).
#include <gtest/gtest.h>

#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>

#include "topofuzz/diff/adapter.hpp"
#include "topofuzz/diff/campaign.hpp"
#include "topofuzz/diff/compare.hpp"
#include "topofuzz/diff/engine.hpp"
#include "topofuzz/formats/ops.hpp"
#include "topofuzz/kernel/builders.hpp"
#include "topofuzz/kernel/mesh.hpp"
#include "topofuzz/oracles/known_meshes.hpp"

// Outside any anonymous namespace, so that the worker names it from the dynamic symbol table.
namespace crashing_checks {
[[gnu::noinline]] void abort_in_verdicts() {
  std::fputs("crashchecks: about to abort\n", stderr);
  std::abort();
}
}  // namespace crashing_checks

namespace topofuzz::diff {
namespace {

RotationSystem cube() {
  ImplicitMesh m;
  apply_script(m, script_from_rotations(rotations_from_polygons(8, platonic_faces("cube"))));
  return m.rotations();
}

LinearMesh from_ops(const std::string& text) {
  LinearMesh m;
  apply_script(m, parse_ops("topofuzz-ops 1\n" + text, "test.ops").script());
  return m;
}

bool has(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

TEST(DiffCompare, TheReferenceViewReportsItsOwnCounts) {
  const RotationSystem rs = cube();
  const HalfEdgeView v = reference_view(rs);
  EXPECT_EQ(v.reported_vertices, 8);
  EXPECT_EQ(v.reported_edges, 12);
  EXPECT_EQ(v.reported_faces, 6);
  EXPECT_FALSE(compare(rs, v).has_value());
}

TEST(DiffCompare, AWrongReportedCountIsNamed) {
  const RotationSystem rs = cube();
  {
    HalfEdgeView v = reference_view(rs);
    v.reported_edges = 0;  // zero is a count too, not "not reported" (that is -1)
    const auto m = compare(rs, v);
    ASSERT_TRUE(m.has_value());
    EXPECT_EQ(m->check, "reported_counts");
    EXPECT_EQ(m->rule, "E");
  }
  {
    HalfEdgeView v = reference_view(rs);
    v.reported_faces = 5;  // the vertices and edges it reports are right
    const auto m = compare(rs, v);
    ASSERT_TRUE(m.has_value());
    EXPECT_EQ(m->check, "reported_counts");
    EXPECT_EQ(m->rule, "F");
  }
  {
    HalfEdgeView v = reference_view(rs);
    v.reported_vertices = -1;  // not reported: nothing to compare
    v.reported_edges = -1;
    v.reported_faces = -1;
    EXPECT_FALSE(compare(rs, v).has_value());
  }
}

TEST(DiffCompare, TwoVerticesMappedToLibraryVertexZeroAreCaught) {
  const RotationSystem rs = cube();
  HalfEdgeView v = reference_view(rs);
  ASSERT_GE(v.vertex_index.size(), 2u);
  const int zero = v.vertex_index[0];
  ASSERT_EQ(zero, 0);
  v.vertex_index[1] = zero;
  const auto m = compare(rs, v);
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->check, "mapping");
  EXPECT_EQ(m->rule, "vertex_map");
}

TEST(DiffCompare, AnOriginOutOfRangeIsAMismatchNotACrash) {
  const RotationSystem rs = cube();
  HalfEdgeView v = reference_view(rs);
  v.origin[0] = static_cast<int>(v.vertex_out.size());  // one past the last vertex
  EXPECT_TRUE(compare(rs, v).has_value());
}

TEST(DiffShapes, DegreesAndComponentsAreNamed) {
  const auto edge = shapes_of(from_ops("V\nV\nE v0 v1\n").rotations());
  EXPECT_TRUE(has(edge, "vertex of degree 1"));
  EXPECT_FALSE(has(edge, "several components"));
  const auto two = shapes_of(from_ops("V\nV\n").rotations());
  EXPECT_TRUE(has(two, "several components"));
  EXPECT_TRUE(has(two, "point-sphere"));
  const auto c = shapes_of(cube());
  EXPECT_FALSE(has(c, "vertex of degree 1"));
  EXPECT_FALSE(has(c, "several components"));
  EXPECT_FALSE(has(c, "point-sphere"));
}

TEST(DiffClassify, DeletingEdgesOfEachKind) {
  Op del;
  del.kind = OpKind::delete_edge;
  del.edge = EdgeId{0};
  {  // a self-loop
    const Features f = classify(from_ops("V\nE v0 v0\n"), del);
    EXPECT_TRUE(f.delete_self_loop);
  }
  {  // an edge between two vertices: one face on both sides, a bridge, not a handle
    const Features f = classify(from_ops("V\nV\nE v0 v1\n"), del);
    EXPECT_FALSE(f.delete_self_loop);
    EXPECT_TRUE(f.same_face_delete);
    EXPECT_TRUE(f.delete_bridge);
    EXPECT_FALSE(f.delete_handle);
  }
  {  // an edge of the cube: two faces, no bridge, no handle
    const Features f = classify(LinearMesh(cube()), del);
    EXPECT_FALSE(f.delete_self_loop);
    EXPECT_FALSE(f.same_face_delete);
    EXPECT_FALSE(f.delete_bridge);
    EXPECT_FALSE(f.delete_handle);
  }
  {  // the one-vertex torus: two loops, one face; deleting one removes the handle
    const LinearMesh torus = from_ops("V\nE v0 v0\nE 0+ 0-\n");
    ASSERT_EQ(torus.face_count(), 1u);
    del.edge = EdgeId{1};
    const Features f = classify(torus, del);
    EXPECT_TRUE(f.same_face_delete);
    EXPECT_FALSE(f.delete_bridge);
    EXPECT_TRUE(f.delete_handle);
    EXPECT_TRUE(f.delete_self_loop);
  }
}

/// A library whose own checkers crash.
class CrashingChecks : public Adapter {
 public:
  std::string name() const override { return "crashchecks"; }
  std::string version() const override { return "crashchecks 0.1"; }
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
  std::vector<LibraryVerdict> verdicts() const override {
    crashing_checks::abort_in_verdicts();
    return {};
  }

 private:
  ImplicitMesh m_;
};

TEST(DiffPhases, ACrashInTheLibrarysCheckersIsReportedThere) {
  DiffOptions o;
  const AdapterFactory make = [] { return std::unique_ptr<Adapter>(new CrashingChecks); };
  const Script s = parse_ops("topofuzz-ops 1\nV\n", "t").script();
  const LockstepResult r = run_lockstep_isolated(make, s, o);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].kind, "crash");
  EXPECT_NE(r.events[0].actual.find("in the library's own checkers"), std::string::npos)
      << r.events[0].actual;
  EXPECT_EQ(r.events[0].route, "in the library's own checkers");
  EXPECT_EQ(r.events[0].check, std::string(strsignal(SIGABRT)));  // no sanitizer report here
  EXPECT_NE(r.events[0].log.find("crashchecks: about to abort"), std::string::npos) << r.events[0].log;
}

/// A library that prints one byte on stderr and dies in its checkers.
class OneByte : public CrashingChecks {
 public:
  std::vector<LibraryVerdict> verdicts() const override {
    std::fputc('!', stderr);
    std::fflush(stderr);
    std::abort();
  }
};

TEST(DiffPhases, AOneByteLogIsKept) {
  DiffOptions o;
  const AdapterFactory make = [] { return std::unique_ptr<Adapter>(new OneByte); };
  const LockstepResult r = run_lockstep_isolated(make, parse_ops("topofuzz-ops 1\nV\n", "t").script(), o);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].log.substr(0, 1), "!") << r.events[0].log;
}

TEST(DiffPhases, TheWorkersStderrIsKeptWhenStdinIsClosed) {
  // the worker's stderr goes to a new descriptor, which is 0 when stdin is closed
  DiffOptions o;
  const AdapterFactory make = [] { return std::unique_ptr<Adapter>(new CrashingChecks); };
  const Script s = parse_ops("topofuzz-ops 1\nV\n", "t").script();
  const int saved = ::dup(0);
  ASSERT_GE(saved, 0);
  ::close(0);
  const LockstepResult r = run_lockstep_isolated(make, s, o);
  ::dup2(saved, 0);
  ::close(saved);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_NE(r.events[0].log.find("crashchecks: about to abort"), std::string::npos) << r.events[0].log;
}

/// A library that says every state is invalid, or cannot show its structure.
class Grumpy : public CrashingChecks {
 public:
  explicit Grumpy(bool throws) : throws_(throws) {}
  std::string name() const override { return "grumpy"; }
  HalfEdgeView view() const override {
    if (throws_) throw std::runtime_error("grumpy: no view today");
    return CrashingChecks::view();
  }
  std::vector<LibraryVerdict> verdicts() const override { return {{"grumpy::is_valid", false, "never"}}; }

 private:
  bool throws_;
};

TEST(DiffLockstepEvents, TheSameEventIsReportedOnce) {
  DiffOptions o;
  Grumpy lib(false);
  const Script s = parse_ops("topofuzz-ops 1\nV\nV\nE v0 v1\nD 0\n", "t").script();
  std::size_t told = 0;
  const LockstepResult r = run_lockstep(lib, s, o, [&](std::size_t) { ++told; });
  ASSERT_EQ(r.events.size(), 1u);  // every state is judged invalid alike: one event
  EXPECT_EQ(r.events[0].kind, "validator_rejects_valid");
  EXPECT_EQ(told, s.size());  // at_statement hears of every operator
}

TEST(DiffLockstepEvents, AViewThatThrowsIsAnException) {
  DiffOptions o;
  Grumpy lib(true);
  const Script s = parse_ops("topofuzz-ops 1\nV\n", "t").script();
  const LockstepResult r = run_lockstep(lib, s, o, {});
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].kind, "exception");
  EXPECT_EQ(r.events[0].check, "view");
  EXPECT_EQ(r.events[0].expected, "the library's structure can be read");
  EXPECT_EQ(r.events[0].actual, "grumpy: no view today");
}

TEST(DiffShrink, CornersAreLoweredToTheFirstDart) {
  // the failure needs two edge insertions, whichever corners: the shrunk second one uses the
  // lowest corner there is (after dart 0+), at both ends
  const Script s = parse_ops("topofuzz-ops 1\nV\nE v0 v0\nE 0- 0-\n", "t").script();
  const auto fails = [](const Script& x) {
    return std::count_if(x.begin(), x.end(), [](const Op& op) { return op.kind == OpKind::insert_edge; }) >= 2;
  };
  const Script shrunk = shrink_script(s, fails);
  ASSERT_EQ(shrunk.size(), 3u);
  const Corner first = Corner::after(Dart::plus(EdgeId{0}));
  EXPECT_EQ(shrunk[2].c1, first) << to_string(shrunk[2]);
  EXPECT_EQ(shrunk[2].c2, first) << to_string(shrunk[2]);
}

TEST(DiffReport, TheValidatorTableHasAColumnPerLibrary) {
  DiffResult r;
  JudgeRow row{"cube", "twin swapped", "rejects: twin_involution", {{"lib", "accepts"}, {"other", "rejects"}}};
  JudgeRow second{"torus", "next skipped", "rejects: face_is_one_cycle", {{"other", "crash: SIGSEGV"}}};
  const std::string dir = testing::TempDir() + "topofuzz-validator-table";
  write_findings(dir, r, {row, second}, "topofuzz diff");
  std::ifstream in(dir + "/findings.md");
  std::stringstream text;
  text << in.rdbuf();
  const std::string md = text.str();
  EXPECT_NE(md.find("| mesh | corruption | topofuzz | lib | other |\n|---|---|---|---|---|\n"
                    "| cube | twin swapped | rejects: twin_involution | accepts | rejects |\n"
                    "| torus | next skipped | rejects: face_is_one_cycle |  | crash: SIGSEGV |\n"),
            std::string::npos)
      << md;
}

}  // namespace
}  // namespace topofuzz::diff
