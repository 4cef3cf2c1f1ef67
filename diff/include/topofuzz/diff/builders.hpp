// Builders under test (`topofuzz builders`, docs/builders.md): random polygon soups, valid ones
// and ones with each problem the strict reader names, fed to every face-by-face builder and
// file reader an adapter declares (Adapter::soup_builders). The strict reader
// (formats/manifold.hpp) is the reference: a builder that makes a different surface, keeps a
// broken structure, accepts faces that are no 2-manifold with boundary, refuses a face whose
// addition keeps one, or crashes, is a finding; a reader that rejects a valid soup or reads
// another surface is one too.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "topofuzz/diff/adapter.hpp"
#include "topofuzz/diff/campaign.hpp"
#include "topofuzz/diff/native.hpp"

namespace topofuzz::diff {

/// The problems a soup of the campaign is given (besides none): each aims at one rule of the
/// strict reader or of the builders' documented preconditions.
inline constexpr const char* kSoupDefects[] = {
    "reversed_face",        // one face the other way round: inconsistent orientation
    "face_on_used_edge",    // a new triangle on an edge two faces already use
    "fan_at_vertex",        // a new triangle touching the mesh at one vertex only
    "repeated_vertex",      // a face that names a vertex twice in a row
    "vertex_twice",         // a face that passes a vertex twice, not in a row
    "duplicate_face",       // a face listed twice
    "missing_face",         // one face left out: a valid soup with one more border loop
    "two_sided_face",       // a face of two vertices
    "index_out_of_range",   // a face naming a vertex the soup does not have
};

struct SoupCase {
  std::string mesh;    ///< how the surface was made, e.g. "3x3 quadrilateral grid + 5 steps"
  std::string defect;  ///< one of kSoupDefects, or "" for a valid soup
  std::string order;   ///< "grown" (each face next to an earlier one) or "shuffled"
  PolygonSoup soup;    ///< off_path empty: the engine writes the OFF file
};

/// Soup `index` of the campaign seeded by `seed`: a random polygon mesh with boundary (a start
/// mesh of the native lockstep and random composite steps inside the polygon-mesh domain), its
/// faces listed in a grown or a shuffled order from random first corners, vertices numbered at
/// random with distinct positions; half of the soups then get one defect.
/// With `triangles_only` (an adapter with Capabilities::triangles_only), the surface is a
/// triangle mesh: what a TriMesh's builders are for.
SoupCase soup_case(std::uint64_t seed, std::uint64_t index, bool triangles_only = false);

/// What keeps `soup` from being a list of polygons over its vertices: "face 3 names vertex 9,
/// which the soup does not have", "face 3 has 2 vertices (a polygon has three or more)",
/// "face 3 names vertex 4 twice (not a simple polygon)"; "" when none. For the adapters'
/// soup_precondition: both libraries build polygon meshes of simple faces.
std::string soup_polygon_problem(const PolygonSoup& soup);

/// The soup as an OFF file.
std::string soup_off(const PolygonSoup& soup, const std::string& comment = "");

struct BuilderOptions {
  std::uint64_t seed = 1;
  bool isolate = true;  ///< each build in a forked worker
  unsigned timeout_seconds = 10;
  std::string work_dir = "build/builders-work";  ///< where the OFF files for the readers go
};

/// What happened to the soups of one builder.
struct BuilderStats {
  std::uint64_t soups = 0;
  std::uint64_t outside = 0;       ///< outside the builder's documented preconditions
  std::uint64_t strict_valid = 0;  ///< inside, and the strict reader reads a 2-manifold
  std::uint64_t built_whole = 0;   ///< … and the builder made every face (or read it) the same
  /// A face refused in a valid soup because the faces before it and it are no 2-manifold with
  /// boundary yet (the documented "would introduce a non-manifold configuration").
  std::uint64_t order_refusals = 0;
  std::uint64_t rejected_invalid = 0;  ///< inside, strict reader rejects, and so does the library
  std::uint64_t accepted_invalid = 0;  ///< inside, strict reader rejects, the library reads it
  std::uint64_t failures = 0;          ///< a finding's event (crash, wrong surface, …)
  std::map<std::string, std::uint64_t> outside_reasons;
  void add(const BuilderStats& o);
};

/// The verdict on one soup and one builder.
struct SoupVerdict {
  bool outside = false;     ///< outside the builder's documented preconditions
  std::string outside_why;  ///< which
  bool strict_valid = false;
  std::string strict_problem;
  std::optional<Event> event;  ///< what went wrong, if anything (a finding)
  bool built_whole = false, order_refusal = false, rejected_invalid = false,
       accepted_invalid = false;
};

/// Builds `soup` with `builder` of a fresh adapter from `make` (in a worker with o.isolate) and
/// judges it against the strict reader. `soup.off_path` must name the soup's OFF file for a
/// reader.
SoupVerdict judge_soup(const AdapterFactory& make, const SoupBuilder& builder,
                       const PolygonSoup& soup, const BuilderOptions& o);

struct BuilderCampaign {
  std::string adapter, version;
  std::uint64_t soups = 0;
  double seconds = 0;
  std::map<std::string, BuilderStats> stats;  ///< per builder
  std::vector<Finding> findings;  ///< Finding::ops holds the shrunk soup as an OFF file
};

/// Soups 0, 1, … until `soups` (0: no limit) or `max_seconds` (0: no limit) through every
/// builder of the adapter. A new signature is shrunk (faces removed while it still happens)
/// and classified with `policy` and the built-in table.
BuilderCampaign run_builder_campaign(const AdapterFactory& make, const BuilderOptions& o,
                                     std::uint64_t soups, double max_seconds,
                                     const std::vector<FindingRule>& policy = {});

/// The report: per adapter and builder what was built, refused and found, with reproducers.
std::string builders_report_md(const std::vector<BuilderCampaign>& runs, const BuilderOptions& o);

}  // namespace topofuzz::diff
