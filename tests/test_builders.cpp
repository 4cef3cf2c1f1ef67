// Builders under test (diff/builders.hpp): the soups the campaign makes, the verdicts against
// the strict reader, and what a wrong builder or reader looks like.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <set>

#include "cgal_adapter.hpp"
#include "openmesh_adapter.hpp"
#include "polyhedron_adapter.hpp"
#include "topofuzz/diff/builders.hpp"
#include "topofuzz/formats/manifold.hpp"
#include "topofuzz/formats/output.hpp"

namespace topofuzz {
namespace {

using diff::AdapterFactory;

std::vector<std::pair<std::string, AdapterFactory>> libraries() {
  return {{"cgal", [] { return cgal::make_adapter(true); }},
          {"openmesh", [] { return openmesh::make_adapter(true); }},
          {"openmesh-tri", [] { return openmesh::make_tri_adapter(true); }},
          {"cgal-polyhedron", [] { return cgal_polyhedron::make_adapter(true); }},
          {"cgal-polyhedron-euler", [] { return cgal_polyhedron::make_euler_adapter(true); }}};
}

diff::BuilderOptions options(const std::string& name) {
  diff::BuilderOptions o;
  o.seed = 3;
  o.work_dir = (std::filesystem::temp_directory_path() / ("topofuzz-builders-test-" + name)).string();
  return o;
}

bool strict_valid(const diff::PolygonSoup& soup) {
  Soup s;
  s.positions = soup.positions;
  s.faces = soup.faces;
  s.face_lines.assign(soup.faces.size(), 1);
  s.format = "off";
  return analyse_soup(s).valid;
}

// The soups are a function of (seed, index); a soup without a defect is a polygon mesh with
// boundary the strict reader reads, and every defect is drawn.
TEST(BuilderSoups, AreDeterministicValidWithoutADefectAndCoverEveryDefect) {
  std::set<std::string> defects, orders;
  for (std::uint64_t i = 0; i < 300; ++i) {
    const diff::SoupCase a = diff::soup_case(5, i), b = diff::soup_case(5, i);
    ASSERT_EQ(a.soup.faces, b.soup.faces) << i;
    ASSERT_EQ(a.soup.positions, b.soup.positions) << i;
    defects.insert(a.defect);
    orders.insert(a.order);
    if (a.defect.empty()) {
      EXPECT_TRUE(strict_valid(a.soup)) << i << " " << a.mesh << "\n" << diff::soup_off(a.soup);
      EXPECT_EQ(diff::soup_polygon_problem(a.soup), "") << i;
    }
  }
  EXPECT_EQ(defects.size(), std::size(diff::kSoupDefects) + 1);  // with "" (none)
  EXPECT_EQ(orders, (std::set<std::string>{"grown", "shuffled"}));
}

TEST(BuilderSoups, NameWhatIsNoSimplePolygon) {
  diff::PolygonSoup s;
  s.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  s.faces = {{0, 1, 2}};
  EXPECT_EQ(diff::soup_polygon_problem(s), "");
  s.faces = {{0, 1, 2}, {0, 1}};
  EXPECT_EQ(diff::soup_polygon_problem(s), "face 1 has 2 vertices (a polygon has three or more)");
  s.faces = {{0, 1, 0, 2}};
  EXPECT_EQ(diff::soup_polygon_problem(s), "face 0 names vertex 0 twice (not a simple polygon)");
  s.faces = {{0, 1, 3}};
  EXPECT_EQ(diff::soup_polygon_problem(s), "face 0 names vertex 3, which the soup does not have");
}

// Every builder and reader builds every valid soup inside its preconditions whole, as the
// surface the strict reader reads; every finding is classified (none is left "unclassified").
TEST(BuilderCampaign, EveryValidSoupIsBuiltWholeAndEveryFindingIsClassified) {
  for (const auto& [name, make] : libraries()) {
    const diff::BuilderCampaign c = diff::run_builder_campaign(make, options(name), 120, 0);
    EXPECT_EQ(c.soups, 120u);
    ASSERT_EQ(c.stats.size(), make()->soup_builders().size()) << name;
    for (const auto& [builder, s] : c.stats) {
      EXPECT_GT(s.strict_valid, 30u) << name << " " << builder;
      EXPECT_EQ(s.built_whole + s.order_refusals, s.strict_valid) << name << " " << builder;
      EXPECT_GT(s.outside, 0u) << name << " " << builder;
    }
    for (const diff::Finding& f : c.findings)
      EXPECT_NE(f.classification, "unclassified") << f.id << ": " << f.event.actual << "\n" << f.ops;
  }
}

/// A builder that says it refused the first face it made, or a reader that fails on every file.
class Lying final : public diff::Adapter {
 public:
  explicit Lying(std::unique_ptr<diff::Adapter> in) : in_(std::move(in)) {}
  std::string name() const override { return in_->name(); }
  std::string version() const override { return in_->version(); }
  diff::Capabilities capabilities() const override { return in_->capabilities(); }
  void clear() override {}
  void load(const RotationSystem&) override {}
  diff::Applied create_vertex(VertexId) override { return diff::Applied::outside("no"); }
  diff::Applied delete_vertex(VertexId) override { return diff::Applied::outside("no"); }
  diff::Applied insert_edge(EdgeId, Corner, Corner) override { return diff::Applied::outside("no"); }
  diff::Applied delete_edge(EdgeId) override { return diff::Applied::outside("no"); }
  std::vector<diff::SoupBuilder> soup_builders() const override { return in_->soup_builders(); }
  std::string soup_precondition(const std::string& b, const diff::PolygonSoup& s,
                                const std::string& p) const override {
    return in_->soup_precondition(b, s, p);
  }
  diff::SoupBuild build_soup(const std::string& b, const diff::PolygonSoup& s) override {
    diff::SoupBuild out = in_->build_soup(b, s);
    if (!out.added.empty()) out.added.front() = false;
    out.read = false;
    return out;
  }

 private:
  std::unique_ptr<diff::Adapter> in_;
};

// Such a builder disagrees with the strict reading of the faces it says it made, and such a
// reader rejects a valid soup; both are findings, shrunk to a few faces.
TEST(BuilderCampaign, AWrongBuilderOrReaderIsAFindingWithASmallReproducer) {
  const AdapterFactory lying = [] { return std::make_unique<Lying>(openmesh::make_adapter(true)); };
  const diff::BuilderCampaign c = diff::run_builder_campaign(lying, options("lying"), 20, 0);
  std::set<std::string> kinds;
  for (const diff::Finding& f : c.findings) {
    const std::string kind = f.event.kind + " " + f.event.check;
    kinds.insert(kind);
    EXPECT_LE(f.statements, kind == "disagreement faces" || kind == "rejects_valid_soup reader" ? 2u : 12u)
        << f.id << "\n" << f.ops;
    EXPECT_NE(f.ops.find("OFF\n"), std::string::npos);
  }
  EXPECT_TRUE(kinds.count("disagreement faces")) << c.findings.size();
  EXPECT_TRUE(kinds.count("rejects_valid_soup reader")) << c.findings.size();
}

// A crash outside the builder's documented preconditions is an outside_domain finding: OpenMesh
// (built with its asserts, as Debian ships it) aborts on a face of two vertices.
TEST(BuilderCampaign, ACrashOutsideThePreconditionsIsOfItsOwnKind) {
  diff::PolygonSoup s;
  s.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  s.faces = {{2, 1}};
  const AdapterFactory om = [] { return openmesh::make_adapter(true); };
  const diff::SoupVerdict v = diff::judge_soup(om, {"PolyConnectivity::add_face", false}, s, options("om"));
  EXPECT_TRUE(v.outside);
  EXPECT_NE(v.outside_why.find("three vertices or more"), std::string::npos) << v.outside_why;
  ASSERT_TRUE(v.event.has_value());
  EXPECT_EQ(v.event->kind, "precondition_crash");
  EXPECT_TRUE(diff::outside_domain_kind(v.event->kind));
}

}  // namespace
}  // namespace topofuzz
