// `topofuzz remesh --scheme NAME [--levels K] IN OUT`: one of the book's remeshing schemes
// (schemes/), applied K times by its program of minimal operators, checked against its count
// formula and (up to a size) its reference construction, written in any format.
#include <fmt/core.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>

#include "adapters.hpp"
#include "commands.hpp"
#include "load.hpp"
#include "topofuzz/diff/subdivision.hpp"
#include "topofuzz/formats/output.hpp"
#include "topofuzz/fuzz/random_polygon_mesh.hpp"
#include "topofuzz/oracles/known_meshes.hpp"
#include "topofuzz/oracles/scheme_reference.hpp"
#include "topofuzz/schemes/schemes.hpp"

namespace topofuzz::cli {

namespace {

struct RemeshOptions {
  std::string in, out, scheme, policy = "implicit", verify = "auto", format;
  unsigned levels = 1;
  double tension = -1;
  bool repair = false, force = false, quiet = false;
};

/// Results up to this many darts are compared with the reference construction under
/// --verify auto (canonical forms cost up to O(m^2) on a dart-transitive mesh).
constexpr std::size_t kReferenceDarts = 20000;

/// Positions by dense vertex id follow a compaction.
void rename_positions(Positions& pos, const Renaming& r) {
  Positions moved(r.vertex.size() - std::count(r.vertex.begin(), r.vertex.end(), kNoIndex));
  for (std::size_t v = 0; v < r.vertex.size() && v < pos.size(); ++v)
    if (r.vertex[v] != kNoIndex) moved[r.vertex[v]] = pos[v];
  pos = std::move(moved);
}

template <class P>
RotationSystem run_levels(const RotationSystem& start, SchemeKind kind, const RemeshOptions& o,
                          Positions* pos, const SchemeOptions& options) {
  Mesh<P> mesh(start);
  const bool progress = !o.quiet && start.edge_count() >= 100000;
  for (unsigned k = 1; k <= o.levels; ++k) {
    apply_scheme(mesh, kind, pos, options);
    const Renaming r = mesh.compact();
    if (pos) rename_positions(*pos, r);
    if (progress || (!o.quiet && o.levels > 1 && mesh.edge_count() >= 100000))
      std::cerr << fmt::format("remesh: level {}/{}: {} vertices, {} edges\n", k, o.levels,
                               mesh.vertex_count(), mesh.edge_count());
  }
  return mesh.rotations();
}

int run_remesh(const RemeshOptions& o) {
  const SchemeSpec* spec = find_scheme(o.scheme);
  if (!spec) {
    std::string names;
    for (const SchemeSpec& s : scheme_catalog())
      names += (names.empty() ? "" : ", ") + std::string(s.name);
    std::cerr << "remesh: unknown scheme '" << printable(o.scheme, 80) << "' (one of " << names
              << ")\n";
    return 2;
  }
  const std::string format = checked_output("remesh", o.out, {o.in}, o.force);
  if (format.empty()) return 2;
  const Loaded l = load(o.in, o.repair, o.format);
  const std::string shown = printable(o.in, std::string::npos);
  print_diagnostics(l);
  if (l.input_error) return 2;
  if (!l.valid || !l.mesh) return 1;
  if (l.holes) {
    std::cerr << fmt::format(
        "{}: {}: the mesh has {} hole{} (border loops); the schemes are defined on closed "
        "surfaces so far (fill them first: `topofuzz convert` keeps them as H statements)\n",
        shown, spec->name, l.holes, l.holes == 1 ? "" : "s");
    return 2;
  }
  const RotationSystem before = l.mesh->rotations();
  try {
    require_scheme_domain(before, spec->kind);
    const Counts want =
        predict_scheme_counts(spec->kind, topofuzz::counts_of(before),
                              static_cast<long long>(before.isolated_vertex_count()), o.levels);
    if (2 * want.E > 0xFFFFFFF0LL) throw std::overflow_error("dart ids");
  } catch (const SchemeDomainError& e) {
    std::cerr << shown << ": " << e.what() << "\n";
    return 2;
  } catch (const std::overflow_error&) {
    std::cerr << fmt::format("{}: {} levels of {} would exceed the 32-bit dart ids\n", shown,
                             o.levels, spec->name);
    return 2;
  }
  SchemeOptions options;
  if (o.tension >= 0) options.tension = o.tension;
  Positions positions = l.extra.positions;
  Positions* pos = positions.empty() ? nullptr : &positions;
  RotationSystem after;
  try {
    if (o.policy == "implicit")
      after = run_levels<ImplicitFaces>(before, spec->kind, o, pos, options);
    else if (o.policy == "linear")
      after = run_levels<LinearFaces>(before, spec->kind, o, pos, options);
    else if (o.policy == "balanced")
      after = run_levels<BalancedFaces>(before, spec->kind, o, pos, options);
    else
      after = run_levels<HybridFaces>(before, spec->kind, o, pos, options);
  } catch (const TopologyError& e) {  // a program's own operator rejected: the program's fault
    std::cerr << fmt::format("{}: {}: an operator of the program was rejected: {}\n", shown,
                             spec->name, e.what());
    return 1;
  }
  // the oracles: the result is a valid rotation system, the counts are the formula's, and
  // (up to a size) it is the reference construction
  std::uint64_t work = 0;
  if (auto v = check_rotations(after, work)) {
    std::cerr << fmt::format("{}: {}: the result fails {}\n", shown, spec->name, v->to_string());
    return 1;
  }
  const bool reference =
      o.verify == "full" || (o.verify == "auto" && after.dart_count() <= kReferenceDarts);
  if (auto v = check_scheme(before, after, spec->kind, o.levels, reference)) {
    std::cerr << fmt::format("{}: {}\n", shown, v->to_string());
    return 1;
  }
  PolygonExport extra;
  if (pos) extra.positions = positions;
  if (const int rc = write_mesh("remesh", o.out, format, after, extra)) return rc;
  if (!o.quiet) {
    const Counts b = topofuzz::counts_of(before), a = topofuzz::counts_of(after);
    std::cout << fmt::format(
        "{} x{} ({} policy): V E F {} {} {} -> {} {} {}; formula held; reference {}; wrote {}\n",
        spec->name, o.levels, o.policy, b.V, b.E, b.F, a.V, a.E, a.F,
        reference
            ? "isomorphic"
            : fmt::format("not compared ({} darts; --verify full compares)", after.dart_count()),
        printable(o.out, std::string::npos));
  }
  return 0;
}

}  // namespace

void add_remesh(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<RemeshOptions>();
  auto* cmd =
      app.add_subcommand("remesh", "Apply one of the book's remeshing schemes (docs/schemes.md)");
  std::vector<std::string> names;
  for (const SchemeSpec& s : scheme_catalog()) names.emplace_back(s.name);
  cmd->add_option("--scheme", o->scheme, "the scheme: " + fmt::format("{}", fmt::join(names, ", ")))
      ->required();
  cmd->add_option("--levels", o->levels, "how many times to apply it (default 1)")
      ->check(CLI::Range(1u, 12u));
  cmd->add_option("--policy", o->policy,
                  "face policy of the mesh the program runs on (default implicit)")
      ->check(CLI::IsMember({"implicit", "linear", "balanced", "hybrid"}));
  cmd->add_option("--tension", o->tension,
                  "doo_sabin, doo_sabin_2: the book's tension a (eq. 11.2, 0 < a < 1); default the "
                  "Doo-Sabin coefficients")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--verify", o->verify,
                  "auto (default): counts, validity, and the reference construction up to 20,000 "
                  "darts; full: the reference always; counts: no reference")
      ->check(CLI::IsMember({"auto", "full", "counts"}));
  cmd->add_option("in", o->in, "input mesh (.ops, .off, .obj, .ply, .stl)")->required();
  cmd->add_option("out", o->out, "output file; its extension picks the format")->required();
  add_file_options(cmd, o->repair, o->format, o->force);
  cmd->add_flag("--quiet", o->quiet, "no summary line and no progress");
  cmd->footer(
      "Every scheme is a program of CREATEVERTEX, DELETEVERTEX, INSERTEDGE and DELETEEDGE and "
      "works on every closed orientable mesh (self-loops, 1-gons, 2-gons, point-spheres, any "
      "genus); loop and sqrt3 need triangles and name the first face that is not one. The "
      "result is compacted (dense ids), checked (validity, the count formula, the reference "
      "construction up to a size) and written atomically, never over the input unless --force. "
      "Positions follow the scheme's geometric rule; polygon output cannot hold a self-loop or "
      "a second edge between two vertices (exit 1: write .ops).\n"
      "Exit status: 0 written, 1 a check failed or the result is not representable, 2 usage "
      "or input error (also: holes, a face outside the scheme's domain).");
  cmd->callback([o, &exit_code] { exit_code = run_remesh(*o); });
}

// ---- remesh-diff: the libraries' subdivision methods against the schemes -------------------

namespace {

struct RemeshDiffOptions {
  std::vector<std::string> files;
  bool known = false;
  unsigned random = 0;
  std::uint64_t seed = 1;
  unsigned levels = 1;
  std::string adapters = "cgal,openmesh", schemes, json, report;
  unsigned timeout = 120;
  std::size_t max_faces = 200000;
  bool quiet = false;
};

/// One input of the comparison: its name, its rotations and the same as a polygon soup.
struct DiffInput {
  std::string name;
  RotationSystem rs;
  diff::PolygonSoup soup;
};

/// The polygons of `rs` in breadth-first order over shared edges (face-by-face builders then
/// always add a face next to one they have: fewer temporary non-manifold vertices), with
/// `positions` or, when there are none, points on a seeded sphere.
std::optional<diff::PolygonSoup> soup_of(const RotationSystem& rs, const Positions& positions,
                                         std::uint64_t seed) {
  std::vector<std::vector<Index>> polys;
  try {
    polys = export_polygons(rs, PolygonExport{});
  } catch (const std::invalid_argument&) {
    return std::nullopt;  // a self-loop or a multi-edge: no polygon mesh
  }
  std::map<std::pair<Index, Index>, std::vector<std::size_t>> by_edge;
  for (std::size_t f = 0; f < polys.size(); ++f)
    for (std::size_t i = 0; i < polys[f].size(); ++i) {
      Index a = polys[f][i], b = polys[f][(i + 1) % polys[f].size()];
      by_edge[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  std::vector<bool> seen(polys.size(), false);
  diff::PolygonSoup soup;
  for (std::size_t start = 0; start < polys.size(); ++start) {
    if (seen[start]) continue;
    std::vector<std::size_t> queue{start};
    seen[start] = true;
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const auto& p = polys[queue[q]];
      soup.faces.emplace_back(p.begin(), p.end());
      for (std::size_t i = 0; i < p.size(); ++i) {
        Index a = p[i], b = p[(i + 1) % p.size()];
        for (std::size_t g : by_edge[{std::min(a, b), std::max(a, b)}])
          if (!seen[g]) seen[g] = true, queue.push_back(g);
      }
    }
  }
  const std::size_t n = rs.vertex_count();
  if (positions.size() >= n) {
    soup.positions.assign(positions.begin(), positions.begin() + static_cast<std::ptrdiff_t>(n));
  } else {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> g;
    for (std::size_t i = 0; i < n; ++i) soup.positions.push_back({g(rng), g(rng), g(rng)});
  }
  return soup;
}

/// A random closed polygon mesh of simple polygons (gen::random_polygon_mesh); every other
/// one made of triangles, for Loop and sqrt3.
std::optional<DiffInput> random_input(std::uint64_t seed, bool triangles) {
  const unsigned moves = 5 + static_cast<unsigned>(seed % 60);
  const RotationSystem rs = gen::random_polygon_mesh(seed, moves, triangles);
  auto soup = soup_of(rs, {}, seed);
  if (!soup) return std::nullopt;
  return DiffInput{
      fmt::format("random seed {} ({} moves{})", seed, moves, triangles ? ", triangles" : ""), rs,
      *soup};
}

nlohmann::json outcome_json(const diff::SubdivisionOutcome& r) {
  auto counts = [](const Counts& c) {
    return nlohmann::json{{"V", c.V}, {"E", c.E}, {"F", c.F}, {"C", c.C}, {"G", c.G}};
  };
  nlohmann::json j{{"input", r.input},     {"adapter", r.adapter},
                   {"version", r.version}, {"method", r.method},
                   {"scheme", r.scheme},   {"levels", r.levels},
                   {"outcome", r.outcome}, {"detail", r.detail},
                   {"outside", r.outside}, {"expected", counts(r.expected)}};
  if (r.outside) j["outside_why"] = r.outside_why;
  if (r.outcome == "agrees" || r.outcome == "differs") j["got"] = counts(r.got);
  if (!r.log.empty()) j["log"] = r.log;
  return j;
}

std::string markdown_report(const std::vector<diff::SubdivisionOutcome>& all,
                            const RemeshDiffOptions& o, std::size_t inputs) {
  std::string md = "# The libraries' subdivision against the schemes\n\n";
  md += fmt::format(
      "`topofuzz remesh-diff` (docs/schemes.md, \"The libraries\"): {} inputs, {} level{} each; "
      "every "
      "library result converted back and compared with the topofuzz scheme's program up to "
      "orientation-preserving isomorphism, with the count formula and the library's own checkers. "
      "\"outside\" marks inputs outside the method's documented domain (quoted below).\n\n",
      inputs, o.levels, o.levels == 1 ? "" : "s");
  std::map<std::pair<std::string, std::string>, std::map<std::string, std::size_t>> table;
  std::map<std::pair<std::string, std::string>, std::string> versions;
  for (const auto& r : all) {
    table[{r.method, r.scheme}][(r.outside ? "outside " : "") + r.outcome]++;
    // the library and its version ("OpenMesh 9.0"), not the adapter's mesh type
    const auto second = r.version.find(' ', r.version.find(' ') + 1);
    versions[{r.method, r.scheme}] = r.version.substr(0, second);
  }
  md +=
      "| library method | scheme | agrees | differs | invalid | crash/hang | refused | outside: "
      "agrees | outside: other |\n";
  md += "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& entry : table) {
    const auto& key = entry.first;
    const auto& n = entry.second;
    auto at = [&](const std::string& k) {
      auto it = n.find(k);
      return it == n.end() ? std::size_t{0} : it->second;
    };
    std::size_t outside_other = 0;
    for (const auto& [k, c] : n)
      if (k.rfind("outside ", 0) == 0 && k != "outside agrees") outside_other += c;
    md += fmt::format("| `{}` ({}) | `{}` | {} | {} | {} | {} | {} | {} | {} |\n", key.first,
                      versions[key], key.second, at("agrees"), at("differs"), at("invalid"),
                      at("crash") + at("hang"), at("refused"), at("outside agrees"), outside_other);
  }
  md += "\n## Every result that is not an agreement\n\n";
  std::size_t listed = 0;
  for (const auto& r : all) {
    if (r.outcome == "agrees") continue;
    if (++listed > 200) break;
    md += fmt::format("- **{}** `{}` on {}: {}{}\n", r.outcome, r.method, r.input, r.detail,
                      r.outside ? " (outside the documented domain: " + r.outside_why + ")" : "");
  }
  if (listed == 0) md += "None.\n";
  if (listed > 200) md += "- … (the JSON lists every one)\n";
  return md;
}

int run_remesh_diff(const RemeshDiffOptions& o) {
  if (o.files.empty() && !o.known && o.random == 0) {
    std::cerr << "remesh-diff: no input (give mesh files, --known or --random N)\n";
    return 2;
  }
  std::vector<std::string> wanted;
  for (std::size_t a = 0; a <= o.adapters.size();) {
    const std::size_t b = std::min(o.adapters.find(',', a), o.adapters.size());
    if (b > a) wanted.push_back(o.adapters.substr(a, b - a));
    a = b + 1;
  }
  const NamedAdapters registry = adapter_registry(false);
  NamedAdapters chosen;
  for (const std::string& w : wanted) {
    auto it =
        std::find_if(registry.begin(), registry.end(), [&](const auto& p) { return p.first == w; });
    if (it == registry.end()) {
      std::cerr << "remesh-diff: no adapter '" << printable(w, 80) << "' in this build\n";
      return 2;
    }
    chosen.push_back(*it);
  }
  for (const std::string* out : {&o.json, &o.report})
    if (!out->empty()) try {
        check_output_file(*out, o.files, false);
      } catch (const OutputError& e) {
        std::cerr << "remesh-diff: " << printable(e.what(), std::string::npos) << "\n";
        return 2;
      }
  std::vector<DiffInput> inputs;
  std::size_t skipped = 0;
  for (const std::string& f : o.files) {
    const Loaded l = load(f, false);
    if (l.input_error || !l.valid || !l.mesh || l.holes ||
        l.mesh->rotations().isolated_vertex_count()) {
      ++skipped;  // not a closed polygon mesh without stray vertices: outside every library's
                  // domain here
      continue;
    }
    if (count_faces(l.mesh->rotations()) > o.max_faces) {
      ++skipped;
      continue;
    }
    auto soup = soup_of(l.mesh->rotations(), l.extra.positions, 1);
    if (!soup) {
      ++skipped;
      continue;
    }
    std::string name = f;
    if (const auto slash = name.rfind('/'); slash != std::string::npos)
      name = name.substr(slash + 1);
    inputs.push_back({name, l.mesh->rotations(), *soup});
  }
  if (o.known)
    for (const KnownMesh& km : known_meshes()) {
      ImplicitMesh m;
      apply_script(m, km.script);
      if (m.rotations().isolated_vertex_count()) continue;
      auto soup = soup_of(m.rotations(), {}, 7);
      if (soup) inputs.push_back({"known: " + km.name, m.rotations(), *soup});
    }
  for (unsigned i = 0; i < o.random; ++i)
    if (auto in = random_input(o.seed + i, i % 2 == 1)) inputs.push_back(std::move(*in));
  std::vector<diff::SubdivisionOutcome> all;
  std::size_t not_agreeing = 0;
  for (const DiffInput& in : inputs)
    for (const auto& [name, make] : chosen)
      for (const diff::SubdivisionMethod& m : make()->subdivision_methods()) {
        if (!o.schemes.empty() &&
            ("," + o.schemes + ",").find("," + m.scheme + ",") == std::string::npos)
          continue;
        const SchemeSpec* spec = find_scheme(m.scheme);
        try {
          require_scheme_domain(in.rs, spec->kind);
        } catch (const SchemeDomainError&) {
          continue;  // the scheme itself is not defined there (loop on quads)
        }
        diff::SubdivisionOptions so;
        so.levels = o.levels;
        so.timeout_seconds = o.timeout;
        all.push_back(diff::compare_subdivision(make, m, in.name, in.rs, in.soup, so));
        const auto& r = all.back();
        if (r.outcome != "agrees" && r.outcome != "refused" && !r.outside) ++not_agreeing;
        if (!o.quiet && (r.outcome != "agrees"))
          std::cerr << fmt::format("remesh-diff: {} {}: {} on {}: {}\n",
                                   r.outside ? "outside" : "FINDING", r.outcome, r.method, r.input,
                                   r.detail);
      }
  if (!o.json.empty()) {
    std::string text;
    for (const auto& r : all) text += outcome_json(r).dump() + "\n";
    write_file_atomically(o.json, text);
  }
  if (!o.report.empty()) write_file_atomically(o.report, markdown_report(all, o, inputs.size()));
  std::size_t agree = 0;
  for (const auto& r : all) agree += r.outcome == "agrees";
  std::cout << fmt::format(
      "remesh-diff: {} inputs ({} files skipped: not closed polygon meshes or above --max-faces), "
      "{} comparisons: "
      "{} agree, {} inside the documented domains do not, {} outside\n",
      inputs.size(), skipped, all.size(), agree, not_agreeing,
      std::count_if(all.begin(), all.end(), [](const auto& r) { return r.outside; }));
  return not_agreeing ? 1 : 0;
}

}  // namespace

void add_remesh_diff(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<RemeshDiffOptions>();
  auto* cmd = app.add_subcommand(
      "remesh-diff",
      "Compare the libraries' subdivision methods with the schemes (docs/schemes.md)");
  cmd->add_option("files", o->files, "closed polygon meshes (.off, .obj, .ply, .stl)");
  cmd->add_flag("--known", o->known, "also the book's known meshes that are polygon meshes");
  cmd->add_option("--random", o->random,
                  "also N random closed polygon meshes (every other one triangles)");
  cmd->add_option("--seed", o->seed, "the first random mesh's seed (default 1)");
  cmd->add_option("--levels", o->levels, "levels of each method (default 1)")
      ->check(CLI::Range(1u, 4u));
  cmd->add_option("--adapters", o->adapters, "comma-separated adapters (default cgal,openmesh)");
  cmd->add_option("--schemes", o->schemes, "only the methods of these comma-separated schemes");
  cmd->add_option("--json", o->json, "every comparison as a JSON line in FILE");
  cmd->add_option("--report", o->report,
                  "the summary table and every disagreement as Markdown in FILE");
  cmd->add_option("--timeout", o->timeout, "seconds a library run may take (default 120)");
  cmd->add_option("--max-faces", o->max_faces, "skip inputs with more faces (default 200000)");
  cmd->add_flag("--quiet", o->quiet, "no line per disagreement");
  cmd->footer(
      "Each library method runs in a forked worker (a crash or hang ends only the worker) on a "
      "mesh built face by face from the input; its result is converted back and compared with "
      "the scheme's program up to orientation-preserving isomorphism, with the count formula and "
      "the library's own checkers. Inputs outside a method's documented domain are compared too "
      "and reported as observations.\n"
      "Exit status: 0 every comparison inside the documented domains agrees, 1 one does not, 2 "
      "usage or input error.");
  cmd->callback([o, &exit_code] { exit_code = run_remesh_diff(*o); });
}

}  // namespace topofuzz::cli
