#!/usr/bin/env python3
"""Line and branch coverage of kernel/ and oracles/ from a `coverage` preset build whose tests
have run (make coverage): gcovr twice, once counting every branch g++ emits (the exception
edges of calls that may throw included) and once without the branches that only an exception
takes (--exclude-throw-branches). Writes coverage.json and coverage.md into OUT.

Usage: coverage.py ROOT BUILD_DIR OUT [--min-branches PERCENT]
Exit status 0 written (and the branch goal met when --min-branches is given), 1 the goal
missed, 2 usage error or gcovr failed."""
import json
import os
import subprocess
import sys
import time

from atomic import write_atomically

FOLDERS = ["kernel", "oracles"]


def gcovr(root, build, extra):
    cmd = ["gcovr", "-r", root, "--object-directory", build, "--json-summary", "-",
           "--exclude-unreachable-branches"]
    for f in FOLDERS:
        cmd += ["--filter", os.path.join(root, f) + "/"]
    p = subprocess.run(cmd + extra, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if p.returncode != 0:
        print(f"coverage.py: {' '.join(cmd + extra)} failed:\n{p.stderr}", file=sys.stderr)
        sys.exit(2)
    return json.loads(p.stdout)


def folder_totals(summary):
    out = {}
    for f in summary["files"]:
        top = f["filename"].split("/")[0]
        t = out.setdefault(top, {"lines": 0, "lines_covered": 0, "branches": 0, "branches_covered": 0})
        t["lines"] += f["line_total"]
        t["lines_covered"] += f["line_covered"]
        t["branches"] += f["branch_total"]
        t["branches_covered"] += f["branch_covered"]
    return out


def pct(covered, total):
    return 100.0 * covered / total if total else 100.0


def main():
    args = sys.argv[1:]
    if len(args) < 3:
        print(__doc__, file=sys.stderr)
        return 2
    root, build, out = (os.path.abspath(a) for a in args[:3])
    goal = None
    if len(args) == 5 and args[3] == "--min-branches":
        goal = float(args[4])
    elif len(args) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    every = gcovr(root, build, [])
    no_throw = gcovr(root, build, ["--exclude-throw-branches"])
    os.makedirs(out, exist_ok=True)
    doc = {"date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
           "every_branch": every, "without_throw_branches": no_throw}
    write_atomically(os.path.join(out, "coverage.json"), json.dumps(doc, indent=1) + "\n")
    a, b = folder_totals(every), folder_totals(no_throw)
    lines = ["# Coverage of kernel/ and oracles/", "",
             f"`make coverage` ({doc['date']}): the `coverage` preset (g++ 12 `--coverage -O0`, no "
             "adapters), its ctest suite, then gcovr 5. *Every branch* counts each edge g++ emits, "
             "the exception edge of every call that may throw included; *without throw branches* "
             "leaves out the edges only an exception takes (`--exclude-throw-branches`). "
             "Unreachable branches are left out of both.", "",
             "| folder | lines | branches (every) | branches (without throw branches) |",
             "|---|---|---|---|"]
    for top in FOLDERS:
        if top not in a:
            continue
        x, y = a[top], b[top]
        lines.append(f"| {top}/ | {pct(x['lines_covered'], x['lines']):.1f}% of {x['lines']} | "
                     f"{pct(x['branches_covered'], x['branches']):.1f}% of {x['branches']} | "
                     f"{pct(y['branches_covered'], y['branches']):.1f}% of {y['branches']} |")
    lines += ["", "## Files below 95% of their branches (without throw branches)", "",
              "| file | lines | branches |", "|---|---|---|"]
    for f in sorted(no_throw["files"], key=lambda f: f["filename"]):
        if f["branch_total"] and pct(f["branch_covered"], f["branch_total"]) < 95:
            lines.append(f"| `{f['filename']}` | {pct(f['line_covered'], f['line_total']):.1f}% | "
                         f"{pct(f['branch_covered'], f['branch_total']):.1f}% of {f['branch_total']} |")
    write_atomically(os.path.join(out, "coverage.md"), "\n".join(lines) + "\n")
    total_b = sum(v["branches"] for v in b.values())
    covered_b = sum(v["branches_covered"] for v in b.values())
    overall = pct(covered_b, total_b)
    print(f"coverage: kernel/ and oracles/: {overall:.1f}% of {total_b} branches without throw "
          f"branches; wrote {out}/coverage.md", file=sys.stderr)
    if goal is not None and overall < goal:
        print(f"coverage: below the goal of {goal:g}%", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
