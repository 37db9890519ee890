#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# Copyright (c) 2026 the aeroframe authors
"""Golden tests of the real aeroframe binary, in a cram-like format.

A case file holds blocks:

    # a comment
    $ aeroframe matrix x 30 -f csv        the command (bash, pipefail)
    angle,m11,...                         its exact standard output
    2> aeroframe: ...                     its exact standard error, line by line
    [2]                                   its exit status, when not 0

Commands run in tests/cli/data with the binary first on PATH and standard
input from /dev/null (a case pipes its own input).  Usage:
golden.py BINARY CASE.t [--update] (--update rewrites the file from the
actual output: review the diff by hand before committing it).
"""
import os
import subprocess
import sys
import tempfile


def parse(path):
    """Blocks, separated by blank lines: comment lines ('#'), then
    '$ command', then what it prints (which may itself start with '#')."""
    cases, comments, cur = [], [], None
    with open(path, encoding="utf-8") as f:
        for line in f:
            line = line.rstrip("\n")
            if line == "":  # a blank line ends a block
                cur = None
            elif cur is None and line.startswith("#"):  # between blocks: a comment
                comments.append(line)
            elif line.startswith("$ "):
                cur = {"cmd": line[2:], "out": [], "err": [], "status": 0, "comments": comments}
                comments = []
                cases.append(cur)
            elif cur is None:
                continue
            elif line.startswith("2> ") or line == "2>":
                cur["err"].append(line[3:])
            elif line.startswith("[") and line.endswith("]") and line[1:-1].isdigit():
                cur["status"] = int(line[1:-1])
            else:
                cur["out"].append(line)
    for c in cases:  # the blank line that ends a block is not output
        while c["out"] and c["out"][-1] == "":
            c["out"].pop()
    return cases


def parse_markdown(path):
    """The ```console blocks of a Markdown file: '$ command' and its output,
    standard output first and then standard error (as a terminal shows a
    short run), and '[N]' when the exit status N is not 0."""
    cases, cur, inside = [], None, False
    with open(path, encoding="utf-8") as f:
        for line in f:
            line = line.rstrip("\n")
            if line.startswith("```"):
                inside = line == "```console"
                cur = None
                continue
            if not inside:
                continue
            if line.startswith("$ "):
                cur = {"cmd": line[2:], "out": [], "err": [], "status": 0, "comments": [], "merged": True}
                cases.append(cur)
            elif cur is not None and line.startswith("[") and line.endswith("]") and line[1:-1].isdigit():
                cur["status"] = int(line[1:-1])
            elif cur is not None:
                cur["out"].append(line)
    for c in cases:
        while c["out"] and c["out"][-1] == "":
            c["out"].pop()
    return cases


def run(binary, cmd, cwd):
    env = dict(os.environ)
    env["PATH"] = os.path.dirname(os.path.abspath(binary)) + os.pathsep + env.get("PATH", "")
    env["LC_ALL"] = "C"
    with open(os.devnull, "rb") as null:
        p = subprocess.run(["bash", "-o", "pipefail", "-c", cmd], cwd=cwd, env=env, stdin=null,
                           capture_output=True, timeout=120)
    out = p.stdout.decode("utf-8", "replace").split("\n")
    err = p.stderr.decode("utf-8", "replace").split("\n")
    if out and out[-1] == "":
        out.pop()
    if err and err[-1] == "":
        err.pop()
    while out and out[-1] == "":
        out.pop()
    return out, err, p.returncode


def main():
    binary, path = sys.argv[1], sys.argv[2]
    update = "--update" in sys.argv
    markdown = path.endswith(".md")
    cwd = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data")
    cases = parse_markdown(path) if markdown else parse(path)
    failed = 0
    results = []
    for c in cases:
        out, err, status = run(binary, c["cmd"], cwd)
        if c.get("merged"):
            out, err = out + err, []
        results.append((out, err, status))
        if (out, err, status) != (c["out"], c["err"], c["status"]):
            failed += 1
            print(f"FAIL: $ {c['cmd']}")
            if out != c["out"]:
                print("  stdout expected:\n    " + "\n    ".join(c["out"]))
                print("  stdout got:\n    " + "\n    ".join(out))
            if err != c["err"]:
                print("  stderr expected:\n    " + "\n    ".join(c["err"]))
                print("  stderr got:\n    " + "\n    ".join(err))
            if status != c["status"]:
                print(f"  status expected {c['status']}, got {status}")
    if update and not markdown:
        lines = []
        for c, (out, err, status) in zip(cases, results):
            lines += c["comments"]
            lines.append("$ " + c["cmd"])
            lines += out
            lines += ["2> " + e if e else "2>" for e in err]
            if status:
                lines.append(f"[{status}]")
            lines.append("")
        with open(path, "w", encoding="utf-8") as f:
            f.write("\n".join(lines).rstrip("\n") + "\n")
    print(f"{len(cases) - failed} passed, {failed} failed")
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
