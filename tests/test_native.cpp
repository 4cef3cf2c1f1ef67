// The native lockstep (diff/native.hpp): the libraries' own composite operators against the
// catalog's programs, the renaming it allows, what it catches, and its .ops programs.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <set>
#include <stdexcept>

#include "cgal_adapter.hpp"
#include "lcc_adapter.hpp"
#include "native_rounds.hpp"
#include "openmesh_adapter.hpp"
#include "polyhedron_adapter.hpp"
#include "test_helpers.hpp"
#include "topofuzz/diff/compare.hpp"
#include "topofuzz/diff/native.hpp"
#include "topofuzz/formats/format_error.hpp"
#include "topofuzz/formats/ops.hpp"
#include "topofuzz/kernel/builders.hpp"
#include "topofuzz/oracles/canonical.hpp"
#include "topofuzz/oracles/composite_check.hpp"
#include "topofuzz/oracles/known_meshes.hpp"

namespace topofuzz {
namespace {

using diff::Adapter;
using diff::AdapterFactory;

/// The adapters under test, with or without the workarounds of known bugs.
AdapterFactory factory(const std::string& name, bool workarounds) {
  if (name == "cgal") return [=] { return cgal::make_adapter(workarounds); };
  if (name == "openmesh") return [=] { return openmesh::make_adapter(workarounds); };
  if (name == "openmesh-tri") return [=] { return openmesh::make_tri_adapter(workarounds); };
  if (name == "cgal-polyhedron") return [=] { return cgal_polyhedron::make_adapter(workarounds); };
  if (name == "cgal-polyhedron-euler")
    return [=] { return cgal_polyhedron::make_euler_adapter(workarounds); };
  if (name == "cgal-lcc") return [=] { return cgal_lcc::make_adapter(workarounds); };
  throw std::invalid_argument("no adapter " + name);
}

std::vector<std::pair<std::string, AdapterFactory>> libraries() {
  // with the workarounds: OpenMesh's remove_edge on a boundary edge aborts (a known bug, kept
  // in reports/findings/standalone/openmesh-native-crash-e8a38862.cpp)
  std::vector<std::pair<std::string, AdapterFactory>> out;
  for (const char* name :
       {"cgal", "openmesh", "openmesh-tri", "cgal-polyhedron", "cgal-polyhedron-euler", "cgal-lcc"})
    out.emplace_back(name, factory(name, true));
  return out;
}

diff::NativeOptions quick() {
  diff::NativeOptions o;
  o.seed = 7;
  o.isolate = false;  // the libraries are not expected to crash here; a crash fails the test
  return o;
}

// Every native operator of each adapter is drawn, applied inside the library's documented
// domain and agrees with the catalog's program on every state, the libraries' own checkers
// included.
TEST(NativeLockstep, EveryNativeOperatorIsAppliedAndAgrees) {
  for (const auto& [name, make] : libraries()) {
    const diff::NativeCampaign c = diff::run_native_campaign(make, quick(), 240, 0);
    EXPECT_EQ(c.sequences, 240u) << name;
    for (const diff::Finding& f : c.findings)
      ADD_FAILURE() << name << ": " << f.id << " " << f.event.actual << "\n" << f.ops;
    for (const diff::NativeOperator& n : make()->native_operators()) {
      const std::string op(spec_of(n.kind).name);
      ASSERT_TRUE(c.stats.count(op)) << name << " never drew " << op;
      EXPECT_GT(c.stats.at(op).applied, 10u) << name << " " << op;
      EXPECT_EQ(c.stats.at(op).route, n.route) << name << " " << op;
      EXPECT_EQ(c.stats.at(op).failures, 0u) << name << " " << op;
      for (const auto& reason : c.stats.at(op).outside_reasons)  // rules, not instances
        EXPECT_EQ(reason.first.find_first_of("0123456789"), std::string::npos)
            << name << " " << reason.first;
    }
    // CGAL: Surface_mesh::collect_garbage() after about a quarter of the operators that leave
    // removed elements, the id maps carried through it and compared after the step.
    std::uint64_t collected = 0;
    for (const auto& [op, s] : c.stats)
      if (s.calls.count("Surface_mesh::collect_garbage"))
        collected += s.calls.at("Surface_mesh::collect_garbage");
    if (name == "cgal")
      EXPECT_GT(collected, 100u);
    else
      EXPECT_EQ(collected, 0u);
  }
}

/// An adapter that passes everything to another one; the tests below change one operator.
class Forwarding : public Adapter {
 public:
  explicit Forwarding(std::unique_ptr<Adapter> inner) : in_(std::move(inner)) {}
  std::string name() const override { return in_->name(); }
  std::string version() const override { return in_->version(); }
  diff::Capabilities capabilities() const override { return in_->capabilities(); }
  void clear() override { in_->clear(); }
  void load(const RotationSystem& rs) override { in_->load(rs); }
  void load_with_holes(const RotationSystem& rs, const HoleFlags& holes) override {
    in_->load_with_holes(rs, holes);
  }
  diff::Applied create_vertex(VertexId v) override { return in_->create_vertex(v); }
  diff::Applied delete_vertex(VertexId v) override { return in_->delete_vertex(v); }
  diff::Applied insert_edge(EdgeId e, Corner a, Corner b) override {
    return in_->insert_edge(e, a, b);
  }
  diff::Applied delete_edge(EdgeId e) override { return in_->delete_edge(e); }
  diff::HalfEdgeView view() const override { return in_->view(); }
  std::string surface_problem(const RotationSystem& rs, const HoleFlags& holes) const override {
    return in_->surface_problem(rs, holes);
  }
  std::vector<diff::LibraryVerdict> verdicts() const override { return in_->verdicts(); }
  std::vector<diff::NativeOperator> native_operators() const override {
    return in_->native_operators();
  }
  std::string native_precondition(const diff::Surface& before, const CompositeOp& op,
                                  const diff::Surface& after) const override {
    return in_->native_precondition(before, op, after);
  }

 protected:
  std::unique_ptr<Adapter> in_;
};

/// A library adapter whose native operator is applied to other operands than asked, or with
/// the operands of a split_face swapped (the same edge, its darts the other way round).
class Twisted final : public Forwarding {
 public:
  enum class How { other_face, swapped_corners };
  Twisted(std::unique_ptr<Adapter> inner, How how) : Forwarding(std::move(inner)), how_(how) {}
  std::vector<diff::NativeOperator> native_operators() const override {
    std::vector<diff::NativeOperator> out;
    for (const diff::NativeOperator& n : in_->native_operators())
      if (n.kind ==
          (how_ == How::other_face ? CompositeKind::add_center_vertex : CompositeKind::split_face))
        out.push_back(n);
    return out;
  }
  diff::Applied apply_native(const CompositeOp& op, const diff::Surface& before,
                             const diff::Surface& after) override {
    CompositeOp twisted = op;
    if (how_ == How::other_face)
      twisted.args[0] = Operand::dart(op.args[0].as_dart().rev());
    else
      std::swap(twisted.args[0], twisted.args[1]);
    return in_->apply_native(twisted, before, after);
  }

 private:
  How how_;
};

/// The reference after `p`'s start: its rotation system and holes.
struct Started {
  LinearMesh mesh;
  HoleFlags holes;
  explicit Started(const diff::NativeProgram& p) {
    apply_script(mesh, p.start);
    for (Dart d : p.start_holes) holes.set_face(mesh.rotations(), d, true);
  }
};

// A library that puts the centre vertex into the face across the edge is a disagreement at
// that step, found and shrunk (its start mesh too, inside the library's domain) to a
// reproducer that replays it.
TEST(NativeLockstep, AWrongNativeOperatorIsAFindingWithAReproducer) {
  for (const auto& [name, make] : libraries()) {
    const AdapterFactory wrong = [make = make] {
      return std::make_unique<Twisted>(make(), Twisted::How::other_face);
    };
    diff::NativeOptions o = quick();
    o.isolate = true;
    const diff::NativeCampaign c = diff::run_native_campaign(wrong, o, 3, 0);
    ASSERT_FALSE(c.findings.empty()) << name;
    const diff::Finding& f = c.findings.front();
    EXPECT_EQ(f.event.kind, "disagreement") << name;
    EXPECT_EQ(f.event.op.rfind("add_center_vertex ", 0), 0u) << name << ": " << f.event.op;
    EXPECT_LE(f.statements, f.original_statements) << name;
    Script start;
    std::vector<Dart> holes;
    std::vector<CompositeOp> steps;
    diff::split_native_program(parse_ops(f.ops, "finding.ops"), "finding.ops", start, holes, steps);
    const diff::NativeRun again = diff::replay_native_isolated(wrong, start, holes, steps, o);
    ASSERT_NE(again.fatal(), nullptr) << name << "\n" << f.ops;
    EXPECT_EQ(again.fatal()->signature(name), f.signature) << name;
    // The same program on the real library agrees at every step.
    const diff::NativeRun right = diff::replay_native_isolated(make, start, holes, steps, o);
    EXPECT_EQ(right.fatal(), nullptr) << name << "\n" << f.ops;
    EXPECT_EQ(right.steps.size(), steps.size()) << name << " " << right.stopped;
    // every finding was shrunk (its start mesh too) to a start inside the library's domain
    for (const diff::Finding& g : c.findings) {
      diff::NativeProgram p;
      diff::split_native_program(parse_ops(g.ops, "g.ops"), "g.ops", p.start, p.start_holes,
                                 p.steps);
      EXPECT_EQ(g.statements, p.statements()) << name;
      const Started s(p);
      EXPECT_EQ(make()->surface_problem(s.mesh.rotations(), s.holes), "") << name << "\n" << g.ops;
    }
  }
}

// The fuzzer's form (native_fuzzer): one step per seed, the same steps for the same seeds, a
// changed seed changes its step and what follows but not what came before, and a wrong library
// is found.
TEST(NativeLockstep, SeededRunsDrawEachStepFromItsOwnSeed) {
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t i = 0; i < 8; ++i) seeds.push_back(0x9E3779B97F4A7C15ull * (i + 1));
  for (const auto& [name, make] : libraries()) {
    const std::unique_ptr<Adapter> a = make();
    diff::NativeOptions o = quick();
    o.library_verdicts = false;
    const diff::NativeRun r = diff::run_native_seeded(*a, 3, seeds, o);
    EXPECT_EQ(r.fatal(), nullptr) << name;
    EXPECT_GE(r.steps.size(), 3u) << name;  // a step whose draws all fail is skipped
    EXPECT_EQ(diff::run_native_seeded(*a, 3, seeds, o).steps, r.steps) << name;
    std::vector<std::uint64_t> changed = seeds;
    changed.back() ^= 0xFFFFull;
    const diff::NativeRun c = diff::run_native_seeded(*a, 3, changed, o);
    const std::size_t before = std::min(r.steps.size(), c.steps.size()) - 1;
    EXPECT_TRUE(std::equal(r.steps.begin(), r.steps.begin() + before, c.steps.begin())) << name;
    Twisted wrong(make(), Twisted::How::other_face);
    bool found = false;
    for (std::size_t start = 0; start < 4 && !found; ++start)
      found = diff::run_native_seeded(wrong, start, seeds, o).fatal() != nullptr;
    EXPECT_TRUE(found) << name;
  }
}

// An isolated campaign runs its sequences in batches, one worker for many: it counts exactly
// what the same sequences count in-process, and a failing sequence still runs alone (a wrong
// library's finding, shrunk, comes out the same).
TEST(NativeLockstep, BatchedWorkersCountWhatEachSequenceCounts) {
  const AdapterFactory make = factory("cgal-lcc", true);
  diff::NativeOptions o = quick();
  const diff::NativeCampaign in_process = diff::run_native_campaign(make, o, 300, 0);
  o.isolate = true;
  const diff::NativeCampaign batched = diff::run_native_campaign(make, o, 300, 0);
  EXPECT_EQ(batched.sequences, 300u);
  ASSERT_EQ(batched.stats.size(), in_process.stats.size());
  for (const auto& [op, s] : in_process.stats) {
    EXPECT_EQ(batched.stats.at(op).applied, s.applied) << op;
    EXPECT_EQ(batched.stats.at(op).outside_library, s.outside_library) << op;
    EXPECT_EQ(batched.stats.at(op).calls, s.calls) << op;
  }
  const AdapterFactory wrong = [make] {
    return std::make_unique<Twisted>(make(), Twisted::How::other_face);
  };
  const diff::NativeCampaign a = diff::run_native_campaign(wrong, o, 20, 0);
  o.isolate = false;
  const diff::NativeCampaign b = diff::run_native_campaign(wrong, o, 20, 0);
  ASSERT_FALSE(a.findings.empty());
  ASSERT_EQ(a.findings.size(), b.findings.size());
  for (std::size_t i = 0; i < a.findings.size(); ++i) {
    EXPECT_EQ(a.findings[i].signature, b.findings[i].signature);
    EXPECT_EQ(a.findings[i].sequence, b.findings[i].sequence);
  }
  EXPECT_EQ(a.sequences, 20u);
}

/// A library that checks its documented preconditions itself: outside them it throws, and
/// either leaves its mesh as it was (a clean refusal) or changes it first (a dirty one).
class Guarded final : public Forwarding {
 public:
  enum class How { clean, dirty };
  Guarded(std::unique_ptr<Adapter> inner, How how) : Forwarding(std::move(inner)), how_(how) {}
  diff::Applied apply_native(const CompositeOp& op, const diff::Surface& before,
                             const diff::Surface& after) override {
    const std::string why = in_->native_precondition(before, op, after);
    if (!why.empty()) {
      if (how_ == How::dirty) in_->create_vertex(VertexId{before.rs.vertex_id_bound()});
      throw std::invalid_argument("precondition violated: " + why);
    }
    return in_->apply_native(op, before, after);
  }

 private:
  How how_;
};

diff::NativeOptions robust() {
  diff::NativeOptions o = quick();
  o.robustness = true;
  o.timeout_seconds = 2;
  return o;
}

std::uint64_t total(const diff::NativeCampaign& c,
                    std::uint64_t diff::NativeOperatorStats::*field) {
  std::uint64_t n = 0;
  for (const auto& [op, s] : c.stats) n += s.*field;
  return n;
}

// Robustness mode gives the library instances outside its documented domain. One that
// refuses them cleanly (throws, its mesh as it was) has no finding, and the sequences go on
// inside the domain; one that changes its mesh before it throws has an outside_domain finding.
TEST(NativeRobustness, ACleanRefusalIsNoFindingADirtyOneIs) {
  const AdapterFactory cgal = [] { return cgal::make_adapter(true); };
  const AdapterFactory clean = [&] {
    return std::make_unique<Guarded>(cgal(), Guarded::How::clean);
  };
  const diff::NativeCampaign c = diff::run_native_campaign(clean, robust(), 40, 0);
  for (const diff::Finding& f : c.findings) ADD_FAILURE() << f.id << " " << f.event.actual;
  EXPECT_GT(total(c, &diff::NativeOperatorStats::outside_applied), 100u);
  EXPECT_EQ(total(c, &diff::NativeOperatorStats::outside_refused),
            total(c, &diff::NativeOperatorStats::outside_applied));
  EXPECT_GT(total(c, &diff::NativeOperatorStats::applied), 20u);  // the fall-back steps inside

  const AdapterFactory dirty = [&] {
    return std::make_unique<Guarded>(cgal(), Guarded::How::dirty);
  };
  const diff::NativeCampaign d = diff::run_native_campaign(dirty, robust(), 5, 0);
  ASSERT_FALSE(d.findings.empty());
  for (const diff::Finding& f : d.findings) {
    EXPECT_EQ(f.event.kind, "outside_domain_corruption") << f.id;
    EXPECT_EQ(f.event.check, "exception_safety") << f.id;
    EXPECT_EQ(f.classification, "outside_domain") << f.id;
    EXPECT_NE(f.event.expected.find("outside the library's documented domain"), std::string::npos);
  }
  // Without robustness mode nothing outside the domain is given to the library.
  const diff::NativeCampaign inside = diff::run_native_campaign(dirty, quick(), 20, 0);
  EXPECT_TRUE(inside.findings.empty());
  EXPECT_EQ(total(inside, &diff::NativeOperatorStats::outside_applied), 0u);
  EXPECT_GT(total(inside, &diff::NativeOperatorStats::outside_library), 0u);
}

// On the real libraries (Debian's OpenMesh keeps its asserts, CGAL's preconditions are off in a
// release build) robustness mode finds crashes, aborts and broken structures outside the
// documented domains; each is an outside_domain finding, never a bug, with a reproducer that
// replays it in robustness mode and is refused as outside the domain without it.
TEST(NativeRobustness, CrashesOutsideTheDomainAreAFindingOfTheirOwnKind) {
  diff::NativeOptions o = robust();
  o.isolate = true;
  const AdapterFactory om = [] { return openmesh::make_adapter(true); };
  const diff::NativeCampaign c = diff::run_native_campaign(om, o, 40, 0);
  ASSERT_FALSE(c.findings.empty());
  bool crash = false;
  for (const diff::Finding& f : c.findings) {
    EXPECT_TRUE(diff::outside_domain_kind(f.event.kind)) << f.id << " " << f.event.kind;
    EXPECT_EQ(f.classification, "outside_domain") << f.id;
    EXPECT_NE(f.replay.find("--robustness"), std::string::npos) << f.replay;
    crash |= f.event.kind == "precondition_crash";
  }
  EXPECT_TRUE(crash);
  const diff::Finding& f = c.findings.front();
  Script start;
  std::vector<Dart> holes;
  std::vector<CompositeOp> steps;
  diff::split_native_program(parse_ops(f.ops, "finding.ops"), "finding.ops", start, holes, steps);
  const diff::NativeRun again = diff::replay_native_isolated(om, start, holes, steps, o);
  ASSERT_NE(again.fatal(), nullptr) << f.ops;
  EXPECT_EQ(again.fatal()->signature("openmesh"), f.signature);
  const diff::NativeRun inside = diff::replay_native_isolated(om, start, holes, steps, quick());
  EXPECT_EQ(inside.fatal(), nullptr) << f.ops;
  EXPECT_NE(inside.stopped, "") << f.ops;
}

// Every bug of the committed native report (reports/native/) still reproduces from its
// reproducer with its signature, and the adapter's workarounds keep the same program clean: the
// standalone programs show the bugs with the library alone, this shows that the reproducers and
// the workarounds stay true to them.
TEST(NativeLockstep, CommittedBugReproducersReplayAndTheWorkaroundsAvoidThem) {
  const std::string folder = std::string(TOPOFUZZ_SOURCE_DIR) + "/reports/native/";
  std::ifstream index(folder + "native.md");
  ASSERT_TRUE(index) << folder;
  // the findings table of native.md: "### `id` (bug)"
  std::vector<std::string> bugs;
  for (std::string line; std::getline(index, line);)
    if (line.rfind("### `", 0) == 0 && line.find("` (bug)") != std::string::npos)
      bugs.push_back(line.substr(5, line.find('`', 5) - 5));
  ASSERT_GE(bugs.size(), 7u);
  const std::set<std::string> known = diff::read_baseline(folder + "index.json");
  for (const std::string& id : bugs) {
    const std::string library = id.substr(0, id.find("-native-"));
    Script start;
    std::vector<Dart> holes;
    std::vector<CompositeOp> steps;
    const std::string file = folder + id + ".ops";
    diff::split_native_program(read_ops_file(file), file, start, holes, steps);
    diff::NativeOptions o = quick();
    o.isolate = true;
    const diff::NativeRun bare =
        diff::replay_native_isolated(factory(library, false), start, holes, steps, o);
    ASSERT_NE(bare.fatal(), nullptr) << id;
    // under a sanitizer a crash is its report and CGAL's assertions are on: another signature
    if (!test_scale::kSanitized) {
      EXPECT_EQ(known.count(bare.fatal()->signature(library)), 1u)
          << id << ": " << bare.fatal()->signature(library);
    }
    const diff::NativeRun avoided =
        diff::replay_native_isolated(factory(library, true), start, holes, steps, o);
    EXPECT_EQ(avoided.fatal(), nullptr) << id << ": " << avoided.fatal()->actual;
  }
}

/// The canonical form (holes included) of the reference after the start and after each step.
std::vector<CanonicalForm> surfaces(const diff::NativeProgram& p) {
  LinearMesh m;
  HoleFlags holes;
  apply_script(m, p.start);
  for (Dart d : p.start_holes) holes.set_face(m.rotations(), d, true);
  std::vector<CanonicalForm> out{canonical_form(m.rotations(), holes)};
  for (const CompositeOp& op : p.steps) {
    apply_composite(m, op, holes);
    out.push_back(canonical_form(m.rotations(), holes));
  }
  return out;
}

diff::NativeProgram committed_program(const std::string& file) {
  diff::NativeProgram p;
  diff::split_native_program(read_ops_file(file), file, p.start, p.start_holes, p.steps);
  return p;
}

/// The native start mesh "open cube (one face removed)", no steps.
diff::NativeProgram open_cube() {
  for (const diff::StartMesh& m : diff::native_start_meshes())
    if (m.name == "open cube (one face removed)")
      return {diff::start_mesh_script(m), diff::start_mesh_holes(m), {}};
  throw std::logic_error("no open cube among the start meshes");
}

std::vector<std::string> committed_reproducers() {
  std::vector<std::string> out;
  const std::string folder = std::string(TOPOFUZZ_SOURCE_DIR) + "/reports/native/";
  for (const std::string sub : {"", "robustness/"})
    for (const auto& entry : std::filesystem::directory_iterator(folder + sub))
      if (entry.path().extension() == ".ops") out.push_back(entry.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

// Rebasing a program onto its own start renumbers it densely and renames the steps' operands:
// every step then meets the same surface; a reduction of the start renames the steps to the
// smaller start, and a step that names a removed element makes the candidate void.
TEST(NativeShrink, RebasingRenamesTheStepsToTheNewStart) {
  const std::vector<std::string> files = committed_reproducers();
  ASSERT_GE(files.size(), 20u);
  for (const std::string& file : files) {
    const diff::NativeProgram p = committed_program(file);
    const std::optional<diff::NativeProgram> same =
        diff::rebase_native_start(p, [](LinearMesh&, HoleFlags&) {});
    ASSERT_TRUE(same) << file;
    EXPECT_EQ(same->statements(), p.statements()) << file;
    EXPECT_EQ(surfaces(*same), surfaces(p)) << file;
  }
  // An open cube whose last edge is deleted: the steps' ids shift down by one edge.
  diff::NativeProgram cube = open_cube();
  cube.steps = {CompositeOp{CompositeKind::split_edge, {Operand::edge(EdgeId{3})}},
                CompositeOp{CompositeKind::split_edge, {Operand::edge(EdgeId{12})}}};
  const EdgeId last{static_cast<Index>(cube.start.size()) - 9};  // 8 vertices, then the edges
  const std::optional<diff::NativeProgram> smaller = diff::rebase_native_start(
      cube, [&](LinearMesh& m, HoleFlags& h) { h.apply(m, Op::delete_edge(last)); });
  ASSERT_TRUE(smaller);
  EXPECT_EQ(smaller->start.size(), cube.start.size() - 1);
  EXPECT_EQ(smaller->steps[0].args[0].value, 3u);   // a start edge below the deleted one
  EXPECT_EQ(smaller->steps[1].args[0].value, 11u);  // the first step's new edge, one down
  std::vector<CanonicalForm> by_hand;
  {
    LinearMesh m;
    HoleFlags holes;
    apply_script(m, cube.start);
    for (Dart d : cube.start_holes) holes.set_face(m.rotations(), d, true);
    holes.apply(m, Op::delete_edge(last));
    for (const CompositeOp& op : cube.steps) {
      apply_composite(m, op, holes);
      by_hand.push_back(canonical_form(m.rotations(), holes));
    }
  }
  std::vector<CanonicalForm> rebased = surfaces(*smaller);
  rebased.erase(rebased.begin());
  EXPECT_EQ(rebased, by_hand);
  // Dropping a step renames what later steps made; naming what the dropped step made voids it.
  auto split = [](Index e) { return CompositeOp{CompositeKind::split_edge, {Operand::edge(EdgeId{e})}}; };
  diff::NativeProgram three = open_cube();  // 12 edges: split_edge makes two, 12 and 13, …
  three.steps = {split(3), split(5), split(14)};
  const std::optional<diff::NativeProgram> dropped = diff::drop_native_step(three, 0);
  ASSERT_TRUE(dropped);
  EXPECT_EQ(dropped->steps, (std::vector<CompositeOp>{split(5), split(12)}));
  EXPECT_EQ(surfaces(*dropped).size(), 3u);  // it runs
  EXPECT_FALSE(diff::drop_native_step(three, 1));  // split(14) names what split(5) made
  // Re-basing onto the state after the first step: the same surfaces from there on.
  const std::optional<diff::NativeProgram> later =
      diff::rebase_native_start(three, [](LinearMesh&, HoleFlags&) {}, 1);
  ASSERT_TRUE(later);
  EXPECT_EQ(later->steps.size(), 2u);
  std::vector<CanonicalForm> all = surfaces(three);
  all.erase(all.begin());
  EXPECT_EQ(surfaces(*later), all);
  // a step on the deleted edge: no candidate
  cube.steps = {CompositeOp{CompositeKind::split_edge, {Operand::edge(last)}}};
  EXPECT_FALSE(diff::rebase_native_start(
      cube, [&](LinearMesh& m, HoleFlags& h) { h.apply(m, Op::delete_edge(last)); }));
}

// Shrinking reduces the start mesh too, and only to surfaces inside the domain the candidate
// is judged in. A finding that needs a quadrilateral (here: a predicate that fails when
// add_center_vertex meets a face of four sides on a polygon mesh) shrinks from the open cube
// and four steps to the smallest polygon mesh with a quadrilateral and that one step.
TEST(NativeShrink, TheStartMeshShrinksToTheSmallestThatStillFails) {
  diff::NativeProgram p = open_cube();
  {
    Started s(p);  // add_center_vertex on four darts of faces, the first one fails
    for (Index d = 0; d < s.mesh.rotations().dart_id_bound() && p.steps.size() < 4; d += 3)
      if (!s.holes.is_hole(Dart{d}))
        p.steps.push_back(CompositeOp{CompositeKind::add_center_vertex, {Operand::dart(Dart{d})}});
  }
  std::size_t calls = 0;
  auto quad_centre = [&](const diff::NativeProgram& c) -> std::optional<diff::Event> {
    ++calls;
    Started s(c);
    if (!diff::polygon_mesh_problem(s.mesh.rotations(), s.holes).empty()) return std::nullopt;
    for (const CompositeOp& op : c.steps) {
      const Dart d = op.args[0].as_dart();
      if (!s.mesh.rotations().has_dart(d) || s.holes.is_hole(d)) return std::nullopt;
      if (op.kind == CompositeKind::add_center_vertex && diff::face_degree(s.mesh.rotations(), d) == 4)
        return diff::Event{};
      try {
        apply_composite(s.mesh, op, s.holes);
      } catch (const TopologyError&) {
        return std::nullopt;
      }
    }
    return std::nullopt;
  };
  ASSERT_TRUE(quad_centre(p)) << "the unshrunk program fails";
  diff::Event event;
  const diff::NativeProgram q = diff::shrink_native_program(p, quad_centre, event);
  EXPECT_TRUE(quad_centre(q));
  ASSERT_EQ(q.steps.size(), 1u);
  // four vertices and four edges: two quadrilaterals on a sphere, or one and its border (plus H)
  Started s(q);
  EXPECT_EQ(s.mesh.rotations().vertex_count(), 4u);
  EXPECT_EQ(s.mesh.rotations().edge_count(), 4u);
  EXPECT_EQ(q.statements(), 9u + q.start_holes.size()) << diff::native_ops(q.start, q.start_holes, q.steps);
  EXPECT_LT(calls, 4000u);
}

// The benchmark's rounds (bench/native_rounds.hpp, Adapter::native_round) give the surface back:
// the reference's programs keep the counts and the valences, and each library's own calls keep
// its counts and its checkers' verdicts, round after round.
TEST(NativeRounds, EveryRoundGivesTheSurfaceBack) {
  auto valences = [](const RotationSystem& rs) {
    std::vector<std::size_t> out;
    for (Index v = 0; v < rs.vertex_id_bound(); ++v)
      if (rs.has_vertex(VertexId{v})) out.push_back(rs.valence(VertexId{v}));
    std::sort(out.begin(), out.end());
    return out;
  };
  std::size_t offered = 0;
  for (const std::string workload : bench::kNativeWorkloads) {
    const bench::NativeWorkload w = bench::native_workload(workload, 8, 6);
    ImplicitMesh m{RotationSystem(w.mesh)};
    for (const Script& round : w.rounds) {
      for (const Op& o : round) apply_op(m, o);
      EXPECT_EQ(m.rotations().vertex_count(), w.mesh.vertex_count()) << workload;
      EXPECT_EQ(m.rotations().edge_count(), w.mesh.edge_count()) << workload;
      EXPECT_EQ(valences(m.rotations()), valences(w.mesh)) << workload;
    }
    for (const auto& [name, make] : libraries()) {
      auto a = make();
      a->load(w.mesh);
      const diff::HalfEdgeView start = a->view();
      const std::function<void()> round = a->native_round(workload, w.a, w.b);
      if (!round) continue;
      ++offered;
      for (int r = 0; r < 6; ++r) {
        round();
        const diff::HalfEdgeView now = a->view();
        EXPECT_EQ(now.vertex_out.size(), start.vertex_out.size()) << name << " " << workload;
        EXPECT_EQ(now.origin.size(), start.origin.size()) << name << " " << workload;
        EXPECT_EQ(now.face_halfedge.size(), start.face_halfedge.size()) << name << " " << workload;
        for (const diff::LibraryVerdict& v : a->verdicts())
          EXPECT_TRUE(v.valid) << name << " " << workload << ": " << v.check << " " << v.message;
      }
    }
  }
  EXPECT_GE(offered, 10u);  // every CGAL adapter all three, OpenMesh's split_collapse and flip_flip
}

// The comparison is up to a renaming of what the operator touched: the same edge made with
// its darts the other way round is not a finding.
TEST(NativeLockstep, ComparesUpToTheRenamingOfWhatTheOperatorTouched) {
  for (const auto& [name, make] : libraries()) {
    const auto natives = make()->native_operators();
    if (std::none_of(natives.begin(), natives.end(), [](const diff::NativeOperator& n) {
          return n.kind == CompositeKind::split_face;
        }))
      continue;  // OpenMesh's TriMesh: no split_face (it would leave a quadrilateral)
    const AdapterFactory swapped = [make = make] {
      return std::make_unique<Twisted>(make(), Twisted::How::swapped_corners);
    };
    const diff::NativeCampaign c = diff::run_native_campaign(swapped, quick(), 60, 0);
    EXPECT_TRUE(c.findings.empty()) << name << ": " << c.findings.front().event.actual;
    EXPECT_GT(c.stats.at("split_face").applied, 20u) << name;
  }
}

TEST(NativeLockstep, TheDomainRuleNamesWhatFallsOutsideIt) {
  auto problem = [](const std::string& mesh) {
    for (const KnownMesh& k : known_meshes())
      if (k.name == mesh) {
        LinearMesh m;
        apply_script(m, k.script);
        return diff::polygon_mesh_problem(m.rotations());
      }
    ADD_FAILURE() << "no known mesh " << mesh;
    return std::string();
  };
  EXPECT_EQ(problem("tetrahedron from point-spheres"), "");
  EXPECT_EQ(problem("self-loop"), "a self-loop (edge 0)");
  EXPECT_EQ(problem("two-sided 2-gon").rfind("parallel edges 0 and 1", 0), 0u);
  EXPECT_EQ(problem("line").rfind("a face of 2 sides", 0), 0u);
  std::size_t open = 0;
  for (const diff::StartMesh& s : diff::native_start_meshes()) {
    LinearMesh m;
    apply_script(m, diff::start_mesh_script(s));
    HoleFlags holes;
    for (Dart d : diff::start_mesh_holes(s)) holes.set_face(m.rotations(), d, true);
    EXPECT_EQ(holes.count(m.rotations()), s.holes.size()) << s.name;
    EXPECT_EQ(diff::polygon_mesh_problem(m.rotations(), holes), "") << s.name;
    open += !s.holes.empty();
  }
  EXPECT_GE(open, 4u);
  // with holes: a dangling edge, a pinched vertex
  auto dart_from_to = [](const RotationSystem& rs, Index a, Index b) {
    for (Index d = 0; d < rs.dart_id_bound(); ++d)
      if (rs.has_dart(Dart{d}) && rs.origin(Dart{d}).value == a && rs.target(Dart{d}).value == b)
        return Dart{d};
    ADD_FAILURE() << "no dart v" << a << " -> v" << b;
    return Dart{0};
  };
  auto start = [](const std::string& name) {
    for (const diff::StartMesh& s : diff::native_start_meshes())
      if (s.name == name) return s;
    ADD_FAILURE() << "no start mesh " << name;
    return diff::StartMesh{};
  };
  {
    const diff::StartMesh disk = start("two triangles (a disk)");
    LinearMesh m;
    apply_script(m, diff::start_mesh_script(disk));
    HoleFlags holes;
    for (Dart d : diff::start_mesh_holes(disk)) holes.set_face(m.rotations(), d, true);
    holes.set_face(m.rotations(), dart_from_to(m.rotations(), 0, 1), true);  // face (v0 v1 v2)
    EXPECT_NE(diff::polygon_mesh_problem(m.rotations(), holes).find("with a border on both sides"),
              std::string::npos);
    // a 2-map has no dart on such an edge (v1 lies on holes only), and v0 is on the border twice
    EXPECT_EQ(cgal_lcc::combinatorial_map_problem(m.rotations(), holes),
              "v0 on a border 2 times (its darts would be 2 vertices)");
  }
  {
    const diff::StartMesh torus = start("3x3 quadrilateral torus");
    LinearMesh m;
    apply_script(m, diff::start_mesh_script(torus));
    HoleFlags holes;  // the quadrilaterals (v0 v3 v4 v1) and (v4 v7 v8 v5) meet at v4 only
    holes.set_face(m.rotations(), dart_from_to(m.rotations(), 0, 3), true);
    EXPECT_EQ(diff::polygon_mesh_problem(m.rotations(), holes), "");
    holes.set_face(m.rotations(), dart_from_to(m.rotations(), 4, 7), true);
    EXPECT_EQ(diff::polygon_mesh_problem(m.rotations(), holes),
              "v4 on two border loops (a pinched, non-manifold vertex)");
    // its darts would fall into two orbits, two vertices of the map
    EXPECT_EQ(cgal_lcc::combinatorial_map_problem(m.rotations(), holes),
              "v4 on a border 2 times (its darts would be 2 vertices)");
  }
  // The combinatorial map's domain is wider than the polygon meshes': self-loops, 1-gons,
  // 2-gons and parallel edges are 2-maps; an isolated vertex (no dart) is not.
  auto map_problem = [](const std::string& mesh) {
    for (const KnownMesh& k : known_meshes())
      if (k.name == mesh) {
        LinearMesh m;
        apply_script(m, k.script);
        return cgal_lcc::combinatorial_map_problem(m.rotations(), HoleFlags{});
      }
    ADD_FAILURE() << "no known mesh " << mesh;
    return std::string();
  };
  EXPECT_EQ(map_problem("self-loop"), "");
  EXPECT_EQ(map_problem("two-sided 2-gon"), "");
  EXPECT_EQ(map_problem("line"), "");
  EXPECT_EQ(map_problem("tetrahedron from point-spheres"), "");
  EXPECT_EQ(map_problem("point-sphere"), "v0 isolated (a vertex with no dart)");
}

// Holes are compared: a library that holds a hole as a face, or a face as a border loop, is
// a mismatch naming the dart; with the border half-edges where the holes are it agrees.
TEST(NativeLockstep, BorderHalfEdgesAreExactlyTheHoles) {
  for (const diff::StartMesh& s : diff::native_start_meshes()) {
    if (s.holes.empty()) continue;
    LinearMesh m;
    apply_script(m, diff::start_mesh_script(s));
    HoleFlags holes;
    for (Dart d : diff::start_mesh_holes(s)) holes.set_face(m.rotations(), d, true);
    const RotationSystem& rs = m.rotations();
    EXPECT_EQ(diff::compare(rs, diff::reference_view(rs, holes), holes), std::nullopt) << s.name;
    const auto as_faces = diff::compare(rs, diff::reference_view(rs), holes);
    ASSERT_TRUE(as_faces.has_value()) << s.name;
    EXPECT_EQ(as_faces->rule, "border") << s.name;
    EXPECT_NE(as_faces->expected.find("a hole"), std::string::npos) << as_faces->expected;
    const auto closed = diff::compare(rs, diff::reference_view(rs, holes));
    ASSERT_TRUE(closed.has_value()) << s.name;
    EXPECT_EQ(closed->rule, "closed") << s.name;
    // and each library holds exactly these border loops after loading
    for (const auto& [name, make] : libraries()) {
      std::unique_ptr<diff::Adapter> a = make();
      a->load_with_holes(rs, holes);
      EXPECT_EQ(diff::compare(rs, a->view(), holes), std::nullopt) << name << " " << s.name;
      for (const diff::LibraryVerdict& v : a->verdicts())
        EXPECT_TRUE(v.valid) << name << " " << s.name << ": " << v.check << ": " << v.message;
    }
  }
}

TEST(NativeLockstep, ProgramsReadBackAndRejectOperatorsAfterTheSteps) {
  const diff::StartMesh& cube = diff::native_start_meshes()[1];
  const Script start = script_from_rotations(rotations_from_polygons(cube.vertices, cube.faces));
  const std::vector<CompositeOp> steps = {
      CompositeOp{CompositeKind::split_edge, {Operand::edge(EdgeId{3}), {}}},
      CompositeOp{CompositeKind::add_center_vertex, {Operand::dart(Dart{5}), {}}}};
  const std::string text = diff::native_ops(start, {}, steps);
  Script start2;
  std::vector<Dart> holes2;
  std::vector<CompositeOp> steps2;
  diff::split_native_program(parse_ops(text, "p.ops"), "p.ops", start2, holes2, steps2);
  EXPECT_EQ(start2, start);
  EXPECT_EQ(steps2, steps);
  try {
    diff::split_native_program(parse_ops(text + "V\n", "p.ops"), "p.ops", start2, holes2, steps2);
    FAIL() << "a minimal operator after the steps was accepted";
  } catch (const FormatError& e) {
    EXPECT_EQ(e.file(), "p.ops");
    EXPECT_EQ(e.line(), static_cast<int>(1 + start.size() + 2 + 1));  // header, start, steps, V
    EXPECT_NE(std::string(e.what()).find("come before its first composite"), std::string::npos);
  }
}

}  // namespace
}  // namespace topofuzz
