#!/usr/bin/env python3
"""Opens reports/index.html in headless Chromium and checks that it renders: every table
the generator wrote is in the DOM with rows, and every image (the SVG plots) really loaded
(the page's own script counts images with a natural width after the load event).

usage: report_render_check.py REPORT_HTML [CHROMIUM]"""
import os
import re
import shutil
import subprocess
import sys
import tempfile


def main():
    page = os.path.abspath(sys.argv[1])
    chromium = sys.argv[2] if len(sys.argv) > 2 else (shutil.which("chromium") or shutil.which("chromium-browser"))
    if not chromium:
        print("report_render_check: chromium not found (Debian package chromium)", file=sys.stderr)
        return 1
    with tempfile.TemporaryDirectory() as profile:
        out = subprocess.run(
            [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
             "--user-data-dir=" + profile, "--virtual-time-budget=10000", "--dump-dom", "file://" + page],
            capture_output=True, text=True, timeout=120)
    dom = out.stdout
    if out.returncode != 0 or "<body" not in dom:
        print("report_render_check: chromium failed (%d): %s" % (out.returncode, out.stderr[-2000:]), file=sys.stderr)
        return 1
    body = re.search(r"<body([^>]*)>", dom).group(1)
    attrs = dict(re.findall(r'([\w-]+)="([^"]*)"', body))
    want_tables, want_images = int(attrs.get("data-tables", 0)), int(attrs.get("data-images", 0))
    loaded = attrs.get("data-images-loaded")
    tables = dom.count("<table")
    rows = len(re.findall(r"<tr>\s*<td", dom))
    problems = []
    if want_tables < 5:
        problems.append("the report declares only %d tables" % want_tables)
    if tables != want_tables:
        problems.append("%d tables in the DOM, %d declared" % (tables, want_tables))
    if rows < 3 * want_tables:
        problems.append("only %d data rows for %d tables" % (rows, want_tables))
    if want_images < 4:
        problems.append("the report declares only %d images" % want_images)
    if loaded is None:
        problems.append("the page's load script did not run (no data-images-loaded)")
    elif int(loaded) != want_images:
        problems.append("%s of %d images loaded" % (loaded, want_images))
    if problems:
        print("report_render_check: " + "; ".join(problems), file=sys.stderr)
        return 1
    print("report_render_check: %d tables with %d rows, %d of %d images loaded" % (tables, rows, int(loaded), want_images))
    return 0


if __name__ == "__main__":
    sys.exit(main())
