// ptrmesh: a small node-based mesh library of the kind topofuzz is meant to test, with bugs
// that can be planted one at a time. Elements are heap nodes named by pointers; every
// vertex keeps its outgoing half-edges in counter-clockwise order (its corner list: the
// corner after out[i] is the gap before out[i+1]); faces are stored, a point-sphere has one.
// It depends on nothing but the standard library: the engine sees it only through its
// adapter (ptrmesh_adapter.hpp).
#pragma once

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace ptrmesh {

/// Bugs that can be planted.
struct Bugs {
  bool stale_corner = false;  ///< deleting a self-loop leaves its second end in the corner list
  bool handle_face = false;   ///< a handle (two faces of one component) keeps the merged-away face
  bool join_face = false;     ///< joining two components paints the face it then deletes
  bool leak = false;          ///< deleting an edge whose ends both become isolated leaks it
  bool use_after_free = false;  ///< deleting a vertex reads it after freeing it
};

struct Vert;
struct Face;
struct Half {
  Vert* from = nullptr;
  Half* twin = nullptr;
  Half* next = nullptr;  ///< successor on its face
  Face* face = nullptr;
};
struct Face {
  Half* half = nullptr;  ///< nullptr: the face of a point-sphere
};
struct Vert {
  std::vector<Half*> out;      ///< counter-clockwise
  Face* point_face = nullptr;  ///< the face of a point-sphere, while out is empty
};

class Mesh {
 public:
  explicit Mesh(Bugs bugs = {}) : bugs_(bugs) {}
  Mesh(const Mesh&) = delete;
  Mesh& operator=(const Mesh&) = delete;
  ~Mesh() {
    for (Vert* v : verts) delete v;
    for (Face* f : faces) delete f;
    for (Half* h : halves) delete h;
  }

  std::vector<Vert*> verts;
  std::vector<Face*> faces;
  std::vector<Half*> halves;

  Vert* add_vertex() {
    auto* v = new Vert;
    v->point_face = new_face(nullptr);
    verts.push_back(v);
    return v;
  }

  void remove_vertex(Vert* v) {
    if (!v->out.empty()) throw std::invalid_argument("remove_vertex: the vertex has edges");
    erase(verts, v);
    Face* f = v->point_face;
    Vert* volatile freed = v;  // volatile: the compiler must not see the planted bug coming
    delete v;
    if (bugs_.use_after_free) f = freed->point_face;  // planted: reads the freed vertex
    erase(faces, f);
    delete f;
  }

  /// A new edge from `a` to `b`; its half-edge leaving `a` goes right after `after_a` in a's
  /// rotation (nullptr: `a` is isolated), likewise at `b`. Returns the half-edge from `a`.
  Half* connect(Vert* a, Half* after_a, Vert* b, Half* after_b) {
    Face* fa = face_of_corner(a, after_a);
    Face* fb = face_of_corner(b, after_b);
    auto* h = new Half;
    auto* t = new Half;
    h->from = a;
    t->from = b;
    h->twin = t;
    t->twin = h;
    halves.push_back(h);
    halves.push_back(t);
    insert_after(a, after_a, h);
    insert_after(b, after_b == after_a && a == b ? h : after_b, t);  // same gap: d, h, t
    relink(a);
    relink(b);
    const bool merge = fa != fb;
    if (merge) {
      Face* keep = fa->half ? fa : fb;
      Face* gone = keep == fa ? fb : fa;
      const bool join = fa->half && fb->half && !same_component(a, b, h);
      paint(h, keep);
      if (join && bugs_.join_face)
        drop_face(keep);  // planted: frees the face it just painted
      else if (!(bugs_.handle_face && fa->half && fb->half && !join))  // planted: keeps both
        drop_face(gone);
    } else {
      paint(h, fa);
      if (!on_cycle(h, t)) paint(t, new_face(t));
    }
    for (Vert* v : {a, b}) v->point_face = nullptr;
    return h;
  }

  /// Removes the edge of `h`.
  void disconnect(Half* h) {
    Half* t = h->twin;
    Vert *a = h->from, *b = t->from;
    Face *fh = h->face, *ft = t->face;
    const bool loop = a == b;
    const bool stale = loop && bugs_.stale_corner && a->out.size() > 2;
    // The cycles that ran through the edge run, once it is gone, through the gaps it leaves:
    // each is entered by the twin of the half-edge before h (or t) in the rotation.
    std::vector<Half*> seeds;
    for (Half* x : {h, t})
      if (Half* p = before(x->from->out, x, h, t)) seeds.push_back(p->twin);
    erase(a->out, h);
    if (!stale) erase(b->out, t);
    std::vector<Half*> rest_b = b->out;
    if (stale) erase(rest_b, t);  // planted: the links are right, the stored list is not
    relink(a, loop ? rest_b : a->out);
    if (!loop) relink(b, rest_b);
    std::vector<Face*> spare = {fh};
    if (ft != fh) spare.push_back(ft);
    std::vector<Half*> painted;
    for (Half* s : seeds) {
      if (std::any_of(painted.begin(), painted.end(), [&](Half* p) { return on_cycle(p, s); }))
        continue;
      Face* f = spare.empty() ? new_face(s) : spare.front();
      if (!spare.empty()) spare.erase(spare.begin());
      paint(s, f);
      painted.push_back(s);
    }
    for (Face* f : spare) drop_face(f);
    for (Vert* v : {a, b})
      if (v->out.empty() && !v->point_face) v->point_face = new_face(nullptr);
    erase(halves, h);
    erase(halves, t);
    if (bugs_.leak && !loop && a->out.empty() && b->out.empty()) return;  // planted: never freed
    delete h;
    delete t;
  }

 private:
  static void erase(auto& list, auto* x) {
    const auto it = std::find(list.begin(), list.end(), x);
    if (it != list.end()) list.erase(it);
  }
  Face* new_face(Half* h) {
    auto* f = new Face{h};
    faces.push_back(f);
    return f;
  }
  void drop_face(Face* f) {
    erase(faces, f);
    delete f;
  }
  /// The face a new edge enters at the corner after `after` (or the point-sphere's face).
  static Face* face_of_corner(Vert* v, Half* after) {
    if (!after) return v->point_face;
    const auto& out = v->out;
    const auto i = std::find(out.begin(), out.end(), after) - out.begin();
    return out[(static_cast<std::size_t>(i) + 1) % out.size()]->face;
  }
  static void insert_after(Vert* v, Half* after, Half* h) {
    auto& out = v->out;
    const auto it = after ? std::find(out.begin(), out.end(), after) + 1 : out.end();
    out.insert(it, h);
  }
  /// next(h) for every h entering `v`: the rotation successor of its twin.
  static void relink(Vert* v) { relink(v, v->out); }
  static void relink(Vert*, const std::vector<Half*>& out) {
    if (out.empty()) return;
    for (std::size_t i = 0; i < out.size(); ++i) out[i]->twin->next = out[(i + 1) % out.size()];
  }
  /// The half-edge before `x` in rotation `out`, skipping `h` and `t`; nullptr if none.
  static Half* before(const std::vector<Half*>& out, Half* x, Half* h, Half* t) {
    const auto n = out.size();
    const std::size_t i =
        static_cast<std::size_t>(std::find(out.begin(), out.end(), x) - out.begin());
    for (std::size_t k = 1; k < n; ++k) {
      Half* p = out[(i + n - k) % n];
      if (p != h && p != t) return p;
    }
    return nullptr;
  }
  static bool on_cycle(Half* start, Half* x) {
    Half* h = start;
    do {
      if (h == x) return true;
      h = h->next;
    } while (h != start);
    return false;
  }
  void paint(Half* start, Face* f) {
    Half* h = start;
    do {
      h->face = f;
      h = h->next;
    } while (h != start);
    f->half = start;
  }
  /// Whether `a` and `b` are connected without the new edge `skip` (and its twin).
  static bool same_component(Vert* a, Vert* b, Half* skip) {
    std::vector<Vert*> todo = {a}, seen = {a};
    while (!todo.empty()) {
      Vert* v = todo.back();
      todo.pop_back();
      if (v == b) return true;
      for (Half* h : v->out) {
        if (h == skip || h == skip->twin) continue;
        Vert* w = h->twin->from;
        if (std::find(seen.begin(), seen.end(), w) == seen.end()) {
          seen.push_back(w);
          todo.push_back(w);
        }
      }
    }
    return false;
  }

  Bugs bugs_;
};

}  // namespace ptrmesh
