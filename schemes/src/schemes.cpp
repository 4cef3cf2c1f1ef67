#include "topofuzz/schemes/schemes.hpp"

#include <complex>
#include <numbers>

namespace topofuzz {

namespace {

constexpr SchemeSpec kCatalog[] = {
    {SchemeKind::dual, "dual", "§19 remarks (the dual rotation system); ch. 12",
     "V' = F, E' = E, F' = V", "a vertex per face, an edge across each edge, a face per vertex",
     false},
    {SchemeKind::mid_edge, "mid_edge", "ch. 12 (medial remeshing)",
     "V' = E + P, E' = 2E, F' = V + F - P",
     "a vertex in each edge, joined around each face: a face per old face and per old vertex",
     false},
    {SchemeKind::catmull_clark, "catmull_clark", "§11.3 and ch. 12 (vertex insertion)",
     "V' = V + E + F - P, E' = 4E, F' = 2E + P",
     "edge and face points, each face into quadrilaterals around its face point", false},
    {SchemeKind::doo_sabin, "doo_sabin", "§11.4, remeshing algorithm 1 (§11.5.1)",
     "V' = 2E + P, E' = 4E, F' = V + E + F - P",
     "corner cutting: a face per face, per edge (a quadrilateral) and per vertex", false},
    {SchemeKind::doo_sabin_2, "doo_sabin_2", "§11.4, remeshing algorithm 2 (§11.5.2)",
     "V' = 2E + P, E' = 4E, F' = V + E + F - P",
     "corner cutting by CREATEFACEMANIFOLD, the old mesh kept until the end", false},
    {SchemeKind::vertex_truncation, "vertex_truncation", "ch. 16 (vertex truncation)",
     "V' = 2E + P, E' = 3E, F' = F + V - P", "each vertex cut off by a polygon of its valence",
     false},
    {SchemeKind::loop, "loop", "ch. 12 (Loop subdivision; triangles only)",
     "V' = V + E, E' = 2E + 3T, F' = 4T + P (T = F - P triangles)",
     "every edge split, each triangle into four", true},
    {SchemeKind::sqrt3, "sqrt3", "ch. 12 (sqrt(3) subdivision; triangles only)",
     "V' = V + T, E' = E + 3T, F' = 3T + P (T = F - P triangles)",
     "a vertex in each triangle joined to its corners, every old edge flipped", true},
};
static_assert(std::size(kCatalog) == kSchemeKinds);

using Point = std::array<double, 3>;

Point operator+(Point a, const Point& b) {
  for (int i = 0; i < 3; ++i) a[i] += b[i];
  return a;
}
Point operator*(double s, Point a) {
  for (double& x : a) x *= s;
  return a;
}

/// A vertex cycle like "v0 v1 v2", clipped.
std::string cycle_text(const RotationSystem& rs, Dart d) {
  std::string s;
  std::size_t n = 0;
  rs.for_each_dart_of_face(d, [&](Dart x) {
    if (++n > 12) return;
    if (!s.empty()) s += ' ';
    s += to_string(rs.origin(x));
  });
  if (n > 12) s += " ...";
  return s;
}

}  // namespace

std::span<const SchemeSpec> scheme_catalog() { return kCatalog; }

const SchemeSpec& scheme_spec(SchemeKind kind) { return kCatalog[static_cast<std::size_t>(kind)]; }

const SchemeSpec* find_scheme(std::string_view word) {
  for (const SchemeSpec& s : kCatalog)
    if (s.name == word) return &s;
  return nullptr;
}

SchemeInput read_scheme_input(const RotationSystem& rs) {
  SchemeInput in;
  in.dart_bound = rs.dart_id_bound();
  in.face_of.assign(in.dart_bound, kNoIndex);
  in.phi.assign(in.dart_bound, kNoIndex);
  in.face_darts.reserve(rs.dart_count());
  in.face_start.push_back(0);
  for (Index i = 0; i < in.dart_bound; ++i) {
    const Dart d{i};
    if (!rs.has_dart(d) || in.face_of[i] != kNoIndex) continue;
    const Index f = static_cast<Index>(in.face_start.size() - 1);
    Dart x = d;
    do {
      in.face_of[x.value] = f;
      in.face_darts.push_back(x);
      const Dart y = rs.phi(x);
      in.phi[x.value] = y.value;
      x = y;
    } while (x != d);
    in.face_start.push_back(static_cast<Index>(in.face_darts.size()));
  }
  for (Index e = 0; e < rs.edge_id_bound(); ++e)
    if (rs.has_edge(EdgeId{e})) in.edges.push_back(EdgeId{e});
  for (Index v = 0; v < rs.vertex_id_bound(); ++v)
    if (rs.has_vertex(VertexId{v}) && !rs.is_isolated(VertexId{v}))
      in.vertices.push_back(VertexId{v});
  return in;
}

SchemeGrowth scheme_growth(SchemeKind kind, const SchemeInput& in) {
  const std::size_t E = in.edges.size(), F = in.face_count();
  switch (kind) {
    case SchemeKind::dual:
    case SchemeKind::sqrt3: return {F, 3 * E};  // spokes (2E), flipped edges (E)
    case SchemeKind::mid_edge:
    case SchemeKind::loop: return {E, 4 * E};  // SUBDIV (2 per edge), face polygons (2E)
    case SchemeKind::catmull_clark: return {E + F, 4 * E};      // SUBDIV, spokes (2E)
    case SchemeKind::vertex_truncation: return {2 * E, 6 * E};  // SUBDIV twice, polygons (2E)
    case SchemeKind::doo_sabin: return {2 * E, 8 * E};    // SUBDIV twice, face and vertex polygons
    case SchemeKind::doo_sabin_2: return {2 * E, 4 * E};  // face manifolds (2E), vertex edges (2E)
  }
  return {};
}

void require_scheme_domain(const RotationSystem& rs, SchemeKind kind) {
  const SchemeSpec& spec = scheme_spec(kind);
  if (!spec.triangles_only) return;
  std::vector<bool> seen(rs.dart_id_bound(), false);
  for (Index i = 0; i < rs.dart_id_bound(); ++i) {
    const Dart d{i};
    if (!rs.has_dart(d) || seen[i]) continue;
    std::size_t sides = 0;
    rs.for_each_dart_of_face(d, [&](Dart x) {
      seen[x.value] = true;
      ++sides;
    });
    if (sides != 3)
      throw SchemeDomainError(std::string(spec.name) + " needs triangles: the face of dart " +
                              to_string(d) + " (vertices " + cycle_text(rs, d) + ") has " +
                              std::to_string(sides) + (sides == 1 ? " side" : " sides"));
  }
}

SchemePoints scheme_points(const RotationSystem& rs, const SchemeInput& in, SchemeKind kind,
                           const Positions& pos, const SchemeOptions& options) {
  SchemePoints out;
  auto at = [&](VertexId v) -> Point { return v.value < pos.size() ? pos[v.value] : Point{}; };
  const std::size_t faces = in.face_count();
  std::vector<Point> centroid(faces);
  for (std::size_t f = 0; f < faces; ++f) {
    Point s{};
    for (Dart x : in.face(f)) s = s + at(rs.origin(x));
    centroid[f] = (1.0 / static_cast<double>(in.face(f).size())) * s;
  }
  auto mid = [&](EdgeId e) {
    return 0.5 * (at(rs.origin(Dart::plus(e))) + at(rs.origin(Dart::minus(e))));
  };
  // the neighbours' sum and count per vertex (a loop's other end is the vertex itself)
  auto ring = [&](VertexId v, Point* sum) {
    std::size_t n = 0;
    *sum = Point{};
    rs.for_each_dart_at(v, [&](Dart d) {
      *sum = *sum + at(rs.target(d));
      ++n;
    });
    return n;
  };
  switch (kind) {
    case SchemeKind::dual: out.face = centroid; break;
    case SchemeKind::mid_edge: {
      out.edge.resize(in.dart_bound / 2);
      for (EdgeId e : in.edges) out.edge[e.value] = mid(e);
      break;
    }
    case SchemeKind::catmull_clark: {
      out.face = centroid;
      out.edge.resize(in.dart_bound / 2);
      for (EdgeId e : in.edges) {
        const Point fp =
            centroid[in.face_of[Dart::plus(e).value]] + centroid[in.face_of[Dart::minus(e).value]];
        out.edge[e.value] = 0.5 * mid(e) + 0.25 * fp;
      }
      out.vertex.resize(rs.vertex_id_bound());
      for (VertexId v : in.vertices) {
        Point q{}, r{};
        std::size_t n = 0;
        rs.for_each_dart_at(v, [&](Dart d) {
          q = q + centroid[in.face_of[d.value]];
          r = r + mid(d.edge());
          ++n;
        });
        const double k = static_cast<double>(n);
        out.vertex[v.value] =
            n < 3 ? at(v) : (1.0 / k) * ((1.0 / k) * q + (2.0 / k) * r + (k - 3.0) * at(v));
      }
      break;
    }
    case SchemeKind::doo_sabin:
    case SchemeKind::doo_sabin_2: {
      // c_n = sum_m a_nm v_m with a_nm = w0 + w1 cos(2 pi (n - m) / N) for m != n and a_nn as
      // the scheme says: one complex sum per face gives every cosine sum.
      out.dart.resize(in.dart_bound);
      for (std::size_t f = 0; f < faces; ++f) {
        const auto darts = in.face(f);
        const std::size_t N = darts.size();
        const double n = static_cast<double>(N);
        Point sum{};
        std::array<std::complex<double>, 3> z{};
        for (std::size_t m = 0; m < N; ++m) {
          const Point p = at(rs.origin(darts[m]));
          sum = sum + p;
          const std::complex<double> w =
              std::polar(1.0, -2.0 * std::numbers::pi * static_cast<double>(m) / n);
          for (int i = 0; i < 3; ++i) z[i] += w * p[i];
        }
        for (std::size_t k = 0; k < N; ++k) {
          const Point p = at(rs.origin(darts[k]));
          if (N < 3) {  // a 1-gon or 2-gon: the corner point between the vertex and the centroid
            out.dart[darts[k].value] = 0.5 * (p + centroid[f]);
            continue;
          }
          const std::complex<double> w =
              std::polar(1.0, 2.0 * std::numbers::pi * static_cast<double>(k) / n);
          Point cosine{};  // sum_m cos(2 pi (k - m) / N) v_m
          for (int i = 0; i < 3; ++i) cosine[i] = (w * z[i]).real();
          Point c{};
          if (options.tension) {  // eq. 11.2: a_nn = a, a_nm = (3 + 2 cos)(1 - a) / (3N - 5)
            const double a = *options.tension, s = (1.0 - a) / (3.0 * n - 5.0);
            c = a * p + (3.0 * s) * (sum + (-1.0) * p) + (2.0 * s) * (cosine + (-1.0) * p);
          } else {  // §11.4.1: a_nm = (3 + 2 cos) / 4N, a_nn = 1/4 + 5/4N
            c = 0.25 * p + (3.0 / (4.0 * n)) * sum + (2.0 / (4.0 * n)) * cosine;
          }
          out.dart[darts[k].value] = c;
        }
      }
      break;
    }
    case SchemeKind::vertex_truncation: {
      out.dart.resize(in.dart_bound);
      for (Dart d : in.face_darts) {
        const Point a = at(rs.origin(d)), b = at(rs.target(d));
        out.dart[d.value] = (2.0 / 3.0) * a + (1.0 / 3.0) * b;
      }
      break;
    }
    case SchemeKind::loop: {
      out.edge.resize(in.dart_bound / 2);
      for (EdgeId e : in.edges) {
        // 3/8 of each end, 1/8 of each opposite corner
        const Dart p = Dart::plus(e), q = Dart::minus(e);
        const Point opposite = at(rs.origin(rs.phi_inverse(p))) + at(rs.origin(rs.phi_inverse(q)));
        out.edge[e.value] = 0.75 * mid(e) + 0.125 * opposite;
      }
      out.vertex.resize(rs.vertex_id_bound());
      for (VertexId v : in.vertices) {
        Point s;
        const std::size_t n = ring(v, &s);
        const double k = static_cast<double>(n);
        const double beta = n > 3 ? 3.0 / (8.0 * k) : 3.0 / 16.0;  // Warren's weights
        out.vertex[v.value] = (1.0 - k * beta) * at(v) + beta * s;
      }
      break;
    }
    case SchemeKind::sqrt3: {
      out.face = centroid;
      out.vertex.resize(rs.vertex_id_bound());
      for (VertexId v : in.vertices) {
        Point s;
        const std::size_t n = ring(v, &s);
        const double k = static_cast<double>(n);
        const double alpha = (4.0 - 2.0 * std::cos(2.0 * std::numbers::pi / k)) / 9.0;
        out.vertex[v.value] = (1.0 - alpha) * at(v) + (alpha / k) * s;
      }
      break;
    }
  }
  return out;
}

}  // namespace topofuzz
