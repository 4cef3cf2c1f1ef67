#!/usr/bin/env python3
"""Real data: every OFF mesh Debian's libcgal-demo ships, checked by `topofuzz check --json`
and by an independent count written here (its own OFF parser and manifold rules, in another
language, sharing nothing with the C++ code). Every field must agree, one JSON line per file,
and the exit code must say whether any file was invalid.

usage: real_data_check.py TOPOFUZZ DATA_TARBALL WORKDIR
"""
import json
import os
import subprocess
import sys
import tarfile


def parse_off(path):
    lines = []
    with open(path, "rb") as f:
        for raw in f.read().decode("latin-1").split("\n"):
            raw = raw.split("#", 1)[0].split()
            if raw:
                lines.append(raw)
    head = lines[0]
    i = 0
    if head[0].endswith("OFF"):
        head = head[1:]
        i = 1
        if not head:
            head = lines[1]
            i = 2
    else:
        i = 1
    nv, nf = int(head[0]), int(head[1])
    faces = []
    for k in range(nf):
        w = lines[i + nv + k]
        n = int(w[0])
        faces.append([int(x) for x in w[1:1 + n]])
    return nv, faces


def independent_count(nv, faces):
    """Strict manifold reading, by dictionaries."""
    for f in faces:
        if not f or any(i < 0 or i >= nv for i in f):
            return None
        if any(f[k] == f[(k + 1) % len(f)] for k in range(len(f))):
            return None
    directed = {}
    for fi, f in enumerate(faces):
        for k in range(len(f)):
            e = (f[k], f[(k + 1) % len(f)])
            if e in directed:
                return None  # inconsistent orientation (or worse)
            directed[e] = fi
    undirected = {}
    for (a, b) in directed:
        undirected.setdefault((min(a, b), max(a, b)), 0)
        undirected[(min(a, b), max(a, b))] += 1
    # boundary: directed edges whose reverse is missing; hole darts are their reverses
    hole_out = {}
    for (a, b) in directed:
        if (b, a) not in directed:
            if b in hole_out:
                return None  # two boundary gaps at b
            hole_out[b] = (b, a)
    # rotation at each vertex: for a corner u->v->w, next(v->u) = v->w; boundary a->b
    # continues with the hole dart leaving a
    nxt = {}
    for f in faces:
        for k in range(len(f)):
            u, v, w = f[k - 1], f[k], f[(k + 1) % len(f)]
            nxt[(v, u)] = (v, w)
    for (a, b) in directed:
        if (b, a) not in directed:
            nxt[(a, b)] = hole_out[a]
    seen = set()
    fans = {}
    for d in nxt:
        if d in seen:
            continue
        fans[d[0]] = fans.get(d[0], 0) + 1
        x = d
        while x not in seen:
            seen.add(x)
            x = nxt[x]
    if any(c > 1 for c in fans.values()):
        return None  # a vertex with more than one fan
    holes = 0
    done = set()
    for d in hole_out.values():
        if d in done:
            continue
        holes += 1
        x = d
        while x not in done:
            done.add(x)
            x = hole_out[x[1]]
    used = {v for f in faces for v in f}
    parent = list(range(nv))

    def find(x):
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    for (a, b) in undirected:
        parent[find(a)] = find(b)
    components = len({find(v) for v in range(nv)})
    point_spheres = nv - len(used)
    edges = len(undirected)
    faces_total = len(faces) + holes + point_spheres
    chi = nv - edges + faces_total
    return {
        "vertices": nv, "edges": edges, "faces": faces_total, "holes": holes,
        "point_spheres": point_spheres, "components": components,
        "euler_characteristic": chi, "genus": components - chi // 2,
    }


def main():
    topofuzz, tarball, work = sys.argv[1:4]
    if not os.path.exists(tarball):
        print(f"missing {tarball}: install Debian's libcgal-demo (scripts/install-deps.sh)")
        return 1
    os.makedirs(work, exist_ok=True)
    with tarfile.open(tarball) as t:
        members = [m for m in t.getmembers() if m.name.startswith("data/meshes/") and m.name.endswith(".off")]
        t.extractall(work, members=members)
    files = sorted(os.path.join(work, m.name) for m in members)
    run = subprocess.run([topofuzz, "check", "--json", *files], capture_output=True, text=True)
    rows = [json.loads(l) for l in run.stdout.splitlines()]
    failures = 0
    if len(rows) != len(files):
        print(f"{len(rows)} JSON lines for {len(files)} files")
        return 1
    any_invalid = False
    for path, row in zip(files, rows):
        name = os.path.basename(path)
        nv, faces = parse_off(path)
        truth = independent_count(nv, faces)
        problems = []
        if row["file"] != path:
            problems.append(f"file is {row['file']}")
        if row["valid"] != (truth is not None):
            problems.append(f"valid is {row['valid']}, the independent count says {truth is not None}")
        if truth is None:
            any_invalid = True
            if not row["problems"]:
                problems.append("invalid without problems")
            for p in row["problems"]:
                if set(p) != {"kind", "line", "message"} or p["line"] <= 0:
                    problems.append(f"malformed problem {p}")
        else:
            for k, v in truth.items():
                if row.get(k) != v:
                    problems.append(f"{k} is {row.get(k)}, the independent count says {v}")
            if row["problems"]:
                problems.append("valid with problems")
        if "shuffled" in name and truth is not None:
            problems.append("a shuffled (badly oriented) soup read as valid")
        if problems:
            failures += 1
            print(f"{name}: " + "; ".join(problems))
    expected_rc = 1 if any_invalid else 0
    if run.returncode != expected_rc:
        print(f"exit code {run.returncode}, expected {expected_rc}")
        failures += 1
    valid = sum(1 for r in rows if r["valid"])
    print(f"{len(files)} CGAL meshes: {valid} valid, {len(files) - valid} invalid; "
          f"max genus {max(r.get('genus', 0) for r in rows)}; {failures} disagreements")
    print(f"{len(files) - failures} passed, {failures} failed")
    return 0 if failures == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
