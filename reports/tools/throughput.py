#!/usr/bin/env python3
"""The campaign's throughput in one run: `topofuzz fuzz` with the engine of before (every
policy its own CheckedMesh, --per-policy-oracles), the shared lockstep at K = 1, 8 and 32
(--check-every), and no oracle at all (--unchecked), each for the same time on the same
machine, one after the other. Writes throughput.json and throughput.md into OUT.

Each configuration runs --repeat times (the rounds interleaved, so that a slow minute of the
machine touches every row alike); the table gives the median and the range.

Usage: throughput.py TOPOFUZZ OUT [--seconds S] [--seed N] [--repeat R]
Exit status 0 written, 1 a campaign failed or found something, 2 usage error."""
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time

from atomic import write_atomically

RUNS = [
    ("before: one CheckedMesh per policy", ["--per-policy-oracles"]),
    ("lockstep, K = 1 (every oracle after every operator)", ["--check-every", "1"]),
    ("lockstep, K = 8 (the default)", ["--check-every", "8"]),
    ("lockstep, K = 32", ["--check-every", "32"]),
    ("unchecked (decoding and policies, no oracle)", ["--unchecked"]),
]


def main():
    args = sys.argv[1:]
    if len(args) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    binary, out = args[0], args[1]
    seconds, seed, repeat = 20.0, 1, 3
    rest = args[2:]
    while rest:
        if rest[0] == "--seconds" and len(rest) > 1:
            seconds = float(rest[1])
        elif rest[0] == "--seed" and len(rest) > 1:
            seed = int(rest[1])
        elif rest[0] == "--repeat" and len(rest) > 1:
            repeat = max(1, int(rest[1]))
        else:
            print(f"throughput.py: unknown argument {rest[0]}", file=sys.stderr)
            return 2
        rest = rest[2:]
    os.makedirs(out, exist_ok=True)
    results = [None] * len(RUNS)
    rates = [[] for _ in RUNS]
    load_before = os.getloadavg()
    with tempfile.TemporaryDirectory() as work:
        for _ in range(repeat):
            for i, (name, flags) in enumerate(RUNS):
                stats = os.path.join(work, "stats.json")
                cmd = [binary, "fuzz", "--seconds", str(seconds), "--seed", str(seed), "--stats",
                       stats, "--out", os.path.join(work, "findings")] + flags
                p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
                if p.returncode != 0:
                    print(f"throughput.py: {' '.join(cmd)} exited {p.returncode}\n{p.stdout}{p.stderr}",
                          file=sys.stderr)
                    return 1
                with open(stats, encoding="utf-8") as f:
                    st = json.load(f)
                rates[i].append(st["statements_per_second"])
                print(f"{name}: {st['statements_per_second']:.0f} statements/s", file=sys.stderr)
                results[i] = {"name": name, "flags": flags, "policies": st["policies"],
                              "check_every": st.get("check_every"), "unchecked": st.get("unchecked")}
    for i, r in enumerate(results):
        r["statements_per_second_runs"] = rates[i]
        r["statements_per_second"] = statistics.median(rates[i])
    load_after = os.getloadavg()
    base = results[0]["statements_per_second"]
    unchecked = results[-1]["statements_per_second"]
    doc = {
        "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
        "machine": f"{platform.machine()}, {os.cpu_count()} cores",
        "load_average_before": load_before[0],
        "load_average_after": load_after[0],
        "seconds_per_run": seconds,
        "repeat": repeat,
        "seed": seed,
        "runs": results,
    }
    write_atomically(os.path.join(out, "throughput.json"), json.dumps(doc, indent=2) + "\n")
    lines = [
        "# Campaign throughput",
        "",
        f"`topofuzz fuzz --seconds {seconds:g} --seed {seed}` over the four face policies "
        f"(implicit, linear, balanced, hybrid), {repeat} rounds of one run per row, interleaved, "
        f"on {doc['machine']} "
        f"({doc['date']}; load average {load_before[0]:.2f} before, {load_after[0]:.2f} after). "
        "A statement is a minimal operator or a composite statement (its whole program). "
        "Regenerate: `make throughput`.",
        "",
        "| engine | flags | statements/s (median) | range | × before | share of unchecked |",
        "|---|---|---|---|---|---|",
    ]
    for r in results:
        rate = r["statements_per_second"]
        runs = r["statements_per_second_runs"]
        lines.append(f"| {r['name']} | `{' '.join(r['flags'])}` | {rate:,.0f} | "
                     f"{min(runs):,.0f}–{max(runs):,.0f} | {rate / base:.1f}× | "
                     f"{100 * rate / unchecked:.0f}% |")
    lines += [
        "",
        "K is the interval of the whole-mesh oracles (`--check-every`); the incremental oracles "
        "run after every operator, and every oracle runs at the end of each sequence "
        "(docs/oracle-rules.md, \"Lockstep\"; at K = 1 only the comparison of stored faces with "
        "Facing as sets, which the other stored-faces rules imply, waits for the end of the "
        "sequence). The detection latency that K costs, per mutant, is in reports/mutants.md. "
        "The engine of before ran 9,158 statements/s on this machine before this work (the "
        "earlier `topofuzz fuzz --stats`); it gains from the decoder's reused buffers here.",
        "",
    ]
    write_atomically(os.path.join(out, "throughput.md"), "\n".join(lines))
    return 0


if __name__ == "__main__":
    sys.exit(main())
