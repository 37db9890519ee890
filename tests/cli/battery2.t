# SPDX-License-Identifier: MIT
# Copyright (c) 2026 the aeroframe authors
# The bad-input battery, round two: each defect and weak spot of the second
# hostile round, with its exact status and message.  Expected values: the
# quaternion of 30 degrees about an axis is (cos 15, sin 15 n) = (0.9659258262890683,
# 0.25881904510252074 n), q1 of the axis (1, 1, 0) sin 15 / sqrt 2 = 0.18301270189221933; V of
# (u, 0, u) is sqrt(2) u, 1.414213562373095e-200 for u = 1e-200 (python's decimal, 50 digits).
# --- 1. a bad first record loses nothing: every following row is written
$ python3 -c "print('\n'.join('{\"psi\":%d,\"theta\":1,\"phi\":2,\"alpha\":3,\"beta\":4}' % i for i in range(2000)))" > /tmp/af-b.ndjson; (head -c 30 /tmp/af-b.ndjson; echo; tail -n +2 /tmp/af-b.ndjson) | aeroframe angles --to path --fields psi | wc -l; (head -c 30 /tmp/af-b.ndjson; echo; tail -n +2 /tmp/af-b.ndjson) | aeroframe angles --to path --fields psi --on-error skip 2>/dev/null | wc -l; rm /tmp/af-b.ndjson
2000
1999
2> aeroframe: line 1: not valid JSON (a string is not closed)

$ printf '{"psi":1,"psi":2,"theta":1,"phi":1,"alpha":1,"beta":1}\n{"psi":1,"theta":1,"phi":1,"alpha":1,"beta":1}\n' | aeroframe angles --to path --fields chi --precision 6
{"line":1,"error":"key \"psi\" appears twice"}
{"chi":1.9824}
2> aeroframe: line 1: key "psi" appears twice
[1]

$ printf '{"psi":1,"theta":1}\n{"psi":1,"theta":1,"phi":1,"alpha":1,"beta":1}\n' | aeroframe angles --to path --fields chi --precision 6
{"line":1,"error":"missing key phi,alpha,beta"}
{"chi":1.9824}
2> aeroframe: line 1: missing key phi,alpha,beta
[1]

$ printf '[{"psi":"x","theta":1,"phi":1,"alpha":1,"beta":1},\n{"psi":1,"theta":1,"phi":1,"alpha":1,"beta":1}]' | aeroframe angles --to path --fields chi --precision 6 -f json
[
{"line":1,"error":"psi: expected a number, got a string"},
{"chi":1.9824}
]
2> aeroframe: line 1: psi: expected a number, got a string
[1]

$ printf '[garbage,\n{"psi":1,"theta":1,"phi":1,"alpha":1,"beta":1}]' | aeroframe angles --to path --fields chi --precision 6 -f json --on-error skip
[
{"chi":1.9824}
]
2> aeroframe: line 1: not valid JSON
[1]

# the first line after a CSV header, and the last line, bad
$ printf 'psi,theta,phi,alpha,beta\nx,1,1,1,1\n1,1,1,1,1\ny,1,1,1,1' | aeroframe angles --to path --fields psi,chi --precision 6
psi,chi
,
1,1.9824
,
2> aeroframe: line 2: psi: not a number: "x"
2> aeroframe: line 4: psi: not a number: "y"
[1]

# only a bad header stops the run
$ printf 'psi,"theta\n1,1\n' | aeroframe matrix b/0
2> aeroframe: line 1: the header has an unterminated quoted name
[2]

# --- 2. a one-field record is "", in CSV and TSV
$ printf 'psi,theta,phi,alpha,beta\nx,1,1,1,1\n' | aeroframe angles --to path --fields chi -f tsv
chi
""
2> aeroframe: line 2: psi: not a number: "x"
[1]

# --- 3. axis-angle and rotation vectors of any scale
$ aeroframe matrix --axis-angle 1e155,1e155,0,30 --as quat --fields q0,q1,q2 -f csv
q0,q1,q2
0.9659258262890683,0.18301270189221933,0.18301270189221933

$ aeroframe matrix --axis-angle 2e-162,0,0,30 --as quat --fields q0,q1 -f csv
q0,q1
0.9659258262890683,0.25881904510252074

$ aeroframe matrix --axis-angle 1e-170,0,0,30 --as quat --fields q1 -f csv
q1
0.25881904510252074

$ aeroframe matrix --axis-angle 0,0,0,30 --as quat
ax     0
ay     0
az     0
angle  30
q0     -
q1     -
q2     -
q3     -
2> aeroframe: axis-angle: the axis (0, 0, 0) has no direction
[1]

$ aeroframe matrix --quat 1e200,1e200,0,0 --normalize --as axis-angle --fields ax,angle -f csv
ax,angle
1,90

# --- 4. velocity magnitudes that neither under- nor overflow
$ aeroframe angles --to incidence --u 1e-200 --v 0 --w 1e-200 -f csv --fields V,alpha
V,alpha
1.414213562373095e-200,45

$ aeroframe angles --to incidence --u 1e155 --v 1e155 --w 1e155 -f csv --fields V,beta --precision 15
V,beta
1.73205080756888e+155,35.2643896827547

$ aeroframe angles --to incidence --u 1e-160 --v 0 --w 1e-160 -f csv --fields V
V
1.414213562373095e-160

# --- 5. the fin keeps its physical root when the far one cannot be represented
$ aeroframe fin --cy-beta -1.5 --cx0 0.3 --k 0.2 --beta 1e-320 -f csv --fields cy_a,cx,cy_a_other
cy_a,cx,cy_a_other
-2.08e-322,0.3,
2> aeroframe: note: cy_a_other: the other root exceeds the largest double; left empty

# --- 6. --compare keeps the exact results where the small-angle form is undefined
$ aeroframe angles --to path --psi 0 --theta 30 --phi 60 --alpha 0:80:40 --beta 89 --compare --fields alpha,mu,mu_approx,mu_diff -f csv
alpha,mu,mu_approx,mu_diff
0,49.83370354814267,,
40,10.221158455688062,,
80,-29.906608562725687,36.506637045822565,66.41324560854825
2> aeroframe: row 1: note: the small-angle form is undefined here (and maybe on later rows): _approx and _diff left empty

# --- 7. numeric options: finite, in range, one number syntax with the data
$ aeroframe matrix x 30 --tol nan
2> aeroframe: --tol: not a finite number: "nan"
2> Run 'aeroframe --help' or 'aeroframe COMMAND --help' for more.
[2]

$ aeroframe matrix x 30 --tol 0x10
2> aeroframe: --tol: not a number: "0x10"
2> Run 'aeroframe --help' or 'aeroframe COMMAND --help' for more.
[2]

$ aeroframe matrix x 30 --tol 0
2> aeroframe: --tol: 0 must be a positive number
2> Run 'aeroframe --help' or 'aeroframe COMMAND --help' for more.
[2]

# a subnormal --tol is positive, and taken as it is (through CLI11 exactly: a double given to it in hexadecimal)
$ aeroframe matrix x 30 --tol 5e-324 -f csv --fields m22
m22
0.8660254037844386

$ aeroframe matrix x 30 --line-offset -3
2> aeroframe: --line-offset: -3 must be from 0 to 9007199254740991
2> Run 'aeroframe --help' or 'aeroframe COMMAND --help' for more.
[2]

$ aeroframe matrix x 30 --precision 0x10
2> aeroframe: --precision: not a number: "0x10"
2> Run 'aeroframe --help' or 'aeroframe COMMAND --help' for more.
[2]

$ aeroframe matrix x 30 --threads 0
2> aeroframe: --threads: 0 must be from 1 to 1024
2> Run 'aeroframe --help' or 'aeroframe COMMAND --help' for more.
[2]

# an integer option in the syntax of data: 1e1 is 10, 2.0 is 2 (CLI11 alone refuses both)
$ printf 'angle\nx\n' | aeroframe matrix x --line-offset 1e1 --threads 2.0 --precision " 3" -f csv --fields m22
m22
""
2> aeroframe: line 12: angle: not a number: "x"
[1]

# beyond 2^53 - 1 an integer could not be told from its neighbour
$ aeroframe matrix x 30 --line-offset 9007199254740993
2> aeroframe: --line-offset: 9007199254740993 must be from 0 to 9007199254740991
2> Run 'aeroframe --help' or 'aeroframe COMMAND --help' for more.
[2]

# --- 8. a write error exits 1 everywhere
$ aeroframe completion bash > /dev/full
2> aeroframe: write error: No space left on device
[1]

$ aeroframe --help > /dev/full
2> aeroframe: write error: No space left on device
[1]

$ aeroframe --version > /dev/full
2> aeroframe: write error: No space left on device
[1]

# --- 9. --plot-output to a directory that is not there, before any row
$ aeroframe fin --cy-beta -1.5 --cx0 0.3 --k 0.2 --beta -20:20:10 --plot cy_a --plot-output /nonexistent/dir/x.svg
2> aeroframe: --plot-output /nonexistent/dir/x.svg: no such directory /nonexistent/dir
[2]

# --- 10. input file is output file
$ printf 'angle\n30\n' > /tmp/af-self.csv; aeroframe matrix x -i /tmp/af-self.csv -f csv >> /tmp/af-self.csv; echo "status $?"; wc -l < /tmp/af-self.csv; rm /tmp/af-self.csv
status 1
2
2> aeroframe: /tmp/af-self.csv: input file is output file

# --- 11. commands and options at the top level
$ aeroframe matirx x 30
2> aeroframe: unknown command "matirx"; did you mean "matrix"?
[2]

$ aeroframe frmaes
2> aeroframe: unknown command "frmaes" (one of matrix, angles, rates, resolve, fin, draw, completion; aeroframe help COMMAND)
[2]

$ aeroframe --bogus
2> aeroframe: unknown option --bogus before the command (aeroframe --help lists the options; a command's own options go after it)
[2]

$ aeroframe help fin | head -2
fin in sideslip (alpha = 0 only): lateral lift Cy_a and drag Cx
Usage: aeroframe fin [OPTIONS]

# only the command asked for gets its options built (start-up): it is found
# behind global options and their values, and "help COMMAND" builds it too;
# cos 1 = 0.5403, sin 1 = 0.8415
$ aeroframe --precision 3 -f csv --fields angle,m22,m23 --units=rad matrix x 1
angle,m22,m23
1,0.54,0.841

$ aeroframe help rates > /tmp/af-help.txt; aeroframe rates --help | cmp - /tmp/af-help.txt && grep -c -- "--thetadot" /tmp/af-help.txt; rm /tmp/af-help.txt
3

$ aeroframe --fields angles matrix x 30
2> aeroframe: --fields: unknown field "angles" (available: angle,m11,m12,m13,m21,m22,m23,m31,m32,m33)
[2]

$ aeroframe matrix x 30 --bogus1 --bogus2
2> aeroframe: unknown option or extra arguments: --bogus1 --bogus2 (the command's --help lists its options)
2> Run 'aeroframe --help' or 'aeroframe COMMAND --help' for more.
[2]

# --- weak spots: inputs that are not text aeroframe reads, said as what they are
$ printf 'angle\n30\n' | gzip | aeroframe matrix x
2> aeroframe: the input is gzip-compressed: decompress it first (zcat FILE | aeroframe ...)
[2]

$ printf 'angle\n30\n' | iconv -t UTF-16 | aeroframe matrix x
2> aeroframe: the input is UTF-16 text: convert it to UTF-8 first (iconv -f UTF-16 -t UTF-8 FILE | aeroframe ...)
[2]

$ printf 'angle\r30\r' | aeroframe matrix x
2> aeroframe: the input's lines end with a lone CR (old Mac text): tr '\r' '\n' < FILE | aeroframe ...
[2]

$ printf 'psi;theta;phi\n30;10;20\n' | aeroframe matrix b/0
2> aeroframe: the header is separated by ';' (a CSV of some locales): aeroframe reads ',' tabs or blanks, so convert it first (tr ';' ',' < FILE | aeroframe ...)
[2]

# a misspelt header column is named
$ printf 'alpha,bta\n5,2\n' | aeroframe matrix b/a
2> aeroframe: no column beta; the input has bta: --map beta=bta
[2]

# [A,B,] is an error, not a third record; -i '' is a usage error
$ printf '[{"angle":1},{"angle":2},]' | aeroframe matrix x -f csv --fields angle
angle
1
2
2> aeroframe: line 1: an array element is missing ("[a,]" or "[,a]")
[1]

$ printf 'angle\n1\n' | aeroframe matrix x -i ''
2> aeroframe: --input takes a file name, or - for standard input, not ""
[2]

# a long value is cut at 60 characters; UTF-8 is shown as it is
$ printf 'angle\nπ≈3.14159\n' | aeroframe matrix x -f csv --fields angle
angle
""
2> aeroframe: line 2: angle: not a number: "π≈3.14159"
[1]

# JSON numbers: not JSON numbers are said so
$ printf '{"angle":01}\n{"angle":5.}\n{"angle":0x10}\n' | aeroframe matrix x --fields angle
{"line":1,"error":"angle: not a JSON number: \"01\""}
{"line":2,"error":"angle: not a JSON number: \"5.\""}
{"line":3,"error":"angle: not a JSON number: \"0x10\""}
2> aeroframe: line 1: angle: not a JSON number: "01"
2> aeroframe: line 2: angle: not a JSON number: "5."
2> aeroframe: line 3: angle: not a JSON number: "0x10"
[1]

# 1e-400 underflows: out of the range of a double, as 1e400 is (a subnormal is kept)
$ printf 'angle\n1e-400\n1e-310\n' | aeroframe matrix x -f csv --fields angle
angle
""
1e-310
2> aeroframe: line 2: angle: out of the range of a double: "1e-400"
[1]

# sweeps: a STOP off the grid is said; a step below the doubles' spacing, and counts without overflow
$ aeroframe matrix x 0:1:0.3 -f csv --fields angle
angle
0
0.3
0.6
0.8999999999999999
2> aeroframe: angle: warning: sweep 0:1:0.3 does not reach STOP: its last value is 0.8999999999999999

$ aeroframe matrix x 1:1.0000000000000002:1e-17 -f csv
2> aeroframe: angle: sweep 1:1.0000000000000002:1e-17: STEP 1e-17 is below the spacing of the doubles near START and STOP (the values would repeat)
[2]

$ aeroframe matrix x -1e308:1e308:1e307 -f csv --fields angle | wc -l
22

# --fields chi,chi is a usage error
$ aeroframe angles --to path --psi 30 --theta 10 --phi 20 --alpha 5 --beta 2 --fields chi,chi
2> aeroframe: --fields: chi is asked twice
[2]

# a rounded value stays in its range: round, then wrap
$ aeroframe angles --to path --psi 359.96 --theta 0 --phi 0 --alpha 0 --beta 0 --heading 360 --precision 3 --fields chi
chi  0

$ aeroframe angles --to path --psi -179.99 --theta 0 --phi 0 --alpha 0 --beta 0 --precision 3 --fields chi
chi  180

# the slack of 1e-9 degrees on |theta| <= 90 (pi/2 rad is 90.00000000000001 degrees), no more
$ aeroframe matrix b/0 --psi 0 --theta 90.0000000005 --phi 0 --fields m13 -f csv
m13
-1

$ aeroframe matrix b/0 --psi 0 --theta 90.000000002 --phi 0 --fields m13 -f csv
m13
""
2> aeroframe: theta: 90.000000002 is out of range: |theta| must be at most 90 degrees
[1]

# choices ignore case, as frame names and sequences do
$ aeroframe angles --to PATH --psi 30 --theta 10 --phi 20 --alpha 5 --beta 2 -f CSV --fields chi
chi
30.172673956945427

$ aeroframe matrix x 90 --as QUAT -f csv --fields q0 --precision 6
q0
0.707107

# --- a quoted CSV field may hold a line break (RFC 4180): one record for the one logical row
$ printf 'angle,note\n30,"two\nlines"\n60,x\n' | aeroframe matrix x -f csv --fields angle,m22,note --keep note
angle,m22,note
30,0.8660254037844386,"two
lines"
60,0.5,x

$ printf 'angle,note\n30,"two\r\nlines"\r\n"6\n0",x\n90,y\n' | aeroframe matrix x -f ndjson --fields m22,note --keep note --precision 3
{"m22":0.866,"note":"two\r\nlines"}
{"note":"x","line":4,"error":"angle: not a number: \"6\\x0a0\""}
{"m22":0,"note":"y"}
2> aeroframe: line 4: angle: not a number: "6\x0a0"
[1]

# an unbalanced quote runs to the end of the input: one error record
$ printf 'angle,note\n30,"open\n60,x\n90,y\n' | aeroframe matrix x -f csv --fields angle,m22
angle,m22
30,
2> aeroframe: line 2: unterminated quoted field
[1]

# ... or, still open after 1000 lines, its first line alone is the bad record
$ { printf 'angle\n"5\n'; seq 1200; } | aeroframe matrix x -f csv --fields angle 2>&1 | sed -n '1,4p;$p'
angle
5
aeroframe: line 2: unterminated quoted field
1
1200
[1]

# --- --chunk K/N: only where the parts can be concatenated
$ printf 'psi,theta,phi,alpha,beta\n1,2,3,4,5\n' | aeroframe angles --to path --chunk 0/2
2> aeroframe: --chunk K/N reads the K-th part of a file: give it --input FILE (standard input cannot be split)
[2]

$ printf 'psi,theta,phi,alpha,beta\n1,2,3,4,5\n' | aeroframe angles --to path --chunk 0/2 -i /dev/stdin
2> aeroframe: --chunk: /dev/stdin is not a regular file: a pipe or a device cannot be split
[2]

$ aeroframe angles --to path --chunk 1/2 -i two-rows.csv -f json
2> aeroframe: --chunk: the parts of a JSON array cannot be concatenated: write NDJSON (-f ndjson), CSV or TSV
[2]

$ aeroframe angles --to path --chunk 2/2 -i two-rows.csv
2> aeroframe: --chunk "2/2": give K/N, whole numbers with 0 <= K < N (N at most 2^32): --chunk 0/4 ... --chunk 3/4
[2]

# part 1 of 2 of two rows: the second row, no header, the file's own line number
$ aeroframe angles --to path --chunk 1/2 -i two-rows.csv -f csv --fields psi,chi
,
2> aeroframe: line 3: psi: not a number: "x"
[1]

# a CSV field quoted over lines stays whole across a part boundary
$ for k in 0 1; do aeroframe matrix x -i quoted-lines.csv -f csv --fields angle,note --keep note --chunk $k/2; done
angle,note
1,"a
b
c"
2,d

$ aeroframe angles --to path -i two-rows.csv --chunk 0/2 --on-error abort
2> aeroframe: --chunk with --on-error abort: the parts after the first bad row would still write theirs; use record or skip (and the status of each part)
[2]

# a kept quoted field that was never closed is written as valid CSV (its bytes, quoted again)
$ printf 'note,psi,theta,phi\n"a\n1,2,3\n' | aeroframe angles --to path --alpha 5 --beta 2 --keep note -f csv --fields note,chi
note,chi
"""a
1,2,3",
2> aeroframe: line 2: unterminated quoted field
[1]

# --plot cannot be split
$ aeroframe angles --to path -i two-rows.csv --chunk 0/2 --plot chi
2> aeroframe: --chunk and --plot: the plots of the parts do not make the plot of the file
[2]
