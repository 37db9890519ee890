#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Copyright (c) 2026 the aeroframe authors
# Chunked processing is exact: --columns + --no-header + --on-error record
# give the same bytes from one run and from GNU parallel --pipe over
# chunks, concatenated in order (200k rows, some bad).
#   tests/scaleout.sh BINARY
set -euo pipefail
bin=$1
command -v parallel > /dev/null || { echo "tests/scaleout.sh: GNU parallel is needed (Debian parallel)"; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
awk 'BEGIN { srand(7); for (i = 1; i <= 200000; i++) {
  if (i % 9973 == 0) print "bad," i ",1,2,3"; else printf "%.6f,%.6f,%.6f,%.6f,%.6f\n",
    360 * rand() - 180, 178 * rand() - 89, 360 * rand() - 180, 40 * rand() - 20, 40 * rand() - 20 } }' > "$tmp/rows.csv"
args=(angles --to path --columns psi,theta,phi,alpha,beta --no-header --on-error record -f csv)
"$bin" "${args[@]}" --input "$tmp/rows.csv" > "$tmp/one.csv" 2> /dev/null || true
parallel --will-cite --pipe --keep-order -j2 --block 512k "$bin" "${args[@]}" \
  < "$tmp/rows.csv" > "$tmp/chunks.csv" 2> /dev/null || true
rows=$(wc -l < "$tmp/one.csv")
if [ "$rows" = 200000 ] && cmp -s "$tmp/one.csv" "$tmp/chunks.csv"; then
  echo "one run and parallel chunks: identical ($rows rows)"
  echo "1 passed, 0 failed"
else
  echo "differ: $rows rows in one run"; cmp "$tmp/one.csv" "$tmp/chunks.csv" || true
  echo "0 passed, 1 failed"; exit 1
fi
