#!/usr/bin/env python3
"""Adapter plugins (`topofuzz diff --adapter PATH[:OPTIONS]`, diff/plugin.hpp): the CGAL and
OpenMesh plugins replay the committed findings exactly like the compiled-in adapters (the CGAL
one reproduces), their "workarounds" option avoids them, and plugins that cannot be used are
refused with exit 2 and a message that says why. `topofuzz native --adapter` drives a plugin's
native operators like the compiled-in adapter's.

usage: plugin_check.py TOPOFUZZ CGAL_PLUGIN OPENMESH_PLUGIN WRONG_ABI_PLUGIN WRONG_BUILD_PLUGIN
                       NOT_A_PLUGIN PROJECT_DIR
"""
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import check, finish  # noqa: E402


def diff(*args, cwd=None):
    return subprocess.run([TOPOFUZZ, "diff", *args], capture_output=True, text=True, cwd=cwd)


def events(stdout):
    """The event lines of a replay (`FILE: NAME: KIND (CHECK) after operator …`)."""
    return [line for line in stdout.splitlines() if " after operator " in line]


TOPOFUZZ, CGAL, OPENMESH, WRONG_ABI, WRONG_BUILD, NOT_A_PLUGIN, PROJECT = map(os.path.abspath,
                                                                          sys.argv[1:8])
work = tempfile.mkdtemp()
findings = os.path.join(PROJECT, "reports", "findings")

# (a) the plugins replay a finding exactly like the compiled-in adapters (the CGAL one must
# reproduce: exit 1), and avoid it with their "workarounds" option
for name, plugin, finding, must_reproduce in [
        ("cgal", CGAL, "cgal/cgal-disagreement-997f3b7d.ops", True),
        ("openmesh", OPENMESH, "openmesh/openmesh-disagreement-903d46cc.ops", True)]:
    repro = os.path.join(findings, finding)
    builtin = diff("--against", name, "--replay", repro, "--no-verdicts")
    loaded = diff("--adapter", plugin, "--replay", repro, "--no-verdicts")
    if must_reproduce:
        check(f"{name}: compiled-in adapter reproduces (exit 1)", builtin.returncode == 1,
              builtin.stdout + builtin.stderr)
        check(f"{name}: plugin reproduces (exit 1)", loaded.returncode == 1,
              loaded.stdout + loaded.stderr)
        check(f"{name}: plugin reports a disagreement", " disagreement (" in loaded.stdout,
              loaded.stdout)
    check(f"{name}: plugin and compiled-in adapter agree on the exit status",
          loaded.returncode == builtin.returncode and loaded.returncode in (0, 1),
          f"{loaded.returncode} vs {builtin.returncode}: {loaded.stderr}")
    check(f"{name}: plugin reports the same events and output", loaded.stdout == builtin.stdout
          and (events(loaded.stdout) or not must_reproduce), f"{loaded.stdout!r} vs {builtin.stdout!r}")
    inproc = diff("--adapter", plugin, "--replay", repro, "--no-verdicts", "--no-isolate")
    check(f"{name}: plugin in-process gives the same output",
          inproc.returncode == builtin.returncode and inproc.stdout == builtin.stdout, inproc.stdout)
    avoided = diff("--adapter", plugin + ":workarounds", "--replay", repro, "--no-verdicts")
    check(f"{name}: plugin with :workarounds agrees (exit 0)",
          avoided.returncode == 0 and "agrees with the reference" in avoided.stdout,
          avoided.stdout + avoided.stderr)
    bogus = diff("--adapter", plugin + ":bogus", "--replay", repro)
    check(f"{name}: an unknown option is refused (exit 2)",
          bogus.returncode == 2 and bogus.stderr.startswith("diff: ") and "'bogus'" in bogus.stderr,
          bogus.stderr)

repro = os.path.join(findings, "cgal", "cgal-disagreement-997f3b7d.ops")
# plugins join --against; a name used twice is a usage error
both = diff("--against", "openmesh", "--adapter", CGAL, "--replay", repro, "--no-verdicts")
check("--adapter joins --against", both.returncode == 1 and ": cgal: " in both.stdout
      and ": openmesh: " in both.stdout, both.stdout + both.stderr)
twice = diff("--against", "cgal", "--adapter", CGAL, "--replay", repro)
check("a duplicate adapter name is a usage error (exit 2)",
      twice.returncode == 2 and "two adapters are named 'cgal'" in twice.stderr, twice.stderr)
# a relative path (dlopen would search the library path for it) and a path with ':'
relative = diff("--adapter", os.path.basename(CGAL) + ":workarounds", "--replay", repro,
                "--no-verdicts", cwd=os.path.dirname(CGAL))
check("a relative plugin path loads", relative.returncode == 0, relative.stdout + relative.stderr)
colon_dir = os.path.join(work, "with:colon")
os.makedirs(colon_dir)
colon_plugin = shutil.copy(CGAL, colon_dir)
colon = diff("--adapter", colon_plugin, "--replay", repro, "--no-verdicts")
check("a path with ':' loads", colon.returncode == 1 and events(colon.stdout) == events(
    diff("--adapter", CGAL, "--replay", repro, "--no-verdicts").stdout), colon.stdout + colon.stderr)
colon = diff("--adapter", colon_plugin + ":workarounds", "--replay", repro, "--no-verdicts")
check("a path with ':' takes options", colon.returncode == 0, colon.stdout + colon.stderr)

# (b) another adapter ABI
r = diff("--adapter", WRONG_ABI, "--replay", repro)
check("wrong ABI: exit 2", r.returncode == 2, r.returncode)
check("wrong ABI: says ABI and names the file",
      r.stderr.startswith("diff: ") and "ABI" in r.stderr and WRONG_ABI in r.stderr
      and "rebuild the plugin" in r.stderr, r.stderr)
r = diff("--adapter", WRONG_BUILD, "--replay", repro)
check("wrong build signature: exit 2 and says so",
      r.returncode == 2 and "build signature mismatch" in r.stderr and "cxx11-abi=0" in r.stderr
      and WRONG_BUILD in r.stderr, r.stderr)
# (c) a shared object without the entry point, and a file that is no shared object
r = diff("--adapter", NOT_A_PLUGIN, "--replay", repro)
check("no entry point: exit 2", r.returncode == 2, r.returncode)
check("no entry point: says so",
      r.stderr.startswith("diff: ") and "not a topofuzz adapter plugin" in r.stderr
      and NOT_A_PLUGIN in r.stderr, r.stderr)
r = diff("--adapter", repro, "--replay", repro)
check("not a shared object: exit 2 with dlopen's reason",
      r.returncode == 2 and "cannot load adapter plugin" in r.stderr and repro in r.stderr, r.stderr)
# (d) a missing file
missing = os.path.join(work, "missing.so")
r = diff("--adapter", missing, "--replay", repro)
check("missing plugin: exit 2", r.returncode == 2, r.returncode)
check("missing plugin: names the path",
      r.stderr.startswith("diff: ") and missing in r.stderr and "No such file" in r.stderr, r.stderr)

# (e) `topofuzz native --adapter`: a plugin's native operators are driven like the compiled-in
# adapter's (the same sequences, the same counts), and its known bug replays from the committed
# reproducer (exit 1) and is avoided with the "workarounds" option


def native(*args):
    return subprocess.run([TOPOFUZZ, "native", *args], capture_output=True, text=True)


def operator_lines(stdout):
    """The per-operator lines of a campaign (the first line holds the elapsed time)."""
    return [line for line in stdout.splitlines() if line.startswith("  ") and " applied " in line]


builtin = native("--against", "cgal", "--sequences", "120", "--seed", "3", "--out",
                 os.path.join(work, "native-builtin"))
loaded = native("--adapter", CGAL, "--sequences", "120", "--seed", "3", "--out",
                os.path.join(work, "native-plugin"))
check("native --adapter: the same exit status as --against",
      loaded.returncode == builtin.returncode and loaded.returncode in (0, 1),
      builtin.stdout + builtin.stderr + loaded.stdout + loaded.stderr)
check("native --adapter: the same operators applied as --against",
      operator_lines(loaded.stdout) == operator_lines(builtin.stdout)
      and len(operator_lines(loaded.stdout)) >= 10, loaded.stdout + "\n---\n" + builtin.stdout)
crash = os.path.join(PROJECT, "reports", "native", "cgal-native-crash-26bfac80.ops")
r = native("--adapter", CGAL, "--replay", crash)
check("native --adapter replays the committed crash (exit 1)",
      r.returncode == 1 and "crash" in r.stdout, r.stdout + r.stderr)
r = native("--adapter", CGAL + ":workarounds", "--replay", crash)
# the step is outside the adapter's domain now: the replay stops there (exit 2), naming the rule
check("native --adapter PATH:workarounds avoids it",
      r.returncode == 2 and "avoided (workarounds)" in r.stderr and "crash" not in r.stdout,
      r.stdout + r.stderr)
r = native("--adapter", WRONG_ABI, "--sequences", "1", "--out", os.path.join(work, "native-bad"))
check("native --adapter of another ABI: exit 2 naming the file",
      r.returncode == 2 and r.stderr.startswith("native: ") and WRONG_ABI in r.stderr, r.stderr)

shutil.rmtree(work)
finish("plugin_check")
