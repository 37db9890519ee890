#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# Copyright (c) 2026 the aeroframe authors
"""--chunk K/N: the N parts, concatenated in order, are one run, byte for byte.

    chunk_identity.py BINARY [--rows N] [--parts 1,2,3,7,64]

CSV, TSV, NDJSON and JSON-array inputs of N rows (default 200000) with bad
rows sprinkled over them (threads_identity.py's), each written as CSV, TSV
and NDJSON, split into 1, 2, 3, 7 and 64 parts (or the --parts given: the
sanitizer pass of CI takes fewer, as each part is a process start and a
sanitized start costs some 50 times more): stdout and stderr
concatenated equal one run's, and the worst status of the parts is one run's
status.  Also a CSV whose kept notes are quoted over two lines (a part starts
at a record start, not inside a field), one with a quote never closed (the
1000-line rule decided as in one run), a file of three rows in 16 parts
(empty parts), a JSON array that breaks off (said once, by the part that
holds the break), and a header-only file.
"""
import argparse
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from threads_identity import write_inputs  # noqa: E402


def run(binary, args):
    p = subprocess.run([binary] + args, capture_output=True)
    return p.returncode, p.stdout, p.stderr


def compare(binary, label, args, parts_list):
    one = run(binary, args)
    problems = []
    for n in parts_list:
        out, err, worst = b"", b"", 0
        for k in range(n):
            status, o, e = run(binary, args + ["--chunk", f"{k}/{n}"])
            out, err, worst = out + o, err + e, max(worst, status)
        if out != one[1]:
            problems.append(f"{n} parts: stdout differs ({len(out)} bytes against {len(one[1])})")
        if err != one[2]:
            problems.append(f"{n} parts: stderr differs")
        if worst != one[0]:
            problems.append(f"{n} parts: worst status {worst}, one run {one[0]}")
    if problems:
        print(f"FAIL: {label}: " + "; ".join(problems))
        return False
    print(f"ok: {label}: {len(one[1])} bytes, status {one[0]}, identical in {', '.join(map(str, parts_list))} parts")
    return True


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("binary")
    ap.add_argument("--rows", type=int, default=200000)
    ap.add_argument("--parts", default="1,2,3,7,64", help="the part counts of the big inputs")
    args = ap.parse_args()
    parts = [int(n) for n in args.parts.split(",")]
    binary = os.path.abspath(args.binary)
    results = []
    with tempfile.TemporaryDirectory() as d:
        inputs = write_inputs(d, args.rows, False, notes=False)
        for fmt, path in inputs.items():
            for out in ("csv", "tsv", "ndjson"):
                results.append(compare(binary, f"{fmt} -> {out}", ["angles", "--to", "path", "--input", path, "-f", out], parts))
        quoted = write_inputs(d, args.rows // 4, False, notes=True)["csv"]
        results.append(compare(binary, "csv with notes quoted over two lines, kept",
                               ["angles", "--to", "path", "--input", quoted, "--keep", "note", "-f", "csv"], parts))
        unbalanced = os.path.join(d, "unbalanced.csv")  # a quote never closed: its first line alone is the bad record
        with open(unbalanced, "w") as f:
            f.write("psi,theta,phi,alpha,beta,note\n1,2,3,4,5,a\n4,5,6,1,1,\"open\n")
            f.writelines(f"{i},1,2,3,4,n{i}\n" for i in range(1200))
        results.append(compare(binary, "an unbalanced quote, 1200 lines before the end",
                               ["angles", "--to", "path", "--input", unbalanced, "--keep", "note", "-f", "csv"], [1, 2, 3, 7, 64]))
        small = os.path.join(d, "small.csv")
        with open(small, "w") as f:
            f.write("psi,theta,phi,alpha,beta\n1,2,3,4,5\nx,2,3,4,5\n10,20,30,4,5\n")
        results.append(compare(binary, "3 rows in 16 parts", ["angles", "--to", "path", "--input", small, "-f", "csv"], [16]))
        empty = os.path.join(d, "header.csv")
        with open(empty, "w") as f:
            f.write("psi,theta,phi,alpha,beta\n")
        results.append(compare(binary, "a header alone", ["angles", "--to", "path", "--input", empty, "-f", "csv"], [1, 4]))
        broken = os.path.join(d, "broken.json")
        with open(inputs["json"]) as f, open(broken, "w") as o:
            text = f.read()
            o.write(text[: len(text) * 2 // 3])  # cut inside an element
        results.append(compare(binary, "a JSON array that breaks off",
                               ["angles", "--to", "path", "--input", broken, "-f", "ndjson"], parts))
    failed = results.count(False)
    print(f"{len(results) - failed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
