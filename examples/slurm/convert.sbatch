#!/bin/bash
# SPDX-License-Identifier: MIT
# Copyright (c) 2026 the aeroframe authors
#
# One Slurm array job over a big flight log: task K of N converts the K-th
# of N parts of the file (aeroframe --chunk K/N), and `cat` of the parts in
# order is the output of one run, byte for byte (messages too).
#
#   sbatch --array=0-7 --export=ALL,IN=/data/flight.csv,OUT=/data/path \
#     examples/slurm/convert.sbatch
#   # once every task has ended (or: sbatch --wait ...):
#   cat /data/path/part-*.csv > /data/path.csv
#   cat /data/path/part-*.err > /data/path.err
#
# IN: the input file (CSV, TSV, NDJSON or a JSON array; on a file system
# every node sees). OUT: a directory for the parts. AEROFRAME: the binary
# (default: aeroframe on PATH). The command is an example: change it.
#SBATCH --job-name=aeroframe
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --output=/dev/null
set -u
: "${IN:?set IN to the input file}" "${OUT:?set OUT to a directory for the parts}"
aeroframe=${AEROFRAME:-aeroframe}
part=$(printf '%s/part-%06d' "$OUT" "$SLURM_ARRAY_TASK_ID")
# --threads: the CPUs Slurm gave the task; the parts are CSV (concatenable)
"$aeroframe" angles --to path --input "$IN" -f csv --on-error record \
  --chunk "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT" --threads "${SLURM_CPUS_PER_TASK:-1}" \
  > "$part.csv.tmp" 2> "$part.err.tmp"
status=$?
# a part appears whole or not at all; status 1 (a bad row) is not a failure of the task
mv "$part.csv.tmp" "$part.csv" && mv "$part.err.tmp" "$part.err"
[ "$status" -le 1 ]
