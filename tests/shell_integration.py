#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# Copyright (c) 2026 the aeroframe authors
"""Shell integration checks of the real binary.

    shell_integration.py CHECK BINARY SOURCE_DIR

CHECK is one of: completions-fresh, bash, zsh, fish, man-lint, man-options,
man-examples.  Exits 0 when the check passes, printing '1 passed, 0 failed'.
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

CHECK, BINARY, SRC = sys.argv[1], os.path.abspath(sys.argv[2]), os.path.abspath(sys.argv[3])
COMPLETIONS = {"bash": "completions/aeroframe.bash", "zsh": "completions/_aeroframe", "fish": "completions/aeroframe.fish"}
failures = []


def run(cmd, **kw):
    env = dict(os.environ, PATH=os.path.dirname(BINARY) + os.pathsep + os.environ.get("PATH", ""), LC_ALL="C")
    return subprocess.run(cmd, capture_output=True, text=True, env=env, stdin=subprocess.DEVNULL, timeout=120, **kw)


def expect(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def need(tool):
    if shutil.which(tool) is None:
        sys.exit(f"shell_integration: {tool} is not installed (README's set-up installs it)")


def completions_fresh():
    for shell, path in COMPLETIONS.items():
        got = run([BINARY, "completion", shell]).stdout
        with open(os.path.join(SRC, path)) as f:
            expect(got == f.read(), f"{path} is stale: regenerate with 'aeroframe completion {shell} > {path}'")


def bash_check():
    need("bash")
    script = os.path.join(SRC, COMPLETIONS["bash"])
    cases = [  # COMP_WORDS, expected member of COMPREPLY
        ("aeroframe ma", "matrix"),
        ("aeroframe matrix --ps", "--psi"),
        ("aeroframe matrix -f c", "csv"),
        ("aeroframe angles --to a", "attitude"),
        ("aeroframe resolve --from w", "wind"),
        ("aeroframe matrix zy", "zyx"),
        ("aeroframe fin --cy-beta-per d", "deg"),
        ("aeroframe --units r", "rad"),
    ]
    for words, want in cases:
        w = words.split(" ")
        prog = f"source {script}; COMP_WORDS=({' '.join(repr(x) for x in w)}); COMP_CWORD={len(w) - 1}; _aeroframe; printf '%s\\n' \"${{COMPREPLY[@]}}\""
        out = run(["bash", "-c", prog]).stdout.split()
        expect(want in out, f"bash: '{words}' completes to {out}, not {want}")
    # --input completes file names
    with tempfile.TemporaryDirectory() as d:
        open(os.path.join(d, "flight.csv"), "w").close()
        prog = f"cd {d}; source {script}; COMP_WORDS=(aeroframe matrix --input fl); COMP_CWORD=3; _aeroframe; echo ${{COMPREPLY[@]}}"
        expect("flight.csv" in run(["bash", "-c", prog]).stdout, "bash: --input does not complete file names")
        # a name with blanks stays one completion, and a directory is completed as one
        # (by the real completion machinery of an interactive bash: -o filenames adds its '/')
        open(os.path.join(d, "my flight.csv"), "w").close()
        os.mkdir(os.path.join(d, "logs"))
        prog = f"cd {d}; source {script}; COMP_WORDS=(aeroframe matrix --input my); COMP_CWORD=3; _aeroframe; printf '%s|' \"${{COMPREPLY[@]}}\""
        out = run(["bash", "-c", prog]).stdout
        expect(out == "my flight.csv|", f"bash: a file name with a blank completes as {out!r}")
        r = run(["bash", "-c", f"cd {d}; source {script}; complete -p aeroframe; COMP_WORDS=(aeroframe matrix --input lo); "
                 "COMP_CWORD=3; _aeroframe; printf '%s|' \"${COMPREPLY[@]}\""])
        expect(r.stdout.endswith("logs|"), f"bash: the directory completes as {r.stdout!r}")
        expect("compopt -o filenames" in open(script).read(), "bash: file names are not marked with compopt -o filenames")


def zsh_tab(d, typed, pattern):
    """An interactive zsh on a pseudo-terminal, with the completions in d:
    types `typed` and TAB, and waits for `pattern` on the screen; stdout says
    "completed" when it came, then what was read."""
    script = (
        "zmodload zsh/zpty; zpty z zsh -f -i; "
        f"zpty -w z \"PS1='> '; fpath=({d} \\$fpath); autoload -U compinit; compinit -u -D\"; "
        f"zpty -w z $'{typed}\\t'; sleep 1; "
        f"zpty -r z out '{pattern}' && print -r -- completed; print -r -- \"$out\"; zpty -d z")
    return run(["timeout", "30", "zsh", "-f", "-c", script])


def zsh_check():
    need("zsh")
    path = os.path.join(SRC, COMPLETIONS["zsh"])
    r = run(["zsh", "-n", path])
    expect(r.returncode == 0 and not r.stderr, f"zsh -n: {r.stderr}")
    d = os.path.dirname(path)
    r = run(["zsh", "-f", "-c", f"fpath=({d} $fpath); autoload -U compinit; compinit -u -D; "
             "print -r -- $_comps[aeroframe]; autoload +X _aeroframe && print loaded"])
    expect(r.stdout.split() == ["_aeroframe", "loaded"] and not r.stderr, f"zsh: {r.stdout!r} {r.stderr!r}")
    # one real completion, in an interactive zsh on a pseudo-terminal:
    # 'aeroframe ma<TAB>' must become 'aeroframe matrix'
    r = zsh_tab(d, "aeroframe ma", "*matrix*")
    expect("completed" in r.stdout, f"zsh: 'aeroframe ma<TAB>' did not complete to matrix: {r.stdout!r} {r.stderr!r}")
    # the choices of --as hold colons (euler:zyx): 'aeroframe matrix --as euler:zy<TAB>' completes, no parse error
    r = zsh_tab(d, "aeroframe matrix --as euler:zy", "*euler:zy[xz]*")
    expect("completed" in r.stdout and "parse error" not in r.stdout,
           f"zsh: 'aeroframe matrix --as euler:zy<TAB>': {r.stdout!r} {r.stderr!r}")


def fish_check():
    need("fish")
    path = os.path.join(SRC, COMPLETIONS["fish"])
    r = run(["fish", "-c", f"source {path}; complete -C 'aeroframe ma'; complete -C 'aeroframe angles --to '"])
    expect(not r.stderr, f"fish: {r.stderr}")
    lines = [l.split("\t")[0] for l in r.stdout.splitlines()]
    expect("matrix" in lines, f"fish: 'aeroframe ma' gives {lines}")
    expect("incidence" in lines, f"fish: 'angles --to ' gives {lines}")


def man_text():
    with open(os.path.join(SRC, "man/aeroframe.1")) as f:
        return f.read()


def man_lint():
    page = os.path.join(SRC, "man/aeroframe.1")
    if shutil.which("mandoc"):
        r = run(["mandoc", "-T", "lint", "-W", "warning", page])
        expect(r.returncode == 0 and not r.stdout and not r.stderr, f"mandoc -T lint: {r.stdout}{r.stderr}")
    need("groff")
    r = run(["groff", "-man", "-ww", "-z", page])
    expect(r.returncode == 0 and not r.stderr, f"groff -ww: {r.stderr}")


def sections(text):
    """{'matrix': text, ..., 'COMMON OPTIONS': text}"""
    out, name, buf = {}, None, []
    for line in text.splitlines():
        m = re.match(r"^\.(SS|SH) (.*)$", line)
        if m:
            if name:
                out[name] = "\n".join(buf)
            name, buf = m.group(2).strip('"'), []
        else:
            buf.append(line)
    if name:
        out[name] = "\n".join(buf)
    return out


def man_options():
    secs = sections(man_text())
    fish = run([BINARY, "completion", "fish"]).stdout
    for line in fish.splitlines():
        if " -l " not in line:
            continue
        m = re.search(r"__fish_seen_subcommand_from (\w+)", line)
        sub = m.group(1) if m else None
        for name in re.findall(r" -l (\S+)", line):
            section = secs.get(sub if sub else "COMMON OPTIONS", "")
            if sub == "completion" or (sub and name == "help"):  # --help: under COMMON OPTIONS
                continue
            roff = "\\-\\-" + name.replace("-", "\\-")
            expect(roff in section, f"man page: --{name} of {sub or 'every command'} is not in its section")


def man_examples():
    secs = sections(man_text())
    lines = [l for l in secs["EXAMPLES"].splitlines() if l.startswith("$ ")]
    expect(len(lines) >= 10, "man page: fewer than 10 EXAMPLES")
    with tempfile.TemporaryDirectory() as d:
        for l in lines:
            cmd = l[2:].replace("\\-", "-").replace("\\en", "\\n").replace("\\e", "\\")
            r = run(["bash", "-o", "pipefail", "-c", cmd], cwd=d)
            expect(r.returncode == 0 and (r.stdout or ">" in cmd), f"EXAMPLES: '{cmd}' exited {r.returncode}: {r.stderr.strip()}")


{"completions-fresh": completions_fresh, "bash": bash_check, "zsh": zsh_check, "fish": fish_check,
 "man-lint": man_lint, "man-options": man_options, "man-examples": man_examples}[CHECK]()
print(f"{0 if failures else 1} passed, {1 if failures else 0} failed")
sys.exit(1 if failures else 0)
