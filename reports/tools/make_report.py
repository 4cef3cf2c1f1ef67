#!/usr/bin/env python3
"""topofuzz report: turns the latest JSON results into reports/index.html and reports/summary.md.

Inputs (each optional; a missing one is reported as missing):
  <in>/bench/faces.json    Google Benchmark JSON of build/release/bench/topofuzz_bench_faces
  <in>/bench/import.json   Google Benchmark JSON of build/release/bench/topofuzz_bench_import
  <in>/bench/fuzz.json     statistics of a fuzzing campaign (topofuzz fuzz --stats)
  <in>/mutants.json        topofuzz mutants
  <in>/findings/index.json topofuzz diff
Outputs: <out>/index.html, <out>/summary.md, <out>/plots/*.png and *.svg (matplotlib).
"""
import argparse
import html
import json
import math
import os
import platform
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

STRUCTURES = ["implicit", "linear", "balanced", "hybrid", "cgal", "openmesh"]
LABELS = {
    "implicit": "topofuzz implicit (O(1))",
    "linear": "topofuzz linear (O(min(s1,s2)))",
    "balanced": "topofuzz balanced DLFL (O(log s))",
    "hybrid": "topofuzz hybrid",
    "cgal": "CGAL Surface_mesh",
    "openmesh": "OpenMesh PolyMesh",
}
UNIT = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


def load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


def parse_faces(bench):
    """{workload: {structure: {size: (ns per operator, visits per operator)}}} and validators."""
    pairs, validate = {}, {}
    for b in bench.get("benchmarks", []):
        if b.get("run_type") == "aggregate" or b.get("error_occurred"):
            continue
        parts = b["name"].split("/")
        t = b["real_time"] * UNIT[b.get("time_unit", "ns")]
        if parts[0] in ("split_merge", "handle"):
            workload, structure, size = parts[0], parts[1], int(parts[2])
            pairs.setdefault(workload, {}).setdefault(structure, {})[size] = (t / 2, b.get("visits", 0.0))
        elif parts[0] == "small_faces":
            workload, structure, size = "small_faces_" + parts[1], parts[2], int(parts[3])
            pairs.setdefault(workload, {}).setdefault(structure, {})[size] = (t / 2, b.get("visits", 0.0))
        elif parts[0] == "validate":
            validate.setdefault(parts[1], {})[int(parts[2])] = b.get("darts_per_s", 0.0)
    return pairs, validate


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


def fmt_time(ns):
    if ns != ns:
        return "–"
    for unit, scale in (("s", 1e9), ("ms", 1e6), ("µs", 1e3)):
        if ns >= scale:
            return "%.3g %s" % (ns / scale, unit)
    return "%.3g ns" % ns


def plot(workload, data, out_dir, title, xlabel):
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    for s in STRUCTURES:
        if s not in data:
            continue
        xs = sorted(data[s])
        ax.loglog(xs, [data[s][x][0] for x in xs], marker="o", markersize=3, label=LABELS[s])
    ax.set_xlabel(xlabel)
    ax.set_ylabel("time per operator (ns)")
    ax.set_title(title)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    names = []
    for ext in ("svg", "png"):
        name = "plots/%s.%s" % (workload, ext)
        fig.savefig(os.path.join(out_dir, name), dpi=110)
        names.append(name)
    plt.close(fig)
    return names


def plot_visits(workload, data, out_dir):
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    for s in ("linear", "balanced", "hybrid"):
        if s not in data:
            continue
        xs = sorted(data[s])
        ax.loglog(xs, [max(data[s][x][1], 1e-1) for x in xs], marker="o", markersize=3, label=LABELS[s])
    ax.set_xlabel("face size s")
    ax.set_ylabel("darts + tree nodes visited per operator")
    ax.set_title("Deterministic cost counters: %s" % workload.replace("_", " "))
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    names = []
    for ext in ("svg", "png"):
        name = "plots/%s_visits.%s" % (workload, ext)
        fig.savefig(os.path.join(out_dir, name), dpi=110)
        names.append(name)
    plt.close(fig)
    return names


def machine(bench):
    ctx = (bench or {}).get("context", {})
    model = "?"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return {
        "host": ctx.get("host_name", platform.node()),
        "cpu": model,
        "cpus": ctx.get("num_cpus", os.cpu_count()),
        "mhz": ctx.get("mhz_per_cpu", "?"),
        "os": platform.platform(),
        "date": ctx.get("date", "?"),
        "build": ctx.get("library_build_type", "?"),
        "load": ctx.get("load_avg", []),
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--in", dest="src", default="reports")
    ap.add_argument("--out", default="reports")
    a = ap.parse_args()
    os.makedirs(os.path.join(a.out, "plots"), exist_ok=True)
    faces = load(os.path.join(a.src, "bench", "faces.json"))
    imp = load(os.path.join(a.src, "bench", "import.json"))
    fuzz = load(os.path.join(a.src, "bench", "fuzz.json"))
    mutants = load(os.path.join(a.src, "mutants.json"))
    findings = load(os.path.join(a.src, "findings", "index.json"))

    md, body, images = [], [], []

    def table(headers, rows, caption=None):
        if caption:
            md.append("\n**%s**\n" % caption)
        md.append("| " + " | ".join(headers) + " |")
        md.append("|" + "---|" * len(headers))
        for r in rows:
            md.append("| " + " | ".join(str(c) for c in r) + " |")
        h = "<table>"
        if caption:
            h += "<caption>%s</caption>" % html.escape(caption)
        h += "<tr>" + "".join("<th>%s</th>" % html.escape(str(x)) for x in headers) + "</tr>"
        for r in rows:
            h += "<tr>" + "".join("<td>%s</td>" % html.escape(str(c)) for c in r) + "</tr>"
        body.append(h + "</table>")

    def section(title, text=None):
        md.append("\n## %s\n" % title)
        body.append("<h2>%s</h2>" % html.escape(title))
        if text:
            md.append(text)
            body.append("<p>%s</p>" % html.escape(text))

    def figure(names, alt):
        svg, png = names
        md.append("\n![%s](%s)\n" % (alt, png))
        body.append('<figure><img src="%s" alt="%s" width="720"><figcaption>%s (<a href="%s">PNG</a>)</figcaption></figure>'
                    % (svg, html.escape(alt), html.escape(alt), png))
        images.append(svg)

    mach = machine(faces or imp)
    md.append("# topofuzz results\n")
    md.append("Generated by `topofuzz report` from the JSON files under reports/. Machine: %s, %s CPUs at %s MHz, %s; "
              "benchmarks run %s (Google Benchmark, %s build)." % (mach["cpu"], mach["cpus"], mach["mhz"], mach["os"],
                                                                 mach["date"], mach["build"]))
    body.append("<h1>topofuzz results</h1><p class='machine'>Machine: %s, %s CPUs at %s MHz, %s; benchmarks run %s.</p>"
                % tuple(html.escape(str(x)) for x in (mach["cpu"], mach["cpus"], mach["mhz"], mach["os"], mach["date"])))

    goals = []
    if faces:
        pairs, validate = parse_faces(faces)
        titles = {
            "split_merge": ("Workload 1: split and re-merge one s-gon (insert a chord, delete it)", "face size s"),
            "handle": ("Workload 2: a handle between two s-gon faces (insert, delete)", "face size s"),
            "small_faces_tri": ("Workload 3: random delete + re-insert on a triangle torus", "faces"),
            "small_faces_quad": ("Workload 3: random delete + re-insert on a quad torus", "faces"),
        }
        for w, (title, xlabel) in titles.items():
            if w not in pairs:
                continue
            data = pairs[w]
            section(title)
            sizes = sorted({x for s in data.values() for x in s})
            rows = []
            for x in sizes:
                rows.append([x] + [fmt_time(data[s][x][0]) if s in data and x in data[s] else "–" for s in STRUCTURES])
            table(["s" if xlabel.startswith("face") else "faces"] + STRUCTURES, rows, "time per operator")
            if w in ("split_merge", "handle"):
                fits = []
                for s in STRUCTURES:
                    if s in data:
                        pts = [(x, data[s][x][0]) for x in sorted(data[s])]
                        name, k = complexity(pts)
                        vk = slope([(x, data[s][x][1]) for x in sorted(data[s]) if x >= 256])
                        fits.append([LABELS[s], name, "%.2f" % k, "–" if math.isnan(vk) else "%.2f" % vk])
                table(["structure", "fitted growth of time", "log-log slope of time (s ≥ 256)",
                       "log-log slope of visits"], fits, "fitted complexity")
                figure(plot(w, data, a.out, title, xlabel), title)
                figure(plot_visits(w, data, a.out), "cost counters, " + title)
            else:
                figure(plot(w, data, a.out, title, xlabel), title)

        # the goals of the benchmarking issue
        def t(w, s, x):
            return pairs.get(w, {}).get(s, {}).get(x, (float("nan"), 0))[0]
        for w in ("split_merge", "handle"):
            top = max(pairs.get(w, {}).get("balanced", {4: 0}))
            for peer in ("cgal", "openmesh"):
                r = t(w, peer, top) / t(w, "balanced", top)
                goals.append(["%s at s = %d: %s / balanced per operator" % (w, top, peer), "≥ 1000×", "%.0f×" % r,
                              "met" if r >= 1000 else "NOT met"])
        for w in ("split_merge", "handle"):
            imp_t = [v[0] for v in pairs.get(w, {}).get("implicit", {}).values()]
            if imp_t:
                r = max(imp_t) / min(imp_t)
                goals.append(["%s: implicit max / min over the sweep" % w, "≤ 2×", "%.2f×" % r, "met" if r <= 2 else "NOT met"])
        for w, x in (("split_merge", 4), ("split_merge", 8), ("handle", 4), ("handle", 8),
                     ("small_faces_tri", 1000), ("small_faces_quad", 1000)):
            best = min(t(w, "cgal", x), t(w, "openmesh", x))
            r = t(w, "hybrid", x) / best
            goals.append(["%s at %s: hybrid / fastest peer" % (w, x), "≤ 1.3×", "%.2f×" % r, "met" if r <= 1.3 else "NOT met"])
        if validate:
            section("Workload 4: validity checking throughput", "Darts checked per second on closed quad tori.")
            checkers = sorted(validate)
            sizes = sorted({x for c in validate.values() for x in c})
            table(["faces"] + checkers,
                  [[x] + ["%.3g M darts/s" % (validate[c].get(x, 0) / 1e6) for c in checkers] for x in sizes],
                  "validator throughput")
            for mine in ("topofuzz_rotation_system", "topofuzz_half_edge"):
                if mine in validate and "cgal_is_valid_polygon_mesh" in validate:
                    worst = min(validate[mine][x] / validate["cgal_is_valid_polygon_mesh"][x]
                                for x in sizes if x in validate[mine] and x in validate["cgal_is_valid_polygon_mesh"])
                    goals.append(["%s / CGAL is_valid_polygon_mesh (worst size)" % mine, "≥ 3×", "%.2f×" % worst,
                                  "met" if worst >= 3 else "NOT met"])
        section("Goals", "Measured ratios against the goals of the benchmarking issue (time per operator, same run).")
        table(["goal", "target", "measured", "verdict"], goals)
    else:
        section("Benchmarks", "No reports/bench/faces.json: run `topofuzz bench`.")

    if imp:
        section("Workload 5: import of a large polygon soup")
        rows = []
        medians = any(b.get("aggregate_name") == "median" for b in imp.get("benchmarks", []))
        for b in imp.get("benchmarks", []):
            if medians and b.get("aggregate_name") != "median":
                continue  # the median of the repetitions only
            rows.append([b["name"], fmt_time(b["real_time"] * UNIT[b.get("time_unit", "ns")]),
                         "%.3g M/s" % (b.get("faces_per_s", 0) / 1e6)])
        table(["reader", "time", "faces/s"], rows, "a 1000 × 1000 quad grid (one million faces) from an OFF file")

    if mutants:
        section("Mutation testing")
        ms = mutants if isinstance(mutants, list) else mutants.get("mutants", [])
        killed = sum(1 for m in ms if m.get("killed"))
        md.append("%d of %d named kernel mutants killed." % (killed, len(ms)))
        body.append("<p>%d of %d named kernel mutants killed.</p>" % (killed, len(ms)))
        table(["id", "mutant", "killed"], [[m.get("id"), m.get("name"), "yes" if m.get("killed") else "NO"] for m in ms])
    if findings:
        section("Differential findings against CGAL and OpenMesh", "See findings/findings.md for explanations and reproducers.")
        table(["adapter", "library", "operators", "operators/s"],
              [[x["name"], x["version"], x["operators"], "%.0f" % x["operators_per_second"]] for x in findings.get("adapters", [])])
        table(["id", "kind", "check", "classification"],
              [[f["id"], f["kind"], f["check"], f["classification"]] for f in findings.get("findings", [])])
    if fuzz:
        section("Fuzzing campaign")
        table(["seed", "policies", "operators", "seconds", "checked operators/s", "failures"],
              [[fuzz.get("seed"), ",".join(fuzz.get("policies", [])), fuzz.get("operators"), "%.1f" % fuzz.get("seconds", 0),
                "%.0f" % fuzz.get("operators_per_second", 0), fuzz.get("failures")]])

    page = """<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>topofuzz results</title>
<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em}table{border-collapse:collapse;margin:1em 0}
td,th{border:1px solid #bbb;padding:2px 8px;text-align:right;font-size:90%%}caption{font-weight:bold;text-align:left}
figure{margin:1em 0}</style></head>
<body data-tables="%d" data-images="%d">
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
""" % (sum(b.startswith("<table") for b in body), len(images), "\n".join(body))
    with open(os.path.join(a.out, "index.html"), "w") as f:
        f.write(page)
    with open(os.path.join(a.out, "summary.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    print("report: %s/index.html (%d tables, %d images), %s/summary.md"
          % (a.out, sum(b.startswith("<table") for b in body), len(images), a.out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
