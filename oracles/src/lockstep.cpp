#include "topofuzz/oracles/lockstep.hpp"

#include <algorithm>
#include <stdexcept>

#include "topofuzz/oracles/checked_mesh.hpp"
#include "topofuzz/oracles/compaction.hpp"
#include "topofuzz/oracles/postconditions.hpp"

namespace topofuzz {

namespace {

/// Throws the violation unless a rule mutant disables the rule (then the run goes on).
void fail(const char* oracle, const char* rule, const std::string& message) {
  if (!rule_disabled(oracle, rule)) throw OracleFailure(Violation{oracle, rule, message});
}

std::string n(std::size_t x) { return std::to_string(x); }

}  // namespace

Lockstep::Lockstep(const std::vector<std::string>& policies, LockstepOptions options)
    : options_(options) {
  for (const std::string& p : policies) {
    if (p == "implicit")
      implicit_.emplace();
    else if (p == "linear")
      linear_.emplace();
    else if (p == "balanced")
      balanced_.emplace();
    else if (p == "hybrid")
      hybrid_.emplace();
    else
      throw std::invalid_argument("unknown face policy '" + p +
                                  "' (implicit, linear, balanced, hybrid)");
  }
  if (!implicit_ && !linear_ && !balanced_ && !hybrid_)
    throw std::invalid_argument("no face policy chosen");
}

const RotationSystem& Lockstep::rotations() const {
  if (implicit_) return implicit_->rotations();
  if (linear_) return linear_->rotations();
  if (balanced_) return balanced_->rotations();
  return hybrid_->rotations();
}

template <class F>
void Lockstep::each(F&& f) {
  if (implicit_) f(*implicit_);
  if (linear_) f(*linear_);
  if (balanced_) f(*balanced_);
  if (hybrid_) f(*hybrid_);
}

template <class F>
void Lockstep::each_stored(F&& f) {
  if (linear_) f(*linear_);
  if (balanced_) f(*balanced_);
  if (hybrid_) f(*hybrid_);
}

// ---- rejections ---------------------------------------------------------------------------

namespace {

/// The error code the argument checks give `op` on `rs` (nullopt: valid).
std::optional<ErrorCode> precheck(const RotationSystem& rs, const Op& op) {
  switch (op.kind) {
    case OpKind::create_vertex: return std::nullopt;
    case OpKind::delete_vertex:
      if (auto bad = rs.check_vertex(op.vertex)) return bad;
      if (!rs.is_isolated(op.vertex)) return ErrorCode::vertex_not_isolated;
      return std::nullopt;
    case OpKind::insert_edge:
      if (auto bad = rs.check_corner(op.c1)) return bad;
      if (auto bad = rs.check_corner(op.c2)) return bad;
      if (rs.edge_ids_exhausted()) return ErrorCode::id_space_exhausted;
      return std::nullopt;
    case OpKind::delete_edge: return rs.check_edge(op.edge);
  }
  return std::nullopt;
}

/// The non-throwing kernel call for `op`.
template <class M>
std::optional<ErrorCode> try_op(M& m, const Op& op) {
  switch (op.kind) {
    case OpKind::create_vertex: (void)m.create_vertex(); return std::nullopt;
    case OpKind::delete_vertex: return m.try_delete_vertex(op.vertex);
    case OpKind::insert_edge: return m.try_insert_edge(op.c1, op.c2);
    case OpKind::delete_edge: return m.try_delete_edge(op.edge);
  }
  return std::nullopt;
}

/// The TopologyError the throwing kernel API gives a rejected `op` (its message names the
/// element), built from the const argument checks: nothing is applied.
[[noreturn]] void throw_rejection(const RotationSystem& rs, const Op& op, ErrorCode code) {
  switch (op.kind) {
    case OpKind::delete_vertex:
      rs.require_vertex(op.vertex);
      throw TopologyError(code, "cannot delete vertex " + to_string(op.vertex) + ": it has " +
                                    std::to_string(rs.valence(op.vertex)) +
                                    " darts (delete its edges first)");
    case OpKind::insert_edge:
      rs.require_corner(op.c1);
      rs.require_corner(op.c2);
      break;
    case OpKind::delete_edge: rs.require_edge(op.edge); break;
    case OpKind::create_vertex: break;
  }
  throw TopologyError(code,
                      to_string(op) + " was rejected (" + std::string(error_code_name(code)) + ")");
}

}  // namespace

std::optional<ErrorCode> Lockstep::rejection(const Op& op) {
  const std::optional<ErrorCode> pre = precheck(rotations(), op);
  if (!pre) return std::nullopt;
  if (!options_.checked) return pre;
  std::optional<ErrorCode> first;
  bool accepted = false;
  each([&](auto& mesh) {
    auto& saved = std::get<std::decay_t<decltype(mesh)>>(saved_);
    saved = mesh;  // copy-assignment: reuses the saved mesh's storage
    const std::optional<ErrorCode> code = try_op(mesh, op);
    if (!code) {
      accepted = true;
      return;
    }
    if (!first) first = code;
    if (!(mesh == saved))
      fail("lockstep", "rejection_changes_nothing",
           to_string(op) + " was rejected by the " +
               std::string(std::decay_t<decltype(mesh)>::FacePolicyType::name) + " policy (" +
               std::string(error_code_name(*code)) + ") but changed the mesh");
  });
  bool model_rejects = false;
  try {
    switch (op.kind) {
      case OpKind::create_vertex: (void)model_.create_vertex(); break;
      case OpKind::delete_vertex: model_.delete_vertex(static_cast<int>(op.vertex.value)); break;
      case OpKind::insert_edge: (void)model_.insert_edge(to_gap(op.c1), to_gap(op.c2)); break;
      case OpKind::delete_edge: model_.delete_edge(static_cast<int>(op.edge.value)); break;
    }
  } catch (const model::ModelError&) {
    model_rejects = true;
  }
  if (accepted)
    fail("lockstep", "same_verdict",
         to_string(op) + ": " +
             (first ? "some policies rejected it, others accepted it"
                    : std::string("the kernel accepted it")) +
             (model_rejects ? ", the adjacency model rejected it"
                            : ", the argument checks reject it"));
  if (!model_rejects)
    fail("lockstep", "same_verdict",
         to_string(op) + ": the kernel rejected it (" +
             std::string(error_code_name(first.value_or(*pre))) +
             "), the adjacency model accepted it");
  if (accepted || !model_rejects)  // a rule mutant let it through: the meshes may differ now
    throw TopologyError(ErrorCode::precondition_failed,
                        to_string(op) + " was accepted against its checks");
  return first.value_or(*pre);
}

// ---- local helpers ------------------------------------------------------------------------

std::size_t Lockstep::trace(Dart seed, Dart other, bool* contains) {
  const std::size_t count = trace_degree(rotations(), seed, other, contains);
  visits_ += count;
  return count;
}

void Lockstep::record_rotation(VertexId v, std::vector<Index>& out) {
  out.clear();
  const RotationSystem& rs = rotations();
  const Dart start = rs.first_dart(v);
  if (!start.valid()) return;
  Dart d = start;
  do {
    out.push_back(d.value);
    const Dart after = rs.next(d);
    if (rs.prev(after) != d)
      fail("rotation_system", "prev_inverts_next",
           "prev(next(" + to_string(d) + ")) is " + to_string(rs.prev(after)) + " at " +
               to_string(v));
    d = after;
  } while (d != start && d.valid() && out.size() <= rs.dart_count());
  visits_ += out.size();
}

// True when the rotation at `v` in `rs` is `expected` up to where it starts.
bool Lockstep::same_rotation(const RotationSystem& rs, VertexId v,
                             const std::vector<Index>& expected) {
  const Dart start = rs.first_dart(v);
  if (!start.valid()) return expected.empty() && rs.has_vertex(v);
  const auto at = std::find(expected.begin(), expected.end(), start.value);
  if (at == expected.end()) return false;
  std::size_t i = static_cast<std::size_t>(at - expected.begin());
  Dart d = start;
  for (std::size_t k = 0; k < expected.size(); ++k) {
    if (d.value != expected[i]) return false;
    i = i + 1 == expected.size() ? 0 : i + 1;
    d = rs.next(d);
  }
  visits_ += expected.size();
  return d == start && rs.valence(v) == expected.size();
}

void Lockstep::check_running_counts(const char* what) {
  const RotationSystem& rs = rotations();
  const auto sz = [](auto x) { return static_cast<long long>(x); };
  if (sz(rs.vertex_count()) != running_.V || sz(rs.edge_count()) != running_.E ||
      model_.vertex_count() != running_.V || model_.edge_count() != running_.E)
    fail("postcondition", "counts",
         std::string(what) + " should give V=" + std::to_string(running_.V) +
             " E=" + std::to_string(running_.E) + ", the kernel has V=" + n(rs.vertex_count()) +
             " E=" + n(rs.edge_count()) + " and the model V=" +
             std::to_string(model_.vertex_count()) + " E=" + std::to_string(model_.edge_count()));
  each_stored([&](auto& m) {
    if (sz(m.faces().face_count()) != running_.F)
      fail("postcondition", "counts",
           std::string(what) + " should give F=" + std::to_string(running_.F) + ", the " +
               std::string(std::decay_t<decltype(m)>::FacePolicyType::name) + " policy counts " +
               n(m.faces().face_count()));
  });
}

// The rotation and valence at `v` in every policy and in the model, and each stored policy's
// point-sphere record for it.
void Lockstep::check_vertex_local(VertexId v, const char* what) {
  const RotationSystem& rs = rotations();
  record_rotation(v, buffer_);
  if (rs.valence(v) != buffer_.size())
    fail("rotation_system", "valence",
         std::string(what) + ": vertex " + to_string(v) + " records valence " + n(rs.valence(v)) +
             ", its rotation has " + n(buffer_.size()) + " darts");
  each([&](auto& m) {
    if (&m.rotations() != &rs && !same_rotation(m.rotations(), v, buffer_))
      fail("lockstep", "same_policies",
           std::string("the policies' rotations at ") + to_string(v) + " disagree after " + what);
  });
  const bool same = same_model_rotation(rs, model_, v);
  visits_ += buffer_.size();
  if (!same)
    fail("model", "same_rotations",
         std::string(what) + ": the rotation at " + to_string(v) +
             " differs between the adjacency model and the kernel");
  const bool isolated = rs.is_isolated(v);
  FaceId reference{};
  bool have_reference = false;
  each_stored([&](auto& m) {
    const auto& faces = m.faces();
    const FaceId f = faces.point_sphere_face(v);
    const char* name = std::decay_t<decltype(m)>::FacePolicyType::name.data();
    if (isolated && (!faces.has_face(f) || !faces.is_point_sphere(f) ||
                     faces.point_sphere_vertex(f) != v || faces.degree(f) != 0))
      fail("stored_faces", "point_sphere_is_isolated_vertex",
           std::string(what) + ": isolated vertex " + to_string(v) + " has no point-sphere face " +
               "naming it in the " + name + " policy");
    if (!isolated && f.valid())
      fail("stored_faces", "point_sphere_is_isolated_vertex",
           std::string(what) + ": vertex " + to_string(v) + " has darts but still names " +
               "point-sphere face " + to_string(f) + " in the " + name + " policy");
    if (!have_reference) {
      reference = f;
      have_reference = true;
    } else if (f != reference) {
      fail("lockstep", "same_face_ids",
           std::string("the stored policies name the point-sphere of ") + to_string(v) +
               " differently after " + what);
    }
  });
}

// Each stored policy along the face of `seed` (traced degree `degree`): one live face id on
// every dart, that face's recorded degree, its representative on the walk, and the same id in
// every stored policy.
void Lockstep::check_face_local(Dart seed, std::size_t degree, const char* what) {
  if (!seed.valid() || (!linear_ && !balanced_ && !hybrid_)) return;
  const RotationSystem& rs = rotations();
  FaceId reference{};
  bool have_reference = false;
  each_stored([&](auto& m) {
    const auto& faces = m.faces();
    const char* name = std::decay_t<decltype(m)>::FacePolicyType::name.data();
    const FaceId f = faces.face_of(seed);
    if (!faces.has_face(f) || faces.is_point_sphere(f))
      fail("stored_faces", "dart_has_live_face",
           std::string(what) + ": dart " + to_string(seed) + " is labelled " + to_string(f) +
               ", not a live polygon face, in the " + name + " policy");
    const Dart rep = faces.some_dart(f);
    bool rep_seen = false;
    std::size_t walked = 0;
    Dart d = seed;
    do {
      if (faces.face_of(d) != f)
        fail("stored_faces", "one_orbit_per_face",
             std::string(what) + ": the boundary of " + to_string(f) + " from " + to_string(seed) +
                 " reaches dart " + to_string(d) + " labelled " + to_string(faces.face_of(d)) +
                 " in the " + name + " policy");
      rep_seen = rep_seen || d == rep;
      ++walked;
      d = rs.phi(d);
    } while (d != seed && d.valid() && walked <= rs.dart_count());
    visits_ += walked;
    if (faces.degree(f) != degree)
      fail("stored_faces", "degree",
           std::string(what) + ": face " + to_string(f) + " records degree " + n(faces.degree(f)) +
               ", its boundary has " + n(degree) + " darts in the " + name + " policy");
    if (!rep_seen)
      fail("stored_faces", "representative_on_face",
           std::string(what) + ": face " + to_string(f) + " names dart " + to_string(rep) +
               ", which is not on it, in the " + name + " policy");
    if (!have_reference) {
      reference = f;
      have_reference = true;
    } else if (f != reference) {
      fail("lockstep", "same_face_ids",
           std::string("the stored policies name the face of ") + to_string(seed) +
               " differently after " + what);
    }
  });
}

void Lockstep::after_operator() {
  ++operators_;
  ++since_full_;
  if (options_.check_every != 0 && since_full_ >= options_.check_every)
    check_whole(options_.check_every == 1 ? SharedLevel{true, true, false}
                                          : SharedLevel{false, false, false});
}

// ---- the operators --------------------------------------------------------------------------

VertexId Lockstep::create_vertex() {
  VertexId v{};
  bool first = true;
  each([&](auto& m) {
    const VertexId x = m.create_vertex();
    if (first) {
      v = x;
      first = false;
    } else if (x != v && options_.checked) {
      fail("lockstep", "same_ids", "CREATEVERTEX made different vertex ids in two policies");
    }
  });
  if (!options_.checked) {
    ++operators_;
    return v;
  }
  if (model_.create_vertex() != static_cast<int>(v.value))
    fail("lockstep", "same_ids",
         "CREATEVERTEX made " + to_string(v) + " in the kernel, another id in the model");
  running_.V += 1;
  running_.F += 1;
  running_.X += 1;
  check_running_counts("CREATEVERTEX");
  check_vertex_local(v, "CREATEVERTEX");
  after_operator();
  return v;
}

void Lockstep::delete_vertex(VertexId v) {
  const RotationSystem& rs = rotations();
  if (rs.check_vertex(v) || !rs.is_isolated(v))
    if (const auto code = rejection(Op::delete_vertex(v)))
      throw_rejection(rs, Op::delete_vertex(v), *code);
  each([&](auto& m) {
    try {
      m.delete_vertex(v);
    } catch (const TopologyError& e) {
      fail("lockstep", "same_verdict",
           "DELETEVERTEX " + to_string(v) + ": the kernel rejected it (" + e.what() +
               "), the argument checks accept it");
      throw;
    }
  });
  if (!options_.checked) {
    ++operators_;
    return;
  }
  try {
    model_.delete_vertex(static_cast<int>(v.value));
  } catch (const model::ModelError& e) {
    fail("lockstep", "same_verdict",
         "DELETEVERTEX " + to_string(v) + ": the kernel accepted it, the adjacency model " +
             "rejected it (" + e.what() + ")");
  }
  running_.V -= 1;
  running_.F -= 1;
  running_.X -= 1;
  check_running_counts("DELETEVERTEX");
  each_stored([&](auto& m) {
    if (m.faces().point_sphere_face(v).valid())
      fail("stored_faces", "point_sphere_is_isolated_vertex",
           "DELETEVERTEX " + to_string(v) + ": the deleted vertex still names a point-sphere " +
               "face in the " + std::string(std::decay_t<decltype(m)>::FacePolicyType::name) +
               " policy");
  });
  after_operator();
}

InsertResult Lockstep::insert_edge(Corner c1, Corner c2) {
  const RotationSystem& rs = rotations();
  if (rs.check_corner(c1) || rs.check_corner(c2) || rs.edge_ids_exhausted())
    if (const auto code = rejection(Op::insert_edge(c1, c2)))
      throw_rejection(rs, Op::insert_edge(c1, c2), *code);
  const char* what = "INSERTEDGE";
  const auto apply = [&](auto& m) -> InsertResult {
    try {
      return m.insert_edge(c1, c2);
    } catch (const TopologyError& e) {
      fail("lockstep", "same_verdict",
           "INSERTEDGE " + to_string(c1) + " " + to_string(c2) + ": the kernel rejected it (" +
               e.what() + "), the argument checks accept it");
      throw;
    }
  };
  if (!options_.checked) {
    InsertResult r{};
    bool first = true;
    each([&](auto& m) {
      const InsertResult x = apply(m);
      if (first) r = x, first = false;
    });
    ++operators_;
    return r;
  }
  // Before: the touched vertices' rotations and the case, predicted by tracing the corners'
  // faces.
  const VertexId u = rs.corner_vertex(c1), w = rs.corner_vertex(c2);
  if (options_.verify_inverse) {
    record_rotation(u, before_u_);
    record_rotation(w, before_w_);
  }
  const Dart s1 = corner_seed(rs, c1), s2 = corner_seed(rs, c2);
  bool same = false;
  std::size_t d1 = 0, d2 = 0;
  if (c1.is_vertex() || c2.is_vertex()) {
    same = c1 == c2;
    d1 = trace(s1, Dart{}, nullptr);
    d2 = trace(s2, Dart{}, nullptr);
  } else {
    d1 = trace(s1, s2, &same);
    d2 = same ? d1 : trace(s2, Dart{}, nullptr);
  }
  // A point-sphere meeting another face joins two components; otherwise two faces merging
  // make a handle or join components, which only a search can tell (run when asked).
  InsertCase truth = same                                 ? InsertCase::split_face
                     : (c1.is_vertex() || c2.is_vertex()) ? InsertCase::join_components
                                                          : InsertCase::merge_faces;
  // Apply.
  InsertResult r{};
  bool first = true;
  bool resolve = options_.check_every == 1 && truth == InsertCase::merge_faces;
  InsertCase kinds[4];
  std::size_t policies = 0;
  each([&](auto& m) {
    const InsertResult x = apply(m);
    if (first) {
      r = x;
      first = false;
    } else if (x.edge != r.edge) {
      fail("lockstep", "same_ids", "INSERTEDGE made different edge ids in two policies");
    }
    kinds[policies++] = x.kind;
    if (x.kind == InsertCase::add_handle || x.kind == InsertCase::join_components) resolve = true;
  });
  try {
    const int id = model_.insert_edge(to_gap(c1), to_gap(c2));
    if (id != static_cast<int>(r.edge.value))
      fail("lockstep", "same_ids",
           "INSERTEDGE " + to_string(c1) + " " + to_string(c2) + " made edge " + n(r.edge.value) +
               " in the kernel, " + std::to_string(id) + " in the model");
  } catch (const model::ModelError& e) {
    fail("lockstep", "same_verdict",
         "INSERTEDGE " + to_string(c1) + " " + to_string(c2) +
             ": the kernel accepted it, the adjacency model rejected it (" + e.what() + ")");
  }
  if (resolve && truth == InsertCase::merge_faces)
    truth = connected_without(rotations(), u, w, r.edge) ? InsertCase::add_handle
                                                         : InsertCase::join_components;
  for (std::size_t i = 0; i < policies; ++i)
    if (!compatible(kinds[i], truth))
      fail("postcondition", "reported_case",
           "INSERTEDGE " + to_string(c1) + " " + to_string(c2) + " is a " +
               std::string(to_string(truth)) + " but a policy reported " +
               std::string(to_string(kinds[i])));
  // After: counts, the reported case, the degrees of the faces made, the touched vertices and
  // faces, the inverse.
  running_.E += 1;
  if (same) {
    running_.F += 1;
  } else {
    running_.F -= 1;
    running_.X -= 1;
  }
  const auto op_text = [&] { return "INSERTEDGE " + to_string(c1) + " " + to_string(c2); };
  check_running_counts(what);
  const Dart plus = Dart::plus(r.edge), minus = Dart::minus(r.edge);
  bool together = false;
  const std::size_t dp = trace(plus, minus, &together);
  if (same) {
    const std::size_t dm = trace(minus, Dart{}, nullptr);
    if (together || dp + dm != d1 + 2)
      fail("postcondition", "split_degrees",
           op_text() + " split a face of degree " + n(d1) + " into faces of degree " + n(dp) +
               " and " + n(dm) + (together ? " (the same face)" : ""));
    check_face_local(plus, dp, what);
    check_face_local(minus, dm, what);
  } else {
    if (!together || dp != d1 + d2 + 2)
      fail("postcondition", "merge_degree",
           op_text() + " merged faces of degree " + n(d1) + " and " + n(d2) + " into degree " +
               n(dp) + (together ? "" : " (k+ and k- on different faces)"));
    check_face_local(plus, dp, what);
  }
  check_vertex_local(u, what);
  if (w != u) check_vertex_local(w, what);
  if (options_.verify_inverse) {
    scratch_.assign(rotations());
    if (scratch_.try_delete_edge(r.edge))
      fail("inverse", "same_rotations", op_text() + ": DELETEEDGE of the new edge was rejected");
    if (!same_rotation(scratch_.rotations(), u, before_u_) ||
        !same_rotation(scratch_.rotations(), w, before_w_))
      fail("inverse", "same_rotations",
           op_text() + " then DELETEEDGE " + n(r.edge.value) +
               " does not restore the rotations at " + to_string(u) + " and " + to_string(w));
    if (scratch_.edge_count() + 1 != rotations().edge_count())
      fail("inverse", "same_rotations", op_text() + " then DELETEEDGE: wrong edge count");
  }
  after_operator();
  return r;
}

DeleteResult Lockstep::delete_edge(EdgeId e) {
  const RotationSystem& rs = rotations();
  if (rs.check_edge(e))
    if (const auto code = rejection(Op::delete_edge(e)))
      throw_rejection(rs, Op::delete_edge(e), *code);
  const char* what = "DELETEEDGE";
  const auto apply = [&](auto& m) -> DeleteResult {
    try {
      return m.delete_edge(e);
    } catch (const TopologyError& x) {
      fail("lockstep", "same_verdict",
           "DELETEEDGE " + n(e.value) + ": the kernel rejected it (" + x.what() +
               "), the argument checks accept it");
      throw;
    }
  };
  if (!options_.checked) {
    DeleteResult r{};
    bool first = true;
    each([&](auto& m) {
      const DeleteResult x = apply(m);
      if (first) r = x, first = false;
    });
    ++operators_;
    return r;
  }
  const Dart plus = Dart::plus(e), minus = Dart::minus(e);
  const VertexId u = rs.origin(plus), w = rs.origin(minus);
  if (options_.verify_inverse) {
    record_rotation(u, before_u_);
    record_rotation(w, before_w_);
  }
  // k-, k+ side by side in a rotation with other darts: re-inserting gives the loop reversed
  const bool reversed_loop = u == w && rs.next(minus) == plus && rs.valence(u) > 2;
  bool same = false;
  const std::size_t dplus = trace(plus, minus, &same);
  const std::size_t dminus = same ? dplus : trace(minus, Dart{}, nullptr);
  const bool pendant = (u != w && (rs.valence(u) == 1 || rs.valence(w) == 1));
  DeleteCase truth = !same     ? DeleteCase::merge_faces
                     : pendant ? DeleteCase::split_component
                               : DeleteCase::split_face;
  bool resolve = options_.check_every == 1 && truth == DeleteCase::split_face;
  DeleteResult r{};
  bool first = true;
  DeleteCase kinds[4];
  std::size_t policies = 0;
  each([&](auto& m) {
    const DeleteResult x = apply(m);
    if (first) {
      r = x;
      first = false;
    } else if (!(x.left_plus == r.left_plus) || !(x.left_minus == r.left_minus)) {
      fail("lockstep", "same_policies",
           "DELETEEDGE " + n(e.value) + ": the policies report different corners left behind");
    }
    kinds[policies++] = x.kind;
    if (x.kind == DeleteCase::remove_handle || x.kind == DeleteCase::split_component)
      resolve = true;
  });
  try {
    model_.delete_edge(static_cast<int>(e.value));
  } catch (const model::ModelError& x) {
    fail("lockstep", "same_verdict",
         "DELETEEDGE " + n(e.value) +
             ": the kernel accepted it, the adjacency model rejected it (" + x.what() + ")");
  }
  if (resolve && truth == DeleteCase::split_face)
    truth = connected_without(rotations(), u, w, e) ? DeleteCase::remove_handle
                                                    : DeleteCase::split_component;
  for (std::size_t i = 0; i < policies; ++i) {
    const DeleteCase k = kinds[i];
    if (!compatible(k, truth))
      fail("postcondition", "reported_case",
           "DELETEEDGE " + n(e.value) + " is a " + std::string(to_string(truth)) +
               " but a policy reported " + std::string(to_string(k)));
  }
  running_.E -= 1;
  if (same) {
    running_.F += 1;
    running_.X += 1;
  } else {
    running_.F -= 1;
  }
  check_running_counts(what);
  const RotationSystem& now = rotations();
  const Dart a = corner_seed(now, r.left_plus), b = corner_seed(now, r.left_minus);
  bool together = false;
  const std::size_t da = trace(a, b, &together);
  if (!same) {
    const std::size_t expect = dplus + dminus - 2;
    const bool same_face = (a.valid() && together) || r.left_plus == r.left_minus;
    if (da != expect || !same_face)
      fail("postcondition", "merge_degree",
           "DELETEEDGE " + n(e.value) + " merged faces of degree " + n(dplus) + " and " +
               n(dminus) + " into degree " + n(da) +
               (same_face ? "" : " (its corners on different faces)"));
    check_face_local(a, da, what);
  } else {
    const std::size_t db = trace(b, Dart{}, nullptr);
    const bool distinct = !(a.valid() && together) && !(r.left_plus == r.left_minus);
    if (!distinct || da + db + 2 != dplus)
      fail("postcondition", "split_degrees",
           "DELETEEDGE " + n(e.value) + " split a face of degree " + n(dplus) +
               " into faces of degree " + n(da) + " and " + n(db) +
               (distinct ? "" : " (the same face)"));
    check_face_local(a, da, what);
    check_face_local(b, db, what);
  }
  check_vertex_local(u, what);
  if (w != u) check_vertex_local(w, what);
  if (options_.verify_inverse) {
    scratch_.assign(now);
    InsertResult again{};
    if (scratch_.try_insert_edge(r.left_plus, r.left_minus, &again))
      fail("inverse", "same_rotations",
           "DELETEEDGE " + n(e.value) + ": INSERTEDGE at the corners it left was rejected");
    // the re-inserted edge stands for e: rename its darts (swapped for a reversed loop)
    const Index p2 = Dart::plus(again.edge).value, m2 = Dart::minus(again.edge).value;
    const Index to_p = reversed_loop ? minus.value : plus.value;
    const Index to_m = reversed_loop ? plus.value : minus.value;
    auto rename = [&](std::vector<Index>& list) {
      for (Index& x : list) {
        if (x == to_p || x == to_m) x = x == to_p ? p2 : m2;  // before's darts of e → again's
      }
    };
    rename(before_u_);
    rename(before_w_);
    if (!same_rotation(scratch_.rotations(), u, before_u_) ||
        !same_rotation(scratch_.rotations(), w, before_w_))
      fail("inverse", "same_rotations",
           "DELETEEDGE " + n(e.value) + " then INSERTEDGE at the corners it left does not " +
               "restore the rotations at " + to_string(u) + " and " + to_string(w));
  }
  after_operator();
  return r;
}

// ---- whole-mesh checks ----------------------------------------------------------------------

Renaming Lockstep::compact() {
  if (!options_.checked) {
    std::optional<Renaming> first;
    each([&](auto& m) {
      Renaming r = m.compact();
      if (!first) first = std::move(r);
    });
    (void)model_.compact();
    return *first;
  }
  // each stored policy's face ids before, to find them on the renamed darts after
  std::size_t k = 0;
  each_stored([&](auto& m) { record_face_ids(m.rotations(), m.faces(), face_ids_[k++]); });
  std::optional<Renaming> first;
  each([&](auto& m) {
    Renaming r = m.compact();
    if (!first)
      first = std::move(r);
    else if (!(r == *first))
      fail("compaction", "same_renaming",
           std::string("compact() renumbers differently in the ") +
               std::string(std::decay_t<decltype(m)>::FacePolicyType::name) +
               " policy than in the first");
  });
  const model::AdjacencyModel::Renumbering m = model_.compact();
  if (auto v = check_compaction(*first, m, rotations())) throw OracleFailure(*v);
  k = 0;
  each_stored([&](auto& mesh) {
    const char* name = std::decay_t<decltype(mesh)>::FacePolicyType::name.data();
    if (auto v = check_face_ids_kept(face_ids_[k++], *first, mesh.faces(), name))
      throw OracleFailure(*v);
  });
  // every record moved: the whole-mesh oracles at the level of a K-check (the model's
  // rotations, compacted by its own code, against the kernel's among them); the exports wait
  // for the end of the sequence as after any operator
  check_whole(options_.check_every == 1 ? SharedLevel{true, true, false}
                                        : SharedLevel{false, false, false});
  return *first;
}

void Lockstep::check_now() { check_whole(SharedLevel{}); }

void Lockstep::check_whole(SharedLevel level) {
  since_full_ = 0;
  if (!options_.checked) return;
  ++full_checks_;
  const RotationSystem& rs = rotations();
  each([&](auto& m) {
    if (!(m.rotations() == rs))
      fail("lockstep", "same_policies",
           std::string("the rotation arrays of the ") +
               std::string(std::decay_t<decltype(m)>::FacePolicyType::name) +
               " policy differ from the first policy's");
  });
  SharedTruth truth;
  if (auto v = check_shared(rs, model_, truth, level, &exports_)) throw OracleFailure(*v);
  bool first = true;  // component_count() reads only the rotations, equal in every policy
  each([&](auto& m) {
    if (auto v = check_policy(m, truth, first)) throw OracleFailure(*v);
    first = false;
  });
  if (linear_ && balanced_ && !same_face_ids(rs, linear_->faces(), balanced_->faces()))
    fail("lockstep", "same_face_ids", "linear and balanced name faces differently");
  if (linear_ && hybrid_ && !same_face_ids(rs, linear_->faces(), hybrid_->faces()))
    fail("lockstep", "same_face_ids", "linear and hybrid name faces differently");
  const Counts& t = truth.totals;
  if (t.V != running_.V || t.E != running_.E || t.F != running_.F || t.C - t.G != running_.X)
    fail("postcondition", "counts",
         "the operators since the last whole check should give V=" + std::to_string(running_.V) +
             " E=" + std::to_string(running_.E) + " F=" + std::to_string(running_.F) +
             " C-G=" + std::to_string(running_.X) + ", the mesh has " + to_string(t));
  running_ = Running{t.V, t.E, t.F, t.C - t.G};
  last_was_complete_ = level.facing && level.exports && level.stored_sets;
}

void Lockstep::finish() {
  if (since_full_ > 0 || full_checks_ == 0 || !last_was_complete_) check_now();
}

}  // namespace topofuzz
