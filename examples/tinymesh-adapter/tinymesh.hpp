// tinymesh: a deliberately small half-edge mesh in the style of a third-party library, the
// kind a user brings to topofuzz. It is not part of topofuzz; it only shows how a library is
// put under differential test (tinymesh_adapter.cpp). Half-edges come in pairs (twin = h ^ 1),
// every half-edge has a face, an isolated vertex has no half-edge.
#pragma once

#include <cstddef>
#include <vector>

namespace tinymesh {

struct HalfEdge {
  int to = -1, next = -1, prev = -1, face = -1;
  bool alive = false;
};
struct Vertex {
  int out = -1;  // an outgoing half-edge, -1 when isolated
  bool alive = false;
};
struct Face {
  int half = -1;
  bool alive = false;
};

class Mesh {
 public:
  /// With `plant_bug`, connect() forgets to relabel the absorbed face on a merge: the kind
  /// of slip the differential test exists to catch.
  explicit Mesh(bool plant_bug = false) : bug_(plant_bug) {}

  int add_vertex() {
    vs.push_back(Vertex{-1, true});
    return static_cast<int>(vs.size()) - 1;
  }
  void remove_vertex(int v) { vs[v].alive = false; }
  static int twin(int h) { return h ^ 1; }
  int from(int h) const { return hs[twin(h)].to; }

  /// A new edge from vertex a to vertex b, placed after incoming half-edge `in_a` at a and
  /// `in_b` at b (-1: the vertex is isolated). Returns the half-edge from a to b.
  int connect(int a, int in_a, int b, int in_b) {
    const int h = static_cast<int>(hs.size()), t = h + 1;
    hs.push_back(HalfEdge{b, -1, -1, -1, true});
    hs.push_back(HalfEdge{a, -1, -1, -1, true});
    const int fa = in_a >= 0 ? hs[in_a].face : -1, fb = in_b >= 0 ? hs[in_b].face : -1;
    if (in_a < 0 && in_b < 0 && a == b) {  // a loop on an isolated vertex: two 1-gons
      link(h, h), link(t, t);
      paint(h, new_face()), paint(t, new_face());
    } else if (in_a >= 0 && in_a == in_b) {  // the same corner: t bounds a 1-gon
      const int n = hs[in_a].next;
      link(in_a, h), link(h, n), link(t, t);
      paint(h, fa), paint(t, new_face());
    } else {
      const int na = in_a >= 0 ? hs[in_a].next : h, nb = in_b >= 0 ? hs[in_b].next : t;
      link(in_a >= 0 ? in_a : t, h), link(h, nb), link(in_b >= 0 ? in_b : h, t), link(t, na);
      if (fa >= 0 && fa == fb) {  // split
        paint(h, fa), paint(t, new_face());
      } else {  // merge (an isolated vertex counts as a face without half-edges)
        const int keep = fa >= 0 ? fa : fb >= 0 ? fb : new_face();
        if (bug_ && fa >= 0 && fb >= 0) {
          hs[h].face = hs[t].face = keep;  // BUG: fb's half-edges keep naming fb
        } else {
          paint(h, keep);
        }
        if (fa >= 0 && fb >= 0) fs[fb].alive = false;
      }
    }
    if (in_a < 0) vs[a].out = h;
    if (in_b < 0 && !(in_a < 0 && a == b)) vs[b].out = t;
    return h;
  }

  /// Removes the edge of half-edge h.
  void disconnect(int h) {
    const int t = twin(h), a = from(h), b = hs[h].to, fh = hs[h].face, ft = hs[t].face;
    int rest_a = unlink(h), rest_b = unlink(t);
    if (rest_a == h || rest_a == t) rest_a = -1;
    hs[h].alive = hs[t].alive = false;
    if (fh != ft) {
      const int seed = rest_a >= 0 ? rest_a : rest_b;
      if (seed >= 0)
        paint(seed, fh);
      else
        fs[fh].alive = false;
      fs[ft].alive = false;
    } else if (rest_a < 0 && rest_b < 0) {
      fs[fh].alive = false;
    } else {
      paint(rest_a >= 0 ? rest_a : rest_b, fh);
      if (rest_a >= 0 && rest_b >= 0 && hs[rest_b].face == fh && !on_cycle(rest_a, rest_b))
        paint(rest_b, new_face());
    }
    if (a == b) {
      vs[a].out = rest_b >= 0 ? rest_b : rest_a;
    } else {
      vs[a].out = rest_a;
      vs[b].out = rest_b;
    }
  }

  std::vector<HalfEdge> hs;
  std::vector<Vertex> vs;
  std::vector<Face> fs;

 private:
  void link(int h, int n) { hs[h].next = n, hs[n].prev = h; }
  int new_face() {
    fs.push_back(Face{-1, true});
    return static_cast<int>(fs.size()) - 1;
  }
  void paint(int start, int f) {
    int h = start;
    do hs[h].face = f, h = hs[h].next;
    while (h != start);
    fs[f].half = start;
  }
  bool on_cycle(int start, int x) const {
    int h = start;
    do {
      if (h == x) return true;
      h = hs[h].next;
    } while (h != start);
    return false;
  }
  /// Takes outgoing half-edge `out` out of its vertex's rotation; the next one, or -1.
  int unlink(int out) {
    const int after = hs[twin(out)].next;
    if (after == out) return -1;
    link(hs[out].prev, after);
    return after;
  }
  bool bug_;
};

}  // namespace tinymesh
