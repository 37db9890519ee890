#!/usr/bin/python3
# SPDX-License-Identifier: MIT
# Copyright (c) 2026 the aeroframe authors
"""aeroframe draw, checked from the pixels: each state is drawn to PNG
(rsvg-convert), and the tip of each body and aerodynamic axis must be where
the projection of the library's matrix puts it -- within 2 px, and the axis
must end there.  The matrices come from `aeroframe matrix` (the numbers the
tool prints), the projection is written here from the man page: the eye's
frame is T_s0 = T_b0(azimuth + 180, -elevation, 0), screen x = 210 + 165
(T_s0 v)_y, screen y = 222 + 165 (T_s0 v)_z.  Also: the SVG is valid XML
with a title and a description, its text holds each angle as `angles`
prints it, beta > 0 puts x_a to the right of x_b seen from behind, phi > 0
puts the right wing (y_b) down, and the errors are the usual ones.

    /usr/bin/python3 tests/draw_test.py BINARY [readme]

Needs rsvg-convert (librsvg2-bin) and PIL (python3-pil); exits 77 without.
With `readme`: the README's pictures are what doc/make-pictures makes (the
SVGs byte for byte), and the README shows them."""
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

BINARY = os.path.abspath(sys.argv[1])
if sys.argv[2:] == ["readme"]:
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    readme = open(os.path.join(root, "README.md")).read()
    bad = []
    with tempfile.TemporaryDirectory() as d:
        r = subprocess.run([os.path.join(root, "doc", "make-pictures"), BINARY, d], capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit(f"doc/make-pictures: {r.returncode} {r.stderr}")
        for name in ("draw-turn", "draw-fin"):
            made = open(os.path.join(d, name + ".svg"), "rb").read()
            kept = open(os.path.join(root, "doc", name + ".svg"), "rb").read()
            if made != kept:
                bad.append(f"doc/{name}.svg is not what doc/make-pictures makes now: run it")
            if f"(doc/{name}.svg)" not in readme:
                bad.append(f"README does not show doc/{name}.svg")
            with open(os.path.join(root, "doc", name + ".png"), "rb") as f:
                kept_png = f.read()
            if kept_png[:8] != b"\x89PNG\r\n\x1a\n":
                bad.append(f"doc/{name}.png is not a PNG")
            made_png = os.path.join(d, name + ".png")  # made when rsvg-convert is installed
            if os.path.exists(made_png) and open(made_png, "rb").read() != kept_png:
                bad.append(f"doc/{name}.png is not what doc/make-pictures makes now: run it")
    for b in bad:
        print("FAIL:", b)
    sys.exit(1 if bad else 0)

try:
    from PIL import Image
except ImportError:
    print("python3-pil is not installed: skipped")
    sys.exit(77)
if not shutil.which("rsvg-convert"):
    print("rsvg-convert is not installed (Debian: librsvg2-bin): skipped")
    sys.exit(77)

COLOURS = {"x_b": "#0047ab", "y_b": "#00a0d0", "z_b": "#6a3fc0", "x_a": "#d62020", "y_a": "#e87d00", "z_a": "#b0306e"}
SCALE, CX, CY = 165, 210, 222
failures = []


def expect(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def tool(*args):
    r = subprocess.run([BINARY, *args], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"aeroframe {' '.join(args)}: {r.returncode} {r.stderr}")
    return r.stdout


def matrix(frames, state):
    return json.loads(tool("matrix", frames, *state, "-f", "json"))[0]["matrix"]


def project(T_s0, v):
    s = [sum(T_s0[i][k] * v[k] for k in range(3)) for i in range(3)]
    return CX + SCALE * s[1], CY + SCALE * s[2]


def rgb(hexcolour):
    return tuple(int(hexcolour[i:i + 2], 16) for i in (1, 3, 5))


def cover(p, c):
    """How much of pixel p is colour c over white (0 to 1), if p is a
    blend of the two at all; 0 for any other colour."""
    f = [(255 - a) / (255 - b) if b < 250 else None for a, b in zip(p, c)]
    f = [x for x in f if x is not None]
    if not f or max(f) - min(f) > 0.25:
        return 0
    return sum(f) / len(f)


def check_state(name, state, view, d):
    az, el = view
    T_s0 = matrix("b/0", ["--psi", repr(az + 180), "--theta", repr(-el), "--phi", "0"])
    B = matrix("b/0", state[:6])
    A = matrix("a/0", state)  # through b: psi theta phi alpha beta
    png = os.path.join(d, name + ".png")
    svg = os.path.join(d, name + ".svg")
    r = subprocess.run([BINARY, "draw", *state, "--view", f"{az},{el}", "--output", png], capture_output=True, text=True)
    expect(r.returncode == 0 and r.stdout == "" and r.stderr == "", f"{name}: status {r.returncode}: {r.stderr}")
    r = subprocess.run([BINARY, "draw", *state, "--view", f"{az},{el}", "--output", svg], capture_output=True, text=True)
    expect(r.returncode == 0, f"{name}: svg status {r.returncode}: {r.stderr}")
    img = Image.open(png).convert("RGB")
    expect(img.size == (600, 450), f"{name}: size {img.size}")
    px = img.load()
    tips = {}
    origin = project(T_s0, [0, 0, 0])
    drawn_over = [project(T_s0, B[i]) for i in range(3)]  # b is drawn last, over a
    for frame, T in (("b", B), ("a", A)):
        for i, axis in enumerate("xyz"):
            key = f"{axis}_{frame}"
            c = rgb(COLOURS[key])
            tip = project(T_s0, T[i])
            tips[key] = tip
            if math.hypot(tip[0] - origin[0], tip[1] - origin[1]) < 20:
                continue  # along the line of sight: a point, nothing to find
            if frame == "a" and any(math.hypot(tip[0] - q[0], tip[1] - q[1]) < 4 for q in drawn_over):
                continue  # the same axis as a body axis (z_a = z_b at alpha = 0), under it
            # walk along the expected line: the last point (within 1 px of
            # it) where the axis's colour covers a pixel at least half is the
            # drawn tip, which must be within 2 px of the expected one
            L = math.hypot(tip[0] - origin[0], tip[1] - origin[1])
            ux, uy = (tip[0] - origin[0]) / L, (tip[1] - origin[1]) / L
            end = None
            for k in range(int((L - 8) * 4), int((L + 10) * 4)):
                t = k / 4
                x, y = origin[0] + ux * t, origin[1] + uy * t
                if any(cover(px[int(round(x)) + dx, int(round(y)) + dy], c) >= 0.5
                       for dx in (-1, 0, 1) for dy in (-1, 0, 1)):
                    end = t
            expect(end is not None and abs(end - L) <= 2,
                   f"{name}: {key} ends {'nowhere near' if end is None else f'{end - L:+.1f} px from'} its tip "
                   f"({tip[0]:.1f}, {tip[1]:.1f})")
    # the text: valid XML (xmllint: libxml2-utils, which the README installs),
    # a title and a description, each angle as printed
    if shutil.which("xmllint"):
        r = subprocess.run(["xmllint", "--noout", svg], capture_output=True, text=True)
        expect(r.returncode == 0, f"{name}: xmllint: {r.stderr}")
    root = ET.parse(svg).getroot()
    ns = "{http://www.w3.org/2000/svg}"
    expect(root.find(ns + "title") is not None and root.find(ns + "desc") is not None, f"{name}: no title or desc")
    text = " ".join("".join(t.itertext()) for t in root.iter(ns + "text"))
    # each arc from its reference to the turned axis, as the matrices say:
    # the directions of its first and last points, seen from the centre
    I = matrix("i/0", state[:8])  # psi theta phi alpha
    def horizontal(v):
        n = math.hypot(v[0], v[1])
        return [v[0] / n, v[1] / n, 0] if n > 1e-9 else None
    h, ha = horizontal(B[0]), horizontal(A[0])
    arcs = {"psi": ([1, 0, 0], h), "theta": (h, B[0]), "phi": (h and [-h[1], h[0], 0], B[1]),
            "alpha": (B[0], I[0]), "beta": (I[0], A[0]), "chi": ([1, 0, 0], ha), "gamma": (ha, A[0]),
            "mu": (ha and [-ha[1], ha[0], 0], A[1])}
    paths = {p.get("id"): p.get("d") for p in root.iter(ns + "path") if (p.get("id") or "").startswith("arc-")}
    def direction(v):
        x, y = project(T_s0, v)
        return (x - origin[0], y - origin[1])
    def angle_between(a, b):
        d = math.degrees(math.atan2(a[1], a[0]) - math.atan2(b[1], b[0]))
        return abs((d + 180) % 360 - 180)
    for arc, (ref, turned) in arcs.items():
        d_attr = paths.get("arc-" + arc)
        if d_attr is None or ref is None:
            continue  # under half a degree (no arc), or no horizontal reference
        pts = [tuple(float(c) for c in p.strip("ML ").split(",")) for p in d_attr.split(" L")]
        for (px_, py_), v, which in ((pts[0], ref, "starts"), (pts[-1], turned, "ends")):
            want = direction(v)
            if math.hypot(*want) < 0.15 * SCALE:
                continue  # nearly along the line of sight: no direction to read
            got = (px_ - origin[0], py_ - origin[1])
            expect(angle_between(got, want) < 2, f"{name}: the {arc} arc {which} {angle_between(got, want):.1f} degrees off")
    values = json.loads(tool("angles", "--to", "path", *state, "-f", "json"))[0]
    drawn = {k for k in arcs if abs(values[k]) >= 0.5}
    expect({k[4:] for k in paths} == drawn, f"{name}: arcs {sorted(k[4:] for k in paths)}, expected {sorted(drawn)}")
    for sym, field in (("ψ", "psi"), ("θ", "theta"), ("φ", "phi"), ("α", "alpha"), ("β", "beta"),
                       ("χ", "chi"), ("γ", "gamma"), ("μ", "mu")):
        printed = tool("angles", "--to", "path", *state, "-f", "csv", "--fields", field, "--no-header").strip()
        expect(f"{sym} = {printed}°" in text, f"{name}: the legend lacks {sym} = {printed}°")
    return tips, origin


def state(psi, theta, phi, alpha, beta):
    return ["--psi", str(psi), "--theta", str(theta), "--phi", str(phi), "--alpha", str(alpha), "--beta", str(beta)]


with tempfile.TemporaryDirectory() as d:
    check_state("turn", state(30, 12, 25, 6, 4), (135, 30), d)
    check_state("oblique", state(-60, 20, -40, 15, -20), (200, 20), d)
    # from behind (the eye south of a north-flying aircraft, a little above)
    tips, o = check_state("sideslip", state(0, 0, 0, 0, 20), (180, 10), d)
    expect(tips["x_a"][0] > tips["x_b"][0] + 20, "beta > 0: x_a is not to the right of x_b seen from behind")
    tips, o = check_state("bank", state(0, 0, 30, 0, 0), (180, 0), d)
    expect(tips["y_b"][1] > o[1] + 40 and tips["y_b"][0] > o[0], "phi > 0: y_b (the right wing) is not down and right")
    tips, o = check_state("climb", state(0, 25, 0, 5, 0), (90, 0), d)  # the eye east, facing west: north to the right
    expect(tips["x_b"][1] < o[1] - 40, "theta > 0: x_b does not point up")

    # errors as elsewhere
    def run(*args):
        return subprocess.run([BINARY, "draw", *args], capture_output=True, text=True)
    r = run("--psi", "0", "--theta", "95", "--phi", "0")
    expect(r.returncode == 1 and r.stdout == "" and
           r.stderr == "aeroframe: theta: 95 is out of range: |theta| must be at most 90 degrees\n", f"theta 95: {r.returncode} {r.stderr}")
    r = run("--psi", "0:10:5", "--theta", "0", "--phi", "0")
    expect(r.returncode == 2 and "put {n} in --output" in r.stderr, f"sweep without {{n}}: {r.returncode} {r.stderr}")
    r = run("--psi", "0:10:5", "--theta", "0", "--phi", "0", "--output", os.path.join(d, "s-{n}.svg"))
    expect(r.returncode == 0 and all(os.path.exists(os.path.join(d, f"s-{n}.svg")) for n in (1, 2, 3)), f"sweep files: {r.stderr}")
    r = run("--psi", "0", "--theta", "0", "--phi", "0", "--output", os.path.join(d, "x.pdf"))
    expect(r.returncode == 2 and "FILE.svg or FILE.png" in r.stderr, f"pdf: {r.returncode} {r.stderr}")
    if os.path.exists("/dev/full"):
        with open("/dev/full", "w") as full:
            r = subprocess.run([BINARY, "draw", "--psi", "0", "--theta", "0", "--phi", "0"], stdout=full, stderr=subprocess.PIPE, text=True)
        expect(r.returncode == 1 and r.stderr.startswith("aeroframe: "), f"/dev/full: {r.returncode} {r.stderr}")
    env = dict(os.environ, PATH=d)
    r = subprocess.run([BINARY, "draw", "--psi", "0", "--theta", "0", "--phi", "0", "--output", os.path.join(d, "y.png")],
                       capture_output=True, text=True, env=env)
    expect(r.returncode == 1 and "librsvg2-bin" in r.stderr, f"no rsvg-convert: {r.returncode} {r.stderr}")

if failures:
    sys.exit(f"{len(failures)} failures")
print("draw: all checks passed")
