# SPDX-License-Identifier: MIT
# Copyright (c) 2026 the aeroframe authors
# Streams: a closed pipe ends quietly, a full disk is an error, results
# reach a pipe before the input ends.
# head closes the pipe after two lines of a 12 MB output: no message, status 0.
$ aeroframe matrix b/0 --psi 0:359:1 --theta -89:89:1 --phi 0 -f csv | head -2
psi,theta,phi,m11,m12,m13,m21,m22,m23,m31,m32,m33
0,-89,0,0.01745240643728351,0,0.9998476951563913,0,1,0,-0.9998476951563913,0,0.01745240643728351

# A write error is reported and gives status 1.
$ aeroframe matrix x 30 -f csv > /dev/full
2> aeroframe: write error: No space left on device
[1]

# The first row comes out while the input is still open (the writer
# flushes before each read that may wait); timeout then stops the run.
$ { printf 'angle\n30\n'; sleep 5; } | (timeout 3 aeroframe matrix x -f csv --fields m22; echo "status $?")
m22
0.8660254037844386
status 124

# Standard input is read when the command line lacks inputs and stdin is not a terminal.
$ printf 'a1,a2,a3\n30,10,20\n' | aeroframe matrix zyx --as quat -f csv --precision 6
a1,a2,a3,q0,q1,q2,q3
30,10,20,0.951549,0.144878,0.127679,0.239298

# ... and a command line that is complete does not read it.
$ aeroframe matrix x 90 -f csv --fields m23 < <(printf 'junk\n')
m23
1

# --input - reads standard input explicitly.
$ printf 'angle\n90\n' | aeroframe matrix x --input - -f csv --fields m23
m23
1

$ aeroframe matrix x --input missing.csv
2> aeroframe: cannot open missing.csv: No such file or directory
[1]

$ aeroframe matrix x --input .
2> aeroframe: cannot read .: it is a directory
[1]

$ aeroframe matrix x
2> aeroframe: missing input angle (and standard input has no rows)
[2]

# One thread or two: the same bytes on stdout and on stderr (32400 rows, bad ones among them).
$ aeroframe matrix b/0 --psi 0:359:1 --theta -89:89:2 --phi 0 -f csv --fields psi,theta,phi | sed 's/^7,/x,/' > /tmp/aeroframe-t.csv; for t in 1 2; do aeroframe matrix b/0 --as quat --input /tmp/aeroframe-t.csv --threads $t > /tmp/aeroframe-t$t.out 2> /tmp/aeroframe-t$t.err; echo "status $?"; done; cmp /tmp/aeroframe-t1.out /tmp/aeroframe-t2.out && cmp /tmp/aeroframe-t1.err /tmp/aeroframe-t2.err && wc -l < /tmp/aeroframe-t2.out && wc -l < /tmp/aeroframe-t2.err; rm -f /tmp/aeroframe-t*
status 1
status 1
32401
90

# SIGINT mid-run leaves whole rows only: the writer hands write(2) complete
# lines.  (timeout -s INT: a background job of a script ignores SIGINT.)
$ timeout -s INT 1 aeroframe matrix b/0 --psi 0:359:0.001 --theta -89:89:1 --phi 0 -f csv > /tmp/aeroframe-int.csv; echo "status $?"; tail -c 1 /tmp/aeroframe-int.csv | od -An -c; awk -F, 'NF != 12' /tmp/aeroframe-int.csv | wc -l; [ $(wc -l < /tmp/aeroframe-int.csv) -gt 1000 ] && echo "rows written"; rm -f /tmp/aeroframe-int.csv
status 124
  \n
0
rows written

# From a file every thread writes the chunks it made, in turn; a stop signal
# is held until the write under way is over, even one blocked on a slow
# reader for longer than the signal's delay: the output still ends on a whole
# row, and the run stops there (fewer rows than the input).  The reader
# takes 2.5 MiB at once, then sleeps.  (Which thread is blocked in the write
# is mostly the caller, which goes on writing what is done; the pipeline's
# own tests check who writes.  A delay of 1 s: a sanitized build takes 0.2 s
# to start.)
$ aeroframe matrix b/0 --psi 0:359:0.01 --theta -80:80:20 --phi 10 -f csv --fields psi,theta,phi > /tmp/aeroframe-sig.csv; for sig in INT TERM HUP; do timeout -s $sig 1 aeroframe matrix b/0 --input /tmp/aeroframe-sig.csv -f csv --threads 2 | { dd bs=65536 count=40 iflag=fullblock status=none; sleep 1.5; cat; } > /tmp/aeroframe-sig.out; tail -c 1 /tmp/aeroframe-sig.out | od -An -c; awk -F, 'NF != 12' /tmp/aeroframe-sig.out | wc -l; [ $(wc -l < /tmp/aeroframe-sig.out) -gt 1000 ] && [ $(wc -l < /tmp/aeroframe-sig.out) -lt 323110 ] && echo "stopped after whole rows"; done; rm -f /tmp/aeroframe-sig.csv /tmp/aeroframe-sig.out
  \n
0
stopped after whole rows
  \n
0
stopped after whole rows
  \n
0
stopped after whole rows

# A closed standard output is an error (not a reader that went away).
$ aeroframe matrix x 30 -f csv >&-
2> aeroframe: write error: Bad file descriptor
[1]
