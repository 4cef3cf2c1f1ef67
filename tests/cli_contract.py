#!/usr/bin/env python3
"""The command line against contracts.md §3 and §4: exit codes, FILE:LINE diagnostics on
stderr, JSON Lines, replay naming the failing statement, convert round trips.

usage: cli_contract.py TOPOFUZZ PROJECT_DIR
"""
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402


def run(*args):
    return subprocess.run([TOPOFUZZ, *args], capture_output=True, text=True)


TOPOFUZZ, PROJECT = sys.argv[1], sys.argv[2]
work = tempfile.mkdtemp()


def write(name, text):
    path = os.path.join(work, name)
    with open(path, "w") as f:
        f.write(text)
    return path


good = write("good.ops", "topofuzz-ops 1\nV\nE v0 v0\n? V=1 E=1 F=2 C=1 G=0\n")
bad = write("bad.ops", "topofuzz-ops 1\nV\nE v0 v1\n")
mismatch = write("mismatch.ops", "topofuzz-ops 1\nV\n? F=2\n")
syntax = write("syntax.ops", "topofuzz-ops 1\nV\nQ 1\n")
cube = write("cube.off", "OFF\n8 6 12\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
             "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n")
bowtie = write("bowtie.off", "OFF\n5 2 0\n0 0 0\n1 0 0\n0 1 0\n-1 0 0\n0 -1 0\n3 0 1 2\n3 0 3 4\n")

r = run("replay", good)
check("replay good exits 0", r.returncode == 0, r.stderr)
r = run("replay", bad)
check("replay bad statement exits 2", r.returncode == 2, r.returncode)
check("replay names FILE:LINE", r.stderr.startswith(f"{bad}:3: "), r.stderr)
r = run("replay", mismatch)
check("replay mismatch exits 1", r.returncode == 1, r.returncode)
check("replay mismatch names FILE:LINE", r.stderr.startswith(f"{mismatch}:3: "), r.stderr)
r = run("replay", syntax)
check("replay syntax error exits 2", r.returncode == 2 and r.stderr.startswith(f"{syntax}:3: "), r.stderr)
r = run("replay", os.path.join(work, "missing.ops"))
check("replay missing file exits 2", r.returncode == 2 and "cannot open" in r.stderr, r.stderr)

r = run("check", "--json", good, cube, bowtie)
rows = [json.loads(l) for l in r.stdout.splitlines()]
check("check --json: one line per file", len(rows) == 3, r.stdout)
check("check --json: exit 1 when a file is invalid", r.returncode == 1, r.returncode)
keys = {"file", "valid", "vertices", "edges", "faces", "holes", "point_spheres", "components",
        "euler_characteristic", "genus", "problems"}
check("check --json: keys", keys <= set(rows[1]), rows[1])
check("check --json: cube counts",
      (rows[1]["vertices"], rows[1]["edges"], rows[1]["faces"], rows[1]["genus"]) == (8, 12, 6, 0), rows[1])
check("check --json: bowtie invalid", rows[2]["valid"] is False and rows[2]["problems"][0]["kind"] == "non_manifold_vertex", rows[2])
check("check: diagnostics FILE:LINE on stderr", f"{bowtie}:8: non_manifold_vertex" in r.stderr, r.stderr)
r = run("check", "--repair", "--json", bowtie)
row = json.loads(r.stdout)
check("check --repair makes a manifold", r.returncode == 0 and row["valid"] and row["vertices"] == 5, r.stdout)
r = run("check", cube)
check("check readable default", r.returncode == 0 and "valid V=8 E=12 F=6" in r.stdout, r.stdout)
r = run("check", syntax)
check("check malformed exits 2", r.returncode == 2, r.returncode)
r = run("check")
check("check without files is a usage error", r.returncode == 2, r.returncode)
r = run("frobnicate")
check("unknown subcommand is a usage error", r.returncode == 2, r.returncode)
for sub in ("check", "replay", "convert", "demo", "fuzz", "mutants", "remesh"):
    r = run(sub, "--help")
    check(f"{sub} --help", r.returncode == 0 and "Usage" in r.stdout, r.stdout[:200])

out_ops = os.path.join(work, "cube.ops")
r = run("convert", cube, out_ops)
check("convert off -> ops", r.returncode == 0, r.stderr)
r = run("replay", out_ops)
check("converted .ops replays with its expectation", r.returncode == 0, r.stderr)
out_obj = os.path.join(work, "cube.obj")
r = run("convert", out_ops, out_obj)
check("convert ops -> obj", r.returncode == 0, r.stderr)
r = run("check", "--json", out_obj)
row = json.loads(r.stdout)
check("obj keeps the cube", (row["vertices"], row["edges"], row["faces"]) == (8, 12, 6), row)
r = run("convert", good, os.path.join(work, "loop.off"))
check("a self-loop cannot be written as OFF (exit 1)", r.returncode == 1, r.returncode)

# remesh (docs/schemes.md): a scheme's counts on the cube, two levels, the output readable
# again with the formula's counts; domain and usage errors exit 2 and write nothing
out_cc = os.path.join(work, "cube-cc.off")
r = run("remesh", "--scheme", "catmull_clark", "--levels", "2", cube, out_cc)
check("remesh catmull_clark x2 on the cube", r.returncode == 0 and "reference isomorphic" in r.stdout, r.stdout + r.stderr)
r = run("check", "--json", out_cc)
row = json.loads(r.stdout)
check("remesh output has the formula's counts (98 192 96)",
      (row["vertices"], row["edges"], row["faces"], row["genus"]) == (98, 192, 96, 0), row)
out_loop = os.path.join(work, "cube-loop.off")
r = run("remesh", "--scheme", "loop", cube, out_loop)
check("remesh loop on quads names the face (exit 2)",
      r.returncode == 2 and "needs triangles" in r.stderr and "has 4 sides" in r.stderr and not os.path.exists(out_loop),
      r.stderr)
r = run("remesh", "--scheme", "nonsense", cube, out_loop)
check("remesh unknown scheme lists the schemes (exit 2)", r.returncode == 2 and "catmull_clark" in r.stderr, r.stderr)
r = run("remesh", "--scheme", "dual", cube, cube)
check("remesh never writes over its input (exit 2)", r.returncode == 2, r.stderr)
out_ops2 = os.path.join(work, "loop-dual.ops")
r = run("remesh", "--scheme", "doo_sabin_2", good, out_ops2)
check("remesh on a self-loop mesh writes .ops", r.returncode == 0, r.stdout + r.stderr)
r = run("replay", out_ops2)
check("remesh's .ops replays", r.returncode == 0, r.stderr)

r1 = run("fuzz", "-n", "1000", "-s", "5")
r2 = run("fuzz", "-n", "1000", "-s", "5")
check("fuzz finds nothing in the kernel (exit 0)", r1.returncode == 0, r1.stdout + r1.stderr)
check("fuzz is deterministic for a seed", r1.stdout == r2.stdout and "1000 operators" in r1.stdout, r1.stdout)
r = run("fuzz", "--mix", "nonsense")
check("fuzz rejects a bad --mix (exit 2)", r.returncode == 2, r.returncode)
r = run("mutants")
check("mutants needs a mutants build (exit 2)", r.returncode == 2 and "mutants preset" in r.stderr, r.stderr)

# exhaust (contracts §5): bounds, the JSON, and every written map replays to its claimed counts,
# no two with the same canonical form.
r = run("exhaust", "--max-edges", "0")
check("exhaust --max-edges 0 is a usage error (exit 2)", r.returncode == 2 and "at least 1" in r.stderr, r.stderr)
for bad_n in ("9", "1000"):
    r = run("exhaust", "--max-edges", bad_n)
    check(f"exhaust --max-edges {bad_n} is a usage error naming the cost (exit 2)",
          r.returncode == 2 and "would take" in r.stderr and ("GB" in r.stderr or "any machine" in r.stderr), r.stderr)
r = run("exhaust", "--max-edges", "2", "--policies", "nonsense")
check("exhaust rejects an unknown policy (exit 2)", r.returncode == 2 and "nonsense" in r.stderr, r.stderr)
maps_dir = os.path.join(work, "maps")
exhaust_json = os.path.join(work, "exhaust.json")
r = run("exhaust", "--max-edges", "3", "--jobs", "2", "--json", exhaust_json, "--write-maps", maps_dir)
check("exhaust --max-edges 3 holds (exit 0)", r.returncode == 0, r.stdout + r.stderr)
summary = json.load(open(exhaust_json))
check("exhaust JSON has the contract's keys",
      {"max_edges", "maps", "instances", "findings"} <= set(summary), sorted(summary))
check("exhaust counts 2 + 10 + 74 rooted maps",
      [sum(m["rooted"] for m in summary["maps"] if m["edges"] == n) for n in (1, 2, 3)] == [2, 10, 74],
      summary["maps"])
check("exhaust counts every instance kind",
      all(summary["instances"][k] > 0 for k in ("create_vertex", "delete_vertex", "insert_edge", "delete_edge")),
      summary["instances"])
written = []
for n in ("1", "2", "3"):
    folder = os.path.join(maps_dir, n)
    written += [os.path.join(folder, f) for f in sorted(os.listdir(folder))]
unrooted = sum(m["unrooted"] for m in summary["maps"])
check("exhaust --write-maps writes every map once", len(written) == unrooted, (len(written), unrooted))
r = run("check", "--json", *written)
rows = [json.loads(line) for line in r.stdout.splitlines()]
check("every written map replays to its claimed counts", r.returncode == 0 and all(x["valid"] for x in rows), r.stderr)
digests = [x["canonical"] for x in rows]
check("no two written maps are isomorphic", len(set(digests)) == len(digests), len(set(digests)))
r = run("exhaust", "--max-edges", "2", "--json", "-")
check("exhaust --json - prints only the JSON on stdout (the summary on stderr)",
      r.returncode == 0 and json.loads(r.stdout)["max_edges"] == 2 and "rooted" in r.stderr, r.stdout[:200])
r = run("check", "--json", cube, out_ops)
a, b = (json.loads(line) for line in r.stdout.splitlines())
check("check --json: the same topology in two formats has one canonical digest",
      a["canonical"] == b["canonical"] and len(a["canonical"]) == 32, (a.get("canonical"), b.get("canonical")))

examples = os.path.join(PROJECT, "docs", "examples")
names = sorted(n for n in os.listdir(examples) if n.endswith(".ops"))
check("docs/examples holds the worked examples", len(names) >= 4, names)
for name in names:
    r = run("replay", os.path.join(examples, name))
    check(f"worked example {name}", r.returncode == 0, r.stderr)

# builders --replay: a soup file judged by one builder against the strict reader
if "builders" in run("--help").stdout:
    badoff = write("bad.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1\n3 0 1 2\n")
    r = run("builders", "--replay", badoff)
    check("builders --replay bad OFF exits 2 naming FILE:LINE",
          r.returncode == 2 and f"{badoff}:5: " in r.stderr, r.stderr)
    r = run("builders", "--against", "openmesh", "--builder", "PolyConnectivity::add_face",
            "--replay", cube)
    check("builders --replay of a valid soup exits 0", r.returncode == 0 and "built whole" in r.stdout,
          r.stdout + r.stderr)
    r = run("builders", "--against", "openmesh", "--builder", "PolyConnectivity::add_face",
            "--replay", bowtie)
    check("builders --replay of a pinched vertex the builder accepts exits 1",
          r.returncode == 1 and "accepts_invalid" in r.stdout, r.stdout + r.stderr)
    r = run("builders", "--against", "openmesh", "--builder", "no such builder", "--replay", cube)
    check("builders --replay with an unknown builder exits 2", r.returncode == 2, r.stderr)

finish("cli_contract")
