#!/usr/bin/env python3
"""topofuzz report: turns benchmark, mutant, findings and fuzzing JSON into index.html and summary.md.

Inputs under --in (default build/reports, where `topofuzz bench` writes; each optional, a
missing one is named in the report):
  bench/run.json        how `topofuzz bench` ran: {"mode": "quick"|"full", "date", "command", "filter", ...}
  bench/faces.json      Google Benchmark JSON of build/release/bench/topofuzz_bench_faces
  bench/native.json     Google Benchmark JSON of build/release/bench/topofuzz_bench_native (workloads 6 to 8)
  bench/import.json     Google Benchmark JSON of build/release/bench/topofuzz_bench_import
  bench/fuzz.json       statistics of a fuzzing campaign (topofuzz fuzz --stats)
  mutants.json          topofuzz mutants
  findings/index.json   topofuzz diff (the reproducers it names sit beside it)
  exhaust/*.json        topofuzz exhaust (make exhaust: reference-N.json, N = 1 … 6, against-4*.json)
Outputs under --out (default build/reports): index.html, summary.md, plots/*.png and *.svg.
The committed report (reports/) is written only by an explicit `--in reports --out reports`
(`make report`).

A quick run (s up to 2^12) is marked as such at the top and in every goal: its ratios are
shown as indicative and no goal is judged on it. Without bench/run.json (older data) the mode
is inferred from the largest face size present, and the report says so.

Exit status: 0 report written, 2 a usage or input error (--in missing, no input file found).
"""
import argparse
import html
import json
import math
import os
import platform
import re
import subprocess
import sys
import urllib.parse
from collections import namedtuple
from datetime import datetime, timezone

# -- what the benchmarks measure, and readable names for their ids ---------------------------

STRUCTURES = ["implicit", "linear", "balanced", "hybrid", "cgal", "openmesh", "cgal-polyhedron",
              "cgal-polyhedron-euler", "openmesh-tri", "cgal-lcc"]
STRUCTURE_NAMES = {
    "implicit": "topofuzz implicit policy",
    "linear": "topofuzz linear policy",
    "balanced": "topofuzz balanced policy (DLFL)",
    "hybrid": "topofuzz hybrid policy",
    "cgal": "CGAL Surface_mesh",
    "openmesh": "OpenMesh PolyMesh",
    "cgal-polyhedron": "CGAL Polyhedron_3 (its own operators)",
    "cgal-polyhedron-euler": "CGAL Polyhedron_3 (CGAL::Euler)",
    "openmesh-tri": "OpenMesh TriMesh",
    "cgal-lcc": "CGAL Linear_cell_complex (combinatorial map)",
}
# Plot legends also say the expected complexity.
LEGEND_NAMES = {
    "implicit": "topofuzz implicit (O(1))",
    "linear": "topofuzz linear (O(min(s1,s2)))",
    "balanced": "topofuzz balanced DLFL (O(log s))",
    "hybrid": "topofuzz hybrid",
    "cgal": "CGAL Surface_mesh",
    "openmesh": "OpenMesh PolyMesh",
    "cgal-polyhedron": "CGAL Polyhedron_3",
    "cgal-polyhedron-euler": "CGAL Polyhedron_3, CGAL::Euler",
    "openmesh-tri": "OpenMesh TriMesh",
    "cgal-lcc": "CGAL combinatorial map",
}
# Colour, marker and line style per structure: curves that overlap stay distinguishable
# in print and for readers who do not tell the colours apart.
PLOT_STYLE = {
    "implicit": dict(color="C0", marker="o", linestyle="-"),
    "linear": dict(color="C1", marker="s", linestyle="--"),
    "balanced": dict(color="C2", marker="^", linestyle="-."),
    "hybrid": dict(color="C3", marker="D", linestyle=":"),
    "cgal": dict(color="C4", marker="v", linestyle=(0, (5, 1.5))),
    "openmesh": dict(color="C5", marker="x", linestyle=(0, (3, 1, 1, 1, 1, 1))),
    "cgal-polyhedron": dict(color="C6", marker="P", linestyle="-"),
    "cgal-polyhedron-euler": dict(color="C7", marker="*", linestyle="--"),
    "openmesh-tri": dict(color="C8", marker="X", linestyle=":"),
    "cgal-lcc": dict(color="C9", marker="h", linestyle="-."),
}
# workload key -> (short readable name, section title, x axis label, x column header)
WORKLOADS = {
    "split_merge": ("split/merge", "Workload 1: split and re-merge one s-gon (insert a chord, delete it)",
                    "face size s", "s"),
    "handle": ("handle", "Workload 2: a handle between two s-gon faces (insert, delete)", "face size s", "s"),
    "small_faces_tri": ("triangle torus", "Workload 3: random delete + re-insert on a triangle torus",
                        "faces", "faces"),
    "small_faces_quad": ("quad torus", "Workload 3: random delete + re-insert on a quad torus", "faces", "faces"),
}
# The native-operator benchmark (bench/bench_native.cpp): rounds of two composite operators.
NATIVE_WORKLOADS = {
    "split_collapse": ("split + collapse",
                       "Workload 6: the libraries' own split_edge + collapse_edge on the two-sided s-gon",
                       "face size s", "s"),
    "split_vertex_join": ("vertex split + join",
                          "Workload 7: the libraries' own split_vertex + join at a vertex of valence k",
                          "valence k", "k"),
    "flip_flip": ("flip twice", "Workload 8: the libraries' own flip_edge, twice, at a vertex of valence k",
                  "valence k", "k"),
}
CHECKER_NAMES = {
    "topofuzz_half_edge": "topofuzz half-edge validator",
    "topofuzz_rotation_system": "topofuzz rotation-system validator",
    "cgal_is_valid_polygon_mesh": "CGAL::is_valid_polygon_mesh",
    "openmesh_MeshChecker": "OpenMesh MeshChecker",
}
IMPORT_NAMES = {
    "BM_Import_Topofuzz_Bulk": "topofuzz strict reader + bulk builder",
    "BM_Import_Topofuzz_Bulk_LinearFaces": "topofuzz strict reader + bulk builder, linear face policy",
    "BM_Import_Topofuzz_OperatorsOnly": "topofuzz strict reader + operators only (CREATEVERTEX, INSERTEDGE)",
    "BM_Import_OpenMesh": "OpenMesh PolyMesh reader",
    "BM_Import_CGAL": "CGAL Surface_mesh reader",
}
UNIT = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}

# The largest face size of each mode (bench/bench_faces.cpp: --quick stops at 2^12).
FULL_MAX_S, QUICK_MAX_S = 1 << 20, 1 << 12
FULL_MAX_FACES = 1000000

# Every input: path under --in, and what writes it.
INPUTS = [
    ("run", "bench/run.json", "topofuzz bench"),
    ("faces", "bench/faces.json", "topofuzz bench"),
    ("import", "bench/import.json", "topofuzz bench --full"),
    ("fuzz", "bench/fuzz.json", "topofuzz bench"),
    ("native_bench", "bench/native.json", "topofuzz bench"),
    ("churn", "bench/churn.json", "make steady (topofuzz_bench_churn)"),
    ("steady", "bench/steady.json", "make steady (topofuzz_bench_faces, 5 repetitions)"),
    ("mutants", "mutants.json", "build/mutants/cli/topofuzz mutants"),
    ("findings", "findings/index.json", "topofuzz diff"),
    ("exhaust", "exhaust/reference-6.json", "make exhaust"),
    ("schemes_bench", "bench/schemes.json", "topofuzz_bench_schemes"),
]

# One measured point: time per operator (ns), cost counter per operator, raw benchmark id.
Point = namedtuple("Point", "ns visits raw_id")


def readable_benchmark_name(raw_id):
    """'split_merge/hybrid/64/min_time:0.050' -> 'split/merge, hybrid policy, s = 64'."""
    parts = [p for p in raw_id.split("/") if ":" not in p]
    try:
        if parts[0] in ("split_merge", "handle"):
            return "%s, %s, s = %s" % (WORKLOADS[parts[0]][0], structure_phrase(parts[1]), parts[2])
        if parts[0] == "small_faces":
            return "%s, %s, %s faces" % (WORKLOADS["small_faces_" + parts[1]][0], structure_phrase(parts[2]), parts[3])
        if parts[0] == "validate":
            return "validity check, %s, %s faces" % (CHECKER_NAMES.get(parts[1], parts[1]), parts[2])
    except (IndexError, KeyError):
        pass
    base = raw_id.split("/")[0]
    return IMPORT_NAMES.get(base, raw_id)


def structure_phrase(key):
    """'hybrid' -> 'hybrid policy', 'cgal' -> 'CGAL Surface_mesh'."""
    name = STRUCTURE_NAMES.get(key, key)
    return name[len("topofuzz "):] if name.startswith("topofuzz ") else name


# -- reading the inputs -----------------------------------------------------------------------


class Input:
    """One input file: where it is, its parsed JSON (or why not), and when its data was made."""

    def __init__(self, src, rel, written_by):
        self.rel, self.written_by = rel, written_by
        self.path = os.path.join(src, rel)
        self.data, self.error = None, None
        if os.path.isfile(self.path):
            try:
                with open(self.path) as f:
                    self.data = json.load(f)
            except (OSError, ValueError) as e:
                self.error = "unreadable: %s" % e
        else:
            self.error = "missing"
        self.date, self.date_from = data_date(self.path, self.data) if self.data is not None else (None, None)

    def dated(self):
        """'bench/faces.json, 2026-12-13T18:07:17+00:00 (Google Benchmark context.date)'."""
        return "%s, %s (%s)" % (self.rel, self.date, self.date_from)


def data_date(path, data):
    """When the data was made: a date field in the file, else the file's modification time."""
    if isinstance(data, dict):
        if isinstance(data.get("context"), dict) and data["context"].get("date"):
            return data["context"]["date"], "Google Benchmark context.date"
        if data.get("date"):
            return str(data["date"]), "its date field"
    mtime = datetime.fromtimestamp(os.path.getmtime(path), timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
    how = "file modification time: the file has no date field"
    committed = git_commit_date(path)
    if committed:
        how += "; last committed %s" % committed
    return mtime, how


def git_commit_date(path):
    """The date of the last commit of path if it is tracked and unmodified, else None (read-only)."""
    where, name = os.path.split(os.path.abspath(path))
    try:
        status = subprocess.run(["git", "--no-optional-locks", "-C", where, "status", "--porcelain", "--", name],
                                capture_output=True, text=True, timeout=20)
        if status.returncode != 0 or status.stdout.strip():
            return None  # not a repository, or untracked, or modified since its last commit
        log = subprocess.run(["git", "--no-optional-locks", "-C", where, "log", "-1", "--format=%cI", "--", name],
                             capture_output=True, text=True, timeout=20)
        return log.stdout.strip() or None
    except (OSError, subprocess.SubprocessError):
        return None


def parse_faces(bench):
    """{workload: {structure: {size: Point}}} and {checker: {faces: (darts/s, raw id)}}."""
    pairs, validate = {}, {}
    for b in bench.get("benchmarks", []):
        if b.get("run_type") == "aggregate" or b.get("error_occurred"):
            continue
        raw_id = b.get("name", "")
        parts = raw_id.split("/")
        try:
            t = b["real_time"] * UNIT[b.get("time_unit", "ns")]
            if parts[0] in ("split_merge", "handle"):
                workload, structure, size = parts[0], parts[1], int(parts[2])
            elif parts[0] == "small_faces":
                workload, structure, size = "small_faces_" + parts[1], parts[2], int(parts[3])
            elif parts[0] == "validate":
                validate.setdefault(parts[1], {})[int(parts[2])] = (b.get("darts_per_s", 0.0), raw_id)
                continue
            else:
                continue
        except (KeyError, IndexError, ValueError):
            continue  # a benchmark this report does not know
        # two operators per iteration (insert, delete)
        pairs.setdefault(workload, {}).setdefault(structure, {})[size] = Point(t / 2, b.get("visits", 0.0), raw_id)
    return pairs, validate


def parse_native(bench):
    """{workload: {structure: {size: Point}}} and {workload: {structure: {size: minimal ops}}}."""
    times, ops = {}, {}
    for b in (bench or {}).get("benchmarks", []):
        if b.get("run_type") == "aggregate" or b.get("error_occurred"):
            continue
        parts = b.get("name", "").split("/")
        try:
            if parts[0] not in NATIVE_WORKLOADS:
                continue
            workload, structure, size = parts[0], parts[1], int(parts[2])
            t = b["real_time"] * UNIT[b.get("time_unit", "ns")]
        except (KeyError, IndexError, ValueError):
            continue
        # two composite operators per round
        times.setdefault(workload, {}).setdefault(structure, {})[size] = Point(t / 2, b.get("visits", 0.0), b["name"])
        ops.setdefault(workload, {}).setdefault(structure, {})[size] = b.get("minimal_ops", 0.0)
    return times, ops


# -- quick or full ------------------------------------------------------------------------------


class RunMode:
    """How the benchmarks ran: mode 'quick', 'full' or 'unknown', and how that is known."""

    def __init__(self, mode, how, run=None, warnings=()):
        self.mode, self.how, self.run, self.warnings = mode, how, run or {}, list(warnings)

    @property
    def judged(self):
        """Goals get a verdict only on a full run."""
        return self.mode == "full"


def largest_sizes(pairs):
    """The largest face size of workloads 1 and 2, and the largest torus of workload 3 (0 if none)."""
    s = [x for w in ("split_merge", "handle") for d in pairs.get(w, {}).values() for x in d]
    f = [x for w in ("small_faces_tri", "small_faces_quad") for d in pairs.get(w, {}).values() for x in d]
    return max(s, default=0), max(f, default=0)


def infer_mode(pairs):
    """Quick or full from the data alone (older data has no run.json)."""
    top_s, top_faces = largest_sizes(pairs)
    if top_s:
        mode = "full" if top_s >= FULL_MAX_S else "quick"
        return RunMode(mode, "inferred from the data (no bench/run.json: older data): the largest face size is "
                             "s = %d; a full run reaches %d, a quick one %d" % (top_s, FULL_MAX_S, QUICK_MAX_S))
    if top_faces:
        mode = "full" if top_faces >= FULL_MAX_FACES else "quick"
        return RunMode(mode, "inferred from the data (no bench/run.json: older data): the largest torus has "
                             "%d faces; a full run reaches %d" % (top_faces, FULL_MAX_FACES))
    return RunMode("unknown", "no bench/run.json and no face-size data to infer it from")


def run_mode(run_input, pairs):
    """The mode recorded in run.json, checked against the data; inferred when run.json is missing."""
    run = run_input.data
    if not isinstance(run, dict):
        mode = infer_mode(pairs)
        if run_input.error and run_input.error != "missing":
            mode.warnings.append("bench/run.json is %s" % run_input.error)
        return mode
    recorded = run.get("mode")
    if recorded not in ("quick", "full"):
        mode = infer_mode(pairs)
        mode.warnings.append("bench/run.json has no valid mode (%r)" % (recorded,))
        mode.run = run
        return mode
    warnings = []
    top_s, _ = largest_sizes(pairs)
    if recorded == "full" and top_s and top_s < FULL_MAX_S and not run.get("filter"):
        warnings.append("run.json says full, but the largest face size is s = %d" % top_s)
    if run.get("filter"):
        warnings.append("only the benchmarks matching --filter %s ran" % run["filter"])
    if run.get("status") not in (None, "done"):
        warnings.append("the run did not finish (status: %s)" % run.get("status"))
    return RunMode(recorded, "recorded in bench/run.json", run, warnings)


# -- the goals of the benchmarking issue ----------------------------------------------------------

# A goal: what is compared, the target as text, the measured ratio (nan: no data), whether the
# ratio is within the target, and the raw benchmark ids it was computed from; `note` says how the
# ratio was formed when it is not from one run of faces.json, and `own_run` marks a goal measured
# in a run of its own with repetitions (bench/steady.json: judged whatever faces.json's mode).
Goal = namedtuple("Goal", "name target ratio within sources note own_run", defaults=("", False))


def fmt_ratio(r):
    return "–" if r != r else ("%.0f×" % r if r >= 100 else "%.2f×" % r)


def measure_goals(pairs, validate, reps=None):
    """The 14 goals, measured on whatever data there is (nan where a benchmark is missing).

    `reps` (repetitions() of bench/steady.json, issue 17): the hybrid and implicit goals are then
    taken from it at the 75th percentile of its repetitions, where it has the benchmarks."""
    nan = float("nan")
    reps = reps or {}

    def p75_goal(name, target, within, numerator, denominators, spread=False):
        """A goal from the steady run: p75 of `numerator` over the least p75 of `denominators`
        (spread: the slowest p75 of the numerator names over the fastest); None without data."""
        if spread:
            xs = [quantile(reps[n], 0.75) for n in numerator if n in reps]
            meds = [quantile(reps[n], 0.5) for n in numerator if n in reps]
            if len(xs) < 3:  # not a sweep (the steady run has only s = 4 and 8 of it)
                return None
            r, rm = max(xs) / min(xs), max(meds) / min(meds)
            used = [n for n in numerator if n in reps]
        else:
            dens = [n for n in denominators if n in reps]
            if numerator not in reps or not dens:
                return None
            r = quantile(reps[numerator], 0.75) / min(quantile(reps[n], 0.75) for n in dens)
            rm = quantile(reps[numerator], 0.5) / min(quantile(reps[n], 0.5) for n in dens)
            used = [numerator] + dens
        count = min(len(reps[n]) for n in used)
        return Goal(name, target, r, within(r), ["bench/steady.json: " + n for n in used],
                    "p75 of %d repetitions, median %s" % (count, fmt_ratio(rm)), count >= 5)

    def point(w, s, x):
        return pairs.get(w, {}).get(s, {}).get(x)

    def ratio(num, den):
        return num.ns / den.ns if num and den and den.ns > 0 else nan

    goals = []
    for w in ("split_merge", "handle"):
        top = max(pairs.get(w, {}).get("balanced", {}), default=0)
        for peer in ("cgal", "openmesh"):
            p, b = point(w, peer, top), point(w, "balanced", top)
            r = ratio(p, b)
            at = "at the largest s (%d)" % top if top else "at the largest s"
            name = "%s %s: %s / balanced policy, time per operator" % (WORKLOADS[w][0], at, STRUCTURE_NAMES[peer])
            steady = p75_goal(name, "≥ 1000×", lambda r: r >= 1000, "%s/%s/%d" % (w, peer, top),
                              ["%s/balanced/%d" % (w, top)]) if top else None
            goals.append(steady or Goal(name, "≥ 1000×", r, r >= 1000, [x.raw_id for x in (p, b) if x]))
    for w in ("split_merge", "handle"):
        name = "%s: implicit policy, slowest / fastest over the sweep of s" % WORKLOADS[w][0]
        steady = p75_goal(name, "≤ 2×", lambda r: r <= 2,
                          sorted((n for n in reps if n.startswith(w + "/implicit/")), key=lambda n: int(n.split("/")[-1])),
                          None, spread=True)
        if steady:
            goals.append(steady)
            continue
        sweep = pairs.get(w, {}).get("implicit", {})
        times = [v.ns for v in sweep.values()]
        r = max(times) / min(times) if times and min(times) > 0 else nan
        goals.append(Goal(name, "≤ 2×", r, r <= 2, ["%s/implicit/*" % w] if sweep else []))
    for w, x in (("split_merge", 4), ("split_merge", 8), ("handle", 4), ("handle", 8),
                 ("small_faces_tri", 1000), ("small_faces_quad", 1000)):
        peers = [p for p in (point(w, "cgal", x), point(w, "openmesh", x)) if p]
        fastest = min(peers, key=lambda p: p.ns) if peers else None
        hybrid = point(w, "hybrid", x)
        r = ratio(hybrid, fastest)
        where = "s = %d" % x if w in ("split_merge", "handle") else "%d faces" % x
        name = "%s at %s: hybrid policy / fastest peer" % (WORKLOADS[w][0], where)
        key = w.replace("small_faces_", "small_faces/")
        steady = p75_goal(name, "≤ 1.3×", lambda r: r <= 1.3, "%s/hybrid/%d" % (key, x),
                          ["%s/%s/%d" % (key, p, x) for p in ("cgal", "openmesh")])
        goals.append(steady or Goal(name, "≤ 1.3×", r, r <= 1.3, [p.raw_id for p in (hybrid, fastest) if p]))
    cgal = validate.get("cgal_is_valid_polygon_mesh", {})
    for mine in ("topofuzz_rotation_system", "topofuzz_half_edge"):
        name = "%s / CGAL::is_valid_polygon_mesh, darts per second (worst size)" % CHECKER_NAMES[mine]
        # from the steady run: at each size CGAL's time over ours (the rate ratio, one torus per
        # size) at the 75th percentile of both, the worst size kept
        per_size = [p75_goal(name, "≥ 3×", lambda r: r >= 3, "validate/cgal_is_valid_polygon_mesh/%s" % x,
                             ["validate/%s/%s" % (mine, x)])
                    for x in sorted({n.split("/")[-1] for n in reps if n.startswith("validate/%s/" % mine)}, key=int)]
        per_size = [g for g in per_size if g]
        if per_size:
            goals.append(min(per_size, key=lambda g: g.ratio))
            continue
        ours = validate.get(mine, {})
        sizes = [x for x in ours if x in cgal and cgal[x][0] > 0]
        r = min((ours[x][0] / cgal[x][0] for x in sizes), default=nan)
        goals.append(Goal(name, "≥ 3×", r, r >= 3, ["validate/%s/*" % mine, "validate/cgal_is_valid_polygon_mesh/*"]
                          if sizes else []))
    return goals


def verdict(goal, mode):
    """(measured text, verdict text, css class): no verdict on quick data, none without data."""
    if goal.ratio != goal.ratio:
        return "–", "no data", "no-data"
    measured = fmt_ratio(goal.ratio) + (" (%s)" % goal.note if goal.note else "")
    if not (mode.judged or goal.own_run):
        why = "quick run" if mode.mode == "quick" else "run mode unknown"
        return measured + " (indicative)", "not judged: " + why, "not-judged"
    return measured, "met" if goal.within else "NOT met", "met" if goal.within else "not-met"


# -- formatting -------------------------------------------------------------------------------------


def fmt_time(ns):
    if ns != ns:
        return "–"
    for unit, scale in (("s", 1e9), ("ms", 1e6), ("µs", 1e3)):
        if ns >= scale:
            return "%.3g %s" % (ns / scale, unit)
    return "%.3g ns" % ns


def slope(points):
    """Least-squares slope of log(y) against log(x)."""
    pts = [(math.log(x), math.log(y)) for x, y in points if x > 0 and y > 0]
    if len(pts) < 2:
        return float("nan")
    mx = sum(p[0] for p in pts) / len(pts)
    my = sum(p[1] for p in pts) / len(pts)
    den = sum((p[0] - mx) ** 2 for p in pts)
    return sum((p[0] - mx) * (p[1] - my) for p in pts) / den if den else float("nan")


def complexity(points):
    """A name for the fitted growth of cost against s (large s only)."""
    big = [(x, y) for x, y in points if x >= 256]
    k = slope(big if len(big) >= 3 else points)
    if math.isnan(k):
        return "?", k
    if k < 0.12:
        return "O(1) or O(log s)", k
    if k < 0.55:
        return "sub-linear", k
    return "O(s^%.2f)" % k, k


class Cell:
    """A table cell: its text, and optionally a hover title, a link, a small code span, a css class."""

    def __init__(self, text, title=None, href=None, code=None, css=None):
        self.text, self.title, self.href, self.code, self.css = str(text), title, href, code, css

    def markdown(self):
        text = self.text.replace("|", "\\|")
        if self.href and not self.href.startswith("#"):  # anchors are the HTML page's own
            text = "[%s](%s)" % (text, self.href)
        if self.code:
            text += " `%s`" % self.code
        return text

    def html(self, tag="td"):
        inner = html.escape(self.text)
        if self.href:
            inner = '<a href="%s">%s</a>' % (html.escape(self.href), inner)
        if self.code:
            inner += ' <code class="raw">%s</code>' % html.escape(self.code)
        attrs = ""
        if self.title:
            attrs += ' title="%s"' % html.escape(self.title)
        if self.css:
            attrs += ' class="%s"' % self.css
        return "<%s%s>%s</%s>" % (tag, attrs, inner, tag)


def inline_html(text):
    """Escaped HTML of a line of text, with its `backtick` spans as <code>."""
    return re.sub(r"`([^`]+)`", r"<code>\1</code>", html.escape(text))


def as_cell(c):
    return c if isinstance(c, Cell) else Cell(c)


def link(target_path, out_dir):
    """A relative URL from out_dir to target_path (works wherever index.html is written)."""
    rel = os.path.relpath(os.path.abspath(target_path), os.path.abspath(out_dir))
    return urllib.parse.quote(rel.replace(os.sep, "/"))


class Page:
    """The report being written, in both forms: Markdown (summary.md) and HTML (index.html)."""

    def __init__(self):
        self.md, self.body, self.tables, self.images = [], [], 0, 0

    def section(self, title, anchor):
        self.md.append("\n## %s\n" % title)
        self.body.append('<h2 id="%s">%s</h2>' % (anchor, html.escape(title)))

    def text(self, text, css=None, md=None):
        """A paragraph (`backticks` become code); md overrides the Markdown form."""
        self.md.append((md if md is not None else text) + "\n")
        self.body.append('<p%s>%s</p>' % (' class="%s"' % css if css else "", inline_html(text)))

    def raw(self, md_text, html_text):
        if md_text:
            self.md.append(md_text)
        if html_text:
            self.body.append(html_text)

    def dated(self, inp, extra=""):
        """The 'Data:' line every section starts with: which file, and when its data was made."""
        text = "Data: %s%s." % (inp.dated(), extra)
        self.text(text, "data-date", md="*%s*" % text)

    def table(self, headers, rows, caption=None, css=None):
        headers, rows = [as_cell(h) for h in headers], [[as_cell(c) for c in r] for r in rows]
        if caption:
            self.md.append("\n**%s**\n" % caption)
        self.md.append("| " + " | ".join(h.markdown() for h in headers) + " |")
        self.md.append("|" + "---|" * len(headers))
        for r in rows:
            self.md.append("| " + " | ".join(c.markdown() for c in r) + " |")
        self.md.append("")
        h = "<table%s>" % (' class="%s"' % css if css else "")
        if caption:
            h += "<caption>%s</caption>" % html.escape(caption)
        h += "<tr>" + "".join(c.html("th") for c in headers) + "</tr>"
        for r in rows:
            h += "<tr>" + "".join(c.html() for c in r) + "</tr>"
        self.body.append(h + "</table>")
        self.tables += 1

    def figure(self, names, alt):
        svg, png = names
        self.md.append("\n![%s](%s)\n" % (alt, png))
        self.body.append('<figure><img src="%s" alt="%s" width="860"><figcaption>%s (<a href="%s">PNG</a>)'
                         '</figcaption></figure>' % (svg, html.escape(alt), html.escape(alt), png))
        self.images += 1


# -- plots ----------------------------------------------------------------------------------------


def plot_curves(name, series, out_dir, title, xlabel, ylabel):
    """A log-log plot, one styled curve per structure, the legend outside the axes; returns (svg, png)."""
    import matplotlib
    matplotlib.use("Agg")
    matplotlib.rcParams["svg.hashsalt"] = "topofuzz"  # stable element ids: a rerun changes no byte
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(9.2, 4.8))
    for structure, xs, ys in series:
        ax.loglog(xs, ys, markersize=5, linewidth=1.4, markerfacecolor="none", markeredgewidth=1.2,
                  label=LEGEND_NAMES.get(structure, structure), **PLOT_STYLE.get(structure, {}))
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=11)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0, frameon=False)
    return save_figure(plt, fig, name, out_dir, 110)


def save_figure(plt, fig, name, out_dir, dpi):
    """plots/NAME.svg (no date: a rerun changes no byte) and plots/NAME.png; returns both paths."""
    names = []
    for ext in ("svg", "png"):
        rel = "plots/%s.%s" % (name, ext)
        fig.savefig(os.path.join(out_dir, rel), dpi=dpi, bbox_inches="tight",
                    metadata={"Date": None} if ext == "svg" else None)
        names.append(rel)
    plt.close(fig)
    return names


def plot_times(workload, data, out_dir, title, xlabel):
    series = [(s, sorted(data[s]), [data[s][x].ns for x in sorted(data[s])]) for s in STRUCTURES if s in data]
    return plot_curves(workload, series, out_dir, title, xlabel, "time per operator (ns)")


def plot_visits(workload, data, out_dir, title):
    series = [(s, sorted(data[s]), [max(data[s][x].visits, 1e-1) for x in sorted(data[s])])
              for s in ("linear", "balanced", "hybrid") if s in data]
    return plot_curves(workload + "_visits", series, out_dir, title, "face size s",
                       "darts + tree nodes visited per operator")


# -- the machine ------------------------------------------------------------------------------------


def machine(bench, run):
    """Where the benchmarks ran: run.json's record first, then Google Benchmark's context, then this machine."""
    ctx = (bench or {}).get("context", {})
    host = run.get("host") or ctx.get("host_name", "?")
    cpu, os_name, note = run.get("cpu"), run.get("os"), ""
    if not cpu or not os_name:
        if host == platform.node():
            cpu, os_name = cpu or local_cpu(), os_name or platform.platform()
            note = " (CPU and OS not recorded by the run: read on this host when the report was made)"
        else:
            cpu, os_name = cpu or "CPU not recorded", os_name or "OS not recorded"
    return {"host": host, "cpu": cpu, "cpus": ctx.get("num_cpus", "?"), "mhz": ctx.get("mhz_per_cpu", "?"),
            "os": os_name, "build": ctx.get("library_build_type", "?"), "note": note}


def local_cpu():
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "?"


# -- the report ---------------------------------------------------------------------------------------


STYLE = """body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em}
table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:2px 8px;text-align:right;font-size:90%}
caption{font-weight:bold;text-align:left}figure{margin:1em 0}code.raw{font-size:75%;color:#555}
.run-mode{padding:.6em 1em;border-radius:4px;font-size:105%}
.run-mode.quick,.run-mode.unknown{background:#fff3c4;border:2px solid #d9a400}
.run-mode.full{background:#e6f4e6;border:1px solid #5a5}.warning{color:#a15c00}
.met{color:#176b17}.not-met{color:#b00;font-weight:bold}.not-judged,.no-data{color:#666;font-style:italic}
.data-date{color:#555;font-size:90%}td:first-child{text-align:left}table.text td,table.text th{text-align:left}
table.goals td:not(:first-child){white-space:nowrap}"""


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--in", dest="src", default="build/reports",
                    help="folder with bench/, mutants.json and findings/ (default build/reports)")
    ap.add_argument("--out", default="build/reports",
                    help="folder for index.html, summary.md and plots/ (default build/reports)")
    a = ap.parse_args(argv)
    if not os.path.isdir(a.src):
        print("report: --in %s does not exist or is not a folder (`topofuzz bench` writes build/reports/bench/; "
              "the committed data is under reports/: --in reports)" % a.src, file=sys.stderr)
        return 2
    if os.path.exists(a.out) and not os.path.isdir(a.out):
        print("report: --out %s exists and is not a folder" % a.out, file=sys.stderr)
        return 2
    inputs = {key: Input(a.src, rel, by) for key, rel, by in INPUTS}
    if all(i.data is None for i in inputs.values()):
        print("report: no input under %s; looked for %s (run `topofuzz bench` first)"
              % (a.src, ", ".join(i.path for i in inputs.values())), file=sys.stderr)
        return 2
    os.makedirs(os.path.join(a.out, "plots"), exist_ok=True)
    page = write_report(a.src, a.out, inputs)
    print("report: %s (%d tables, %d images), %s"
          % (os.path.join(a.out, "index.html"), page.tables, page.images, os.path.join(a.out, "summary.md")))
    return 0


def write_report(src, out, inputs):
    """Builds both forms of the report and writes index.html and summary.md; returns the Page."""
    faces, imp, fuzz = inputs["faces"].data, inputs["import"].data, inputs["fuzz"].data
    mutants, findings = inputs["mutants"].data, inputs["findings"].data
    pairs, validate = parse_faces(faces) if isinstance(faces, dict) else ({}, {})
    mode = run_mode(inputs["run"], pairs)
    steady = inputs["steady"].data
    goals = measure_goals(pairs, validate, repetitions(steady) if isinstance(steady, dict) else None)
    bench_files = [inputs[k] for k in ("faces", "import")]
    no_bench = all(i.data is None for i in bench_files)
    if no_bench:
        print("report: no benchmark data: looked for %s" % " and ".join(i.path for i in bench_files), file=sys.stderr)

    page = Page()
    quick_tag = " (quick run, indicative)" if mode.mode == "quick" else ""
    page.raw("# topofuzz results%s\n" % quick_tag, "<h1>topofuzz results%s</h1>" % html.escape(quick_tag))
    page.text("Generated by `topofuzz report --in %s --out %s` (reports/tools/make_report.py)." % (src, out))

    # -- the summary, first: the run's mode, the goals and their verdicts, the other results
    page.raw("", '<section id="summary">')
    page.section("Summary", "summary-title")
    write_mode_banner(page, mode, inputs, no_bench)
    judged = [verdict(g, mode)[1] for g in goals]
    if mode.judged or any(g.own_run for g in goals):
        count = "%d of %d goals met, %d NOT met, %d without data%s." % (
            judged.count("met"), len(goals), judged.count("NOT met"), judged.count("no data"),
            "" if mode.judged else ", %d not judged (%s)" % (
                sum(v.startswith("not judged") for v in judged),
                "a quick run" if mode.mode == "quick" else "the run mode is unknown"))
    elif no_bench:
        count = "no goal judged: no benchmark data."
    else:
        count = "no goal judged: %s. The ratios are shown as indicative only." % (
            "a quick run" if mode.mode == "quick" else "the run mode is unknown")
    page.text("Goals of the benchmarking issue (time per operator, same run): " + count +
              (" A ratio marked \"p75 of N repetitions\" comes from bench/steady.json (make steady: a fixed "
               "working set, every repetition in one run) at the 75th percentile, its median beside it; the "
               "others from one run of bench/faces.json." if any(g.own_run for g in goals) else ""))
    rows = []
    for g in goals:
        measured, text, css = verdict(g, mode)
        rows.append([g.name, g.target, Cell(measured, title="; ".join(g.sources) or None), Cell(text, css=css)])
    page.table(["goal", "target", "measured", "verdict"], rows, "goals", css="goals text")
    write_other_results(page, mutants, findings, fuzz, inputs["exhaust"].data)
    page.table(["input", "status", "data date", "date from"],
               [[Cell(i.rel, title=i.path),
                 "read" if i.data is not None else "%s (written by %s)" % (i.error, i.written_by),
                 i.date or "–", i.date_from or "–"] for i in inputs.values()], "inputs under " + src, css="text")
    page.raw("", "</section>")

    # -- the details
    if not no_bench:
        mach = machine(faces or imp, mode.run)
        page.section("Machine", "machine")
        page.text("Benchmarks ran on %s: %s, %s CPUs at %s MHz, %s%s; Google Benchmark library build type: %s."
                  % (mach["host"], mach["cpu"], mach["cpus"], mach["mhz"], mach["os"], mach["note"], mach["build"]))
    if pairs or validate:
        write_workloads(page, inputs["faces"], pairs, validate, mode, out)
    elif inputs["faces"].data is None:
        page.section("Benchmarks", "benchmarks")
        page.text("No benchmark data: looked for %s (%s). Run `topofuzz bench`."
                  % (inputs["faces"].path, inputs["faces"].error))
    else:
        page.section("Benchmarks", "benchmarks")
        page.dated(inputs["faces"])
        page.text("%s holds no benchmark of workloads 1 to 4%s." % (
            inputs["faces"].rel, " (filter %s)" % mode.run["filter"] if mode.run.get("filter") else ""))
    if inputs["native_bench"].data:
        write_native(page, inputs["native_bench"], out)
    if inputs["churn"].data or inputs["steady"].data:
        write_steady_state(page, inputs["churn"], inputs["steady"], out)
    if imp:
        write_import(page, inputs["import"], mode)
    if mutants:
        write_mutants(page, inputs["mutants"])
    if findings:
        write_findings(page, inputs["findings"], src, out)
    if inputs["exhaust"].data:
        write_exhaust(page, inputs["exhaust"], src)
    if fuzz:
        write_fuzz(page, inputs["fuzz"], mode)
    write_schemes(page, inputs["schemes_bench"], src, out)

    html_page = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>topofuzz results%s</title>
<style>%s</style></head>
<body data-tables="%d" data-images="%d" data-run-mode="%s"%s>
%s
<script>
// For the headless render test: how many images really loaded.
window.addEventListener("load", function () {
  var ok = 0, imgs = document.images;
  for (var i = 0; i < imgs.length; i++) if (imgs[i].complete && imgs[i].naturalWidth > 0) ok++;
  document.body.setAttribute("data-images-loaded", String(ok));
});
</script>
</body></html>
""" % (html.escape(quick_tag), STYLE, page.tables, page.images, mode.mode,
       ' data-findings-index="%s"' % link(inputs["findings"].path, out) if findings else "", "\n".join(page.body))
    with open(os.path.join(out, "index.html"), "w") as f:
        f.write(html_page)
    with open(os.path.join(out, "summary.md"), "w") as f:
        f.write("\n".join(page.md).rstrip("\n") + "\n")
    return page


def write_mode_banner(page, mode, inputs, no_bench):
    """The quick/full mark at the top: what the mode is, how it is known, when and how the run was made."""
    run = mode.run
    if no_bench:
        text = "No benchmark data: looked for %s." % " and ".join(inputs[k].path for k in ("faces", "import"))
        css = "unknown"
    elif mode.mode == "quick":
        text = ("QUICK RUN: face sizes up to s = %d and tori up to 10^4 faces, short timings. Every ratio below "
                "is indicative and no goal is judged on it; `topofuzz bench --full` measures the goals. "
                "Mode %s." % (QUICK_MAX_S, mode.how))
        css = "quick"
    elif mode.mode == "full":
        text = "Full run: s = 4 … 2^20, tori of 10^3 … 10^6 faces. Mode %s." % mode.how
        css = "full"
    else:
        text = "Run mode unknown (%s): no goal is judged." % mode.how
        css = "unknown"
    details = []
    if run.get("date"):
        details.append("run %s" % run["date"])
    elif inputs["faces"].date:
        details.append("benchmarks run %s" % inputs["faces"].date)
    if run.get("command"):
        details.append("command `%s`" % run["command"])
    if "filter" in run:
        details.append("filter %s" % (run["filter"] or "none"))
    if details:
        joined = "; ".join(details)
        text += " " + joined[0].upper() + joined[1:] + "."
    page.raw("\n> **%s**\n" % text.replace("\n", " "),
             '<p class="run-mode %s" id="run-mode"><strong>%s</strong></p>' % (css, inline_html(text)))
    for w in mode.warnings:
        page.text("Note: " + w + ".", "warning")


def write_other_results(page, mutants, findings, fuzz, exhaust=None):
    """Mutants, findings, the exhaustive check and fuzzing in one line each, for the summary."""
    rows = []
    if exhaust:
        inst = exhaust.get("instances", {})
        applied = sum(inst.get(k, 0) for k in ("create_vertex", "delete_vertex", "insert_edge", "delete_edge"))
        rows.append([Cell("bounded-exhaustive check", href="#exhaust"),
                     "every map up to %d edges (%s rooted maps, %s with the literature); %d instances under %d "
                     "policies, %d failures" % (
                         exhaust.get("max_edges", 0), sum(m.get("rooted", 0) for m in exhaust.get("maps", [])),
                         "equal" if exhaust.get("counts_agree") else "NOT equal", applied,
                         len(exhaust.get("policies", [])), len(exhaust.get("failures", [])))])
    if mutants:
        ms = mutants if isinstance(mutants, list) else mutants.get("mutants", [])
        killed = sum(1 for m in ms if m.get("killed"))
        rows.append([Cell("mutation testing", href="#mutants"),
                     "%d of %d named kernel mutants killed" % (killed, len(ms))])
    if findings:
        fs = findings.get("findings", [])
        by_class = {}
        for f in fs:
            by_class[f.get("classification", "?")] = by_class.get(f.get("classification", "?"), 0) + 1
        rows.append([Cell("differential findings", href="#findings"), "%d findings (%s)" % (
            len(fs), ", ".join("%s: %d" % (c, n) for c, n in sorted(by_class.items())))])
    if fuzz:
        rows.append([Cell("fuzzing campaign", href="#fuzzing"), "%s operators in %.0f s, %s failures" % (
            fuzz.get("operators"), fuzz.get("seconds", 0), fuzz.get("failures"))])
    if rows:
        page.table(["result", "value"], rows, "other results", css="text")


def write_workloads(page, inp, pairs, validate, mode, out):
    """Workloads 1 to 4: tables of time per operator, fitted complexity, plots, validator throughput."""
    quick = " (quick run: indicative)" if mode.mode == "quick" else ""
    for w, (short, title, xlabel, xhead) in WORKLOADS.items():
        if w not in pairs:
            continue
        data = pairs[w]
        page.section(title, w)
        page.dated(inp, run_note(mode, "faces.json"))
        present = [s for s in STRUCTURES if s in data]
        sizes = sorted({x for s in data.values() for x in s})
        rows = []
        for x in sizes:
            row = [x]
            for s in present:
                p = data[s].get(x)
                row.append(Cell(fmt_time(p.ns), title=p.raw_id) if p else "–")
            rows.append(row)
        page.table([xhead] + [Cell(STRUCTURE_NAMES[s], title=s) for s in present], rows,
                   "time per operator" + quick)
        if w in ("split_merge", "handle"):
            fits = []
            for s in present:
                name, k = complexity([(x, data[s][x].ns) for x in sorted(data[s])])
                vk = slope([(x, data[s][x].visits) for x in sorted(data[s]) if x >= 256])
                fits.append([LEGEND_NAMES[s], name, "%.2f" % k, "–" if math.isnan(vk) else "%.2f" % vk])
            page.table(["structure", "fitted growth of time", "log-log slope of time (s ≥ 256)",
                        "log-log slope of visits"], fits, "fitted complexity" + quick)
            page.figure(plot_times(w, data, out, title + quick, xlabel), title + quick)
            page.figure(plot_visits(w, data, out, "Deterministic cost counters: %s%s" % (short, quick)),
                        "cost counters, " + title)
        else:
            page.figure(plot_times(w, data, out, title + quick, xlabel), title + quick)
    if validate:
        page.section("Workload 4: validity checking throughput", "validate")
        page.dated(inp)
        page.text("Darts checked per second on closed quad tori.")
        checkers = sorted(validate)
        sizes = sorted({x for c in validate.values() for x in c})
        rows = [[x] + [Cell("%.3g M darts/s" % (validate[c][x][0] / 1e6), title=validate[c][x][1])
                       if x in validate[c] else "–" for c in checkers] for x in sizes]
        page.table(["faces"] + [Cell(CHECKER_NAMES.get(c, c), title=c) for c in checkers], rows,
                   "validator throughput" + quick)


def write_native(page, inp, out):
    """Workloads 6 to 8: the libraries' own composite operators against the catalog's programs."""
    times, ops = parse_native(inp.data)
    mode = inp.data.get("context", {}).get("topofuzz_mode", "unknown")
    quick = " (quick run: indicative)" if mode != "full" else ""
    for w, (short, title, xlabel, xhead) in NATIVE_WORKLOADS.items():
        if w not in times:
            continue
        data = times[w]
        page.section(title + quick, w)
        page.dated(inp)
        page.text("A round is two composite operators that give the surface back; time per composite "
                  "operator. A topofuzz policy replays the catalog's minimal-operator programs "
                  "(bench/native_rounds.hpp); a library calls its own functions (Adapter::native_round).")
        present = [s for s in STRUCTURES if s in data]
        sizes = sorted({x for d in data.values() for x in d})
        rows = [[x] + [Cell(fmt_time(data[s][x].ns), title=data[s][x].raw_id) if x in data[s] else "–"
                       for s in present] for x in sizes]
        page.table([xhead] + [Cell(STRUCTURE_NAMES[s], title=s) for s in present], rows,
                   "time per composite operator" + quick)
        fits = []
        for s in present:
            name, k = complexity([(x, data[s][x].ns) for x in sorted(data[s])])
            o = ops.get(w, {}).get(s, {})
            lengths = "–" if not any(o.values()) else "%g – %g" % (o[min(o)], o[max(o)])
            vk = slope([(x, data[s][x].visits) for x in sorted(data[s]) if data[s][x].visits > 0])
            fits.append([LEGEND_NAMES[s], name, "%.2f" % k, lengths, "–" if math.isnan(vk) else "%.2f" % vk])
        page.table(["structure", "fitted growth of time", "log-log slope of time",
                    "minimal operators per composite (smallest – largest %s)" % xhead,
                    "log-log slope of visits"], fits, "fitted complexity" + quick)
        page.figure(plot_times("native_" + w, data, out, title + quick, xlabel), title + quick)


CHURN_NAMES = {
    "implicit": "topofuzz implicit", "linear": "topofuzz linear", "balanced": "topofuzz balanced",
    "hybrid": "topofuzz hybrid", "cgal": "CGAL Surface_mesh (Euler::split_face + join_face)",
    "openmesh": "OpenMesh PolyMesh (insert_edge + remove_edge, garbage_collection)",
}


def quantile(xs, q):
    """The q-quantile of xs, linearly interpolated (q = 0.5: the median)."""
    xs = sorted(xs)
    k = (len(xs) - 1) * q
    f = int(math.floor(k))
    c = min(f + 1, len(xs) - 1)
    return xs[f] + (xs[c] - xs[f]) * (k - f)


def repetitions(bench):
    """Per benchmark (its name without /min_time and /repeats): the per-operator times (ns) of
    every repetition (real_time / 2: two operators per iteration)."""
    out = {}
    for b in bench.get("benchmarks", []):
        if b.get("run_type") != "iteration":
            continue
        name = b.get("run_name", b["name"]).split("/min_time")[0].split("/iterations")[0]
        out.setdefault(name, []).append(b["real_time"] * UNIT[b.get("time_unit", "ns")] / 2.0)
    return out


def write_steady_state(page, churn, steady, out):
    """Issue 17: memory and time under churn, and the small-face ratios at the 75th percentile."""
    page.section("Steady state: churn, compaction and small faces", "steady")
    if churn.data:
        c = churn.data
        page.dated(churn, "; load average %s before, %s after" % (c.get("load_before", "?"), c.get("load_after", "?")))
        page.text("%s chord insert/delete pairs on one closed quad torus of %s faces, each structure in a "
                  "child process of its own (bench/bench_churn.cpp). A topofuzz mesh \"+ compact\" calls "
                  "compact() whenever half its edge ids are dead; without it the ids are never reused and "
                  "the arrays grow by two darts a pair. Resident set: VmRSS of the child (the torus "
                  "itself is about 75 MiB of it). Growth: from the sample after 10%% of the pairs to the "
                  "end." % ("{:,}".format(c["pairs"]), "{:,}".format(c["faces"])))
        rows, series, flat = [], [], []
        for name, samples in c["samples"].items():
            if not samples:
                rows.append([name, "failed", "–", "–", "–", "–", "–"])
                continue
            base, compact = name.split("+")[0], name.endswith("+compact")
            warm, last = samples[min(1, len(samples) - 1)], samples[-1]
            growth = 100.0 * (last[2] - warm[2]) / warm[2]
            label = CHURN_NAMES.get(base, base) + (" + compact" if compact else "")
            rows.append([label, fmt_time(1e9 * last[1] / last[0]) + " per pair",
                         "%.1f MiB" % (warm[2] / 2 ** 20), "%.1f MiB" % (last[2] / 2 ** 20),
                         "%.1f MiB" % (max(x[2] for x in samples) / 2 ** 20),
                         "%+.1f%%" % growth, "{:,}".format(last[3]) if last[3] >= 0 else "–"])
            if compact:
                flat.append((label, growth))
            series.append((name, [x[0] for x in samples], [x[2] / 2 ** 20 for x in samples]))
        page.table(["structure", "time", "resident after 10%", "at the end", "peak", "growth",
                    "dart id bound at the end"],
                   rows, "churn: time per insert/delete pair and resident memory")
        worst = max(flat, key=lambda x: abs(x[1])) if flat else None
        if worst:
            page.text("Goal: memory flat within 10%% after warm-up for every policy (with compaction): %s "
                      "(largest change %+.1f%%, %s)." % ("met" if abs(worst[1]) <= 10 else "NOT met", worst[1], worst[0]))
        page.figure(plot_curves("churn_memory", series, out, "resident memory under churn", "pairs done",
                                "resident set (MiB)"), "resident memory under churn")
    if steady.data:
        reps = repetitions(steady.data)
        ctx = steady.data.get("context", {})
        load = ctx.get("load_avg")
        page.dated(steady, "; load average %s at the start" % ("/".join("%.2f" % x for x in load) if load else "?"))
        page.text("Workloads 1 to 3 with a fixed working set (bench/README.md, \"Steady state\"), %s "
                  "repetitions of each in one run: the median, the range and the 75th percentile of the "
                  "time per operator. A goal's verdict holds only if it holds at the 75th percentile. The "
                  "peers run through the adapter API (its virtual call, corner lookup and id map are in "
                  "their times); the churn table above times their own calls."
                  % (max((len(v) for v in reps.values()), default=0)))
        structures = ["implicit", "linear", "balanced", "hybrid", "cgal", "openmesh"]
        peers = ["cgal", "openmesh"]

        def cell(name):
            xs = reps.get(name)
            if not xs:
                return "–"
            return Cell("%s [%s – %s] p75 %s" % (fmt_time(quantile(xs, 0.5)), fmt_time(min(xs)), fmt_time(max(xs)),
                                                 fmt_time(quantile(xs, 0.75))), title=name)

        goal_rows = []
        for workload, sizes, label in (("split_merge", ["4", "8"], "split/merge, s = "),
                                       ("handle", ["4", "8"], "handle, s = "),
                                       ("small_faces/quad", None, "quad torus, faces = "),
                                       ("small_faces/tri", None, "triangle torus, faces = ")):
            if sizes is None:
                sizes = sorted({n.split("/")[-1] for n in reps if n.startswith(workload + "/")}, key=int)
            rows = []
            for x in sizes:
                rows.append([label + x] + [cell("%s/%s/%s" % (workload, st, x)) for st in structures])
                h = reps.get("%s/hybrid/%s" % (workload, x))
                peer = [quantile(reps["%s/%s/%s" % (workload, p, x)], 0.75) for p in peers
                        if "%s/%s/%s" % (workload, p, x) in reps]
                if h and peer:
                    r = quantile(h, 0.75) / min(peer)
                    goal_rows.append(["hybrid against the fastest peer, " + label + x, "≤ 1.3×", "%.2f×" % r,
                                      Cell("met" if r <= 1.3 else "NOT met", css="met" if r <= 1.3 else "not-met")])
            if rows:
                page.table(["workload"] + [STRUCTURE_NAMES[s] for s in structures], rows,
                           "%s: median [range] and 75th percentile per operator" % workload)
        imp = {int(n.split("/")[-1]): quantile(v, 0.75) for n, v in reps.items() if n.startswith("split_merge/implicit/")}
        if len(imp) > 1:
            spread = max(imp.values()) / min(imp.values())
            goal_rows.append(["implicit split/merge from s = %d to %d: slowest over fastest" % (min(imp), max(imp)),
                              "≤ 2×",
                              "%.2f× (%s – %s at p75)" % (spread, fmt_time(min(imp.values())), fmt_time(max(imp.values()))),
                              Cell("met" if spread <= 2 else "NOT met", css="met" if spread <= 2 else "not-met")])
        if goal_rows:
            page.table(["goal (75th percentile)", "target", "measured", "verdict"], goal_rows,
                       "steady-state goals", css="goals text")


def write_import(page, inp, mode):
    """Workload 5: the import benchmark (medians of the repetitions when there are any)."""
    imp = inp.data
    page.section("Workload 5: import of a large polygon soup", "import")
    page.dated(inp, run_note(mode, "import.json"))
    benchmarks = imp.get("benchmarks", [])
    medians = any(b.get("aggregate_name") == "median" for b in benchmarks)
    rows = []
    for b in benchmarks:
        if medians and b.get("aggregate_name") != "median":
            continue  # the median of the repetitions only
        what = readable_benchmark_name(b["name"])
        if medians:
            what += " (median of %s repetitions)" % b.get("repetitions", "?")
        rows.append([Cell(what, code=b["name"]), fmt_time(b["real_time"] * UNIT[b.get("time_unit", "ns")]),
                     "%.3g M/s" % (b.get("faces_per_s", 0) / 1e6)])
    page.table(["reader", "time", "faces/s"], rows, "a 1000 × 1000 quad grid (one million faces) from an OFF file")


def run_note(mode, name):
    """How a bench/ file relates to the recorded run: written by it (quick or full), or left from an earlier one."""
    outputs = mode.run.get("outputs")
    if isinstance(outputs, list) and name not in outputs:
        return "; not written by the run in bench/run.json (left from an earlier run)"
    return "; %s run" % mode.mode if mode.mode in ("quick", "full") else ""


def write_mutants(page, inp):
    mutants = inp.data
    ms = mutants if isinstance(mutants, list) else mutants.get("mutants", [])
    page.section("Mutation testing", "mutants")
    page.dated(inp)
    killed = sum(1 for m in ms if m.get("killed"))
    page.text("%d of %d named kernel mutants killed." % (killed, len(ms)))
    rows = []
    for m in ms:
        engines = [e for e in ("properties", "campaign") if isinstance(m.get(e), dict) and m[e].get("killed")]
        if isinstance(m.get("crash"), dict) and m["crash"].get("killed"):
            engines.append("crash (%s)" % m["crash"].get("how", "?"))
        rows.append([m.get("id"), Cell(m.get("what") or m.get("name"), code=m.get("name")),
                     Cell("yes" if m.get("killed") else "NO", css=None if m.get("killed") else "not-met"),
                     ", ".join(engines) or "–"])
    page.table(["id", "mutant", "killed", "killed by"], rows, css="text")


def write_findings(page, inp, src, out):
    """The differential findings, each id linked to its reproducer (relative to where index.html is)."""
    findings = inp.data
    folder = os.path.join(src, "findings")
    page.section("Differential findings against CGAL and OpenMesh", "findings")
    page.dated(inp, "; made by `%s`" % findings["generated_by"] if findings.get("generated_by") else "")
    report_md = os.path.join(folder, "findings.md")
    if os.path.isfile(report_md):
        href = link(report_md, out)
        page.raw("\nExplanations and reproducers: [findings.md](%s).\n" % href,
                 '<p>Explanations and reproducers: <a href="%s">findings.md</a>.</p>' % html.escape(href))
    page.table(["adapter", "library", "operators", "operators/s"],
               [[STRUCTURE_NAMES.get(x["name"], x["name"]), x.get("version", "?"), x.get("operators", "?"),
                 "%.0f" % x.get("operators_per_second", 0)] for x in findings.get("adapters", [])], "adapters")
    rows = []
    for f in findings.get("findings", []):
        reproducer = os.path.join(folder, f["reproducer"]) if f.get("reproducer") else None
        id_cell = Cell(f["id"], href=link(reproducer, out) if reproducer and os.path.isfile(reproducer) else None,
                       title="reproducer %s" % f.get("reproducer") if reproducer else None)
        standalone = f.get("standalone") or "standalone/%s.cpp" % f["id"]
        standalone_path = os.path.join(folder, standalone)
        program = Cell("program", href=link(standalone_path, out)) if os.path.isfile(standalone_path) else "–"
        rows.append([id_cell, f.get("kind", "?").replace("_", " "), f.get("check", "?"),
                     f.get("classification", "?"), program])
    page.table(["id (reproducer)", "kind", "check", "classification", "standalone"], rows, "findings",
               css="text findings")


def write_exhaust(page, inp, src):
    """The bounded-exhaustive check: maps and instances per N, and the libraries at N = 4."""
    folder = os.path.join(src, "exhaust")
    page.section("Bounded-exhaustive verification", "exhaust")
    page.dated(inp, "; made by `make exhaust` (docs/exhaust.md)")
    rows = []
    for n in range(1, 9):
        path = os.path.join(folder, "reference-%d.json" % n)
        if not os.path.isfile(path):
            continue
        with open(path) as f:
            d = json.load(f)
        at_n = [m for m in d.get("maps", []) if m.get("edges") == n]
        inst = d.get("instances", {})
        applied = sum(inst.get(k, 0) for k in ("create_vertex", "delete_vertex", "insert_edge", "delete_edge"))
        secs = d.get("seconds", {})
        rows.append([n, sum(m.get("unrooted", 0) for m in at_n), sum(m.get("rooted", 0) for m in at_n),
                     sum(m.get("literature", 0) for m in at_n), applied, inst.get("rejected", 0),
                     len(d.get("failures", [])),
                     "%.1f" % (secs.get("enumeration", 0) + secs.get("instances", 0)), d.get("jobs", 1)])
    page.text("Every connected map up to N edges, once up to orientation-preserving isomorphism, against the "
              "rooted counts of Carrell and Chapuy; every operator instance on the maps up to N under every face "
              "policy with every oracle.")
    page.table(["N", "maps with N edges", "rooted maps", "literature", "instances (up to N)", "rejected",
                "failures", "seconds", "jobs"], rows, "maps and instances")
    rows = []
    for name, label in (("against-4.json", "as they are"), ("against-4-workarounds.json", "with --workarounds")):
        path = os.path.join(folder, name)
        if not os.path.isfile(path):
            continue
        with open(path) as f:
            d = json.load(f)
        for a in d.get("adapters", []):
            fs = [x for x in d.get("findings", []) if x.get("adapter") == a.get("name")]
            by_class = {}
            for x in fs:
                by_class[x.get("classification", "?")] = by_class.get(x.get("classification", "?"), 0) + 1
            rows.append([a.get("version", a.get("name")), label, a.get("instances", 0), a.get("operators", 0),
                         "%d (%s)" % (len(fs), ", ".join("%s %d" % kv for kv in sorted(by_class.items())) or "none")])
    if rows:
        page.table(["library", "adapter", "instances (N = 4)", "operators", "findings"], rows,
                   "the libraries on every instance up to 4 edges", css="text")


# The one-level count formulas of docs/schemes.md (P point-spheres, T = F - P triangles).
SCHEME_FORMULAS = [
    ("dual", "V' = F, E' = E, F' = V"),
    ("mid_edge", "V' = E + P, E' = 2E, F' = V + F - P"),
    ("catmull_clark", "V' = V + E + F - P, E' = 4E, F' = 2E + P"),
    ("doo_sabin", "V' = 2E + P, E' = 4E, F' = V + E + F - P (remeshing algorithm 1)"),
    ("doo_sabin_2", "as doo_sabin (remeshing algorithm 2, CREATEFACEMANIFOLD)"),
    ("vertex_truncation", "V' = 2E + P, E' = 3E, F' = F + V - P"),
    ("loop", "V' = V + E, E' = 4E, F' = 4T + P (triangles)"),
    ("sqrt3", "V' = V + T, E' = 3E, F' = 3T + P (triangles)"),
]


def read_off_mesh(path):
    """(positions, faces) of a plain OFF file as topofuzz writes it."""
    with open(path) as f:
        words = [w for line in f for w in line.split("#")[0].split()]
    assert words[0] == "OFF"
    nv, nf = int(words[1]), int(words[2])
    pos = [tuple(float(x) for x in words[4 + 3 * i:7 + 3 * i]) for i in range(nv)]
    faces, at = [], 4 + 3 * nv
    for _ in range(nf):
        k = int(words[at])
        faces.append([int(x) for x in words[at + 1:at + 1 + k]])
        at += 1 + k
    return pos, faces


def plot_schemes(name, folder, schemes, out_dir, title):
    """The mesh `name` before and after one level of each scheme, from the OFF files that
    reports/tools/scheme_pictures.py wrote with `topofuzz remesh`; returns (svg, png)."""
    import matplotlib
    matplotlib.use("Agg")
    matplotlib.rcParams["svg.hashsalt"] = "topofuzz"
    import matplotlib.pyplot as plt
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    panels = [(name, "before")] + [("%s-%s" % (name, s), s) for s in schemes]
    cols = 4
    rows = (len(panels) + cols - 1) // cols
    fig = plt.figure(figsize=(3.0 * cols, 3.0 * rows))
    for k, (stem, label) in enumerate(panels):
        pos, faces = read_off_mesh(os.path.join(folder, stem + ".off"))
        ax = fig.add_subplot(rows, cols, k + 1, projection="3d")
        polys = [[pos[i] for i in f] for f in faces]
        ax.add_collection3d(Poly3DCollection(polys, facecolor="#9ecae1", edgecolor="#08306b", linewidths=0.4,
                                             alpha=0.9))
        xs, ys, zs = zip(*pos)
        span = max(max(xs) - min(xs), max(ys) - min(ys), max(zs) - min(zs)) / 2 or 1
        for setter, v in ((ax.set_xlim, xs), (ax.set_ylim, ys), (ax.set_zlim, zs)):
            mid = (max(v) + min(v)) / 2
            setter(mid - span, mid + span)
        ax.view_init(elev=28, azim=35)
        ax.set_axis_off()
        ax.set_title("%s (F = %d)" % (label, len(faces)), fontsize=9)
    fig.suptitle(title, fontsize=11)
    return save_figure(plt, fig, "schemes_" + name, out_dir, 90)


def write_schemes(page, bench_inp, src, out):
    """The remeshing schemes: formulas, the libraries' methods against them, the 10^6-face timings."""
    path = os.path.join(src, "schemes", "differential.jsonl")
    rows_in = []
    if os.path.isfile(path):
        with open(path) as f:
            rows_in = [json.loads(line) for line in f if line.strip()]
    if not rows_in and not bench_inp.data:
        return
    page.section("Remeshing schemes", "schemes")
    page.text("Each scheme is a program of the four minimal operators (docs/schemes.md), checked after every "
              "application against its count formula and a reference construction built from the darts, up to "
              "isomorphism. The libraries' subdivision methods ran on the same closed meshes (`make remesh-diff`: "
              "schemes/differential.md); \"inside\" counts the comparisons inside the method's documented domain.")
    by_scheme = {}
    for r in rows_in:
        d = by_scheme.setdefault(r["scheme"], {})
        m = d.setdefault(r["method"], [0, 0, 0])
        if r.get("outside"):
            m[2] += 1
        else:
            m[1] += 1
            m[0] += r["outcome"] == "agrees"
    rows = []
    for name, formula in SCHEME_FORMULAS:
        methods = by_scheme.get(name, {})
        agree = "; ".join("%s: %d of %d inside agree, %d outside" % (k.split("::")[-1], v[0], v[1], v[2])
                          for k, v in sorted(methods.items())) or "no library method"
        rows.append([name, formula, agree])
    page.table(["scheme", "one level", "libraries (agree / inside, outside)"], rows,
               "schemes and the libraries' methods", css="text")
    bench = bench_inp.data
    if isinstance(bench, dict):
        med = {}
        for b in bench.get("benchmarks", []):
            if b.get("aggregate_name") != "median":
                continue
            parts = b["run_name"].split("/")
            if len(parts) >= 3:
                med[(parts[1], parts[2])] = b["real_time"]  # ms (manual time)
        rows = []
        for scheme, peers_of in (("catmull_clark", "catmull_clark"), ("doo_sabin", "doo_sabin"),
                                 ("doo_sabin_2", "doo_sabin"), ("loop", "loop")):
            t = {k: med.get((scheme, k)) for k in ("implicit", "balanced", "hybrid")}
            t.update({k: med.get((peers_of, k)) for k in ("cgal", "openmesh")})
            peers = [t[k] for k in ("cgal", "openmesh") if t[k]]
            if not t["implicit"] or not peers:
                continue
            fastest = min(peers)
            cell = lambda v: "%.0f ms" % v if v else "–"
            ratio = lambda v: "%.2fx" % (v / fastest) if v else "–"
            rows.append([scheme, cell(t["implicit"]), cell(t["balanced"]), cell(t["hybrid"]), cell(t["cgal"]),
                         cell(t["openmesh"]), ratio(t["implicit"]), ratio(t["balanced"]), ratio(t["hybrid"])])
        page.dated(bench_inp, "; one level on a 10^6-face torus, the medians of 3 repetitions (goal: implicit no "
                              "slower than the faster library, balanced within 2x); doo_sabin_2 is remeshing "
                              "algorithm 2, against the libraries' Doo-Sabin")
        page.table(["scheme", "topofuzz implicit", "topofuzz balanced", "topofuzz hybrid", "CGAL", "OpenMesh",
                    "implicit / fastest", "balanced / fastest", "hybrid / fastest"], rows,
                   "one level on 10^6 faces", css="text")
    pictures = os.path.join(src, "schemes", "pictures")
    if os.path.isfile(os.path.join(pictures, "cube.off")):
        page.text("The cube and a triangulated torus before and after one level of each scheme, drawn from the "
                  "positions the programs carry (schemes/pictures/, written by `make scheme-pictures` with "
                  "`topofuzz remesh`, every result checked against its formula and reference).")
        for name, schemes, title in (
                ("cube", ["dual", "mid_edge", "catmull_clark", "doo_sabin", "vertex_truncation"],
                 "The cube, one level of each scheme"),
                ("torus", ["dual", "mid_edge", "catmull_clark", "doo_sabin", "vertex_truncation", "loop", "sqrt3"],
                 "A triangulated torus, one level of each scheme")):
            if all(os.path.isfile(os.path.join(pictures, "%s-%s.off" % (name, sch))) for sch in schemes):
                page.figure(plot_schemes(name, pictures, schemes, out, title), title)


def write_fuzz(page, inp, mode):
    fuzz = inp.data
    page.section("Fuzzing campaign", "fuzzing")
    page.dated(inp, run_note(mode, "fuzz.json"))
    page.table(["seed", "policies", "operators", "sequences", "seconds", "checked operators/s", "failures"],
               [[fuzz.get("seed"), ", ".join(fuzz.get("policies", [])), fuzz.get("operators"),
                 fuzz.get("sequences", "–"),
                 "%.1f" % fuzz.get("seconds", 0), "%.0f" % fuzz.get("operators_per_second", 0), fuzz.get("failures")]])


if __name__ == "__main__":
    sys.exit(main())
