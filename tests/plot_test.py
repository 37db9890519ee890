#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# Copyright (c) 2026 the aeroframe authors
"""--plot through gnuplot: an SVG parsed as XML has one marker per sweep value
(and one in the key), a PNG is a PNG, a text plot fits the terminal, and
without gnuplot on the PATH the error names the package.

    plot_test.py BINARY svg|png|text|missing|readme

Exits 77 (skipped) when gnuplot is not installed, except for `missing`."""
import os
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

BINARY, CHECK = os.path.abspath(sys.argv[1]), sys.argv[2]
FIN = [BINARY, "fin", "--cy-beta", "-1.5", "--cx0", "0.3", "--k", "0.2", "--beta", "-20:20:1", "--plot", "cy_a,cx"]
failures = []


def expect(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


if CHECK != "missing" and not shutil.which("gnuplot"):
    print("gnuplot is not installed (Debian: gnuplot-nox): skipped")
    sys.exit(77)

with tempfile.TemporaryDirectory() as d:
    if CHECK == "svg":
        out = os.path.join(d, "fin.svg")
        r = subprocess.run(FIN + ["--plot-output", out], capture_output=True, text=True)
        expect(r.returncode == 0 and r.stdout == "" and r.stderr == "", f"status {r.returncode}: {r.stderr}")
        root = ET.parse(out).getroot()  # well-formed XML, or this raises
        svg = "{http://www.w3.org/2000/svg}"
        plots = {g.get("id"): g for g in root.iter(svg + "g") if (g.get("id") or "").startswith("gnuplot_plot_")}
        expect(sorted(plots) == ["gnuplot_plot_1", "gnuplot_plot_2"], f"two curves, got {sorted(plots)}")
        for name, g in plots.items():
            markers = [u for u in g.iter(svg + "use")]
            # one marker per beta in -20:20:1 (41 values), and the key's sample
            expect(len(markers) == 41 + 1, f"{name}: {len(markers)} markers, expected 41 + 1")
        text = " ".join("".join(t.itertext()) for t in root.iter(svg + "text"))
        for label in ["beta [deg]", "cy_a", "cx", "aeroframe fin --cy-beta -1.5 --cx0 0.3 --k 0.2 --beta -20:20:1"]:
            expect(label in text, f"label {label!r} not in the SVG's text")
        # a curve with a failed row has a gap, not a lost or shifted point
        out2 = os.path.join(d, "gap.svg")
        r = subprocess.run([BINARY, "angles", "--to", "path", "--psi", "0", "--theta", "0:100:10", "--phi", "0",
                            "--alpha", "5", "--beta", "0", "--plot", "gamma", "--plot-output", out2],
                           capture_output=True, text=True)
        expect(r.returncode == 1 and "theta" in r.stderr, f"theta > 90 is an error: {r.returncode} {r.stderr}")
        g = [g for g in ET.parse(out2).getroot().iter(svg + "g") if g.get("id") == "gnuplot_plot_1"][0]
        expect(len(list(g.iter(svg + "use"))) == 10 + 1, "theta 0..90 plotted, 100 left out")
    elif CHECK == "png":
        out = os.path.join(d, "fin.png")
        r = subprocess.run(FIN + ["--plot-output", out], capture_output=True)
        expect(r.returncode == 0, f"status {r.returncode}")
        with open(out, "rb") as f:
            expect(f.read(8) == b"\x89PNG\r\n\x1a\n", "not a PNG file")
    elif CHECK == "text":
        env = dict(os.environ, COLUMNS="70", LINES="21")
        r = subprocess.run(FIN, capture_output=True, text=True, env=env)
        lines = r.stdout.split("\n")
        expect(r.returncode == 0, f"status {r.returncode}: {r.stderr}")
        expect(max(len(l) for l in lines) <= 70, "wider than COLUMNS")
        expect(20 <= len(lines) <= 21, f"{len(lines)} lines for LINES=21 (one kept for the prompt)")
        expect("beta [deg]" in r.stdout and "cy_a" in r.stdout, "axis label or key missing")
    elif CHECK == "readme":
        # the README's plots are what doc/make-plots makes, and it makes them
        root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
        r = subprocess.run([os.path.join(root, "doc", "make-plots"), BINARY, d], capture_output=True, text=True)
        expect(r.returncode == 0, f"doc/make-plots: {r.returncode} {r.stderr}")
        readme = open(os.path.join(root, "README.md")).read()
        for name in ["fin.png", "gamma.png"]:
            with open(os.path.join(d, name), "rb") as f:
                expect(f.read(8) == b"\x89PNG\r\n\x1a\n", f"{name}: not a PNG")
            expect(f"(doc/{name})" in readme, f"README does not show doc/{name}")
            expect(os.path.exists(os.path.join(root, "doc", name)), f"doc/{name} is not in the repository")
    elif CHECK == "missing":
        env = dict(os.environ, PATH=d)  # a PATH without gnuplot
        r = subprocess.run(FIN, capture_output=True, text=True, env=env)
        expect(r.returncode == 1, f"status {r.returncode}, expected 1")
        expect(r.stdout == "", "output without a plot")
        expect(r.stderr == "aeroframe: --plot draws with gnuplot, which is not on the PATH: install it (Debian: "
               "sudo apt-get install gnuplot-nox)\n", f"message: {r.stderr!r}")

print(f"{0 if failures else 1} passed, {1 if failures else 0} failed")
sys.exit(1 if failures else 0)
