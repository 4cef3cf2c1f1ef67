// Template part of facing.hpp.
#pragma once

#include <algorithm>
#include <string>

namespace topofuzz {

template <StoredFaces P>
Verdict check_stored_faces(const RotationSystem& rs, const P& faces, const FaceSet* traced,
                           bool against_facing) {
  const std::string oracle = "stored_faces";
  auto fail = [&](const char* rule, std::string msg) {
    return violated(oracle, rule, std::move(msg));
  };
  // A policy that can check its own bookkeeping (the DLFL trees) does so first: a broken
  // tree or a stale record in a dead slot is found where it is, before any query reads it.
  if constexpr (requires { faces.internal_problem(rs); }) {
    if (std::string problem = faces.internal_problem(rs); !problem.empty())
      return fail("policy_internals", std::move(problem));
  }
  // Each live dart is labelled with a live face; count labels per face.
  static thread_local std::vector<std::size_t> labelled;  // reused: no allocation per check
  labelled.assign(faces.face_id_bound(), 0);
  for (Index i = 0; i < rs.dart_id_bound(); ++i) {
    const Dart d{i};
    if (!rs.has_dart(d)) continue;
    const FaceId f = faces.face_of(d);
    if (!faces.has_face(f))
      return fail("dart_has_live_face", "dart " + to_string(d) + " is labelled with dead face " +
                                            to_string(f));
    if (faces.is_point_sphere(f))
      return fail("dart_has_live_face", "dart " + to_string(d) + " is labelled with " +
                                            to_string(f) + ", a point-sphere face");
    ++labelled[f.value];
  }
  FaceSet stored;
  std::size_t live = 0;
  for (Index i = 0; i < faces.face_id_bound(); ++i) {
    const FaceId f{i};
    if (!faces.has_face(f)) continue;
    ++live;
    if (faces.is_point_sphere(f)) {
      const VertexId v = faces.point_sphere_vertex(f);
      if (!rs.has_vertex(v) || !rs.is_isolated(v))
        return fail("point_sphere_is_isolated_vertex",
                    "point-sphere face " + to_string(f) + " names " + to_string(v) +
                        ", which is not a live isolated vertex");
      if (faces.point_sphere_face(v) != f)
        return fail("point_sphere_is_isolated_vertex",
                    "vertex " + to_string(v) + " points to face " +
                        to_string(faces.point_sphere_face(v)) + ", not to its point-sphere " +
                        to_string(f));
      if (faces.degree(f) != 0)
        return fail("degree", "point-sphere face " + to_string(f) + " has degree " +
                                  std::to_string(faces.degree(f)));
      if (against_facing) stored.push_back(CanonicalFace{{}, v.value});
      continue;
    }
    const Dart start = faces.some_dart(f);
    if (!rs.has_dart(start) || faces.face_of(start) != f)
      return fail("representative_on_face",
                  "face " + to_string(f) + " names dart " + to_string(start) +
                      ", which is not on it");
    static thread_local std::vector<Index> walk;  // reused
    walk.clear();
    Dart d = start;
    do {
      if (faces.face_of(d) != f)
        return fail("one_orbit_per_face", "the boundary of " + to_string(f) + " from " +
                                              to_string(start) + " reaches dart " +
                                              to_string(d) + " labelled " +
                                              to_string(faces.face_of(d)));
      walk.push_back(d.value);
      d = rs.phi(d);
    } while (d != start && walk.size() <= rs.dart_count());
    if (walk.size() != labelled[f.value])
      return fail("one_orbit_per_face",
                  "face " + to_string(f) + " labels " + std::to_string(labelled[f.value]) +
                      " darts but its boundary orbit has " + std::to_string(walk.size()));
    if (walk.size() != faces.degree(f))
      return fail("degree", "face " + to_string(f) + " records degree " +
                                std::to_string(faces.degree(f)) + ", its boundary has " +
                                std::to_string(walk.size()) + " darts");
    // A policy that keeps each boundary as a sequence (the DLFL trees) must keep it in
    // boundary order: a rotation of the phi-orbit.
    if constexpr (requires { faces.boundary(rs, f); }) {
      static thread_local std::vector<Dart> seq;  // reused
      if constexpr (requires { faces.boundary(rs, f, seq); })
        faces.boundary(rs, f, seq);
      else
        seq = faces.boundary(rs, f);
      bool in_order = seq.size() == walk.size();
      for (std::size_t k = 0; in_order && k < seq.size(); ++k)
        in_order = rs.phi(seq[k]) == seq[(k + 1) % seq.size()];
      if (!in_order)
        return fail("boundary_order", "face " + to_string(f) + " keeps its " + std::to_string(seq.size()) +
                                          " darts out of boundary order (or not all of them)");
    }
    if (against_facing) stored.push_back(canonical(walk));
  }
  for (Index i = 0; i < rs.vertex_id_bound(); ++i) {
    const VertexId v{i};
    if (rs.has_vertex(v) && rs.is_isolated(v) && !faces.has_face(faces.point_sphere_face(v)))
      return fail("point_sphere_is_isolated_vertex",
                  "isolated vertex " + to_string(v) + " has no point-sphere face");
    if (rs.has_vertex(v) && !rs.is_isolated(v) && faces.point_sphere_face(v).valid())
      return fail("point_sphere_is_isolated_vertex",
                  "vertex " + to_string(v) + " has darts but still names point-sphere face " +
                      to_string(faces.point_sphere_face(v)));
  }
  if (live != faces.face_count())
    return fail("face_count", "policy counts " + std::to_string(faces.face_count()) +
                                  " faces but holds " + std::to_string(live) + " live ids");
  // Every live dart carries a live face whose walk from its representative is exactly the
  // darts labelled with it, and every isolated vertex owns a point-sphere: the stored faces
  // are then Facing's. Comparing the sets as well checks that argument (at the end of each
  // sequence).
  if (!against_facing) return std::nullopt;
  std::sort(stored.begin(), stored.end());
  if (traced) return compare_faces(*traced, stored, oracle, "Facing", "the policy");
  return compare_faces(facing(rs), stored, oracle, "Facing", "the policy");
}

}  // namespace topofuzz
