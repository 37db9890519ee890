#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Copyright (c) 2026 the aeroframe authors
# The LaTeX of matrix --symbolic compiles (amsmath), for a frame pair, a
# sequence with numbered names and the five-angle a/0 through b.  Skipped
# (77) where pdflatex is not installed.
#   tests/symbolic_latex.sh BINARY
set -euo pipefail
bin=$1
command -v pdflatex >/dev/null || { echo "pdflatex is not installed (Debian: texlive-latex-base): skipped"; exit 77; }
d=$(mktemp -d)
trap 'rm -rf "$d"' EXIT
{
  echo '\documentclass{article}\usepackage{amsmath}\begin{document}'
  for args in "b/0" "b/a" "zxz" "a/0 --via b" "y theta"; do
    # shellcheck disable=SC2086
    echo '\['; "$bin" matrix $args --symbolic -f latex; echo '\]'
  done
  echo '\end{document}'
} > "$d/t.tex"
(cd "$d" && pdflatex -interaction=nonstopmode -halt-on-error t.tex > log.txt) || { tail -20 "$d/log.txt"; exit 1; }
echo "1 passed, 0 failed"
