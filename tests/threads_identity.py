#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# Copyright (c) 2026 the aeroframe authors
"""--threads changes nothing: the same stdout, stderr and status for every N.

    threads_identity.py BINARY [--rows N] [--threads 1,2,3,8]

CSV, TSV, NDJSON and JSON-array inputs of N rows (default 200000) with bad
rows sprinkled over them (not numbers, out of range, wrong field counts,
wrong JSON types, missing keys; in CSV also notes quoted over two lines and
a bad first record), each in every --on-error mode, and a sweep of 10^5
values partly out of range, and CSV and NDJSON through a pipe: every
thread count gives the bytes of --threads 1.  The row count of the record mode is checked against the input
(one record per row), so that a run that lost rows everywhere alike would
not pass either.
"""
import argparse
import json
import os
import random
import subprocess
import sys
import tempfile

NAMES = ["psi", "theta", "phi", "alpha", "beta"]


def rows(n, rng, late):
    """(values as text, bad) for n rows; one in about 500 is bad, or (late)
    only the row at three quarters."""
    for i in range(n):
        v = [f"{rng.uniform(-180, 180):.6f}", f"{rng.uniform(-89, 89):.6f}", f"{rng.uniform(-180, 180):.6f}",
             f"{rng.uniform(-20, 20):.6f}", f"{rng.uniform(-20, 20):.6f}"]
        kind = rng.randrange(500) if i else 0  # the first record is bad
        if late:
            kind = 0 if i == n * 3 // 4 else 9
        if kind == 0:
            v[rng.randrange(5)] = "x"
        elif kind == 1:
            v[1] = "95"  # |theta| > 90
        yield i, v, kind


def write_inputs(d, n, late, notes=True):
    rng = random.Random(18)
    data = list(rows(n, rng, late))
    d = os.path.join(d, ("late" if late else "sprinkled") + ("" if notes else "-plain"))
    os.mkdir(d)
    paths = {}
    with open(os.path.join(d, "in.csv"), "w") as f:
        f.write(",".join(NAMES + ["note"]) + "\n")
        for i, v, kind in data:
            note = f'"two\nlines {i}"' if i % 1000 == 7 and notes else f"n{i}"
            if kind == 2:
                f.write(",".join(v[:4]) + "\n")  # a field short
            else:
                f.write(",".join(v + [note]) + "\n")
    paths["csv"] = os.path.join(d, "in.csv")
    with open(os.path.join(d, "in.tsv"), "w") as f:
        f.write("\t".join(NAMES) + "\n")
        for i, v, kind in data:
            f.write("\t".join(v + (["extra"] if kind == 2 else [])) + "\n")
    paths["tsv"] = os.path.join(d, "in.tsv")

    def obj(v, kind):
        o = {k: (x if x == "x" else float(x)) for k, x in zip(NAMES, v)}
        if kind == 2:
            del o["beta"]  # a missing key
        return json.dumps(o)

    with open(os.path.join(d, "in.ndjson"), "w") as f:
        for i, v, kind in data:
            f.write((obj(v, kind)[:20] if kind == 3 else obj(v, kind)) + "\n")  # kind 3: a truncated line
    paths["ndjson"] = os.path.join(d, "in.ndjson")
    with open(os.path.join(d, "in.json"), "w") as f:
        f.write("[\n" + ",\n".join(obj(v, kind) for _, v, kind in data) + "\n]\n")
    paths["json"] = os.path.join(d, "in.json")
    return paths


def run(binary, args, cwd, stdin=None):
    """stdin: bytes given through a pipe (the pipeline's other arrangement:
    the writer's thread only writes, N threads handle the chunks)."""
    p = subprocess.run([binary] + args, cwd=cwd, capture_output=True, input=stdin)
    return p.returncode, p.stdout, p.stderr


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("binary")
    ap.add_argument("--rows", type=int, default=200000)
    ap.add_argument("--threads", default="1,2,3,8")
    args = ap.parse_args()
    binary = os.path.abspath(args.binary)
    counts = [int(t) for t in args.threads.split(",")]
    passed = failed = 0
    with tempfile.TemporaryDirectory() as d:
        # abort stops at the first bad row: there, one bad row at three quarters
        inputs = {False: write_inputs(d, args.rows, False), True: write_inputs(d, args.rows, True)}
        cases = []
        for fmt in inputs[False]:
            for mode in ("record", "skip", "abort"):
                path = inputs[mode == "abort"][fmt]
                keep = ["--keep", "note"] if fmt == "csv" else []
                cases.append((f"{fmt} --on-error {mode}",
                              ["angles", "--to", "path", "--input", path, "--on-error", mode] + keep, fmt, mode, None))
        for fmt in ("csv", "ndjson"):
            for mode in ("record", "abort"):
                with open(inputs[mode == "abort"][fmt], "rb") as f:
                    piped = f.read()
                cases.append((f"{fmt} --on-error {mode}, from a pipe",
                              ["angles", "--to", "path", "--input", "-", "--on-error", mode], fmt, mode, piped))
        sweep_args = ["angles", "--to", "path", "--psi", "30", "--theta", "-100:99.998:0.002", "--phi", "20",
                      "--alpha", "5", "--beta", "2", "-f", "csv"]
        cases.append(("a sweep of 100000 theta values", sweep_args, None, "record", None))
        for label, cmd, fmt, mode, stdin in cases:
            base = run(binary, cmd + ["--threads", str(counts[0])], d, stdin)
            problems = []
            if mode in ("record", "abort"):
                out = base[1].decode()
                records = (len(json.loads(out)) if fmt == "json" else
                           out.count("\n") - (0 if fmt == "ndjson" else 1) - (out.count('"two\n') if fmt == "csv" else 0))
                expected = 100000 if fmt is None else args.rows if mode == "record" else args.rows * 3 // 4
                if records != expected:
                    problems.append(f"{records} records for {expected} rows")
            if base[0] != 1 or not base[2]:
                problems.append(f"status {base[0]}, {len(base[2])} bytes of messages: bad rows must be said")
            for t in counts[1:]:
                got = run(binary, cmd + ["--threads", str(t)], d, stdin)
                for what, a, b in (("status", base[0], got[0]), ("stdout", base[1], got[1]), ("stderr", base[2], got[2])):
                    if a != b:
                        problems.append(f"--threads {t}: {what} differs from --threads {counts[0]}")
            if problems:
                failed += 1
                print(f"FAIL: {label}: " + "; ".join(problems))
            else:
                passed += 1
                print(f"ok: {label}: {len(base[1])} bytes, identical for --threads {args.threads}")
    print(f"{passed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
