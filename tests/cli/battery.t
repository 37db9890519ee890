# SPDX-License-Identifier: MIT
# Copyright (c) 2026 the aeroframe authors
# The bad-input battery: each class of bad input against the real binary,
# with its exact exit status and message (line, field, what is wrong).
# Decisions: a leading '+' and blanks around a number are accepted (CSV
# written as "30, 10"); everything else that is not a plain finite decimal
# number is an error for its row.
# --- numbers
$ printf 'angle\nabc\n' | aeroframe matrix x -f csv --fields angle,m22
angle,m22
,
2> aeroframe: line 2: angle: not a number: "abc"
[1]

$ printf 'angle\n12abc\n' | aeroframe matrix x -f csv --fields angle,m22
angle,m22
,
2> aeroframe: line 2: angle: not a number: "12abc"
[1]

$ printf 'angle\n+90\n' | aeroframe matrix x -f csv --fields angle,m22
angle,m22
90,0

$ printf 'a1,a2,a3\n 90 , 0,\t0\n' | aeroframe matrix zyx -f csv --fields a1,m12
a1,m12
90,1

$ printf 'angle\n1 2\n' | aeroframe matrix x -f csv --fields angle,m22
angle,m22
,
2> aeroframe: line 2: angle: not a number: "1 2"
[1]

$ printf 'a1,a2,a3\n1,,3\n' | aeroframe matrix zyx -f csv --fields a1,a2,m11
a1,a2,m11
1,,
2> aeroframe: line 2: a2: empty value
[1]

$ printf 'angle\nnan\n' | aeroframe matrix x -f csv --fields angle,m22
angle,m22
,
2> aeroframe: line 2: angle: not a finite number: "nan"
[1]

$ printf 'angle\ninf\n' | aeroframe matrix x -f csv --fields angle,m22
angle,m22
,
2> aeroframe: line 2: angle: not a finite number: "inf"
[1]

$ printf 'angle\n-nan\n' | aeroframe matrix x -f csv --fields angle,m22
angle,m22
,
2> aeroframe: line 2: angle: not a finite number: "-nan"
[1]

$ printf 'angle\n-Infinity\n' | aeroframe matrix x -f csv --fields angle,m22
angle,m22
,
2> aeroframe: line 2: angle: not a finite number: "-Infinity"
[1]

$ printf 'angle\n0x1p3\n' | aeroframe matrix x -f csv --fields angle,m22
angle,m22
,
2> aeroframe: line 2: angle: not a number: "0x1p3"
[1]

$ printf 'angle\n1e400\n' | aeroframe matrix x -f csv --fields angle,m22
angle,m22
,
2> aeroframe: line 2: angle: out of the range of a double: "1e400"
[1]

$ printf 'angle\n1e-310\n' | aeroframe matrix x -f csv --fields angle,m22
angle,m22
1e-310,1

$ printf 'angle\n1,5\n' | aeroframe matrix x --input-format tsv -f csv --fields angle,m22
angle,m22
,
2> aeroframe: line 2: angle: not a number: "1,5"
[1]

# --- columns and headers
$ printf 'psi,theta,phi\n1,2\n' | aeroframe matrix b/0 -f csv --fields psi,m11
psi,m11
1,
2> aeroframe: line 2: expected 3 fields (psi,theta,phi), got 2
[1]

$ printf 'psi,theta,phi\n1,2,3,4\n' | aeroframe matrix b/0 -f csv --fields psi,m11
psi,m11
1,
2> aeroframe: line 2: expected 3 fields (psi,theta,phi), got 4
[1]

# A repeated header name is fine; here theta is missing (a usage error).
$ printf 'psi,psi,phi\n1,2,3\n' | aeroframe matrix b/0 -f csv
2> aeroframe: matrix b/0 needs --psi --theta --phi (missing theta); or --chi --gamma --mu --beta --alpha (missing chi, gamma, mu, beta, alpha)
[2]

$ printf 'psi,theta,phi\n' | aeroframe matrix b/0 -f csv --fields psi,m11
psi,m11

# A header of numbers is data: a header problem is a usage error (2).
$ printf '30,10,20\n1,2,3\n' | aeroframe matrix b/0 -f csv
2> aeroframe: line 1: "30,10,20" is not a header row but data: name the columns with --columns
[2]

# Columns the command does not use are ignored.
$ printf 'psi,theta,phi,zeta\n1,2,3,4\n' | aeroframe matrix b/0 -f csv
psi,theta,phi,m11,m12,m13,m21,m22,m23,m31,m32,m33
1,2,3,0.9992386149554826,0.01744177490283016,-0.03489949670250097,-0.015602268173062627,0.9985093154342032,0.05230407459247084,0.03575974845695519,-0.05171973974565148,0.9980211966240684

$ printf 'psi,theta,phi\n1,2,3\n' | aeroframe matrix b/0 --psi 5 -f csv
2> aeroframe: psi is given both as a column and as --psi
[2]

$ printf 'psi,theta\n1,2\n' | aeroframe matrix b/0 -f csv
2> aeroframe: matrix b/0 needs --psi --theta --phi (missing phi); or --chi --gamma --mu --beta --alpha (missing chi, gamma, mu, beta, alpha)
[2]

$ printf '30,10,20\n' | aeroframe matrix b/0 --columns psi,theta,phi -f csv --fields psi,m13
psi,m13
30,-0.17364817766693036

$ printf '30,10\n' | aeroframe matrix b/0 --columns psi,theta,phi -f csv --fields psi,m13
psi,m13
30,
2> aeroframe: line 1: expected 3 fields (psi,theta,phi), got 2
[1]

$ printf '\xef\xbb\xbfangle\n90\n' | aeroframe matrix x -f csv --fields angle,m23
angle,m23
90,1

$ printf 'angle\r\n90\r\n' | aeroframe matrix x -f csv --fields angle,m23
angle,m23
90,1

$ printf 'angle\n90' | aeroframe matrix x -f csv --fields angle,m23
angle,m23
90,1

$ (printf 'angle\n'; head -c 1000000 /dev/zero | tr '\0' '7'; printf '\n90\n') | aeroframe matrix x -f csv --fields angle,m23
angle,m23
,
90,1
2> aeroframe: line 2: angle: out of the range of a double: "777777777777777777777777777777777777777777777777777777777777…"
[1]

$ printf 'angle\n9\0000\n' | aeroframe matrix x -f csv --fields angle,m22
angle,m22
,
2> aeroframe: line 2: angle: not a number: "9\x000"
[1]

$ printf 'angle\n\xff\xfe\n' | aeroframe matrix x -f ndjson
{"line":2,"error":"angle: not a number: \"\\xff\\xfe\""}
2> aeroframe: line 2: angle: not a number: "\xff\xfe"
[1]

# An input of no rows: one rule in every format (the output of no rows, or a usage error when nothing plans it).
$ aeroframe matrix x --input /dev/null
2> aeroframe: missing input angle (and /dev/null has no rows)
[2]

$ printf '# only\n# comments\n' | aeroframe matrix x --input -
2> aeroframe: missing input angle (and standard input has no rows)
[2]

$ printf 'angle\n"90"\n' | aeroframe matrix x -f csv --fields angle,m23
angle,m23
90,1

$ printf 'angle\n"90\n' | aeroframe matrix x -f csv --fields angle,m23
angle,m23
90,
2> aeroframe: line 2: unterminated quoted field
[1]

# --- NDJSON
$ printf '{"psi":1,"theta":2,"phi":3}\n{"psi":1,"theta":"5","phi":3}\n' | aeroframe matrix b/0 --as quat --precision 3
{"psi":1,"theta":2,"phi":3,"q0":0.999,"q1":0.026,"q2":0.0177,"q3":0.00827}
{"line":2,"error":"theta: expected a number, got a string"}
2> aeroframe: line 2: theta: expected a number, got a string
[1]

$ printf '{"psi":1,"theta":2,"phi":3}\n{"psi":null,"theta":2,"phi":3}\n' | aeroframe matrix b/0 --as quat --precision 3
{"psi":1,"theta":2,"phi":3,"q0":0.999,"q1":0.026,"q2":0.0177,"q3":0.00827}
{"line":2,"error":"psi: expected a number, got null"}
2> aeroframe: line 2: psi: expected a number, got null
[1]

$ printf '{"psi":1,"theta":2,"phi":3}\n{"psi":{"a":1},"theta":2,"phi":3}\n' | aeroframe matrix b/0 --as quat --precision 3
{"psi":1,"theta":2,"phi":3,"q0":0.999,"q1":0.026,"q2":0.0177,"q3":0.00827}
{"line":2,"error":"psi: expected a number, got an object"}
2> aeroframe: line 2: psi: expected a number, got an object
[1]

$ printf '{"psi":1,"theta":2,"phi":3}\n{"psi":[1],"theta":2,"phi":3}\n' | aeroframe matrix b/0 --as quat --precision 3
{"psi":1,"theta":2,"phi":3,"q0":0.999,"q1":0.026,"q2":0.0177,"q3":0.00827}
{"line":2,"error":"psi: expected a number, got an array"}
2> aeroframe: line 2: psi: expected a number, got an array
[1]

$ printf '{"psi":1,"theta":2,"phi":3}\n{"psi":true,"theta":2,"phi":3}\n' | aeroframe matrix b/0 --as quat --precision 3
{"psi":1,"theta":2,"phi":3,"q0":0.999,"q1":0.026,"q2":0.0177,"q3":0.00827}
{"line":2,"error":"psi: expected a number, got a boolean"}
2> aeroframe: line 2: psi: expected a number, got a boolean
[1]

$ printf '{"psi":1,"theta":2,"phi":3}\n{"psi":1,"theta":2}\n' | aeroframe matrix b/0 --as quat --precision 3
{"psi":1,"theta":2,"phi":3,"q0":0.999,"q1":0.026,"q2":0.0177,"q3":0.00827}
{"line":2,"error":"missing key phi"}
2> aeroframe: line 2: missing key phi
[1]

# So are keys.
$ printf '{"psi":1,"theta":2,"phi":3}\n{"psi":1,"theta":2,"phi":3,"chi":4}\n' | aeroframe matrix b/0 --as quat --precision 3
{"psi":1,"theta":2,"phi":3,"q0":0.999,"q1":0.026,"q2":0.0177,"q3":0.00827}
{"psi":1,"theta":2,"phi":3,"q0":0.999,"q1":0.026,"q2":0.0177,"q3":0.00827}

$ printf '{"psi":1,"theta":2,"phi":3}\n{"psi":1,"psi":1,"theta":2,"phi":3}\n' | aeroframe matrix b/0 --as quat --precision 3
{"psi":1,"theta":2,"phi":3,"q0":0.999,"q1":0.026,"q2":0.0177,"q3":0.00827}
{"line":2,"error":"key \"psi\" appears twice"}
2> aeroframe: line 2: key "psi" appears twice
[1]

$ printf '{"psi":1,"theta":2,"phi":3}\n{"psi":1,"theta":2,"ph\n' | aeroframe matrix b/0 --as quat --precision 3
{"psi":1,"theta":2,"phi":3,"q0":0.999,"q1":0.026,"q2":0.0177,"q3":0.00827}
{"line":2,"error":"not valid JSON (a string is not closed)"}
2> aeroframe: line 2: not valid JSON (a string is not closed)
[1]

$ printf '{"psi":1,"theta":2,"phi":3}\n[1,2,3]\n' | aeroframe matrix b/0 --as quat --precision 3
{"psi":1,"theta":2,"phi":3,"q0":0.999,"q1":0.026,"q2":0.0177,"q3":0.00827}
{"line":2,"error":"not a JSON object but an array"}
2> aeroframe: line 2: not a JSON object but an array
[1]

$ printf '{"psi":1,"theta":2,"phi":3}\n{"psi":1,"theta":2,"phi":3} extra\n' | aeroframe matrix b/0 --as quat --precision 3
{"psi":1,"theta":2,"phi":3,"q0":0.999,"q1":0.026,"q2":0.0177,"q3":0.00827}
{"line":2,"error":"not valid JSON (something follows the object)"}
2> aeroframe: line 2: not valid JSON (something follows the object)
[1]

# --- JSON arrays
$ printf '[{"psi":1,"theta":2,"phi":3},\n{"psi":4,"theta":5,"phi":6}' | aeroframe matrix b/0 --as quat --precision 3
[
{"psi":1,"theta":2,"phi":3,"q0":0.999,"q1":0.026,"q2":0.0177,"q3":0.00827},
{"psi":4,"theta":5,"phi":6,"q0":0.997,"q1":0.0507,"q2":0.0454,"q3":0.0325}
]
2> aeroframe: line 2: the JSON array is not closed at the end of the input
[1]

$ printf '[{"psi":1,"theta":2,"phi":3} x {"psi":4,"theta":5,"phi":6}]' | aeroframe matrix b/0 --as quat --precision 3
[
{"psi":1,"theta":2,"phi":3,"q0":0.999,"q1":0.026,"q2":0.0177,"q3":0.00827}
]
2> aeroframe: line 1: expected ',' or ']' between array elements
[1]

$ printf '[{"psi":1,"theta":2,"phi":3}] [1]' | aeroframe matrix b/0 --as quat --precision 3
[
{"psi":1,"theta":2,"phi":3,"q0":0.999,"q1":0.026,"q2":0.0177,"q3":0.00827}
]
2> aeroframe: line 1: content after the end of the JSON array
[1]

$ printf '[]' | aeroframe matrix b/0 --as quat
2> aeroframe: matrix b/0 needs --psi --theta --phi (missing psi, theta, phi); or --chi --gamma --mu --beta --alpha (missing chi, gamma, mu, beta, alpha) (and standard input has no rows)
[2]

$ printf '[{"psi":1,"theta":2,"phi":3}, 7]' | aeroframe matrix b/0 --as quat --precision 3
[
{"psi":1,"theta":2,"phi":3,"q0":0.999,"q1":0.026,"q2":0.0177,"q3":0.00827},
{"line":1,"error":"not a JSON object but a number"}
]
2> aeroframe: line 1: not a JSON object but a number
[1]

# --- out of the domain, every command
$ aeroframe matrix b/0 --psi 0 --theta 90.5 --phi 0 -f csv
psi,theta,phi,m11,m12,m13,m21,m22,m23,m31,m32,m33
0,90.5,0,,,,,,,,,
2> aeroframe: theta: 90.5 is out of range: |theta| must be at most 90 degrees
[1]

$ aeroframe angles --to attitude --chi 0 --gamma -91 --mu 0 --alpha 0 --beta 0 -f csv
chi,gamma,mu,alpha,beta,psi,theta,phi
0,-91,0,0,0,,,
2> aeroframe: gamma: -91 is out of range: |gamma| must be at most 90 degrees
[1]

$ aeroframe fin --cy-beta -1.5 --cx0 0.3 --k 0.2 --beta 95 -f csv
cy_beta,cx0,k,beta,cy_a,cx,cy,discriminant,fx_b,fy_b,cy_a_other
-1.5,0.3,0.2,95,,,,,,,
2> aeroframe: beta: 95 is out of range: |beta| must be at most 90 degrees
[1]

$ aeroframe angles --to incidence --u 0 --v 0 --w 0 -f csv
u,v,w,V,alpha,beta
0,0,0,,,
2> aeroframe: V = 0: alpha and beta are undefined without an air velocity
[1]

$ aeroframe angles --to incidence --u 0 --v 1 --w 0 -f csv
u,v,w,V,alpha,beta
0,1,0,,,
2> aeroframe: u = w = 0: the air velocity is along y_b, so alpha = atan2(w, u) is undefined
[1]

$ aeroframe rates --to euler --phi 0 --theta 90 --p 1 --q 2 --r 3 -f csv
phi,theta,p,q,r,phidot,thetadot,psidot
0,90,1,2,3,,,
2> aeroframe: theta = 90: the rates are singular at cos theta = 0 (gimbal lock), |cos theta| = 0 is not above the tolerance 1e-09 (--tol)
[1]

$ aeroframe rates --to path --mu 0 --gamma -90 --pa 1 --qa 2 --ra 3 -f csv
mu,gamma,pa,qa,ra,mudot,gammadot,chidot
0,-90,1,2,3,,,
2> aeroframe: gamma = -90: the rates are singular at cos gamma = 0 (gimbal lock), |cos gamma| = 0 is not above the tolerance 1e-09 (--tol)
[1]

$ aeroframe matrix --dcm "1 0 0 0 1 0 0 0 1.1" --as quat -f csv
m11,m12,m13,m21,m22,m23,m31,m32,m33,q0,q1,q2,q3
1,0,0,0,1,0,0,0,1.1,,,,
2> aeroframe: matrix is not a rotation: max |T^T T - I| = 0.21 exceeds the tolerance 1e-09 (--tol)
[1]

$ aeroframe matrix --dcm "1 0 0 0 1 0 0 0 -1" --as quat -f csv
m11,m12,m13,m21,m22,m23,m31,m32,m33,q0,q1,q2,q3
1,0,0,0,1,0,0,0,-1,,,,
2> aeroframe: matrix is not a rotation: determinant is -1 (a reflection), not +1
[1]

$ aeroframe matrix --dcm "1 0 0 0 1 0 0 0" --as quat
2> aeroframe: --dcm takes 9 numbers (m11 m12 m13 m21 m22 m23 m31 m32 m33), got 8
[2]

$ aeroframe fin --cy-beta 30 --cx0 0.3 --k 50 --beta 20 -f csv
cy_beta,cx0,k,beta,cy_a,cx,cy,discriminant,fx_b,fy_b,cy_a_other
30,0.3,50,20,,,,,,,
2> aeroframe: no real root: the discriminant cos^2 beta - 4 k sin beta c = -722.461 is negative
[1]

$ aeroframe angles --to path --psi 30 --theta 10 --phi 20 --alpha 5 --beta 2 --chi 30 --gamma 4.6 --mu 20 -f csv
psi,theta,phi,alpha,beta,chi,gamma,mu
30,10,20,5,2,30,4.6,20
2> aeroframe: attitude, path and incidence disagree: T_0a T_ai T_ib T_b0 differs from I by 0.00311, more than the tolerance 1e-09 (--tol)
[1]

$ aeroframe angles --to path --vn 0 --ve 0 --vd 10 -f csv
vn,ve,vd,V,chi,gamma
0,0,10,,,
2> aeroframe: vertical flight (vn = ve = 0 relative to the air): chi = atan2(ve, vn) is undefined
[1]

$ aeroframe angles --to path --vn 5 --ve 5 --vd 0 --wn 5 --we 5 --wd 0 -f csv
vn,ve,vd,wn,we,wd,V,chi,gamma
5,5,0,5,5,0,,,
2> aeroframe: V = 0: chi and gamma are undefined without an air velocity
[1]

# --- sweeps
$ aeroframe matrix x 0:10:0
2> aeroframe: angle: sweep 0:10:0: STEP is 0
[2]

$ aeroframe matrix x 0:10:-1
2> aeroframe: angle: sweep 0:10:-1: STEP -1 leads away from STOP
[2]

$ aeroframe matrix x 0:1e9:1
2> aeroframe: angle: sweep 0:1e9:1 has 1000000001 values, more than the limit of 100000000
[2]

$ aeroframe matrix b/0 --psi 0:9999:1 --theta 0:9999:1 --phi 0:9:1
2> aeroframe: the sweeps give 1000000000 rows, more than the limit of 100000000
[2]

$ aeroframe matrix x 0:10
2> aeroframe: angle: a sweep is START:STOP:STEP, not "0:10"
[2]

$ printf 'a1,a2\n1,2\n' | aeroframe matrix zyx --input - --a3 0:1:1
2> aeroframe: unknown option or extra argument: --a3 (the command's --help lists its options)
2> Run 'aeroframe --help' or 'aeroframe COMMAND --help' for more.
[2]

# --- the command line
$ aeroframe matrix x 30 --bogus
2> aeroframe: unknown option or extra argument: --bogus (the command's --help lists its options)
2> Run 'aeroframe --help' or 'aeroframe COMMAND --help' for more.
[2]

$ aeroframe matrix x 30 --format xml
2> aeroframe: --format: xml not in {auto,table,csv,tsv,json,ndjson,latex}
2> Run 'aeroframe --help' or 'aeroframe COMMAND --help' for more.
[2]

$ aeroframe matrix b/0 --psi
2> aeroframe: --psi needs a value
2> Run 'aeroframe --help' or 'aeroframe COMMAND --help' for more.
[2]

$ aeroframe nosuch
2> aeroframe: unknown command "nosuch" (one of matrix, angles, rates, resolve, fin, draw, completion; aeroframe help COMMAND)
[2]

$ aeroframe matrix x --input no-such-file.csv
2> aeroframe: cannot open no-such-file.csv: No such file or directory
[1]

$ aeroframe matrix x --input /tmp
2> aeroframe: cannot read /tmp: it is a directory
[1]

$ aeroframe matrix x 30 --precision 0
2> aeroframe: --precision: 0 must be from 1 to 17
2> Run 'aeroframe --help' or 'aeroframe COMMAND --help' for more.
[2]

$ aeroframe matrix x 30 --fields m99
2> aeroframe: --fields: unknown field "m99" (available: angle,m11,m12,m13,m21,m22,m23,m31,m32,m33)
[2]

$ aeroframe matrix b/0 --psi 1 --psi 2 --theta 0 --phi 0
2> aeroframe: --psi is given 2 times: give it once
2> Run 'aeroframe --help' or 'aeroframe COMMAND --help' for more.
[2]

$ aeroframe matrix zyx 1 2
2> aeroframe: missing input a3 (and standard input has no rows)
[2]

$ aeroframe angles --to path --psi 30 --theta 10 --phi 20 --alpha 5 --beta 2 --approx --compare
2> aeroframe: --approx and --compare exclude each other
[2]

$ aeroframe
2> aeroframe: a command is needed: one of matrix, angles, rates, resolve, fin, draw, completion (aeroframe --help, or aeroframe help COMMAND)
[2]

# A bad frame name is a usage error whatever the input mode (it once exited 1 with batch input).
$ printf 'x,y,z\n1,2,3\n' | aeroframe resolve --from b --to q
2> aeroframe: unknown frame "q" (0|earth|ned, b|body, a|aero|wind, i|stability)
[2]

$ aeroframe resolve --from b --to q --x 1 --y 2 --z 3
2> aeroframe: unknown frame "q" (0|earth|ned, b|body, a|aero|wind, i|stability)
[2]
