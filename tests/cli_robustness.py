#!/usr/bin/env python3
"""Every entry point safe on any input and any file system: a regression test for each item
of the robustness issue (non-UTF-8 input, outputs written atomically and never over an input,
folders and FIFOs as inputs, default outputs under build/, --repair keeping valid meshes,
numeric option checks, missing paths, holes through .ops, message details).

usage: cli_robustness.py TOPOFUZZ PROJECT_DIR
"""
import json
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402


def run(*args, cwd=None, timeout=120):
    try:
        return subprocess.run([TOPOFUZZ, *args], capture_output=True, cwd=cwd, timeout=timeout)
    except subprocess.TimeoutExpired as e:  # a hang is a failed check, not the end of the test
        return subprocess.CompletedProcess(e.cmd, None, e.stdout or b"", (e.stderr or b"") + b"(timed out)")


def text(b):
    return b.decode("utf-8", "replace")


TOPOFUZZ, PROJECT = os.path.abspath(sys.argv[1]), sys.argv[2]
work = tempfile.mkdtemp(prefix="topofuzz-robust-")


def write(name, data, mode="w"):
    path = os.path.join(work, name)
    with open(path, "wb" if isinstance(data, bytes) else mode) as f:
        f.write(data)
    return path


CUBE = ("OFF\n8 6 12\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
        "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n")
cube = write("cube.off", CUBE)

# 1. check --json on non-UTF-8 bytes, in the input and in the file name: no abort, every
# file after it still checked, every line valid JSON
bad_bytes = write("bad-bytes.obj", b"v \xff 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
latin1 = os.path.join(work.encode(), b"lat\xe9.off")
with open(latin1, "wb") as f:
    f.write(CUBE.encode())
r = subprocess.run([TOPOFUZZ.encode(), b"check", b"--json", bad_bytes.encode(), latin1, cube.encode()],
                   capture_output=True, timeout=60)
lines = r.stdout.decode("utf-8").splitlines()  # must be valid UTF-8
rows = [json.loads(line) for line in lines]
check("check --json survives non-UTF-8 input and names", r.returncode == 2 and len(rows) == 3,
      (r.returncode, r.stdout, r.stderr))
check("check --json escapes the bad byte", "\\xFF" in rows[0]["problems"][0]["message"], rows[0])
check("check --json escapes a Latin-1 file name", rows[1]["file"].endswith("lat\\xE9.off") and rows[1]["valid"], rows[1])
check("check --json checks the file after them", rows[2]["valid"] and rows[2]["faces"] == 6, rows[2])

# 2. convert never writes over its input, and a failed write is reported and loses nothing
same = write("same.off", CUBE)
r = run("convert", same, same)
check("convert in.off in.off is refused (exit 2)", r.returncode == 2 and b"input" in r.stderr, r.stderr)
check("convert in.off in.off leaves the input as it was", open(same).read() == CUBE)
link = os.path.join(work, "alias.off")
os.symlink(same, link)
r = run("convert", same, link)
check("a link to the input is the input too", r.returncode == 2 and open(same).read() == CUBE, r.stderr)
full = os.path.join(work, "full.off")
os.symlink("/dev/full", full)
r = run("convert", cube, full)
check("a write to a full device fails with the reason (exit 2)",
      r.returncode == 2 and b"No space left on device" in r.stderr, (r.returncode, r.stderr))
r = run("convert", same, same, "--force")
check("--force converts in place and says what is not kept",
      r.returncode == 0 and b"not kept" in r.stderr and run("check", same).returncode == 0, r.stderr)
check("no temporary file is left behind", not [n for n in os.listdir(work) if ".tmp." in n], os.listdir(work))
out_dir = os.path.join(work, "outdir.off")
os.mkdir(out_dir)
r = run("convert", cube, out_dir)
check("a folder as the output is refused before any work", r.returncode == 2 and b"folder" in r.stderr, r.stderr)
r = run("convert", cube, os.path.join(work, "no", "such", "dir", "x.off"))
check("an output in a missing folder is refused with the reason",
      r.returncode == 2 and b"No such file or directory" in r.stderr, r.stderr)

# 3. a folder or a FIFO as input
r = run("check", out_dir)
check("check FOLDER is an input error, not an abort", r.returncode == 2 and b"directory" in r.stderr.lower(),
      (r.returncode, r.stderr))
r = run("convert", out_dir, os.path.join(work, "x.obj"))
check("convert FOLDER is an input error, not an abort", r.returncode == 2, (r.returncode, r.stderr))
fifo = os.path.join(work, "pipe.off")
os.mkfifo(fifo)
r = run("check", fifo, timeout=20)
check("a FIFO with no writer does not block", r.returncode == 2, (r.returncode, r.stderr))
with open(cube, "rb") as f:
    r = subprocess.run([TOPOFUZZ, "check", "--format", "off", "/dev/stdin"], stdin=f, capture_output=True, timeout=60)
check("check --format off /dev/stdin reads a pipe", r.returncode == 0 and b"valid V=8 E=12 F=6" in r.stdout,
      (r.returncode, r.stdout, r.stderr))
r = subprocess.run(["bash", "-c", f"'{TOPOFUZZ}' check --format off <(cat '{cube}')"], capture_output=True, timeout=60)
check("check --format off <(…) reads a process substitution", r.returncode == 0, (r.returncode, r.stderr))
r = run("check", os.path.join(work, "missing.off"))
check("a missing file names the OS reason", r.returncode == 2 and b"No such file or directory" in r.stderr, r.stderr)

# 4. default outputs go under build/ of the working folder, never into reports/
cwd = tempfile.mkdtemp(prefix="topofuzz-cwd-")
r = run("diff", "--against", "all", "--seed", "1", "--operators", "300", "--no-validators", cwd=cwd, timeout=300)
check("diff writes its findings under build/reports/findings by default",
      r.returncode in (0, 1) and os.path.exists(os.path.join(cwd, "build", "reports", "findings", "index.json"))
      and not os.path.exists(os.path.join(cwd, "reports")), (r.returncode, text(r.stdout)[-500:], text(r.stderr)[-500:]))
for cmd, default in (("fuzz", "build/fuzz-findings"), ("mutants", "build/reports"), ("bench", "build/reports/bench")):
    r = run(cmd, "--help")
    check(f"{cmd} --out defaults under build/", default in text(r.stdout), text(r.stdout))

# 5. --repair keeps a valid manifold whatever its face order, and says what it changed otherwise
shuffled = write("tet-shuffled.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 3\n3 1 2 3\n3 0 2 1\n3 0 3 2\n")
r = run("check", "--json", "--repair", shuffled)
row = json.loads(r.stdout)
check("--repair gives a valid mesh back as it is",
      r.returncode == 0 and (row["faces"], row["genus"]) == (4, 0) and b"nothing repaired" in r.stderr, (row, r.stderr))
flipped = write("tet-flipped.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 3\n3 1 2 3\n3 0 1 2\n3 0 3 2\n")
r = run("check", "--repair", flipped)
check("--repair says what it changed", r.returncode == 0 and b"repaired with the chapter-9 reader" in r.stderr
      and b"where the input lists 4 polygons" in r.stderr, r.stderr)

# 6. numeric options are checked (exit 2 at once, no hang, no wrap-around)
for args in (["--length", "0", "-n", "100"], ["--seconds", "0"], ["--seconds", "-1"], ["-n", "0"],
             ["--seed", "-3"], ["--max-edges", "0"], ["--seconds", "abc"]):
    r = run("fuzz", *args, timeout=20)
    check(f"fuzz {' '.join(args)} is a usage error", r.returncode == 2 and r.stderr, (r.returncode, r.stderr))
for args in (["--length", "0"], ["--seconds", "0"], ["--timeout", "0"], ["--seed", "-1"]):
    r = run("diff", *args, timeout=20)
    check(f"diff {' '.join(args)} is a usage error", r.returncode == 2, (r.returncode, r.stderr))
for args in (["--steps", "0"], ["--seconds", "0"], ["--sequences", "0"], ["--seed", "-1"], ["--timeout", "0"]):
    r = run("native", *args, timeout=20)
    check(f"native {' '.join(args)} is a usage error", r.returncode == 2, (r.returncode, r.stderr))
existing_file = write("native-out.txt", "keep me\n")
r = run("native", "--out", existing_file, "-n", "1", timeout=60)
check("native --out FILE exits 2 before the campaign", r.returncode == 2 and b"not a folder" in r.stderr
      and open(existing_file).read() == "keep me\n", (r.returncode, r.stderr))
late = write("native-late.ops", "topofuzz-ops 2\nV\nV\nV\nE v0 v1\nE 0- v2\nE 1- 0+\nsplit_edge 0\nV\n")
r = run("native", "--against", "cgal", "--replay", late, timeout=60)
check("native --replay: a minimal operator after a composite names the line",
      r.returncode == 2 and f"{late}:9:".encode() in r.stderr, r.stderr)
dead_step = write("native-dead.ops", "topofuzz-ops 2\nV\nV\nV\nE v0 v1\nE 0- v2\nE 1- 0+\nsplit_edge 7\n")
r = run("native", "--against", "cgal", "--replay", dead_step, timeout=60)
check("native --replay: a step on a missing edge names the line, no finding",
      r.returncode == 2 and f"{dead_step}:8:".encode() in r.stderr, (r.returncode, r.stdout, r.stderr))
r = run("demo", "-n", "0", timeout=20)
check("demo -n 0 is a usage error", r.returncode == 2, r.returncode)

# 7. paths that do not exist are errors, not silence
r = run("fuzz", "-n", "100", "--stats", "/nonexistent/s.json", timeout=60)
check("fuzz --stats into a missing folder exits 2", r.returncode == 2 and b"/nonexistent" in r.stderr, r.stderr)
r = run("diff", "--baseline", "/nonexistent.json", "-n", "10", timeout=60)
check("diff --baseline missing exits 2", r.returncode == 2 and b"nonexistent" in r.stderr, r.stderr)
r = run("report", "--in", "/nonexistent", "--out", os.path.join(work, "report"), timeout=120)
check("report --in missing exits 2", r.returncode == 2, (r.returncode, r.stderr))

# 8. an --out that is a file is refused before the campaign
existing = write("existing.txt", "keep me\n")
for cmd in (["diff", "-n", "10"], ["fuzz", "-n", "10"]):
    r = run(*cmd, "--out", existing, timeout=60)
    check(f"{cmd[0]} --out FILE exits 2 at once", r.returncode == 2 and b"not a folder" in r.stderr
          and open(existing).read() == "keep me\n", (r.returncode, r.stderr))

# 11. holes survive .ops: an open cube stays open through .ops and back
open_cube = write("cube_hole.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                  "f 1 4 3 2\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n")
ops = os.path.join(work, "cube_hole.ops")
r = run("convert", open_cube, ops)
body = open(ops).read() if os.path.exists(ops) else ""
check("convert writes the hole as an H statement (.ops 2)",
      r.returncode == 0 and body.startswith("topofuzz-ops 2") and "\nH " in body, (r.stderr, body[:300]))
back = os.path.join(work, "cube_hole_back.off")
r = run("convert", ops, back)
rows = [json.loads(x) for x in run("check", "--json", open_cube, ops, back).stdout.splitlines()]
check("the hole is kept through .ops and back to OFF",
      r.returncode == 0 and [x["holes"] for x in rows] == [1, 1, 1] and [x["faces"] for x in rows] == [6, 6, 6], rows)
r = run("replay", ops)
check("a .ops 2 file with holes replays", r.returncode == 0, r.stderr)
v1_hole = write("v1-hole.ops", "topofuzz-ops 1\nV\nE v0 v0\nH 0+\n")
r = run("check", v1_hole)
check("H in a version 1 file names the line", r.returncode == 2 and f"{v1_hole}:4:".encode() in r.stderr, r.stderr)
dead = write("dead-hole.ops", "topofuzz-ops 2\nV\nE v0 v0\nH 3+\n")
r = run("check", dead)
check("H on an edge that does not exist names the line", r.returncode == 2 and f"{dead}:4:".encode() in r.stderr,
      r.stderr)

# messages and small things
r = run("chek", "x")
check("an unknown command is named, with a suggestion",
      r.returncode == 2 and b"unknown command 'chek'" in r.stderr and b"check" in r.stderr, r.stderr)
obj_index = write("index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3 4\n")
r = run("check", obj_index)
check("OBJ indices in messages are the file's own (1-based)",
      r.returncode in (1, 2) and b"4" in r.stderr and b"index 3 " not in r.stderr, r.stderr)
for name, content in (("upper.obj", "V 1 0 0\n"), ("upper-f.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nF 1 2 3\n")):
    r = run("check", write(name, content))
    check(f"an unknown OBJ statement is an error ({name})", r.returncode == 2 and b":1:" in r.stderr
          or b":4:" in r.stderr, r.stderr)
for name in ("empty.obj", "empty.off"):
    r = run("check", write(name, ""))
    check(f"an empty file is an input error ({name})", r.returncode == 2 and b"empty" in r.stderr, r.stderr)
r = run("check", write("bom.off", b"\xef\xbb\xbf" + CUBE.encode()))
check("a UTF-8 BOM is accepted", r.returncode == 0, r.stderr)
r = run("check", write("bom.ops", b"\xef\xbb\xbftopofuzz-ops 1\nV\n"))
check("a UTF-8 BOM is accepted in .ops", r.returncode == 0, r.stderr)
# a misoriented mesh: every face of a fine grid flipped on alternate rows -> many problems
n = 40
verts = "".join(f"{i} {j} 0\n" for j in range(n + 1) for i in range(n + 1))
faces = ""
for j in range(n):
    for i in range(n):
        a, b, c, d = j * (n + 1) + i, j * (n + 1) + i + 1, (j + 1) * (n + 1) + i + 1, (j + 1) * (n + 1) + i
        faces += f"4 {a} {b} {c} {d}\n" if j % 2 == 0 else f"4 {a} {d} {c} {b}\n"
grid = write("misoriented.off", f"OFF\n{(n + 1) ** 2} {n * n} 0\n{verts}{faces}")
r = run("check", grid)
err = r.stderr.splitlines()
check("stderr is capped for a misoriented mesh", r.returncode == 1 and len(err) <= 22 and b"more problems" in r.stderr,
      (r.returncode, len(err), r.stderr[-300:]))
r = run("check", "--json", grid)
check("--json still lists every problem", len(json.loads(r.stdout)["problems"]) > 100, r.stdout[:200])
huge_token = write("token.off", "OFF\n" + "9" * 5_000_000 + "x 1 0\n")
r = run("check", huge_token)
check("a huge token is clipped in the message", r.returncode == 2 and len(r.stderr) < 2000, len(r.stderr))

finish("cli_robustness")
