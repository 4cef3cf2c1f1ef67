#!/usr/bin/env python3
"""Rule mutants: for every oracle rule in docs/oracle-rules.md, the rule's own negative tests
must fail when that rule alone is disabled (TOPOFUZZ_DISABLE_RULE=oracle/rule, see
oracles/include/topofuzz/oracles/violation.hpp) and pass when nothing is disabled.

Usage: rule_mutants.py TOPOFUZZ_TESTS DOCS/oracle-rules.md [--report FILE.md]
Exit status 0 every rule mutant killed by its tests, 1 one survived or a test fails unmutated,
2 usage error (a table row naming no test, a test that does not exist)."""
import os
import re
import subprocess
import sys


def parse(doc_path):
    """(oracle, rule, [gtest names], note) per table row; rows of unreachable rules keep their note."""
    rows, oracle, header = [], None, None
    with open(doc_path, encoding="utf-8") as f:
        lines = f.read().splitlines()
    for n, line in enumerate(lines, 1):
        heading = re.match(r"^## .*\(oracle `([a-z_]+)`", line)
        if line.startswith("## "):
            oracle = heading.group(1) if heading else None
            continue
        if not line.startswith("| ") or line.startswith("|---"):
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if line.startswith("| rule |") or line.startswith("| oracle |") or line.startswith("| test |"):
            header = cells
            continue
        if header is None or header[0] == "test":
            continue  # the behaviours pinned beside the oracles: not rules
        if header[0] == "oracle":  # | oracle | rule | what | violated by |
            o = cells[0].strip("`")
            o = "*" if o.startswith("(") else o
            rule, by = cells[1].strip("`"), cells[3]
        else:  # | rule | what | violated by |
            o, rule, by = oracle, cells[0].strip("`"), cells[2]
        if o is None:
            print(f"{doc_path}:{n}: a rule row outside an oracle's section", file=sys.stderr)
            sys.exit(2)
        tests = re.findall(r"`([A-Za-z0-9_]+\.[A-Za-z0-9_*]+)`", by)
        rows.append((o, rule, tests, by, n))
    return rows


def run(binary, tests, disabled):
    env = dict(os.environ)
    env.pop("TOPOFUZZ_DISABLE_RULE", None)
    if disabled:
        env["TOPOFUZZ_DISABLE_RULE"] = disabled
    p = subprocess.run([binary, "--gtest_filter=" + ":".join(tests), "--gtest_brief=1"],
                       env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                       timeout=300)
    ran = re.search(r"\[==========\] (\d+) tests? from", p.stdout)
    return p.returncode, int(ran.group(1)) if ran else 0, p.stdout


def main():
    args = sys.argv[1:]
    report = None
    if "--report" in args:
        i = args.index("--report")
        report = args[i + 1]
        del args[i:i + 2]
    if len(args) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    binary, doc = args
    rows = parse(doc)
    out, killed, survived, skipped = [], 0, 0, []
    for oracle, rule, tests, by, line in rows:
        name = f"{oracle}/{rule}"
        if "unreachable" in by:
            skipped.append((name, by))
            continue
        if not tests:
            print(f"{doc}:{line}: {name} names no test", file=sys.stderr)
            return 2
        rc, ran, text = run(binary, tests, None)
        if ran < len([t for t in tests if "*" not in t]):
            print(f"{doc}:{line}: {name}: {', '.join(tests)}: only {ran} of them exist", file=sys.stderr)
            return 2
        if rc != 0:
            print(f"FAIL {name}: its tests fail without any mutant:\n{text[-2000:]}")
            return 1
        rc, _, text = run(binary, tests, name)
        failed = re.findall(r"\[  FAILED  \] ([A-Za-z0-9_.]+)", text)
        if rc != 0:
            killed += 1
            out.append(f"| `{name}` | killed | {', '.join(sorted(set(failed))) or 'exit ' + str(rc)} |")
            print(f"killed   {name:<50} by {', '.join(sorted(set(failed))) or 'exit ' + str(rc)}")
        else:
            survived += 1
            out.append(f"| `{name}` | **survived** | {', '.join(tests)} passed without the rule |")
            print(f"SURVIVED {name:<50} {', '.join(tests)} pass without the rule")
    for name, why in skipped:
        out.append(f"| `{name}` | not run | {why} |")
    print(f"\nrule mutants: {killed} of {killed + survived} killed by their own negative tests"
          f" ({len(skipped)} rules without a test of their own, each explained in the table)")
    if report:
        text = ("# Rule mutants\n\nEach rule of `docs/oracle-rules.md` disabled alone "
                "(`TOPOFUZZ_DISABLE_RULE=oracle/rule`) and its own negative tests run "
                "(`tests/rule_mutants.py`).\n\n"
                f"**{killed} of {killed + survived} killed.**\n\n| rule | result | by |\n|---|---|---|\n"
                + "\n".join(out) + "\n")
        tmp = report + ".tmp"
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(tmp, report)
    return 0 if survived == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
