#!/usr/bin/env python3
"""The meshes behind the report's scheme pictures: the cube (corpus/seeds/off/cube.off) and a
triangulated torus before and after one level of each scheme, written as OFF files by
`topofuzz remesh` (so every picture is a checked result of the real program).

Usage: scheme_pictures.py TOPOFUZZ OUT_DIR   (make scheme-pictures: reports/schemes/pictures)"""
import math
import os
import subprocess
import sys

CUBE_SCHEMES = ["dual", "mid_edge", "catmull_clark", "doo_sabin", "vertex_truncation"]
TORUS_SCHEMES = CUBE_SCHEMES + ["loop", "sqrt3"]


def torus_off(path, n=12, m=6, big=3.0, small=1.0):
    """A torus of revolution, n x m vertices, every quad split into two triangles."""
    vs = []
    for j in range(m):
        for i in range(n):
            a, b = 2 * math.pi * i / n, 2 * math.pi * j / m
            vs.append(((big + small * math.cos(b)) * math.cos(a), (big + small * math.cos(b)) * math.sin(a),
                       small * math.sin(b)))
    at = lambda i, j: (j % m) * n + (i % n)
    fs = []
    for j in range(m):
        for i in range(n):
            a, b, c, d = at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)
            fs += [(a, b, c), (a, c, d)]
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(vs), len(fs)))
        for v in vs:
            f.write("%.6f %.6f %.6f\n" % v)
        for t in fs:
            f.write("3 %d %d %d\n" % t)


def main():
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    topofuzz, out = sys.argv[1], sys.argv[2]
    here = os.path.dirname(os.path.abspath(__file__))
    cube = os.path.join(here, "..", "..", "corpus", "seeds", "off", "cube.off")
    os.makedirs(out, exist_ok=True)
    torus = os.path.join(out, "torus.off")
    torus_off(torus)
    with open(cube) as f, open(os.path.join(out, "cube.off"), "w") as g:
        g.write(f.read())
    for name, path, schemes in (("cube", cube, CUBE_SCHEMES), ("torus", torus, TORUS_SCHEMES)):
        for s in schemes:
            dst = os.path.join(out, "%s-%s.off" % (name, s))
            r = subprocess.run([topofuzz, "remesh", "--quiet", "--scheme", s, path, dst],
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
            if r.returncode != 0:
                print("scheme_pictures: %s on %s failed: %s" % (s, name, r.stdout), file=sys.stderr)
                return 1
    print("scheme_pictures: %d meshes in %s" % (1 + len(CUBE_SCHEMES) + 1 + len(TORUS_SCHEMES), out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
