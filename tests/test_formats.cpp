// Formats: .ops reading and writing, the polygon readers, strict validation with lines,
// the two builders agreeing, the chapter-9 reader on the book's examples, and export round
// trips.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "test_helpers.hpp"
#include "topofuzz/formats/export.hpp"
#include "topofuzz/formats/holes.hpp"
#include "topofuzz/formats/manifold.hpp"
#include "topofuzz/formats/ops.hpp"
#include "topofuzz/formats/repair.hpp"
#include "topofuzz/fuzz/random_ops.hpp"
#include "topofuzz/oracles/checked_mesh.hpp"
#include "topofuzz/oracles/composite_check.hpp"
#include "topofuzz/oracles/known_meshes.hpp"

namespace topofuzz {
namespace {

using namespace test_names;

int error_line(const std::string& text) {
  try {
    parse_ops(text, "t.ops");
  } catch (const FormatError& e) {
    EXPECT_EQ(e.file(), "t.ops");
    EXPECT_EQ(std::string(e.what()).rfind("t.ops:", 0), 0u) << e.what();
    return e.line();
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return -1;
}

// ---- .ops -------------------------------------------------------------------------------

TEST(OpsFormat, ParsesEveryStatement) {
  const auto p = parse_ops(
      "topofuzz-ops 1  # header\n\nV\nV\nE v0 v1\nE 0+ 0-\n? V=2 E=2 F=2 C=1 G=0 chi=2\nD 1\nX v1 "
      "# no: v1 has darts\n",
      "t.ops");
  ASSERT_EQ(p.statements.size(), 7u);
  EXPECT_EQ(p.statements[2].op, Op::insert_edge(at(0), at(1)));
  EXPECT_EQ(p.statements[3].op, Op::insert_edge(after(P(0)), after(M(0))));
  EXPECT_TRUE(p.statements[4].is_expectation);
  EXPECT_EQ(p.statements[4].expect.chi, 2);
  EXPECT_EQ(p.statements[4].line, 7);
  EXPECT_EQ(p.statements[5].op, Op::delete_edge(EdgeId{1}));
  EXPECT_EQ(p.statements[6].op, Op::delete_vertex(VertexId{1}));
  EXPECT_EQ(p.script().size(), 6u);
}

TEST(OpsFormat, SyntaxErrorsNameTheLine) {
  EXPECT_EQ(error_line(""), 0);
  EXPECT_EQ(error_line("# only a comment\n"), 0);
  EXPECT_EQ(error_line("V\n"), 1);                           // no header
  EXPECT_EQ(error_line("topofuzz-ops 3\n"), 1);              // version (1 and 2 are read)
  EXPECT_EQ(error_line("topofuzz-ops\n"), 1);                // missing field
  EXPECT_EQ(error_line("topofuzz-ops 1\nV\nW\n"), 3);        // unknown word
  EXPECT_EQ(error_line("topofuzz-ops 1\nV v0\n"), 2);        // extra field
  EXPECT_EQ(error_line("topofuzz-ops 1\nE v0\n"), 2);        // missing field
  EXPECT_EQ(error_line("topofuzz-ops 1\nE v0 v1 v2\n"), 2);  // extra field
  EXPECT_EQ(error_line("topofuzz-ops 1\nE 0 v1\n"), 2);      // corner without sign
  EXPECT_EQ(error_line("topofuzz-ops 1\nE x+ v1\n"), 2);
  EXPECT_EQ(error_line("topofuzz-ops 1\nE -1+ v1\n"), 2);
  EXPECT_EQ(error_line("topofuzz-ops 1\nE 99999999999+ v1\n"), 2);
  EXPECT_EQ(error_line("topofuzz-ops 1\nX 3\n"), 2);  // vertex without v
  EXPECT_EQ(error_line("topofuzz-ops 1\nX v\n"), 2);
  EXPECT_EQ(error_line("topofuzz-ops 1\nD +3\n"), 2);
  EXPECT_EQ(error_line("topofuzz-ops 1\n?\n"), 2);
  EXPECT_EQ(error_line("topofuzz-ops 1\n? Q=1\n"), 2);
  EXPECT_EQ(error_line("topofuzz-ops 1\n? F=x\n"), 2);
  EXPECT_EQ(error_line("topofuzz-ops 1\n? F=1 F=2\n"), 2);
  EXPECT_EQ(error_line("topofuzz-ops 1\n? F=-1\n"), 2);
  EXPECT_EQ(error_line(std::string("topofuzz-ops 1\nV\0\n", 18)), 2);
}

TEST(OpsFormat, RoundTrip) {
  const std::string text = "topofuzz-ops 1\nV\nV\nE v0 v1\nE 0+ 0+\n? V=2 E=2 F=2\nD 0\nX v0\n";
  const auto p = parse_ops(text, "t.ops");
  EXPECT_EQ(write_ops(p), text);
  auto q = parse_ops(write_ops(p), "u.ops");
  EXPECT_EQ(q.script(), p.script());
  for (const auto& km : known_meshes()) {
    const auto r = parse_ops(write_ops(km.script), km.name);
    EXPECT_EQ(r.script(), km.script) << km.name;
  }
}

TEST(OpsFormat, WorkedExamplesHoldTheirExpectations) {
  // docs/examples/: the worked examples of the .ops format, kept in the repository
  const std::filesystem::path dir =
      std::filesystem::path(TOPOFUZZ_SOURCE_DIR) / "docs" / "examples";
  ASSERT_TRUE(std::filesystem::is_directory(dir)) << dir;
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".ops") continue;
    ++files;
    const auto p = read_ops_file(entry.path().string());
    CheckedMesh<LinearFaces> m;
    HoleFlags holes;
    for (const auto& st : p.statements) {
      if (st.is_expectation) {
        EXPECT_EQ(expectation_mismatch(st.expect, expectation_of(m.mesh().rotations(), holes)), "")
            << entry.path() << ":" << st.line;
      } else if (st.hole != HoleStatement::none) {
        ASSERT_TRUE(m.mesh().rotations().has_edge(st.hole_dart.edge()))
            << entry.path() << ":" << st.line;
        holes.set_face(m.mesh().rotations(), st.hole_dart, st.hole == HoleStatement::mark);
      } else if (st.is_composite) {
        apply_composite(m, st.composite, holes);
      } else {
        holes.apply(m, st.op);
      }
    }
  }
  EXPECT_GE(files, 6);
}

RotationSnapshot rebuilt_snapshot(const RotationSystem& rs, std::vector<Index>& vmap,
                                  std::vector<Index>& emap, std::vector<Index>& reversed) {
  const std::string text = write_rebuild_ops(rs, &vmap, &emap, &reversed);
  const auto p = parse_ops(text, "rebuild.ops");
  for (const Op& op : p.script())
    EXPECT_TRUE(op.kind == OpKind::create_vertex || op.kind == OpKind::insert_edge);
  CheckedMesh<LinearFaces> m;
  for (const auto& st : p.statements) {
    if (st.is_expectation) {
      EXPECT_EQ(expectation_mismatch(st.expect, expectation_of(m.mesh().rotations())), "");
    } else {
      EXPECT_TRUE(st.is_op()) << "the rebuild of a mesh without holes marks none";
      if (st.is_op()) apply_op(m, st.op);
    }
  }
  return snapshot(m.mesh().rotations());
}

/// The original's rotations renamed the way the writer renamed them.
RotationSnapshot renamed(const RotationSystem& rs, const std::vector<Index>& vmap,
                         const std::vector<Index>& emap, const std::vector<Index>& reversed) {
  RotationSnapshot s;
  Index nv = 0;
  for (Index v : vmap) nv += v != kNoIndex;
  s.rotations.resize(nv);
  for (Index v = 0; v < rs.vertex_id_bound(); ++v) {
    if (vmap[v] == kNoIndex) continue;
    std::vector<Index> r;
    rs.for_each_dart_at(VertexId{v}, [&](Dart d) {
      const bool flip =
          std::find(reversed.begin(), reversed.end(), d.edge().value) != reversed.end();
      r.push_back(2 * emap[d.edge().value] + ((d.value & 1u) ^ (flip ? 1u : 0u)));
    });
    if (!r.empty()) std::rotate(r.begin(), std::min_element(r.begin(), r.end()), r.end());
    s.rotations[vmap[v]] = r;
  }
  return s;
}

TEST(OpsFormat, RebuildWriterRestoresEveryRotation) {
  auto check = [](const RotationSystem& rs, const std::string& what) {
    std::vector<Index> vmap, emap, reversed;
    const auto got = rebuilt_snapshot(rs, vmap, emap, reversed);
    EXPECT_EQ(got, renamed(rs, vmap, emap, reversed)) << what;
    return reversed.size();
  };
  for (const auto& km : known_meshes()) {
    LinearMesh m;
    apply_script(m, km.script);
    EXPECT_EQ(check(m.rotations(), km.name), 0u);
  }
  // random histories, with deleted ids and reversed self-loops
  std::size_t reversed_total = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    gen::RandomOps ops(seed);
    LinearMesh m;
    for (int i = 0; i < 300; ++i) {
      bool invalid = false;
      const Op op = ops.next(m.rotations(), &invalid);
      if (!invalid) apply_op(m, op);
    }
    reversed_total += check(m.rotations(), "seed " + std::to_string(seed));
  }
  EXPECT_GT(reversed_total, 0u) << "no reversed self-loop was exercised";
}

// ---- polygon readers ----------------------------------------------------------------------

const char* kCubeOff =
    "OFF # a cube\n"
    "# comment line\n"
    "8 6 12\n"
    "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
    "4 0 3 2 1 255 0 0\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";

TEST(Readers, Off) {
  const Soup s = read_off(kCubeOff, "cube.off");
  EXPECT_EQ(s.positions.size(), 8u);
  ASSERT_EQ(s.faces.size(), 6u);
  EXPECT_EQ(s.faces[0], (std::vector<long long>{0, 3, 2, 1}));  // colour ignored
  EXPECT_EQ(s.face_lines[0], 12);
  const Soup t = read_off("OFF\n3 1 0\n0 0 0 1 1 1\n1 0 0\n0 1 0\n3 0 1 2\n", "t.off");
  EXPECT_EQ(t.faces.size(), 1u);
  const Soup u =
      read_off("COFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "u.off");  // counts on the header
  EXPECT_EQ(u.faces.size(), 1u);
  auto line = [](const char* text) {
    try {
      read_off(text, "x.off");
    } catch (const FormatError& e) {
      return e.line();
    }
    return -1;
  };
  EXPECT_EQ(line("OFF\n3 1 0\n0 0 0\n1 0\n0 1 0\n3 0 1 2\n"), 4);    // short vertex
  EXPECT_EQ(line("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n"), 6);  // short face
  EXPECT_EQ(line("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), 2);  // too few lines
  EXPECT_EQ(line("OFF\nx 1 0\n"), 2);
  EXPECT_EQ(line("4OFF\n"), 1);
  EXPECT_EQ(line(""), 0);
}

TEST(Readers, Obj) {
  const Soup s = read_obj(
      "# tetra\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvt 0 0\nvn 0 0 1\ng a\nusemtl m\n"
      "f 1/1/1 2/1/1 3/1/1\nf 1//1 4//1 2//1\nf -4 -2 -1\nf 2/1 4/1 3/1\n",
      "t.obj");
  EXPECT_EQ(s.positions.size(), 4u);
  ASSERT_EQ(s.faces.size(), 4u);
  EXPECT_EQ(s.faces[2], (std::vector<long long>{0, 2, 3}));  // relative indices
  EXPECT_EQ(s.face_lines[3], 13);
  EXPECT_THROW(read_obj("v 0 0 0\nf 0 1 2\n", "x.obj"), FormatError);
  EXPECT_THROW(read_obj("v 0 0\n", "x.obj"), FormatError);
  const auto m = analyse_soup(s);
  EXPECT_TRUE(m.valid);
}

std::string binary_ply() {
  std::string h =
      "ply\nformat binary_little_endian 1.0\ncomment x\nelement vertex 4\nproperty float x\n"
      "property float y\nproperty float z\nproperty uchar red\nelement face 4\n"
      "property list uchar int vertex_indices\nelement extra 1\nproperty short s\nend_header\n";
  auto put = [&](auto v) { h.append(reinterpret_cast<const char*>(&v), sizeof v); };
  const float p[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (auto& v : p) {
    put(v[0]);
    put(v[1]);
    put(v[2]);
    put(static_cast<unsigned char>(7));
  }
  const int f[4][3] = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  for (auto& t : f) {
    put(static_cast<unsigned char>(3));
    for (int i : t) put(i);
  }
  put(static_cast<short>(5));
  return h;
}

TEST(Readers, Ply) {
  const Soup a = read_ply(
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
      "property double z\nelement face 1\nproperty list uchar int vertex_index\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
      "a.ply");
  EXPECT_EQ(a.positions.size(), 3u);
  EXPECT_EQ(a.face_lines[0], 13);
  const Soup b = read_ply(binary_ply(), "b.ply");
  EXPECT_EQ(b.positions.size(), 4u);
  EXPECT_EQ(b.positions[3][2], 1.0);
  ASSERT_EQ(b.faces.size(), 4u);
  EXPECT_EQ(b.faces[3], (std::vector<long long>{1, 3, 2}));
  EXPECT_TRUE(analyse_soup(b).valid);
  std::string truncated = binary_ply();
  truncated.resize(truncated.size() - 7);
  EXPECT_THROW(read_ply(truncated, "t.ply"), FormatError);
  EXPECT_THROW(read_ply("ply\nformat binary_big_endian 1.0\nend_header\n", "t.ply"), FormatError);
  EXPECT_THROW(
      read_ply("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n1\n",
               "t.ply"),
      FormatError);  // no y, z
}

TEST(Readers, StlWeldsIdenticalCoordinates) {
  const Soup a = read_stl(
      "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 "
      "0\nendloop\nendfacet\n"
      "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex -0 0 "
      "1\nendloop\nendfacet\nendsolid t\n",
      "a.stl");
  EXPECT_EQ(a.positions.size(), 4u);
  ASSERT_EQ(a.faces.size(), 2u);
  EXPECT_EQ(a.faces[1], (std::vector<long long>{0, 2, 3}));
  EXPECT_EQ(a.face_lines[1], 10);
  std::string bin(80, ' ');
  const std::uint32_t n = 2;
  bin.append(reinterpret_cast<const char*>(&n), 4);
  const float tri[2][12] = {{0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0},
                            {0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1}};
  for (auto& t : tri) {
    bin.append(reinterpret_cast<const char*>(t), sizeof t);
    bin.append(2, '\0');
  }
  const Soup b = read_stl(bin, "b.stl");
  EXPECT_TRUE(b.binary);
  EXPECT_EQ(b.positions.size(), 4u);
  EXPECT_EQ(b.faces[1], (std::vector<long long>{0, 2, 3}));
  EXPECT_THROW(read_stl("nonsense", "x.stl"), FormatError);
  EXPECT_THROW(read_stl("solid x\nouter loop\nvertex 0 0 0\n", "x.stl"), FormatError);
}

// ---- strict reading -------------------------------------------------------------------------

Soup soup(Index n, std::vector<std::vector<long long>> faces) {
  Soup s;
  s.positions.assign(n, {0, 0, 0});
  s.faces = std::move(faces);
  for (std::size_t i = 0; i < s.faces.size(); ++i) s.face_lines.push_back(static_cast<int>(10 + i));
  return s;
}

/// A platonic solid as a soup.
Soup platonic_soup(const std::string& name) {
  Index n = 0;
  std::vector<std::vector<long long>> f;
  for (const auto& face : platonic_faces(name)) {
    f.emplace_back(face.begin(), face.end());
    for (Index v : face) n = std::max(n, v + 1);
  }
  return soup(n, f);
}

std::string kinds(const SoupManifold& m) {
  std::string k;
  for (const auto& p : m.problems) k += p.kind + "@" + std::to_string(p.line) + " ";
  return k;
}

TEST(StrictReading, EveryProblemWithItsLine) {
  EXPECT_EQ(kinds(analyse_soup(soup(3, {{0, 1, 5}}))), "index_out_of_range@10 ");
  EXPECT_EQ(kinds(analyse_soup(soup(3, {{0, 1, 1}}))), "repeated_consecutive_vertex@10 ");
  EXPECT_EQ(kinds(analyse_soup(soup(3, {{0, 1, 2, 0}}))), "repeated_consecutive_vertex@10 ");
  EXPECT_EQ(kinds(analyse_soup(soup(3, {{}}))), "empty_face@10 ");
  // three triangles on one edge 0-1
  EXPECT_EQ(kinds(analyse_soup(soup(5, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}}))),
            "non_manifold_edge@12 ");
  // two faces using 0->1
  EXPECT_EQ(kinds(analyse_soup(soup(4, {{0, 1, 2}, {0, 1, 3}}))), "inconsistent_orientation@11 ");
  // two triangles touching at vertex 0 only: two boundary gaps there
  const auto bowtie = analyse_soup(soup(5, {{0, 1, 2}, {0, 3, 4}}));
  EXPECT_EQ(kinds(bowtie), "non_manifold_vertex@10 ");
  // two closed tetrahedra sharing vertex 0: two fans, no gap
  const auto tetras = analyse_soup(soup(
      7, {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}, {0, 4, 5}, {0, 6, 4}, {0, 5, 6}, {4, 6, 5}}));
  EXPECT_EQ(kinds(tetras), "non_manifold_vertex@10 ");
  // several problems are all reported, in line order
  const auto many = analyse_soup(soup(4, {{0, 1, 9}, {2, 2, 3}, {0, 1, 2}}));
  EXPECT_EQ(kinds(many), "index_out_of_range@10 repeated_consecutive_vertex@11 ");
}

TEST(StrictReading, HolesAndPointSpheres) {
  // the cube without its top face, plus an unused vertex 8
  auto faces = platonic_faces("cube");
  std::vector<std::vector<long long>> f;
  for (std::size_t i = 0; i < faces.size(); ++i)
    if (i != 1) f.emplace_back(faces[i].begin(), faces[i].end());
  const auto m = analyse_soup(soup(9, f));
  ASSERT_TRUE(m.valid) << kinds(m);
  EXPECT_EQ(m.holes, 1u);
  EXPECT_EQ(m.point_spheres, 1u);
  const LinearMesh mesh(bulk_build(m));
  EXPECT_EQ(counts_of(mesh.rotations()), (Counts{9, 12, 5 + 1 + 1, 2, 0}));
  EXPECT_FALSE(check_everything(mesh, [&] {
    model::AdjacencyModel am;  // rebuild the model from the same operators
    for (const Op& op : operator_build_script(m)) {
      if (op.kind == OpKind::create_vertex) {
        am.create_vertex();
      } else {
        am.insert_edge(to_gap(op.c1), to_gap(op.c2));
      }
    }
    return am;
  }()));
  std::size_t hole_darts = 0;
  for (bool h : m.hole_dart) hole_darts += h;
  EXPECT_EQ(hole_darts, 4u);
}

TEST(Builders, BulkAndOperatorOnlyAgree) {
  std::vector<std::pair<std::string, Soup>> soups;
  for (const char* name : {"tetrahedron", "cube", "octahedron", "dodecahedron", "icosahedron"}) {
    soups.emplace_back(name, platonic_soup(name));
  }
  soups.emplace_back(
      "open cube", soup(8, {{0, 3, 2, 1}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}));
  soups.emplace_back("two triangles and a point", soup(7, {{0, 1, 2}, {3, 4, 5}}));
  soups.emplace_back("a strip", soup(6, {{0, 1, 4, 3}, {1, 2, 5, 4}}));
  // the real meshes; under the sanitizers only those below 300 KB (112 of the 143 files)
  if (const char* dir = std::getenv("TOPOFUZZ_CGAL_MESHES"))
    for (const auto& entry : std::filesystem::directory_iterator(dir))
      if (entry.path().extension() == ".off" &&
          (!test_scale::kSanitized || entry.file_size() < 300000))
        soups.emplace_back(entry.path().filename().string(), read_soup_file(entry.path().string()));
  std::size_t compared = 0;
  for (const auto& [name, s] : soups) {
    const auto m = analyse_soup(s);
    if (!m.valid) continue;
    const LinearMesh bulk(bulk_build(m));
    ImplicitMesh ops;
    apply_script(ops, operator_build_script(m));
    EXPECT_EQ(snapshot(bulk.rotations()), snapshot(ops.rotations())) << name;
    EXPECT_FALSE(check_rotation_system(bulk.rotations())) << name;
    EXPECT_FALSE(check_stored_faces(bulk.rotations(), bulk.faces())) << name;
    ++compared;
  }
  EXPECT_GE(compared, 8u);
  if (std::getenv("TOPOFUZZ_CGAL_MESHES")) {
    EXPECT_GE(compared, test_scale::kSanitized ? 80u : 100u);
  }
}

TEST(Builders, BulkRejectsWhatIsNotARotationSystem) {
  EXPECT_THROW(RotationSystem::from_arrays(1, {0, 0}, {0, 0}),
               std::invalid_argument);  // not a permutation
  EXPECT_THROW(RotationSystem::from_arrays(2, {0, 1}, {1, 0}),
               std::invalid_argument);  // leaves the vertex
  EXPECT_THROW(RotationSystem::from_arrays(1, {0, 0, 0, 0}, {1, 0, 3, 2}),
               std::invalid_argument);  // two cycles
  EXPECT_THROW(RotationSystem::from_arrays(1, {0, 5}, {0, 1}),
               std::invalid_argument);                                       // missing vertex
  const RotationSystem rs = RotationSystem::from_arrays(2, {0, 1}, {0, 1});  // the line
  EXPECT_EQ(count_faces(rs), 1u);
}

// ---- the chapter-9 reader --------------------------------------------------------------------

Soup book(Index n, std::vector<std::vector<long long>> faces) {  // the book numbers from 1
  for (auto& f : faces)
    for (auto& v : f) --v;
  return soup(n, faces);
}

/// Faces of `rs` as cyclic vertex sequences (1-based, as the book writes them), each rotated
/// to start at its smallest vertex.
std::vector<std::vector<Index>> vertex_faces(const RotationSystem& rs) {
  std::vector<std::vector<Index>> out;
  std::vector<bool> seen(rs.dart_id_bound(), false);
  for (Index i = 0; i < rs.dart_id_bound(); ++i) {
    if (!rs.has_dart(Dart{i}) || seen[i]) continue;
    std::vector<Index> f;
    rs.for_each_dart_of_face(Dart{i}, [&](Dart d) {
      seen[d.value] = true;
      f.push_back(rs.origin(d).value + 1);
    });
    std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
    out.push_back(f);
  }
  return out;
}

bool has_face(const RotationSystem& rs, std::vector<Index> f) {
  std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
  const auto all = vertex_faces(rs);
  return std::find(all.begin(), all.end(), f) != all.end();
}

ImplicitMesh repaired(const Soup& s, RepairResult* out = nullptr) {
  const RepairResult r = repair_soup(s);
  ImplicitMesh m;
  apply_script(m, r.script);
  for (const Op& op : r.script) {
    EXPECT_TRUE(op.kind == OpKind::create_vertex || op.kind == OpKind::insert_edge);
  }
  EXPECT_EQ(m.vertex_count(), s.positions.size());  // every vertex kept
  for (Index e = 0; e < m.rotations().edge_id_bound(); ++e) {
    EXPECT_NE(m.rotations().origin(Dart::plus(EdgeId{e})),
              m.rotations().origin(Dart::minus(EdgeId{e})))
        << "a self-loop";
  }
  if (out) *out = r;
  return m;
}

TEST(ManifoldReader, CrackRepairOfATetrahedronWithoutAFace) {
  // §9.3.3: f0 = {v0 v1 v2}, f1 = {v0 v3 v1}, f2 = {v0 v2 v3}; the back face fills the crack
  const auto m = repaired(soup(4, {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}}));
  EXPECT_EQ(counts_of(m.rotations()), (Counts{4, 6, 4, 1, 0}));
}

TEST(ManifoldReader, ValidInputGivesTheSameManifold) {
  for (const char* name : {"tetrahedron", "cube", "icosahedron", "dodecahedron"}) {
    const Soup s = platonic_soup(name);
    const auto strict = analyse_soup(s);
    ASSERT_TRUE(strict.valid);
    // the same surface; edge ids may differ since postponed edges come later
    auto a = vertex_faces(repaired(s).rotations()), b = vertex_faces(bulk_build(strict));
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    EXPECT_EQ(a, b) << name;
  }
}

/// Input faces (1-based) kept as faces of `rs`, and the faces of `rs` that are no input face.
std::pair<std::size_t, std::vector<std::vector<Index>>> kept_and_new(
    const RotationSystem& rs, const std::vector<std::vector<long long>>& input) {
  std::size_t kept = 0;
  std::vector<std::vector<Index>> fresh;
  std::vector<std::vector<Index>> in;
  for (const auto& f : input) {
    std::vector<Index> g(f.begin(), f.end());
    std::rotate(g.begin(), std::min_element(g.begin(), g.end()), g.end());
    in.push_back(g);
  }
  for (const auto& f : vertex_faces(rs)) {
    if (std::find(in.begin(), in.end(), f) != in.end())
      ++kept;
    else
      fresh.push_back(f);
  }
  return {kept, fresh};
}

// The book (Fig. 19.1, 9.3) shows one manifold interpretation per face order, in which two
// input faces sharing a doubly used edge become one hexagon. Its tie-breaking is not
// specified; this reader picks a valid interpretation of the same kind, deterministically.
TEST(ManifoldReader, Figure19_1) {
  const std::vector<std::vector<long long>> faces = {
      {3, 2, 1, 4}, {7, 8, 9, 10}, {2, 3, 6},    {4, 1, 5},    {6, 9, 8},
      {5, 7, 10},   {6, 5, 10, 9}, {5, 6, 3, 4}, {6, 8, 7, 5}, {1, 2, 6, 5}};
  const Soup s = book(10, faces);
  RepairResult r;
  const auto m = repaired(s, &r);
  EXPECT_EQ(counts_of(m.rotations()), (Counts{10, 17, 9, 1, 0}));
  const auto [kept, fresh] = kept_and_new(m.rotations(), faces);
  EXPECT_EQ(kept, 8u);  // all but two input faces survive
  ASSERT_EQ(fresh.size(), 1u);
  EXPECT_EQ(fresh[0].size(), 6u);  // the two others became one hexagon
  EXPECT_GT(r.duplicates, 0u);
  EXPECT_EQ(repair_soup(s).script, r.script);  // deterministic for a given face order
}

TEST(ManifoldReader, Figure9_3) {
  const std::vector<std::vector<long long>> faces = {
      {3, 2, 1, 4}, {6, 7, 8, 9}, {1, 2, 5}, {7, 6, 5}, {4, 1, 5},
      {6, 9, 5},    {3, 4, 5},    {9, 8, 5}, {2, 3, 5}, {8, 7, 5}};
  const auto m = repaired(book(9, faces));
  EXPECT_EQ(m.face_count(), 9u);
  const auto [kept, fresh] = kept_and_new(m.rotations(), faces);
  EXPECT_EQ(kept, 8u);
  ASSERT_EQ(fresh.size(), 1u);
  // one of the three hexagons the book shows for this shape
  std::vector<std::vector<Index>> book_hexagons = {
      {2, 3, 5, 8, 7, 5}, {1, 2, 5, 8, 7, 5}, {4, 1, 5, 8, 7, 5}};
  for (auto& h : book_hexagons)
    std::rotate(h.begin(), std::min_element(h.begin(), h.end()), h.end());
  EXPECT_NE(std::find(book_hexagons.begin(), book_hexagons.end(), fresh[0]), book_hexagons.end());
}

TEST(ManifoldReader, Figure9_4PrismWithAnInnerFace) {
  const Soup s = book(12, {{4, 3, 2, 1},
                           {9, 10, 11, 12},
                           {7, 8, 12, 11},
                           {3, 4, 8, 7},
                           {4, 1, 5, 8},
                           {8, 5, 9, 12},
                           {2, 3, 7, 6},
                           {6, 7, 11, 10},
                           {1, 2, 6, 5},
                           {5, 6, 10, 9},
                           {5, 6, 7, 8}});
  const auto m = repaired(s);
  // "our algorithm simply eliminates the face f10"
  EXPECT_EQ(counts_of(m.rotations()), (Counts{12, 20, 10, 1, 0}));
  EXPECT_FALSE(has_face(m.rotations(), {5, 6, 7, 8}));
  EXPECT_TRUE(has_face(m.rotations(), {4, 3, 2, 1}));
}

TEST(ManifoldReader, NonManifoldAndMisorientedInputsBecomeManifolds) {
  for (const Soup& s : {soup(5, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}}), soup(4, {{0, 1, 2}, {0, 1, 3}}),
                        soup(5, {{0, 1, 2}, {0, 3, 4}}), soup(3, {{0, 1, 5}, {0, 0, 1}})}) {
    const auto m = repaired(s);
    EXPECT_FALSE(check_rotation_system(m.rotations()));
    EXPECT_FALSE(check_euler(euler_summary(m.rotations())));
  }
}

// ---- export --------------------------------------------------------------------------------

TEST(Export, RoundTripThroughOffObjPly) {
  auto faces = platonic_faces("cube");
  std::vector<std::vector<long long>> f;
  for (std::size_t i = 0; i < faces.size(); ++i)
    if (i != 1) f.emplace_back(faces[i].begin(), faces[i].end());
  Soup open_cube = soup(9, f);  // with a hole and a point-sphere
  for (Index i = 0; i < 9; ++i) open_cube.positions[i] = {double(i), 0.5 * i, -1.0 * i};
  const auto m = analyse_soup(open_cube);
  ASSERT_TRUE(m.valid);
  const LinearMesh mesh(bulk_build(m));
  const PolygonExport extra{open_cube.positions, m.hole_dart};
  auto polygons_of = [](const Soup& s) {
    std::vector<std::vector<long long>> p = s.faces;
    for (auto& face : p)
      std::rotate(face.begin(), std::min_element(face.begin(), face.end()), face.end());
    std::sort(p.begin(), p.end());
    return p;
  };
  const auto expected = polygons_of(open_cube);
  const Soup off = read_off(write_off(mesh.rotations(), extra), "r.off");
  const Soup obj = read_obj(write_obj(mesh.rotations(), extra), "r.obj");
  const Soup ply = read_ply(write_ply(mesh.rotations(), extra), "r.ply");
  for (const Soup* s : {&off, &obj, &ply}) {
    EXPECT_EQ(polygons_of(*s), expected);
    EXPECT_EQ(s->positions, open_cube.positions);
    const auto again = analyse_soup(*s);
    ASSERT_TRUE(again.valid);
    EXPECT_EQ(again.holes, 1u);
    EXPECT_EQ(again.point_spheres, 1u);
  }
}

TEST(Export, RefusesWhatPolygonsCannotSay) {
  LinearMesh loop;
  loop.create_vertex();
  loop.insert_edge(at(0), at(0));
  EXPECT_THROW(write_off(loop.rotations(), {}), std::invalid_argument);
  LinearMesh digon;
  apply_script(digon, known_meshes()[4].script);  // two-sided 2-gon: two edges between v0, v1
  EXPECT_THROW(write_obj(digon.rotations(), {}), std::invalid_argument);
}

// export_polygons skips the ids of deleted edges (a dead edge has no origin; taken for a live
// one it would read as a self-loop and the export would refuse the mesh)
TEST(Export, DeletedEdgesAreSkipped) {
  ImplicitMesh m;
  apply_script(m, script_from_rotations(rotations_from_polygons(8, platonic_faces("cube"))));
  m.delete_edge(EdgeId{0});
  const auto polygons = export_polygons(m.rotations(), {});
  EXPECT_EQ(polygons.size(), 5u);  // two squares became one hexagon
  std::size_t corners = 0;
  for (const auto& p : polygons) corners += p.size();
  EXPECT_EQ(corners, 2u * 11u);
}

// Source mutants of formats/ that survived the suite (reports/source-mutants/):

// OFF's header keyword is optional: a file may start with the counts
TEST(OffHeader, CountsWithoutTheKeyword) {
  const Soup s = read_off("3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "bare.off");
  EXPECT_EQ(s.positions.size(), 3u);
  ASSERT_EQ(s.faces.size(), 1u);
}

// a valid soup is repaired without forcing anything
TEST(RepairCounts, NothingIsForcedOnAValidSoup) {
  const Soup cube = read_off(kCubeOff, "cube.off");
  const RepairResult r = repair_soup(cube);
  EXPECT_EQ(r.inserted, 12u);
  EXPECT_EQ(r.forced, 0u);
  EXPECT_EQ(r.loops, 0u);
}

// version 2 knows the key holes=, and no other key beyond version 1's
TEST(OpsVersions, AnUnknownKeyIsRejectedInVersion2) {
  try {
    (void)parse_ops("topofuzz-ops 2\nV\n? V=1 bogus=2\n", "k.ops");
    FAIL() << "an unknown key was accepted";
  } catch (const FormatError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("unknown key 'bogus'"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW((void)parse_ops("topofuzz-ops 2\nV\n? V=1 holes=0\n", "k.ops"));
}

// a number is read within its own text: the bytes after the text handed to parse_ops are
// not part of its last number
TEST(OpsNumbers, TheLastNumberEndsWithTheText) {
  const std::string buffer = "topofuzz-ops 1\nV\nE v0 v0\nD 01";
  const std::string_view text(buffer.data(), buffer.size() - 1);  // ends "D 0"
  const OpsProgram p = parse_ops(text, "cut.ops");
  ASSERT_EQ(p.script().size(), 3u);
  EXPECT_EQ(p.script()[2].kind, OpKind::delete_edge);
  EXPECT_EQ(p.script()[2].edge, EdgeId{0});
}

// PLY names a vertex's coordinates by property name, in any order
TEST(PlyProperties, CoordinatesInAnyOrder) {
  const Soup s = read_ply(
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float y\nproperty float x\nproperty float "
      "z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n0 1 0\n1 0 0\n3 "
      "0 1 2\n",
      "yxz.ply");
  ASSERT_EQ(s.positions.size(), 3u);
  EXPECT_EQ(s.positions[1][0], 1.0);  // x of the second vertex, given second on its line
  EXPECT_EQ(s.positions[2][1], 1.0);  // y of the third, given first
}

// an ASCII STL ends at endsolid: what follows is not read
TEST(StlText, ReadingStopsAtEndsolid) {
  const Soup s = read_stl(
      "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\n"
      "endfacet\nendsolid t\nthese words are not STL\n",
      "t.stl");
  EXPECT_EQ(s.faces.size(), 1u);
}

}  // namespace
}  // namespace topofuzz
