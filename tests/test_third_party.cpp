// A third-party library under the differential engine: ptrmesh (tests/planted/), a
// node-based mesh with pointer handles and corner lists, and bugs that can be planted one at
// a time. Each planted bug must be found, with a distinct signature and a reproducer of at
// most its planted size + 1 statements, within 10 s; an adapter that declines instances must
// keep its sequences going; corner views, pointer id maps, findings policies and the
// operator shrinker are tested here too.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "planted/ptrmesh_adapter.hpp"
#include "topofuzz/diff/campaign.hpp"
#include "topofuzz/diff/compare.hpp"
#include "topofuzz/formats/ops.hpp"
#include "topofuzz/oracles/known_meshes.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define TOPOFUZZ_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TOPOFUZZ_TEST_ASAN 1
#endif
#endif

// Functions of a crashing library, outside any anonymous namespace so that the worker can
// name them from the dynamic symbol table (the test binary is linked with -rdynamic).
namespace crashing_library {
[[gnu::noinline]] void abort_in_insert() { std::abort(); }
[[gnu::noinline]] void abort_in_delete() { std::abort(); }
}  // namespace crashing_library

namespace topofuzz::diff {
namespace {

AdapterFactory ptrmesh_with(const std::string& options) {
  return [options] {
    return std::unique_ptr<Adapter>(new ptrmesh::Adapter(ptrmesh::AdapterOptions::parse(options)));
  };
}

std::vector<gen::Choice> choices_of(std::uint64_t seq, unsigned length = 60) {
  return gen::random_choices(gen::sequence_seed(11, seq), length, false);
}

RotationSystem built(const Script& s) {
  ImplicitMesh m;
  apply_script(m, s);
  return m.rotations();
}

// ---- the library and its adapter are right when nothing is planted --------------------------

TEST(ThirdParty, CleanPtrMeshAgreesThroughBothViews) {
  DiffOptions o;
  for (const char* options : {"", "half-edge-view"}) {
    std::uint64_t operators = 0;
    for (std::uint64_t s = 0; s < 150; ++s) {
      const LockstepResult r =
          run_lockstep_choices_isolated(ptrmesh_with(options), choices_of(s), o);
      for (const Event& e : r.events)
        ADD_FAILURE() << "'" << options << "' sequence " << s << ": " << e.kind << " " << e.check
                      << " " << e.rule << " at " << e.op << ": " << e.actual << "\n"
                      << e.log;
      operators += r.stats.operators;
    }
    EXPECT_GE(operators, 150u * 50u) << options;
  }
}

TEST(ThirdParty, ReferenceCornerViewAgreesWithItsMesh) {
  for (const KnownMesh& k : known_meshes()) {
    const RotationSystem rs = built(k.script);
    const auto mm = compare(rs, reference_corner_view(rs));
    EXPECT_FALSE(mm) << k.name << ": " << (mm ? mm->check + "/" + mm->rule + " " + mm->actual : "");
  }
}

TEST(ThirdParty, EachCornerRuleHasACorruptionThatBreaksIt) {
  // A torus with a point-sphere beside it: every kind of corner and face.
  const Script s = parse_ops("topofuzz-ops 1\nV\nE v0 v0\nE 0+ 0-\nV\n", "t").script();
  const RotationSystem rs = built(s);
  const CornerView good = reference_corner_view(rs);
  ASSERT_FALSE(compare(rs, good));
  auto rule_of = [&](const CornerView& bad) {
    const auto mm = compare(rs, bad);
    return mm ? mm->check + "/" + mm->rule : std::string("accepted");
  };
  CornerView listed_twice = good;
  listed_twice.vertex_corners[0].push_back(listed_twice.vertex_corners[0].front());
  EXPECT_EQ(rule_of(listed_twice), "corners/vertex_list");
  CornerView unlisted = good;
  unlisted.vertex_corners[0].pop_back();
  EXPECT_EQ(rule_of(unlisted), "corners/vertex_list");
  CornerView stale = good;  // a corner whose edge is gone, beside live ones
  stale.corner_edge[stale.vertex_corners[0].front()] = CornerView::kNone;
  EXPECT_EQ(rule_of(stale), "corners/point_sphere_corner");
  CornerView two_at_one_end = good;
  two_at_one_end.corner_end[0] ^= 1;
  EXPECT_EQ(rule_of(two_at_one_end), "corners/edge_ends");
  CornerView bad_next = good;
  std::swap(bad_next.corner_next[0], bad_next.corner_next[1]);
  EXPECT_EQ(rule_of(bad_next), "corners/corner_next");
  CornerView bad_face_corner = good;
  bad_face_corner.face_corner[0] = bad_face_corner.face_corner[1];
  EXPECT_EQ(rule_of(bad_face_corner), "corners/face_corner");
  CornerView swapped_rotation = good;  // lists in the wrong order: the faces come out wrong
  std::swap(swapped_rotation.vertex_corners[0][0], swapped_rotation.vertex_corners[0][1]);
  swapped_rotation.corner_next.clear();
  EXPECT_NE(rule_of(swapped_rotation), "accepted");
}

TEST(ThirdParty, PointSphereFacesFollowOneRule) {
  // A library that stores a face per point-sphere lists it with no half-edge and reports it;
  // one that does not store them reports one face fewer per point-sphere. Both agree.
  const Script s = parse_ops("topofuzz-ops 1\nV\nV\nE v0 v0\n", "t").script();
  const RotationSystem rs = built(s);
  HalfEdgeView without = reference_view(rs);
  ASSERT_FALSE(compare(rs, without));
  HalfEdgeView with = without;
  with.face_halfedge.push_back(HalfEdgeView::kNone);
  with.point_sphere_face.assign(with.vertex_out.size(), HalfEdgeView::kNone);
  with.point_sphere_face[1] = static_cast<int>(with.face_halfedge.size()) - 1;
  with.reported_faces = static_cast<long>(with.face_halfedge.size());
  EXPECT_FALSE(compare(rs, with));
  HalfEdgeView miscounted = with;  // stores the face but reports without it
  miscounted.reported_faces -= 1;
  ASSERT_TRUE(compare(rs, miscounted));
  EXPECT_EQ(compare(rs, miscounted)->check, "reported_counts");
  HalfEdgeView extra = with;  // a second face without half-edges, named by no point-sphere
  extra.face_halfedge.push_back(HalfEdgeView::kNone);
  extra.reported_faces += 1;
  ASSERT_TRUE(compare(rs, extra));
  EXPECT_EQ(compare(rs, extra)->rule, "face_halfedge");
  HalfEdgeView unnamed = with;  // a face without half-edges that no point-sphere names: lost
  unnamed.point_sphere_face.clear();
  ASSERT_TRUE(compare(rs, unnamed));
  EXPECT_EQ(compare(rs, unnamed)->rule, "face_halfedge");
  HalfEdgeView taken = with;  // a vertex with half-edges that names a point-sphere face
  taken.point_sphere_face[0] = taken.point_sphere_face[1];
  ASSERT_TRUE(compare(rs, taken));
  EXPECT_EQ(compare(rs, taken)->rule, "point_sphere_faces");
}

TEST(ThirdParty, DenseIndexNumbersPointersAndMissesDeadOnes) {
  int a = 0, b = 0, c = 0;
  DenseIndex<int*> index;
  EXPECT_EQ(index.add(&a), 0);
  EXPECT_EQ(index.add(&b), 1);
  EXPECT_EQ(index.add(&a), 0);
  EXPECT_EQ(index(&b), 1);
  EXPECT_EQ(index(&c), HalfEdgeView::kNone);
  EXPECT_EQ(index(nullptr), HalfEdgeView::kNone);
  IdMaps<int*, int*> ids;
  ids.set_vertex(VertexId{2}, &a);
  std::vector<int> darts, verts;
  ids.fill_with(darts, verts, index, index);
  EXPECT_EQ(verts, (std::vector<int>{-1, -1, 0}));
}

// ---- declined instances ---------------------------------------------------------------------

TEST(ThirdParty, DeclinedInstancesAreSkippedAndTheSequenceGoesOn) {
  DiffOptions o;
  std::uint64_t plain = 0, declining = 0, declined = 0;
  for (std::uint64_t s = 0; s < 100; ++s) {
    plain += run_lockstep_choices_isolated(ptrmesh_with(""), choices_of(s), o).stats.operators;
    const LockstepResult r =
        run_lockstep_choices_isolated(ptrmesh_with("decline-same-corner"), choices_of(s), o);
    EXPECT_TRUE(r.events.empty()) << s << ": " << (r.events.empty() ? "" : r.events[0].actual);
    declining += r.stats.operators;
    declined += (r.stats.declined.count("both ends in one corner")
                     ? r.stats.declined.at("both ends in one corner")
                     : 0);
  }
  EXPECT_GT(declined, 100u * 60u / 10u);  // a good share of inserts is same-corner
  EXPECT_GE(declining, plain * 7 / 10) << "declining " << declining << " of " << plain;
}

TEST(ThirdParty, AScriptStopsAtADeclinedStatementAndSaysSo) {
  const Script s = parse_ops("topofuzz-ops 1\nV\nV\nE v0 v1\nE 0+ 0+\nD 0\n", "t").script();
  DiffOptions o;
  const LockstepResult r = replay(ptrmesh_with("decline-same-corner"), s, o);
  ASSERT_TRUE(r.declined_at);
  EXPECT_EQ(*r.declined_at, 3u);
  EXPECT_EQ(r.declined_reason, "both ends in one corner");
  EXPECT_EQ(r.stats.operators, 3u);
  EXPECT_TRUE(r.events.empty());
}

TEST(ThirdParty, AnAdapterThatDeclinesEveryInsertStillRunsAndIsWarnedAbout) {
  DiffOptions o;
  o.max_operators = 2000;
  DiffResult r = run_diff_campaign({ptrmesh_with("decline-inserts")}, o);
  EXPECT_TRUE(r.findings.empty());
  const AdapterStats& a = r.adapters.front();
  EXPECT_GE(a.operators, 2000u);
  EXPECT_GT(a.declined.at("ptrmesh inserts no edges"), a.operators);
  EXPECT_TRUE(a.declines_dominate());
  const auto dir = std::filesystem::temp_directory_path() / "topofuzz-declines-report";
  std::filesystem::remove_all(dir);
  write_findings(dir.string(), r, {}, "test");
  std::ifstream md(dir / "findings.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("**Warning:** ptrmesh declined"), std::string::npos) << text;
  std::filesystem::remove_all(dir);
}

TEST(ThirdParty, TheDomainOptionKeepsFeaturesOutOfTheDraw) {
  DiffOptions o;
  o.domain.same_corner = false;
  o.domain.handles = false;
  LockstepStats seen;
  for (std::uint64_t s = 0; s < 50; ++s) {
    const LockstepResult r =
        run_lockstep_choices(*ptrmesh_with("decline-same-corner")(), choices_of(s), o);
    for (const auto& [k, n] : r.stats.unsupported) seen.unsupported[k] += n;
    for (const auto& [k, n] : r.stats.declined) seen.declined[k] += n;
    LinearMesh m;
    for (const Op& op : r.script) {
      const Features f = classify(m, op);
      EXPECT_FALSE(f.same_corner || f.handles) << to_string(op);
      apply_op(m, op);
    }
  }
  EXPECT_GT(seen.unsupported["same_corner"], 0u);
  EXPECT_GT(seen.unsupported["handles"], 0u);
  EXPECT_TRUE(seen.declined.empty());  // the domain, not the adapter, kept them out
}

// ---- planted bugs ---------------------------------------------------------------------------

struct Planted {
  const char* options;
  std::size_t planted_size;  ///< statements of the smallest reproducer
  const char* kind;
  const char* check;  ///< prefix
};

Finding find_planted(const Planted& p) {
  DiffOptions o;
  o.leak_check = std::string(p.kind) == "leak";  // it costs a heap scan per worker
  o.max_seconds = 10;
  o.stop_at_first_finding = true;
  o.timeout_seconds = 5;
  const DiffResult r = run_diff_campaign({ptrmesh_with(p.options)}, o);
  if (r.findings.empty()) {
    ADD_FAILURE() << p.options << ": not found in " << r.adapters.front().operators << " operators";
    return {};
  }
  const Finding& f = r.findings.front();
  EXPECT_EQ(f.event.kind, p.kind) << p.options << ": " << f.event.actual << "\n" << f.ops;
  EXPECT_EQ(f.event.check.rfind(p.check, 0), 0u) << p.options << ": " << f.event.check;
  EXPECT_LE(f.statements, p.planted_size + 1) << p.options << "\n" << f.ops;
  EXPECT_LE(f.seconds_to_find, 10.0) << p.options;
  EXPECT_GE(f.sequences_to_find, 1u);
  // the reproducer replays to the same signature
  const Script body = parse_ops(f.ops, "reproducer").script();
  const auto again = replay(ptrmesh_with(p.options), body, o);
  EXPECT_FALSE(again.events.empty() || again.events.back().signature("ptrmesh") != f.signature)
      << p.options << "\n"
      << f.ops;
  return f;
}

TEST(ThirdParty, AStaleCornerIsFoundThroughTheCornerView) {
  const Finding f = find_planted({"stale-corner", 4, "disagreement", "corners"});
  EXPECT_FALSE(f.event.rule.empty());
}

TEST(ThirdParty, AStaleCornerIsSeenAtOnceOnlyThroughTheCornerView) {
  // The links are right after the delete, only the stored corner list is wrong: the half-edge
  // view sees nothing at that state (later operators trip over the stale entry).
  const Script s = parse_ops("topofuzz-ops 1\nV\nE v0 v0\nE 0+ 0+\nD 0\n", "t").script();
  DiffOptions o;
  EXPECT_TRUE(replay(ptrmesh_with("stale-corner,half-edge-view"), s, o).events.empty());
  const auto r = replay(ptrmesh_with("stale-corner"), s, o);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].check, "corners");
  EXPECT_EQ(r.events[0].statement, 3u);
  EXPECT_TRUE(replay(ptrmesh_with(""), s, o).events.empty());
}

TEST(ThirdParty, AHandleThatKeepsBothFacesIsFound) {
  find_planted({"handle-face", 3, "disagreement", "corners"});
  find_planted({"handle-face,half-edge-view", 3, "disagreement", "structure"});
}

TEST(ThirdParty, AHandleBugIsFoundPastDeclinedInstances) {
  // without same-corner inserts the smallest handle needs 5 statements (V V E v0 v1 E 0+ 0- E …)
  find_planted({"handle-face,decline-same-corner", 5, "disagreement", "corners"});
}

TEST(ThirdParty, ADanglingFacePointerIsFound) {
  // pointer handles: the face pointer names no live face, in either view
  const Finding f = find_planted({"join-face,half-edge-view", 5, "disagreement", "structure"});
  EXPECT_EQ(f.event.rule, "face_index");
  EXPECT_EQ(find_planted({"join-face", 5, "disagreement", "corners"}).event.rule, "corner_face");
}

#if defined(TOPOFUZZ_TEST_ASAN)
TEST(ThirdParty, ALeakIsFoundByLeakSanitizerInTheWorker) {
  const Finding f = find_planted({"leak", 4, "leak", "LeakSanitizer"});
  EXPECT_NE(f.event.log.find("LeakSanitizer"), std::string::npos);
}

TEST(ThirdParty, AUseAfterFreeIsFoundByAddressSanitizerInTheWorker) {
  const Finding f =
      find_planted({"use-after-free", 2, "crash", "AddressSanitizer: heap-use-after-free"});
  EXPECT_NE(f.event.rule.find("remove_vertex"), std::string::npos) << f.event.rule;
  EXPECT_NE(f.event.log.find("heap-use-after-free"), std::string::npos);
}
#endif

#if !defined(TOPOFUZZ_TEST_ASAN)
// Not under sanitizers: there every shrinking trial costs ten times as much, and each planted
// bug has its own test above in every build.
TEST(ThirdParty, EveryPlantedBugAtOnceGivesDistinctFindings) {
  DiffOptions o;
  o.max_operators = 15000;
  o.timeout_seconds = 5;
  const DiffResult r = run_diff_campaign({ptrmesh_with("stale-corner,handle-face,join-face")}, o);
  std::set<std::string> signatures, kinds;
  for (const Finding& f : r.findings) {
    EXPECT_TRUE(signatures.insert(f.signature).second) << f.signature;
    kinds.insert(f.event.check + "/" + f.event.rule);
  }
  EXPECT_GE(r.findings.size(), 3u);
  EXPECT_GE(kinds.size(), 3u);
}
#endif

// ---- signatures name the place of a crash -----------------------------------------------------

class CrashingAdapter final : public Adapter {
 public:
  std::string name() const override { return "crashing"; }
  std::string version() const override { return "1"; }
  Capabilities capabilities() const override { return {}; }
  void clear() override { m_ = ImplicitMesh{}; }
  void load(const RotationSystem&) override {}
  Applied create_vertex(VertexId) override {
    m_.create_vertex();
    return Applied::by("kernel");
  }
  Applied delete_vertex(VertexId v) override {
    m_.delete_vertex(v);
    return Applied::by("kernel");
  }
  Applied insert_edge(EdgeId, Corner c1, Corner c2) override {
    if (m_.rotations().edge_count() == 2) crashing_library::abort_in_insert();
    m_.insert_edge(c1, c2);
    return Applied::by("kernel");
  }
  Applied delete_edge(EdgeId) override {
    crashing_library::abort_in_delete();
    return Applied::by("kernel");
  }
  HalfEdgeView view() const override { return reference_view(m_.rotations()); }

 private:
  ImplicitMesh m_;
};

TEST(ThirdParty, CrashSignaturesNameTheFunctionThatCrashed) {
  DiffOptions o;
  const AdapterFactory make = [] { return std::unique_ptr<Adapter>(new CrashingAdapter); };
  const Script inserts = parse_ops("topofuzz-ops 1\nV\nE v0 v0\nE 0+ 0+\nE 0+ 0+\n", "t").script();
  const Script deletes = parse_ops("topofuzz-ops 1\nV\nE v0 v0\nD 0\n", "t").script();
  const auto a = run_lockstep_isolated(make, inserts, o);
  const auto b = run_lockstep_isolated(make, deletes, o);
  ASSERT_EQ(a.events.size(), 1u);
  ASSERT_EQ(b.events.size(), 1u);
  EXPECT_EQ(a.events[0].kind, "crash");
  EXPECT_EQ(a.events[0].statement, 3u);
  EXPECT_NE(a.events[0].rule.find("crashing_library::abort_in_insert"), std::string::npos)
      << a.events[0].rule;
  EXPECT_NE(b.events[0].rule.find("crashing_library::abort_in_delete"), std::string::npos)
      << b.events[0].rule;
  EXPECT_NE(a.events[0].signature("crashing"), b.events[0].signature("crashing"));
}

// ---- findings policies --------------------------------------------------------------------------

std::string write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / name;
  std::ofstream(path) << text;
  return path.string();
}

TEST(ThirdParty, APolicyFileClassifiesFindingsBeforeTheBuiltInTable) {
  const std::string path =
      write_temp("topofuzz-policy.json",
                 R"({"rules": [{"library": "ptrmesh", "kind": "disagreement", "check": "corners",
          "classification": "bug", "explanation": "ptrmesh#12: disconnect keeps a stale corner"}]})");
  const auto rules = read_policy(path);
  ASSERT_EQ(rules.size(), 1u);
  Finding f;
  f.library = "ptrmesh";
  f.event.kind = "disagreement";
  f.event.check = "corners";
  classify_finding(f, rules);
  EXPECT_EQ(f.classification, "bug");
  EXPECT_EQ(f.explanation, "ptrmesh#12: disconnect keeps a stale corner");
  Finding other = f;
  other.event.check = "faces";
  classify_finding(other, rules);
  EXPECT_EQ(other.classification, "unclassified");
  // the built-in table round-trips through the policy format
  const std::string builtin = write_temp("topofuzz-builtin.json", policy_json(builtin_rules()));
  EXPECT_EQ(read_policy(builtin).size(), builtin_rules().size());
  std::filesystem::remove(path);
  std::filesystem::remove(builtin);
}

TEST(ThirdParty, ABadPolicyFileIsRejectedWithItsFileAndReason) {
  auto error_of = [](const std::string& text) {
    const std::string path = write_temp("topofuzz-bad-policy.json", text);
    try {
      read_policy(path);
    } catch (const std::runtime_error& e) {
      std::filesystem::remove(path);
      return std::string(e.what());
    }
    std::filesystem::remove(path);
    return std::string("accepted");
  };
  EXPECT_NE(error_of("{\"rules\": [\n{\"kind\": }]}").find("topofuzz-bad-policy.json:2: not JSON"),
            std::string::npos);
  EXPECT_NE(
      error_of(R"({"rules": [{"knd": "crash", "classification": "bug", "explanation": "x"}]})")
          .find("unknown key \"knd\""),
      std::string::npos);
  EXPECT_NE(error_of(R"({"rules": [{"classification": "serious", "explanation": "x"}]})")
                .find("classification \"serious\""),
            std::string::npos);
  EXPECT_NE(error_of(R"({"rules": [{"classification": "bug"}]})").find("explanation"),
            std::string::npos);
  EXPECT_NE(error_of(R"([])").find("\"rules\" array"), std::string::npos);
  try {
    read_policy("/nonexistent/topofuzz-policy.json");
    ADD_FAILURE() << "a missing policy file was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/topofuzz-policy.json:0: cannot open"),
              std::string::npos)
        << e.what();
  }
}

// ---- the operator shrinker ---------------------------------------------------------------------

TEST(ThirdParty, TheOperatorShrinkerDropsUnrelatedComponentsAndRenumbers) {
  const Script big = parse_ops(
                         "topofuzz-ops 1\nV\nV\nE v0 v1\nV\nV\nE v2 v3\nE 1+ 1-\nV\nE v4 v4\n"
                         "E 0+ 0-\nD 2\nV\n",
                         "t")
                         .script();
  // fails: the mesh has a 1-gon (only the loop `E v4 v4` and what it needs make one)
  auto fails = [](const Script& s) {
    LinearMesh m;
    apply_script(m, s);
    const auto& faces = m.faces();
    for (Index d = 0; d < m.rotations().dart_id_bound(); ++d)
      if (m.rotations().has_dart(Dart{d}) && faces.degree(faces.face_of(Dart{d})) == 1) return true;
    return false;
  };
  ASSERT_TRUE(fails(big));
  const Script small = shrink_script(big, fails);
  EXPECT_EQ(write_ops(small, {}), "topofuzz-ops 1\nV\nE v0 v0\n");
}

}  // namespace
}  // namespace topofuzz::diff
