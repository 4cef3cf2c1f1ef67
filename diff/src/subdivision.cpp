#include "topofuzz/diff/subdivision.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "internal.hpp"
#include "topofuzz/diff/compare.hpp"
#include "topofuzz/formats/export.hpp"
#include "topofuzz/kernel/kernel.hpp"
#include "topofuzz/oracles/canonical.hpp"
#include "topofuzz/oracles/postconditions.hpp"
#include "topofuzz/oracles/scheme_reference.hpp"
#include "topofuzz/oracles/validity.hpp"
#include "topofuzz/schemes/schemes.hpp"
#include "worker.hpp"

namespace topofuzz::diff {

namespace {

RotationSystem mirrored(const RotationSystem& rs) {
  ImplicitMesh m(rs);
  m.compact();
  std::vector<Index> origin = m.rotations().raw_origin(), next = m.rotations().raw_prev();
  return RotationSystem::from_arrays(m.rotations().vertex_id_bound(), std::move(origin),
                                     std::move(next));
}

}  // namespace

SubdivisionOutcome compare_subdivision(const AdapterFactory& make, const SubdivisionMethod& method,
                                       const std::string& input_name, const RotationSystem& input,
                                       const PolygonSoup& soup, const SubdivisionOptions& o) {
  SubdivisionOutcome r;
  r.input = input_name;
  r.method = method.name;
  r.scheme = method.scheme;
  r.levels = o.levels;
  const std::string input_problem = polygon_mesh_problem(input);
  {
    const auto adapter = make();
    r.adapter = adapter->name();
    r.version = adapter->version();
    r.outside_why = adapter->subdivision_precondition(method.name, soup);
    r.outside = !r.outside_why.empty();
  }
  if (!input_problem.empty() && !r.outside) {
    r.outside = true;
    r.outside_why = "the input is no polygon mesh of simple polygons (" + input_problem + ")";
  }
  const SchemeSpec* spec = find_scheme(method.scheme);
  if (!spec)
    throw std::invalid_argument("no topofuzz scheme " + method.scheme + " for " + method.name);
  // the reference side: the scheme's program, checked by its own oracle
  ImplicitMesh ours(input);
  for (unsigned k = 0; k < o.levels; ++k) apply_scheme(ours, spec->kind);
  r.expected = counts_of(ours.rotations());
  if (const std::string why = polygon_mesh_problem(ours.rotations()); !why.empty() && !r.outside) {
    // what the scheme must give is no polygon mesh, so no polygon-mesh library can hold it
    r.outside = true;
    r.outside_why = "the scheme's result is no polygon mesh (" + why + ")";
  }

  const WorkerExit w = run_worker(
      [&](int fd) {
        nlohmann::json j;
        try {
          j = build_json(make()->subdivide(method.name, soup, o.levels));
        } catch (const std::exception& ex) {
          j = {{"exception", ex.what()}};
        }
        write_all(fd, j.dump() + "\n");
      },
      o.timeout_seconds);
  if (w.signal != 0 || w.exit_status != 0 || w.output.empty() || w.output.back() != '\n') {
    const Event e = death_event(w, o.timeout_seconds, "in " + method.name);
    r.outcome = e.kind == "hang" ? "hang" : "crash";
    r.detail = e.actual;
    r.log = w.log.substr(0, 4000);
    return r;
  }
  const nlohmann::json j = nlohmann::json::parse(w.output);
  if (j.contains("exception")) {
    r.outcome = "refused";
    r.detail = "threw: " + j.at("exception").get<std::string>();
    return r;
  }
  const SoupBuild b = build_of(j);
  const std::size_t refused =
      static_cast<std::size_t>(std::count(b.added.begin(), b.added.end(), false));
  if (refused) {
    r.outcome = "refused";
    r.detail = fmt::format("the library's add_face refused {} of {} faces of the input", refused,
                           b.added.size());
    return r;
  }
  if (!b.read) {
    r.outcome = "refused";
    r.detail = "the method reported failure";
    return r;
  }
  if (const Verdict bad = validate_half_edge(to_structure(b.mesh))) {
    r.outcome = "invalid";
    r.detail = "the library's result is no valid half-edge structure: " + bad->to_string();
    return r;
  }
  for (const LibraryVerdict& v : b.verdicts)
    if (!v.valid) {
      r.outcome = "invalid";
      r.detail = v.check + " rejects the library's own result: " + v.message;
      return r;
    }
  const std::size_t border = static_cast<std::size_t>(
      std::count(b.mesh.face.begin(), b.mesh.face.end(), HalfEdgeView::kBorder));
  const RotationSystem theirs = rotation_from_view(b.mesh);
  r.got = counts_of(theirs);
  if (border) {
    r.outcome = "differs";
    r.detail = fmt::format("the result of a closed input has {} border half-edges", border);
    return r;
  }
  if (!(r.got == r.expected)) {
    r.outcome = "differs";
    r.detail = "counts: got " + to_string(r.got) + ", the scheme gives " + to_string(r.expected);
    return r;
  }
  if (isomorphic(theirs, ours.rotations())) {
    r.outcome = "agrees";
    return r;
  }
  r.outcome = "differs";
  r.detail =
      isomorphic(theirs, mirrored(ours.rotations()))
          ? "the same counts; isomorphic to the scheme's result only with every rotation reversed "
            "(the "
            "mirror image)"
          : "the same counts, not isomorphic to the scheme's result (nor to its mirror image)";
  return r;
}

}  // namespace topofuzz::diff
