#include "topofuzz/diff/builders.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <set>

#include "internal.hpp"
#include "topofuzz/composite/composite.hpp"
#include "topofuzz/diff/compare.hpp"
#include "topofuzz/diff/native.hpp"
#include "topofuzz/formats/manifold.hpp"
#include "topofuzz/formats/output.hpp"
#include "topofuzz/oracles/validity.hpp"
#include "worker.hpp"

namespace topofuzz::diff {

void BuilderStats::add(const BuilderStats& o) {
  soups += o.soups;
  outside += o.outside;
  strict_valid += o.strict_valid;
  built_whole += o.built_whole;
  order_refusals += o.order_refusals;
  rejected_invalid += o.rejected_invalid;
  accepted_invalid += o.accepted_invalid;
  failures += o.failures;
  for (const auto& [why, n] : o.outside_reasons) outside_reasons[why] += n;
}

namespace {

using Rng = std::mt19937_64;

std::size_t below(Rng& rng, std::size_t n) {
  return n == 0 ? 0 : std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
}

/// The strict reading of a soup.
SoupManifold strict_reading(const PolygonSoup& soup) {
  Soup s;
  s.positions = soup.positions;
  s.faces = soup.faces;
  for (std::size_t i = 0; i < soup.faces.size(); ++i) s.face_lines.push_back(static_cast<int>(i) + 1);
  s.format = "off";
  return analyse_soup(s);
}

/// The faces and border loops of a valid strict reading, as vertex cycles (point-spheres for
/// the vertices no face uses).
std::vector<VertexCycle> strict_cycles(const SoupManifold& m) {
  const RotationSystem rs = bulk_build(m);
  HoleFlags holes;
  for (std::size_t d = 0; d < m.hole_dart.size(); ++d)
    if (m.hole_dart[d]) holes.set_face(rs, Dart{static_cast<Index>(d)}, true);
  return vertex_cycles(rs, holes);
}

/// The faces and border loops a library holds (its view must be a valid structure), with its
/// vertex indices.
std::vector<VertexCycle> view_cycles(const HalfEdgeView& v) {
  std::vector<VertexCycle> out;
  std::vector<bool> seen(v.next.size(), false);
  for (std::size_t h = 0; h < v.next.size(); ++h) {
    if (seen[h]) continue;
    std::vector<Index> vertices;
    for (int x = static_cast<int>(h); !seen[x]; x = v.next[x]) {
      seen[x] = true;
      vertices.push_back(static_cast<Index>(v.origin[x]));
    }
    VertexCycle c = vertex_cycle(std::move(vertices));
    c.hole = v.face[h] == HalfEdgeView::kBorder;
    out.push_back(std::move(c));
  }
  for (std::size_t x = 0; x < v.vertex_out.size(); ++x)
    if (v.vertex_out[x] < 0) out.push_back(vertex_cycle({static_cast<Index>(x)}, true));
  std::sort(out.begin(), out.end());
  return out;
}

std::string cycle_text(const VertexCycle& c) {
  std::string s = c.hole ? "border (" : c.point_sphere ? "point-sphere (" : "face (";
  for (std::size_t i = 0; i < c.vertices.size(); ++i)
    s += (i ? " " : "") + std::to_string(c.vertices[i]);
  return s + ")";
}

/// The first difference of two sorted cycle lists, "" when equal.
std::string cycles_difference(const std::vector<VertexCycle>& expected,
                              const std::vector<VertexCycle>& actual, std::string& expected_text) {
  std::vector<VertexCycle> missing, extra;
  std::set_difference(expected.begin(), expected.end(), actual.begin(), actual.end(),
                      std::back_inserter(missing));
  std::set_difference(actual.begin(), actual.end(), expected.begin(), expected.end(),
                      std::back_inserter(extra));
  if (missing.empty() && extra.empty()) return "";
  expected_text = missing.empty() ? std::string("no such face or border")
                                  : cycle_text(missing.front()) +
                                        (missing.size() > 1 ? fmt::format(" and {} more", missing.size() - 1) : "");
  return extra.empty() ? std::string("no ") + expected_text
                       : cycle_text(extra.front()) +
                             (extra.size() > 1 ? fmt::format(" and {} more", extra.size() - 1) : "");
}

PolygonSoup without_face(const PolygonSoup& soup, std::size_t i) {
  PolygonSoup s = soup;
  s.faces.erase(s.faces.begin() + static_cast<std::ptrdiff_t>(i));
  return s;
}

}  // namespace

nlohmann::json build_json(const SoupBuild& b) {
  nlohmann::json verdicts = nlohmann::json::array();
  for (const LibraryVerdict& v : b.verdicts)
    verdicts.push_back({{"check", v.check}, {"valid", v.valid}, {"message", v.message}});
  const HalfEdgeView& m = b.mesh;
  return {{"added", b.added},
          {"read", b.read},
          {"origin", m.origin},
          {"next", m.next},
          {"twin", m.twin},
          {"face", m.face},
          {"vertex_out", m.vertex_out},
          {"face_halfedge", m.face_halfedge},
          {"reported", {m.reported_vertices, m.reported_edges, m.reported_faces}},
          {"verdicts", verdicts}};
}

SoupBuild build_of(const nlohmann::json& j) {
  SoupBuild b;
  b.added = j.at("added").get<std::vector<bool>>();
  b.read = j.at("read");
  b.mesh.origin = j.at("origin").get<std::vector<int>>();
  b.mesh.next = j.at("next").get<std::vector<int>>();
  b.mesh.twin = j.at("twin").get<std::vector<int>>();
  b.mesh.face = j.at("face").get<std::vector<int>>();
  b.mesh.vertex_out = j.at("vertex_out").get<std::vector<int>>();
  b.mesh.face_halfedge = j.at("face_halfedge").get<std::vector<int>>();
  b.mesh.reported_vertices = j.at("reported").at(0);
  b.mesh.reported_edges = j.at("reported").at(1);
  b.mesh.reported_faces = j.at("reported").at(2);
  for (const auto& v : j.at("verdicts"))
    b.verdicts.push_back(LibraryVerdict{v.at("check"), v.at("valid"), v.at("message")});
  return b;
}

std::string soup_polygon_problem(const PolygonSoup& soup) {
  const long long n = static_cast<long long>(soup.positions.size());
  for (std::size_t k = 0; k < soup.faces.size(); ++k) {
    const std::vector<long long>& f = soup.faces[k];
    for (long long i : f)
      if (i < 0 || i >= n) return fmt::format("face {} names vertex {}, which the soup does not have", k, i);
    if (f.size() < 3) return fmt::format("face {} has {} vertices (a polygon has three or more)", k, f.size());
    std::vector<long long> sorted = f;
    std::sort(sorted.begin(), sorted.end());
    if (const auto it = std::adjacent_find(sorted.begin(), sorted.end()); it != sorted.end())
      return fmt::format("face {} names vertex {} twice (not a simple polygon)", k, *it);
  }
  return "";
}

std::string soup_off(const PolygonSoup& soup, const std::string& comment) {
  std::string s = "OFF\n";
  if (!comment.empty()) {
    std::size_t from = 0;
    while (from < comment.size()) {
      const std::size_t to = comment.find('\n', from);
      s += "# " + comment.substr(from, to - from) + "\n";
      if (to == std::string::npos) break;
      from = to + 1;
    }
  }
  s += fmt::format("{} {} 0\n", soup.positions.size(), soup.faces.size());
  for (const auto& p : soup.positions) s += fmt::format("{} {} {}\n", p[0], p[1], p[2]);
  for (const auto& f : soup.faces) {
    s += std::to_string(f.size());
    for (long long i : f) s += " " + std::to_string(i);
    s += "\n";
  }
  return s;
}

SoupCase soup_case(std::uint64_t seed, std::uint64_t index, bool triangles_only) {
  Rng rng(seed * 0x9E3779B97F4A7C15ull + index * 0xD1B54A32D192ED03ull + 0x50u);
  SoupCase c;
  const unsigned steps = static_cast<unsigned>(below(rng, 9));
  std::string start;
  const std::pair<RotationSystem, HoleFlags> surface =
      random_polygon_surface(rng(), steps, &start, triangles_only);
  const RotationSystem& rs = surface.first;  // (clang 14 cannot capture structured bindings)
  const HoleFlags& holes = surface.second;
  c.mesh = fmt::format("{} + {} steps", start, steps);
  // Vertices numbered at random, each at a distinct position.
  std::vector<Index> live;
  for (Index v = 0; v < rs.vertex_id_bound(); ++v)
    if (rs.has_vertex(VertexId{v})) live.push_back(v);
  std::shuffle(live.begin(), live.end(), rng);
  std::vector<long long> number(rs.vertex_id_bound(), -1);
  for (std::size_t i = 0; i < live.size(); ++i) number[live[i]] = static_cast<long long>(i);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (std::size_t i = 0; i < live.size(); ++i)
    c.soup.positions.push_back({static_cast<double>(i), unit(rng), unit(rng)});
  // The faces (holes are border loops, not faces), each from a random first corner.
  std::vector<Index> face_of(rs.dart_id_bound(), kNoIndex);
  std::vector<Dart> first;
  for (Index d = 0; d < rs.dart_id_bound(); ++d) {
    if (!rs.has_dart(Dart{d}) || face_of[d] != kNoIndex || holes.is_hole(Dart{d})) continue;
    const Index f = static_cast<Index>(first.size());
    first.push_back(Dart{d});
    rs.for_each_dart_of_face(Dart{d}, [&](Dart x) { face_of[x.value] = f; });
  }
  std::vector<std::size_t> order;
  std::vector<bool> used(first.size(), false);
  c.order = below(rng, 2) ? "grown" : "shuffled";
  if (c.order == "grown") {  // breadth first over shared edges, a random face first
    std::vector<std::size_t> unused(first.size());
    for (std::size_t i = 0; i < unused.size(); ++i) unused[i] = i;
    std::shuffle(unused.begin(), unused.end(), rng);
    for (std::size_t root : unused) {
      if (used[root]) continue;
      used[root] = true;
      for (std::size_t at = order.size(), q = (order.push_back(root), at); q < order.size(); ++q)
        rs.for_each_dart_of_face(first[order[q]], [&](Dart x) {
          const Index g = face_of[x.rev().value];
          if (g != kNoIndex && !used[g]) {
            used[g] = true;
            order.push_back(g);
          }
        });
    }
  } else {
    for (std::size_t i = 0; i < first.size(); ++i) order.push_back(i);
    std::shuffle(order.begin(), order.end(), rng);
  }
  for (std::size_t f : order) {
    std::vector<long long> face;
    rs.for_each_dart_of_face(first[f], [&](Dart x) { face.push_back(number[rs.origin(x).value]); });
    std::rotate(face.begin(), face.begin() + static_cast<std::ptrdiff_t>(below(rng, face.size())),
                face.end());
    c.soup.faces.push_back(std::move(face));
  }
  if (below(rng, 2) == 0 || c.soup.faces.empty()) return c;
  c.defect = kSoupDefects[below(rng, std::size(kSoupDefects))];
  auto& faces = c.soup.faces;
  const std::size_t j = below(rng, faces.size());
  auto new_vertex = [&] {
    c.soup.positions.push_back({static_cast<double>(c.soup.positions.size()), unit(rng), unit(rng)});
    return static_cast<long long>(c.soup.positions.size() - 1);
  };
  auto insert_face = [&](std::vector<long long> f) {
    faces.insert(faces.begin() + static_cast<std::ptrdiff_t>(below(rng, faces.size() + 1)), std::move(f));
  };
  if (c.defect == std::string("reversed_face")) {
    std::reverse(faces[j].begin(), faces[j].end());
  } else if (c.defect == std::string("face_on_used_edge")) {
    const std::vector<long long> f = faces[j];
    const long long w = new_vertex();
    insert_face({f[0], f[1], w});
  } else if (c.defect == std::string("fan_at_vertex")) {
    const long long v = faces[j][0];
    const long long w1 = new_vertex(), w2 = new_vertex();
    insert_face({v, w1, w2});
  } else if (c.defect == std::string("repeated_vertex")) {
    faces[j].insert(faces[j].begin() + 1, faces[j][0]);
  } else if (c.defect == std::string("vertex_twice")) {
    faces[j].insert(faces[j].begin() + 2, faces[j][0]);
  } else if (c.defect == std::string("duplicate_face")) {
    insert_face(faces[j]);
  } else if (c.defect == std::string("missing_face")) {
    faces.erase(faces.begin() + static_cast<std::ptrdiff_t>(j));
  } else if (c.defect == std::string("two_sided_face")) {
    faces[j].resize(2);
  } else if (c.defect == std::string("index_out_of_range")) {
    faces[j][below(rng, faces[j].size())] = static_cast<long long>(c.soup.positions.size());
  }
  return c;
}

SoupVerdict judge_soup(const AdapterFactory& make, const SoupBuilder& builder,
                       const PolygonSoup& soup, const BuilderOptions& o) {
  SoupVerdict v;
  const SoupManifold strict = strict_reading(soup);
  v.strict_valid = strict.valid;
  v.strict_problem = strict.valid ? "" : strict.problems.front().kind;
  v.outside_why = make()->soup_precondition(builder.name, soup, v.strict_problem);
  v.outside = !v.outside_why.empty();
  Event base;
  base.op = "build";
  base.route = builder.name;
  if (v.outside)
    base.expected = fmt::format(
        "outside the builder's documented preconditions ({}): a refusal or a mesh, not a crash",
        v.outside_why);
  // The build, in a worker.
  std::optional<SoupBuild> built;
  std::string thrown;
  if (o.isolate) {
    const WorkerExit w = run_worker(
        [&](int fd) {
          nlohmann::json j;
          try {
            j = build_json(make()->build_soup(builder.name, soup));
          } catch (const std::exception& ex) {
            j = {{"exception", ex.what()}};
          }
          write_all(fd, j.dump() + "\n");
        },
        o.timeout_seconds);
    if (w.signal != 0 || w.exit_status != 0 || w.output.empty() || w.output.back() != '\n') {
      Event e = death_event(w, o.timeout_seconds, "in the builder");
      e.op = base.op;
      e.route = base.route;
      if (v.outside) {
        e.kind = "precondition_crash";
        e.expected = base.expected;
      }
      v.event = e;
      return v;
    }
    const nlohmann::json j = nlohmann::json::parse(w.output);
    if (j.contains("exception"))
      thrown = j.at("exception");
    else
      built = build_of(j);
  } else {
    try {
      built = make()->build_soup(builder.name, soup);
    } catch (const std::exception& ex) {
      thrown = ex.what();
    }
  }
  if (v.outside) {
    // Only a crash, or a structure left broken, counts there.
    if (built)
      if (const Verdict bad = validate_half_edge(to_structure(built->mesh))) {
        Event e = base;
        e.kind = "outside_domain_corruption";
        e.check = "structure";
        e.rule = bad->rule;
        e.actual = bad->to_string();
        v.event = std::move(e);
      }
    return v;
  }
  auto fail = [&](std::string kind, std::string check, std::string rule, std::string expected,
                  std::string actual) {
    Event e = base;
    e.kind = std::move(kind);
    e.check = std::move(check);
    e.rule = std::move(rule);
    e.expected = std::move(expected);
    e.actual = std::move(actual);
    v.event = std::move(e);
    return v;
  };
  if (!built)
    return fail("exception", "builder", "", "the builder returns", "threw: " + thrown);
  const SoupBuild& b = *built;
  // The library's structure must be a valid half-edge structure, whatever it accepted.
  if (const Verdict bad = validate_half_edge(to_structure(b.mesh)))
    return fail("disagreement", "structure", bad->rule, "a valid half-edge structure",
                bad->to_string());
  const std::vector<VertexCycle> have = view_cycles(b.mesh);
  if (builder.reads_file) {
    if (!strict.valid) {
      // Only a reader whose domain takes such files gets here: it reads what the strict
      // reader rejects (a finding, which the classification may call the library's
      // convention), or refuses it.
      if (!b.read) {
        v.rejected_invalid = true;
        return v;
      }
      v.accepted_invalid = true;
      return fail("accepts_invalid", "reader", v.strict_problem, "the reader reports failure",
                  fmt::format("read as {} vertices, {} edges, {} faces", b.mesh.vertex_out.size(),
                              b.mesh.origin.size() / 2, b.mesh.face_halfedge.size()));
    }
    if (!b.read)
      return fail("rejects_valid_soup", "reader", "", "the soup is read (a 2-manifold with boundary)",
                  "the reader reports failure");
    std::string expected;
    const std::string diff = cycles_difference(strict_cycles(strict), have, expected);
    if (!diff.empty()) return fail("disagreement", "faces", "face_cycle", expected, diff);
    v.built_whole = true;
  } else {
    PolygonSoup accepted;
    accepted.positions = soup.positions;
    for (std::size_t i = 0; i < soup.faces.size() && i < b.added.size(); ++i)
      if (b.added[i]) accepted.faces.push_back(soup.faces[i]);
    if (b.mesh.vertex_out.size() != soup.positions.size())
      return fail("disagreement", "counts", "V", fmt::format("{} vertices", soup.positions.size()),
                  fmt::format("{} vertices", b.mesh.vertex_out.size()));
    const SoupManifold made = strict_reading(accepted);
    if (!made.valid)
      return fail("accepts_invalid", "faces", made.problems.front().kind,
                  "the faces made form a 2-manifold with boundary",
                  "the strict reader: " + made.problems.front().message);
    std::string expected;
    const std::string diff = cycles_difference(strict_cycles(made), have, expected);
    if (!diff.empty()) return fail("disagreement", "faces", "face_cycle", expected, diff);
    // A refused face whose addition keeps a 2-manifold with boundary.
    PolygonSoup before;
    before.positions = soup.positions;
    bool all = true;
    for (std::size_t i = 0; i < soup.faces.size() && i < b.added.size(); ++i) {
      before.faces.push_back(soup.faces[i]);
      if (b.added[i]) continue;
      all = false;
      if (strict_reading(before).valid)
        return fail("refuses_valid_face", "faces", "keeps_a_manifold",
                    fmt::format("face {} is made: with the {} faces made before it, it forms a "
                                "2-manifold with boundary",
                                i, accepted.faces.size()),
                    "the builder refused it");
      before.faces.pop_back();
      if (strict.valid) v.order_refusal = true;
    }
    if (!strict.valid) {
      (all ? v.accepted_invalid : v.rejected_invalid) = true;
      if (all)  // every face made, so the soup itself would be a 2-manifold
        return fail("accepts_invalid", "faces", v.strict_problem, "a face refused",
                    "every face made");
      return v;
    }
    v.built_whole = all;
    if (!all) return v;
  }
  // A valid surface built whole: the library's own checkers must agree.
  for (const LibraryVerdict& lv : b.verdicts)
    if (!lv.valid)
      return fail("validator_rejects_valid", lv.check, "", "valid: the soup is a polygon mesh the "
                  "strict reader reads, built whole", lv.message);
  return v;
}

BuilderCampaign run_builder_campaign(const AdapterFactory& make, const BuilderOptions& o,
                                     std::uint64_t soups, double max_seconds,
                                     const std::vector<FindingRule>& policy) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  BuilderCampaign c;
  std::vector<SoupBuilder> builders;
  bool triangles_only = false;
  {
    std::unique_ptr<Adapter> a = make();
    c.adapter = a->name();
    c.version = a->version();
    builders = a->soup_builders();
    triangles_only = a->capabilities().triangles_only;
  }
  std::filesystem::create_directories(o.work_dir);
  const std::string off_path = (std::filesystem::path(o.work_dir) / (c.adapter + "-soup.off")).string();
  const std::string shrink_path =
      (std::filesystem::path(o.work_dir) / (c.adapter + "-shrink.off")).string();
  std::set<std::string> signatures;
  for (std::uint64_t index = 0; soups == 0 || index < soups; ++index) {
    if (max_seconds > 0 && elapsed() >= max_seconds) break;
    SoupCase sc = soup_case(o.seed, index, triangles_only);
    sc.soup.off_path = off_path;
    write_file_atomically(off_path, soup_off(sc.soup));
    ++c.soups;
    for (const SoupBuilder& builder : builders) {
      BuilderStats& st = c.stats[builder.name];
      ++st.soups;
      const SoupVerdict v = judge_soup(make, builder, sc.soup, o);
      if (v.outside) {
        ++st.outside;
        ++st.outside_reasons[v.outside_why];
      } else {
        st.strict_valid += v.strict_valid;
        st.built_whole += v.built_whole;
        st.order_refusals += v.order_refusal;
        st.rejected_invalid += v.rejected_invalid;
        st.accepted_invalid += v.accepted_invalid;
      }
      if (!v.event) continue;
      ++st.failures;
      const std::string sig = v.event->signature(c.adapter);
      if (!signatures.insert(sig).second) continue;
      // Shrink: faces removed, from the last one, while the same signature comes out.
      const auto shrink_start = Clock::now();
      PolygonSoup small = sc.soup;
      small.off_path = shrink_path;
      Event event = *v.event;
      for (bool progress = true; progress;) {
        progress = false;
        for (std::size_t i = small.faces.size(); i-- > 0;) {
          if (small.faces.size() <= 1) break;
          PolygonSoup candidate = without_face(small, i);
          write_file_atomically(shrink_path, soup_off(candidate));
          const SoupVerdict x = judge_soup(make, builder, candidate, o);
          if (x.event && x.event->signature(c.adapter) == sig) {
            small = std::move(candidate);
            event = *x.event;
            progress = true;
          }
        }
      }
      Finding f;
      f.signature = sig;
      f.library = c.adapter;
      f.version = c.version;
      f.event = event;
      f.id = fmt::format("{}-builder-{}-{}", f.library, f.event.kind, hex8(sig));
      f.sequence = index;
      f.original_statements = sc.soup.faces.size();
      f.statements = small.faces.size();
      f.seconds_to_find = elapsed();
      f.sequences_to_find = c.soups;
      f.seconds_to_shrink = std::chrono::duration<double>(Clock::now() - shrink_start).count();
      f.shapes = {sc.mesh, sc.defect.empty() ? std::string("valid soup") : sc.defect, sc.order};
      f.replay = fmt::format("topofuzz builders --against {} --builder '{}' --replay THIS_FILE",
                             c.adapter, builder.name);
      classify_finding(f, policy);
      classify_outside_domain(f);
      f.ops = soup_off(small, fmt::format("{} ({})\n{}: {} {} {}\nexpected: {}\nactual: {}\n"
                                          "from soup {} ({}, {}, {}), {} faces shrunk to {}",
                                          f.id, f.classification, builder.name, f.event.kind,
                                          f.event.check, f.event.rule, f.event.expected,
                                          f.event.actual, index, sc.mesh,
                                          f.shapes[1], sc.order, f.original_statements,
                                          f.statements));
      c.findings.push_back(std::move(f));
    }
  }
  c.seconds = elapsed();
  return c;
}

std::string builders_report_md(const std::vector<BuilderCampaign>& runs, const BuilderOptions& o) {
  std::string md = fmt::format(
      "# Builders and readers\n\nRandom polygon soups (`topofuzz builders`, seed {}) fed to each "
      "library's face-by-face builders and file readers, judged against topofuzz's strict reader "
      "(docs/builders.md). Half of the soups are valid polygon meshes with boundary, listed in a "
      "grown or a shuffled order; the other half carry one defect: {}.\n",
      o.seed, [] {
        std::string s;
        for (const char* d : kSoupDefects) s += (s.empty() ? "`" : ", `") + std::string(d) + "`";
        return s;
      }());
  for (const BuilderCampaign& c : runs) {
    md += fmt::format("\n## {} ({})\n\n{} soups in {:.1f} s, {} findings.\n\n", c.adapter, c.version,
                      c.soups, c.seconds, c.findings.size());
    md += "| builder | soups | outside its preconditions | valid soups | built whole | refused "
          "in order (documented) | invalid soups refused | invalid soups accepted | failures "
          "|\n|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& [name, s] : c.stats)
      md += fmt::format("| `{}` | {} | {} | {} | {} | {} | {} | {} | {} |\n", name, s.soups,
                        s.outside, s.strict_valid, s.built_whole, s.order_refusals,
                        s.rejected_invalid, s.accepted_invalid, s.failures);
    bool any = false;
    for (const auto& [name, s] : c.stats)
      for (const auto& [why, n] : s.outside_reasons) {
        if (!any) md += "\nOutside the builders' documented preconditions:\n\n";
        any = true;
        md += fmt::format("- `{}` ({}×): {}\n", name, n, why);
      }
    for (const Finding& f : c.findings)
      md += fmt::format("\n### `{}` ({})\n\n{} {} {} by `{}` ({})\n\n- expected: {}\n- actual: {}\n"
                        "{}\n```\n{}```\n",
                        f.id, f.classification, f.event.kind, f.event.check, f.event.rule,
                        f.event.route, fmt::format("{}", fmt::join(f.shapes, ", ")),
                        f.event.expected, f.event.actual,
                        f.explanation.empty() ? "" : "\n" + f.explanation + "\n", f.ops);
  }
  return md;
}

}  // namespace topofuzz::diff
