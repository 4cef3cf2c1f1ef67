// Differential testing: the comparison, the conversions both ways, the CGAL and OpenMesh
// adapters in lockstep, crash isolation, shrinking, and the validators on corrupted
// structures.
#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "cgal_adapter.hpp"
#include "openmesh_adapter.hpp"
#include "topofuzz/diff/campaign.hpp"
#include "topofuzz/diff/compare.hpp"
#include "topofuzz/diff/exhaust.hpp"
#include "topofuzz/formats/manifold.hpp"
#include "topofuzz/formats/ops.hpp"
#include "topofuzz/formats/soup.hpp"
#include "topofuzz/oracles/known_meshes.hpp"

namespace topofuzz::diff {
namespace {

// ---- an adapter over the reference kernel itself, with faults to inject -------------------

enum class Fault { none, abort_on_third_insert, hang_on_delete, swap_same_gap, wrong_vertex_map };

/// The reference kernel behind the adapter API: ids map to themselves. With a fault it
/// plays a broken library, so the engine's detection, isolation and shrinking can be tested.
class KernelAdapter final : public Adapter {
 public:
  explicit KernelAdapter(Fault f) : fault_(f) {}
  std::string name() const override { return "kernel"; }
  std::string version() const override { return "topofuzz reference kernel"; }
  Capabilities capabilities() const override { return caps_; }
  void clear() override { m_ = ImplicitMesh{}; }
  void load(const RotationSystem& rs) override { m_ = ImplicitMesh{RotationSystem(rs)}; }
  Applied create_vertex(VertexId) override {
    m_.create_vertex();
    return Applied::by("kernel");
  }
  Applied delete_vertex(VertexId v) override {
    m_.delete_vertex(v);
    return Applied::by("kernel");
  }
  Applied insert_edge(EdgeId, Corner c1, Corner c2) override {
    if (fault_ == Fault::abort_on_third_insert && ++inserts_ == 3) std::abort();
    if (fault_ == Fault::swap_same_gap && c1 == c2 && !c1.is_vertex()) {
      // a plausible bug: on the same gap, k- goes first
      m_.insert_edge(c1, c2);
      return Applied::by("kernel (swapped)");
    }
    m_.insert_edge(c1, c2);
    return Applied::by("kernel");
  }
  Applied delete_edge(EdgeId e) override {
    if (fault_ == Fault::hang_on_delete)
      for (;;) pause();  // until the worker's alarm
    m_.delete_edge(e);
    return Applied::by("kernel");
  }
  HalfEdgeView view() const override {
    HalfEdgeView v = reference_view(m_.rotations());
    if (fault_ == Fault::swap_same_gap)  // report the rotation as the broken library would hold it
      for (std::size_t h = 0; h + 1 < v.twin.size(); h += 2)
        if (v.origin[h] == v.origin[h + 1] && v.next[h + 1] == static_cast<int>(h + 1) && h >= 2) {
          std::swap(v.next[h], v.next[h + 1]);
          break;
        }
    if (fault_ == Fault::wrong_vertex_map && v.vertex_index.size() >= 2)
      std::swap(v.vertex_index[0], v.vertex_index[1]);
    return v;
  }
  Capabilities caps_;

 private:
  Fault fault_;
  int inserts_ = 0;
  ImplicitMesh m_;
};

AdapterFactory kernel(Fault f) {
  return [f] { return std::unique_ptr<Adapter>(new KernelAdapter(f)); };
}
AdapterFactory cgal_factory(bool workarounds) {
  return [workarounds] { return cgal::make_adapter(workarounds); };
}
AdapterFactory openmesh_factory(bool workarounds) {
  return [workarounds] { return openmesh::make_adapter(workarounds); };
}

RotationSystem built(const Script& s) {
  ImplicitMesh m;
  apply_script(m, s);
  return m.rotations();
}

std::vector<std::pair<std::string, RotationSystem>> known() {
  std::vector<std::pair<std::string, RotationSystem>> out;
  for (const KnownMesh& k : known_meshes()) out.emplace_back(k.name, built(k.script));
  return out;
}

/// The CGAL meshes of Debian's libcgal-demo that topofuzz reads as valid manifolds.
std::vector<std::pair<std::string, RotationSystem>> real_meshes(
    std::vector<std::string>* paths = nullptr) {
  std::vector<std::pair<std::string, RotationSystem>> out;
  const char* dir = std::getenv("TOPOFUZZ_CGAL_MESHES");
  if (!dir) return out;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".off") continue;
    auto m = analyse_soup(read_soup_file(entry.path().string()));
    if (!m.valid) continue;
    out.emplace_back(entry.path().filename().string(), bulk_build(std::move(m)));
    if (paths) paths->push_back(entry.path().string());
  }
  return out;
}

// ---- comparison and conversions -----------------------------------------------------------

TEST(DiffCompare, ReferenceViewAgreesWithItsMesh) {
  for (const auto& [name, rs] : known()) {
    const auto mm = compare(rs, reference_view(rs));
    EXPECT_FALSE(mm) << name << ": " << (mm ? mm->check + " " + mm->actual : "");
  }
}

TEST(DiffCompare, EachKindOfDifferenceIsNamed) {
  for (const auto& [name, rs] : known()) {
    if (rs.edge_count() < 3) continue;
    HalfEdgeView v = reference_view(rs);
    // a vertex map that is off
    if (rs.vertex_count() >= 2) {
      HalfEdgeView wrong_map = v;
      std::swap(wrong_map.vertex_index[0], wrong_map.vertex_index[1]);
      const auto mm = compare(rs, wrong_map);
      ASSERT_TRUE(mm) << name;
      EXPECT_EQ(mm->check, "mapping") << name;
    }
    // a library that reports a count it does not hold
    HalfEdgeView wrong_count = v;
    wrong_count.reported_faces += 1;
    ASSERT_TRUE(compare(rs, wrong_count)) << name;
    EXPECT_EQ(compare(rs, wrong_count)->check, "reported_counts") << name;
    // a corrupted structure
    if (const auto broken = corrupt(v, Corruption::broken_next, 1)) {
      ASSERT_TRUE(compare(rs, *broken)) << name;
      EXPECT_EQ(compare(rs, *broken)->check, "structure") << name;
    }
  }
}

TEST(DiffCompare, RotationDifferenceNamesTheVertex) {
  // Two structures of the same counts and faces can still differ in one rotation: a library
  // that plays the reference's darts on other half-edges.
  RotationSystem rs;
  for (const auto& [name, m] : known())
    if (name == "tetrahedron from point-spheres") rs = m;
  ASSERT_EQ(rs.edge_count(), 6u);
  HalfEdgeView v = reference_view(rs);
  // swap the half-edges of two darts with the same origin and the same face size pattern:
  // renaming must be caught as a mapping or rotation difference, never pass
  std::swap(v.dart_halfedge[0], v.dart_halfedge[2]);
  const auto mm = compare(rs, v);
  ASSERT_TRUE(mm);
  EXPECT_TRUE(mm->check == "mapping" || mm->check == "rotation") << mm->check;
}

TEST(DiffConvert, NeutralFormRoundTripIsTheIdentity) {
  for (const auto& [name, rs] : known())
    EXPECT_EQ(rotation_from_view(reference_view(rs)), rs) << name;
}

void round_trip_through(const AdapterFactory& make,
                        const std::vector<std::pair<std::string, RotationSystem>>& meshes) {
  auto a = make();
  for (const auto& [name, rs] : meshes) {
    a->load(rs);
    const HalfEdgeView v = a->view();
    const auto mm = compare(rs, v);
    EXPECT_FALSE(mm) << a->name() << " " << name << ": "
                     << (mm ? mm->check + ": " + mm->actual : "");
    EXPECT_EQ(rotation_from_view(v), rs) << a->name() << " " << name;
  }
}

TEST(DiffConvert, KnownMeshesRoundTripThroughCgal) {
  round_trip_through(cgal_factory(false), known());
}
TEST(DiffConvert, KnownMeshesRoundTripThroughOpenMesh) {
  round_trip_through(openmesh_factory(false), known());
}

TEST(DiffConvert, RealMeshesRoundTripThroughBothLibraries) {
  if (!std::getenv("TOPOFUZZ_CGAL_MESHES"))
    GTEST_SKIP() << "TOPOFUZZ_CGAL_MESHES is not set (ctest sets it to the unpacked data/meshes of "
                    "libcgal-demo; make test fails on any skip)";
  const auto meshes = real_meshes();
  EXPECT_GE(meshes.size(), 100u);
  round_trip_through(cgal_factory(false), meshes);
  round_trip_through(openmesh_factory(false), meshes);
}

/// Per vertex, the cyclic sequence of neighbours in rotation order, canonically rotated.
std::vector<std::vector<Index>> neighbour_cycles(const RotationSystem& rs) {
  std::vector<std::vector<Index>> out;
  for (Index v = 0; v < rs.vertex_id_bound(); ++v) {
    std::vector<Index> s;
    rs.for_each_dart_at(VertexId{v}, [&](Dart d) { s.push_back(rs.target(d).value); });
    if (!s.empty()) std::rotate(s.begin(), std::min_element(s.begin(), s.end()), s.end());
    out.push_back(std::move(s));
  }
  return out;
}

/// True when an OFF file has '#' comments or values after a face's indices (colours): the
/// two things OpenMesh 9.0's OFF reader misreads (it drops faces or fails).
bool has_comments_or_face_colours(const std::string& path) {
  const std::string text = read_file_bytes(path);
  if (text.find('#') != std::string::npos) return true;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);  // OFF
  std::size_t nv = 0, nf = 0, ne = 0;
  in >> nv >> nf >> ne;
  std::getline(in, line);
  for (std::size_t i = 0; i < nv && std::getline(in, line);)
    i += line.find_first_not_of(" \t\r") != std::string::npos;
  while (std::getline(in, line)) {
    std::istringstream face(line);
    std::size_t n = 0;
    if (!(face >> n)) continue;
    std::string rest;
    for (std::size_t k = 0; k < n; ++k) face >> rest;
    if (face >> rest) return true;
  }
  return false;
}

TEST(DiffConvert, LibrariesReadRealMeshesAsTopofuzzDoes) {
  // CGAL's and OpenMesh's own readers against topofuzz's: the same rotation at every vertex
  // (border loops of the libraries are topofuzz's hole faces). CGAL agrees on every file;
  // OpenMesh's OFF reader misreads files with comments or face colours, and only those.
  if (!std::getenv("TOPOFUZZ_CGAL_MESHES"))
    GTEST_SKIP() << "TOPOFUZZ_CGAL_MESHES is not set (ctest sets it to the unpacked data/meshes of "
                    "libcgal-demo; make test fails on any skip)";
  std::vector<std::string> paths;
  const auto meshes = real_meshes(&paths);
  std::size_t compared = 0, openmesh_misread = 0;
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    const auto& [name, rs] = meshes[i];
    if (rs.isolated_vertex_count() > 0) continue;  // the libraries drop unreferenced vertices
    const RotationSystem from_cgal = rotation_from_view(cgal::read_view(paths[i]));
    EXPECT_EQ(neighbour_cycles(from_cgal), neighbour_cycles(rs)) << "CGAL " << name;
    EXPECT_EQ(count_faces(from_cgal), count_faces(rs)) << "CGAL " << name;
    bool same = false;
    try {
      same = neighbour_cycles(rotation_from_view(openmesh::read_view(paths[i]))) ==
             neighbour_cycles(rs);
    } catch (const std::runtime_error&) {
    }
    if (!same) {
      ++openmesh_misread;
      EXPECT_TRUE(has_comments_or_face_colours(paths[i])) << "OpenMesh misreads " << name;
    }
    ++compared;
  }
  EXPECT_GE(compared, 100u);
  EXPECT_LT(openmesh_misread, compared / 2);
  std::cout << "OpenMesh's reader misread " << openmesh_misread << " of " << compared << " files\n";
}

// ---- lockstep on the whole supported domain ------------------------------------------------

void lockstep_clean(const AdapterFactory& make, unsigned sequences, std::size_t min_routes = 5) {
  DiffOptions o;
  o.library_verdicts = false;  // the libraries' checkers have their own findings
  auto a = make();
  std::uint64_t operators = 0;
  std::map<std::string, std::uint64_t> routes;
  for (unsigned s = 0; s < sequences; ++s) {
    const Script script =
        decode_for(a->capabilities(), gen::random_choices(gen::sequence_seed(7, s), 80, false), o);
    const LockstepResult r = run_lockstep_isolated(make, script, o);
    for (const Event& e : r.events)
      ADD_FAILURE() << a->name() << " sequence " << s << ": " << e.kind << " " << e.check << " at "
                    << e.op << ": " << e.actual;
    operators += r.stats.operators;
    for (const auto& [k, n] : r.stats.routes) routes[k] += n;
  }
  EXPECT_GE(operators, sequences * 60u);
  // both the library's own operators and the low-level paths were exercised
  EXPECT_GE(routes.size(), min_routes) << a->name();
}

TEST(DiffLockstep, CgalAgreesOnTheWholeDomainWithWorkarounds) {
  lockstep_clean(cgal_factory(true), 300);
}
TEST(DiffLockstep, OpenMeshAgreesOnTheWholeDomainWithWorkarounds) {
  lockstep_clean(openmesh_factory(true), 300);
}
TEST(DiffLockstep, KernelAdapterAgreesWithItself) { lockstep_clean(kernel(Fault::none), 100, 1); }

TEST(DiffLockstep, CommittedBugReproducersStillReproduce) {
  // The findings classified as library bugs: their reproducers give the documented event
  // without workarounds and nothing with them.
  const std::string dir = std::string(TOPOFUZZ_SOURCE_DIR) + "/reports/findings/";
  struct Case {
    const char* file;
    AdapterFactory plain, worked_around;
    const char* kind;
  };
  const Case cases[] = {
      {"cgal/cgal-disagreement-997f3b7d.ops", cgal_factory(false), cgal_factory(true),
       "disagreement"},
      {"openmesh/openmesh-disagreement-903d46cc.ops", openmesh_factory(false),
       openmesh_factory(true), "disagreement"},
  };
  DiffOptions o;
  o.library_verdicts = false;
  for (const Case& c : cases) {
    const Script script = read_ops_file(dir + c.file).script();
    const auto bad = replay(c.plain, script, o);
    ASSERT_FALSE(bad.events.empty()) << c.file;
    EXPECT_EQ(bad.events.back().kind, c.kind) << c.file;
    EXPECT_EQ(bad.events.back().statement, script.size() - 1)
        << c.file << ": the last operator shows it";
    EXPECT_TRUE(replay(c.worked_around, script, o).events.empty()) << c.file;
  }
}

// ---- isolation, detection and shrinking (fault injection) ----------------------------------

TEST(DiffIsolation, AnAbortBecomesACrashEventAtItsOperator) {
  DiffOptions o;
  const Script s =
      read_ops_file(std::string(TOPOFUZZ_SOURCE_DIR) + "/corpus/seeds/ops/tetrahedron.ops")
          .script();
  const auto r = run_lockstep_isolated(kernel(Fault::abort_on_third_insert), s, o);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].kind, "crash");
  EXPECT_EQ(r.events[0].check, strsignal(SIGABRT));
  int inserts = 0;
  std::size_t third = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s[i].kind == OpKind::insert_edge && ++inserts == 3) third = i;
  EXPECT_EQ(r.events[0].statement, third);
}

TEST(DiffIsolation, AnEndlessLoopBecomesAHangEvent) {
  DiffOptions o;
  o.timeout_seconds = 1;
  const Script s =
      read_ops_file(std::string(TOPOFUZZ_SOURCE_DIR) + "/corpus/seeds/ops/tetrahedron.ops")
          .script();
  Script with_delete = s;
  with_delete.push_back(Op::delete_edge(EdgeId{0}));
  const auto r = run_lockstep_isolated(kernel(Fault::hang_on_delete), with_delete, o);
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].kind, "hang");
  EXPECT_EQ(r.events[0].statement, with_delete.size() - 1);
}

TEST(DiffCampaign, AnInjectedBugIsFoundAndShrunk) {
  DiffOptions o;
  o.max_operators = 20000;
  o.stop_at_first_finding = true;
  const auto r = run_diff_campaign({kernel(Fault::swap_same_gap)}, o);
  ASSERT_FALSE(r.findings.empty());
  const Finding& f = r.findings.front();
  EXPECT_EQ(f.event.kind, "disagreement");
  EXPECT_LE(f.statements, 6u) << f.ops;
  EXPECT_LT(f.statements, f.original_statements + 1);
  // the reproducer is a valid .ops file that replays to the same event
  const Script body = parse_ops(f.ops, "reproducer").script();
  const auto again = replay(kernel(Fault::swap_same_gap), body, o);
  ASSERT_FALSE(again.events.empty());
  EXPECT_EQ(again.events.back().signature("kernel"), f.signature);
}

TEST(DiffCampaign, ParallelSharesFindTheSameBug) {
  // Two processes split the sequences and the operator budget: a correct library is clean
  // (the operators add up), and the planted bug of the earliest failing sequence is found with
  // the reproducer a single process gives.
  DiffOptions o;
  o.max_operators = 6000;
  o.jobs = 2;
  const auto clean = run_diff_campaign({kernel(Fault::none)}, o);
  EXPECT_TRUE(clean.findings.empty());
  EXPECT_GE(clean.adapters.at(0).operators, o.max_operators);
  o.max_operators = 20000;
  o.stop_at_first_finding = true;
  const auto parallel = run_diff_campaign({kernel(Fault::swap_same_gap)}, o);
  o.jobs = 1;
  const auto single = run_diff_campaign({kernel(Fault::swap_same_gap)}, o);
  ASSERT_FALSE(single.findings.empty());
  ASSERT_FALSE(parallel.findings.empty());
  EXPECT_EQ(parallel.findings.front().signature, single.findings.front().signature);
  EXPECT_EQ(parallel.findings.front().sequence, single.findings.front().sequence);
  EXPECT_EQ(parallel.findings.front().ops, single.findings.front().ops);
}

TEST(DiffCampaign, UndeclaredFeaturesAreNeverGenerated) {
  DiffOptions o;
  Capabilities no_loops, no_merges;
  no_loops.self_loops = no_loops.multi_edges = false;
  no_merges.merge_faces = no_merges.one_gons = false;
  for (const auto& [caps, off] :
       {std::pair{no_loops, std::vector<std::string>{"self_loops", "multi_edges"}},
        std::pair{no_merges, std::vector<std::string>{"merge_faces", "one_gons"}}}) {
    LockstepStats stats;
    std::size_t ops = 0;
    for (unsigned s = 0; s < 200; ++s) {
      const Script script =
          decode_for(caps, gen::random_choices(gen::sequence_seed(3, s), 60, false), o, &stats);
      LinearMesh m;
      for (const Op& op : script) {
        EXPECT_EQ(unsupported_feature(caps, classify(m, op)), "") << to_string(op);
        apply_op(m, op);
        ++ops;
      }
    }
    EXPECT_GT(ops, 1000u);
    for (const std::string& feature : off) EXPECT_GT(stats.unsupported[feature], 0u) << feature;
  }
}

TEST(DiffCampaign, AWrongVertexMapIsADisagreement) {
  DiffOptions o;
  o.max_operators = 2000;
  o.stop_at_first_finding = true;
  const auto r = run_diff_campaign({kernel(Fault::wrong_vertex_map)}, o);
  ASSERT_FALSE(r.findings.empty());
  EXPECT_EQ(r.findings.front().event.check, "mapping");
}

// ---- validators on corrupted structures ----------------------------------------------------

TEST(DiffValidators, TopofuzzRejectsEveryCorruption) {
  std::size_t tried = 0;
  for (const auto& [name, rs] : corruption_meshes())
    for (Corruption c : kCorruptions)
      for (std::uint64_t seed = 0; seed < 8; ++seed) {
        const auto bad = corrupt(reference_view(rs), c, seed);
        if (!bad) continue;
        ++tried;
        EXPECT_TRUE(validate_half_edge(to_structure(*bad)))
            << name << " " << to_string(c) << " seed " << seed;
      }
  EXPECT_GE(tried, 300u);
}

TEST(DiffValidators, SurveyRecordsEveryLibraryVerdict) {
  std::vector<Finding> findings;
  const auto rows = judge_corruptions({cgal_factory(false), openmesh_factory(false)},
                                      corruption_meshes(), 2, &findings);
  ASSERT_GE(rows.size(), 50u);
  std::size_t unrepresentable = 0;
  for (const JudgeRow& row : rows) {
    EXPECT_EQ(row.topofuzz.rfind("rejects", 0), 0u) << row.mesh << " " << row.corruption;
    EXPECT_FALSE(row.libraries.empty());
    if (row.corruption == "twin_not_involution")
      for (const auto& [lib, verdict] : row.libraries)
        unrepresentable += verdict.rfind("not representable", 0) == 0;
  }
  EXPECT_GT(unrepresentable, 0u);  // both libraries pair half-edges implicitly
  // CGAL's Surface_mesh::is_valid never looks at faces: a stale face passes it
  bool stale_face_passes_surface_mesh = false;
  for (const Finding& f : findings)
    stale_face_passes_surface_mesh |= f.event.check == "Surface_mesh::is_valid" &&
                                      f.shapes.front().find("stale_face") != std::string::npos;
  EXPECT_TRUE(stale_face_passes_surface_mesh);
}

}  // namespace
}  // namespace topofuzz::diff

namespace topofuzz::diff {

// ---- the exhaustive differential ---------------------------------------------------------------

namespace {

bool has_finding(const diff::ExhaustDiffResult& r, const std::string& library,
                 const std::string& kind, const std::string& needle) {
  for (const diff::Finding& f : r.findings)
    if (f.library == library && f.event.kind == kind &&
        (f.event.route + " " + f.event.actual + " " + f.event.rule).find(needle) !=
            std::string::npos)
      return true;
  return false;
}

}  // namespace

TEST(ExhaustDiff, ThreeEdgesRediscoverTheKnownLibraryBugs) {
  // Every instance on every map with at most 3 edges, in forked workers: the three library
  // defects found by random campaigns come back, each with a reproducer of at most 12 statements.
  const exhaust::Enumeration e = exhaust::enumerate_maps(3);
  const auto cases = exhaust::valid_cases(e, exhaust::CheckOptions{});
  diff::DiffOptions o;
  const diff::ExhaustDiffResult r =
      diff::run_exhaustive_diff({cgal_factory(false), openmesh_factory(false)}, cases, o);
  ASSERT_EQ(r.adapters.size(), 2u);
  EXPECT_EQ(r.adapters[0].sequences, cases.size());  // both declare every feature
  EXPECT_TRUE(has_finding(r, "cgal", "disagreement", "CGAL::Euler::join_face"));
  EXPECT_TRUE(has_finding(r, "openmesh", "disagreement", "PolyConnectivity::remove_edge"));
  EXPECT_TRUE(has_finding(r, "openmesh", "validator_rejects_valid", "do not form a cycle"));
  for (const diff::Finding& f : r.findings) {
    EXPECT_LE(f.statements, 12u) << f.id;
    EXPECT_NE(f.classification, "unclassified") << f.id << ": " << f.signature;
  }
  // Two forked shares find the same findings, from the same instances (on the maps up to 2
  // edges, to keep the sanitizer build quick).
  const auto small = exhaust::valid_cases(exhaust::enumerate_maps(2), exhaust::CheckOptions{});
  const diff::ExhaustDiffResult one =
      diff::run_exhaustive_diff({cgal_factory(false), openmesh_factory(false)}, small, o, 1);
  const diff::ExhaustDiffResult shared =
      diff::run_exhaustive_diff({cgal_factory(false), openmesh_factory(false)}, small, o, 2);
  ASSERT_FALSE(one.findings.empty());
  ASSERT_EQ(shared.findings.size(), one.findings.size());
  for (std::size_t i = 0; i < one.findings.size(); ++i) {
    EXPECT_EQ(shared.findings[i].id, one.findings[i].id);
    EXPECT_EQ(shared.findings[i].ops, one.findings[i].ops);
  }
  EXPECT_EQ(shared.adapters[1].operators, one.adapters[1].operators);
  // With the workarounds the operators agree: what is left are the checkers' verdicts.
  const diff::ExhaustDiffResult w =
      diff::run_exhaustive_diff({cgal_factory(true), openmesh_factory(true)}, cases, o);
  for (const diff::Finding& f : w.findings)
    EXPECT_EQ(f.event.kind, "validator_rejects_valid") << f.id << ": " << f.signature;
}

TEST(ExhaustDiff, ACorrectLibraryIsCleanAndACrashCostsOneInstance) {
  const exhaust::Enumeration e = exhaust::enumerate_maps(2);
  const auto cases = exhaust::valid_cases(e, exhaust::CheckOptions{});
  diff::DiffOptions o;
  const diff::ExhaustDiffResult clean = diff::run_exhaustive_diff({kernel(Fault::none)}, cases, o);
  EXPECT_TRUE(clean.findings.empty());
  EXPECT_EQ(clean.adapters[0].sequences, cases.size());
  // Aborting at a worker's third INSERTEDGE: every instance still runs, the crash is a finding
  // whose reproducer aborts on its own.
  const diff::ExhaustDiffResult crashing =
      diff::run_exhaustive_diff({kernel(Fault::abort_on_third_insert)}, cases, o);
  EXPECT_EQ(crashing.adapters[0].sequences, cases.size());
  ASSERT_FALSE(crashing.findings.empty());
  EXPECT_EQ(crashing.findings[0].event.kind, "crash");
  // A planted rotation bug on the same gap is found at 2 edges.
  const diff::ExhaustDiffResult swapped =
      diff::run_exhaustive_diff({kernel(Fault::swap_same_gap)}, cases, o);
  EXPECT_TRUE(std::any_of(swapped.findings.begin(), swapped.findings.end(),
                          [](const diff::Finding& f) { return f.event.kind == "disagreement"; }));
}

}  // namespace topofuzz::diff
