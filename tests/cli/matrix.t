# SPDX-License-Identifier: MIT
# Copyright (c) 2026 the aeroframe authors
# aeroframe matrix: every form, every format, batch, errors.
# Expected values were checked independently: cos 30 = sqrt(3)/2, the MATLAB
# Aerospace Toolbox examples in tests/test_rotation.cpp, and python3's math
# module for the composed matrices (see the comments at each case).
# Tx(30): rows (1 0 0), (0 c s), (0 -s c), c = 0.8660254037844386 (sqrt 3/2), s = 0.5 exactly.
$ aeroframe matrix x 30
angle  30
m11    1
m12    0
m13    0
m21    0
m22    0.8660254037844386
m23    0.5
m31    0
m32    -0.5
m33    0.8660254037844386

# A negative positional angle is an angle, not an option.
$ aeroframe matrix x -30 -f csv
angle,m11,m12,m13,m21,m22,m23,m31,m32,m33
-30,1,0,0,0,0.8660254037844386,-0.5,0,0.5,0.8660254037844386

# Exact degree trigonometry: no 6e-17, no -0.
$ aeroframe matrix y 90 -f csv
angle,m11,m12,m13,m21,m22,m23,m31,m32,m33
90,0,0,-1,0,1,0,1,0,0

$ aeroframe matrix z 180 -f tsv
angle	m11	m12	m13	m21	m22	m23	m31	m32	m33
180	-1	0	0	0	-1	0	0	0	1

# zyx 30 10 20 is Tx(20) Ty(10) Tz(30) = T_b0(psi 30, theta 10, phi 20).
$ aeroframe matrix zyx 30 10 20 -f json
[
{"a1":30,"a2":10,"a3":20,"matrix":[[0.8528685319524432,0.492403876506104,-0.17364817766693036],[-0.4184120444167326,0.843493268656316,0.33682408883346515],[0.3123245560187264,-0.21461017714275643,0.9254165783983234]]}
]

$ aeroframe matrix b/0 --psi 30 --theta 10 --phi 20 -f ndjson
{"psi":30,"theta":10,"phi":20,"matrix":[[0.8528685319524432,0.492403876506104,-0.17364817766693036],[-0.4184120444167326,0.843493268656316,0.33682408883346515],[0.3123245560187264,-0.21461017714275643,0.9254165783983234]]}

# The reverse direction is the transpose.
$ aeroframe matrix 0/b --psi 30 --theta 10 --phi 20 -f ndjson
{"psi":30,"theta":10,"phi":20,"matrix":[[0.8528685319524432,-0.4184120444167326,0.3123245560187264],[0.492403876506104,0.843493268656316,-0.21461017714275643],[-0.17364817766693036,0.33682408883346515,0.9254165783983234]]}

# Quaternion, scalar first (MATLAB angle2quat(30,10,20 deg) = 0.9515 0.1449 0.1277 0.2393).
$ aeroframe matrix b/0 --psi 30 --theta 10 --phi 20 --as quat -f csv
psi,theta,phi,q0,q1,q2,q3
30,10,20,0.9515485246437886,0.14487812541736916,0.12767944069578066,0.23929833774473033

# T_a0 composed through the body frame; the path angles of the issue: 30.172674 4.618501 19.934662.
$ aeroframe matrix a/0 --psi 30 --theta 10 --phi 20 --alpha 5 --beta 2 --as euler:zyx --fields angle1,angle2,angle3 --precision 8 -f csv
angle1,angle2,angle3
30.172674,4.6185012,19.934662

# T_ba = Ty(alpha) Tz(-beta): m13 = -sin 5, m21 = sin 2, m23 = 0.
$ aeroframe matrix b/a --alpha 5 --beta 2 -f csv
alpha,beta,m11,m12,m13,m21,m22,m23,m31,m32,m33
5,2,0.9955878431979479,-0.03476669358110182,-0.08715574274765818,0.03489949670250097,0.9993908270190958,0,0.08710264982404566,-0.0030416915566259194,0.9961946980917455

$ aeroframe matrix i/a --beta 2 -f csv --fields m11,m12,m21
m11,m12,m21
0.9993908270190958,-0.03489949670250097,0.03489949670250097

$ aeroframe matrix wind/body --alpha 0 --beta 90 -f csv
alpha,beta,m11,m12,m13,m21,m22,m23,m31,m32,m33
0,90,0,1,0,-1,0,0,0,0,1

# Several representations at once.
$ aeroframe matrix zyx 90 0 0 --as quat,euler:zxz -f csv
a1,a2,a3,q0,q1,q2,q3,angle1,angle2,angle3,gimbal_lock
90,0,0,0.7071067811865476,0,0,0.7071067811865476,90,0,0,1
2> aeroframe: warning: gimbal lock in zxz: only the sum or difference of angle1 and angle3 is defined; angle3 set to 0 (--gimbal zero-last)

# A DCM in: Tx(90) = (1 0 0; 0 0 1; 0 -1 0) is zyx (0, 0, 90).
$ aeroframe matrix --dcm "1 0 0 0 0 1 0 -1 0" --as euler:zyx -f csv
m11,m12,m13,m21,m22,m23,m31,m32,m33,angle1,angle2,angle3,gimbal_lock
1,0,0,0,0,1,0,-1,0,0,0,90,0

$ aeroframe matrix --dcm "0,1,0,1,0,0,0,0,1" --as quat
m11  0
m12  1
m13  0
m21  1
m22  0
m23  0
m31  0
m32  0
m33  1
q0   -
q1   -
q2   -
q3   -
2> aeroframe: matrix is not a rotation: determinant is -1 (a reflection), not +1
[1]

$ aeroframe matrix --dcm "1 0 0 0 1 0 0 0 1.001" --as quat -f csv
m11,m12,m13,m21,m22,m23,m31,m32,m33,q0,q1,q2,q3
1,0,0,0,1,0,0,0,1.001,,,,
2> aeroframe: matrix is not a rotation: max |T^T T - I| = 0.002 exceeds the tolerance 1e-09 (--tol)
[1]

$ aeroframe matrix --dcm "1 0 0 0 1 0 0 0 1.001" --as quat -f csv --tol 1e-2
m11,m12,m13,m21,m22,m23,m31,m32,m33,q0,q1,q2,q3
1,0,0,0,1,0,0,0,1.001,1,0,0,0

$ aeroframe matrix --dcm "1 0 0 0 1 0 0 0" --as quat
2> aeroframe: --dcm takes 9 numbers (m11 m12 m13 m21 m22 m23 m31 m32 m33), got 8
[2]

# Gimbal lock: flagged, warned, the free angle set by --gimbal.
$ aeroframe matrix zyx 50 90 20 --as euler:zyx -f csv
a1,a2,a3,angle1,angle2,angle3,gimbal_lock
50,90,20,30,90,0,1
2> aeroframe: warning: gimbal lock in zyx: only the sum or difference of angle1 and angle3 is defined; angle3 set to 0 (--gimbal zero-last)

$ aeroframe matrix zyx 50 90 20 --as euler:zyx -f csv --gimbal zero-first
a1,a2,a3,angle1,angle2,angle3,gimbal_lock
50,90,20,0,90,-30,1
2> aeroframe: warning: gimbal lock in zyx: only the sum or difference of angle1 and angle3 is defined; angle1 set to 0 (--gimbal zero-first)

# Lock is detected with a tolerance, not an exact compare.
$ aeroframe matrix zyx 50 89.9999999999 20 --as euler:zyx -f csv --precision 10
a1,a2,a3,angle1,angle2,angle3,gimbal_lock
50,90,20,30,90,0,1
2> aeroframe: warning: gimbal lock in zyx: only the sum or difference of angle1 and angle3 is defined; angle3 set to 0 (--gimbal zero-last)

# Sweeps: inclusive, no drift, product of several.
$ aeroframe matrix zyx 0:90:45 0 0 -f csv --fields a1,m11,m12
a1,m11,m12
0,1,0
45,0.7071067811865476,0.7071067811865476
90,0,1

$ aeroframe matrix b/0 --psi 0:10:10 --theta 0 --phi 0:90:90 -f csv --fields psi,phi,m11,m23
psi,phi,m11,m23
0,0,1,0
0,90,1,1
10,0,0.984807753012208,0
10,90,0.984807753012208,1

# Radians in and out.  pi as a double is not pi: sin of it is
# 1.2246467991473532e-16 (pi - its double), the double nearest the exact
# value, as numpy's sin(pi) prints it.  Converted to degrees first, it
# would have been 180 and sin 0.
$ aeroframe matrix x 3.141592653589793 --units rad -f csv
angle,m11,m12,m13,m21,m22,m23,m31,m32,m33
3.141592653589793,1,0,0,0,-1,1.2246467991473532e-16,0,-1.2246467991473532e-16,-1

$ aeroframe matrix zyx 0.7854 0.1 0 --units rad --as quat -f csv --precision 4
a1,a2,a3,q0,q1,q2,q3
0.7854,0.1,0,0.9227,-0.01913,0.04617,0.3822

# Batch CSV: bad rows keep their place (record), vanish (skip) or stop the run (abort).
$ aeroframe matrix b/0 --as euler:zyx --input attitude.csv
psi,theta,phi,angle1,angle2,angle3,gimbal_lock
30,10,20,30,10,20,0
0,90,0,0,90,0,1
,1,2,,,,
-45,0,180,-45,0,180,0
10,95,0,,,,
2> aeroframe: line 3: warning: gimbal lock in zyx: only the sum or difference of angle1 and angle3 is defined; angle3 set to 0 (--gimbal zero-last)
2> aeroframe: line 4: psi: not a number: "abc"
2> aeroframe: line 6: theta: 95 is out of range: |theta| must be at most 90 degrees
[1]

$ aeroframe matrix b/0 --as euler:zyx --input attitude.csv --on-error skip
psi,theta,phi,angle1,angle2,angle3,gimbal_lock
30,10,20,30,10,20,0
0,90,0,0,90,0,1
-45,0,180,-45,0,180,0
2> aeroframe: line 3: warning: gimbal lock in zyx: only the sum or difference of angle1 and angle3 is defined; angle3 set to 0 (--gimbal zero-last)
2> aeroframe: line 4: psi: not a number: "abc"
2> aeroframe: line 6: theta: 95 is out of range: |theta| must be at most 90 degrees
[1]

$ aeroframe matrix b/0 --as euler:zyx --input attitude.csv --on-error abort
psi,theta,phi,angle1,angle2,angle3,gimbal_lock
30,10,20,30,10,20,0
0,90,0,0,90,0,1
2> aeroframe: line 3: warning: gimbal lock in zyx: only the sum or difference of angle1 and angle3 is defined; angle3 set to 0 (--gimbal zero-last)
2> aeroframe: line 4: psi: not a number: "abc"
[1]

$ cat attitude.csv | aeroframe matrix b/0 --as quat -f json --precision 6
[
{"psi":30,"theta":10,"phi":20,"q0":0.951549,"q1":0.144878,"q2":0.127679,"q3":0.239298},
{"psi":0,"theta":90,"phi":0,"q0":0.707107,"q1":0,"q2":0.707107,"q3":0},
{"line":4,"error":"psi: not a number: \"abc\""},
{"psi":-45,"theta":0,"phi":180,"q0":0,"q1":0.92388,"q2":-0.382683,"q3":0},
{"line":6,"error":"theta: 95 is out of range: |theta| must be at most 90 degrees"}
]
2> aeroframe: line 4: psi: not a number: "abc"
2> aeroframe: line 6: theta: 95 is out of range: |theta| must be at most 90 degrees
[1]

$ aeroframe matrix b/0 --as quat --input attitude.ndjson --precision 6
{"psi":30,"theta":10,"phi":20,"q0":0.951549,"q1":0.144878,"q2":0.127679,"q3":0.239298}
{"line":2,"error":"theta: expected a number, got a string"}
{"psi":90,"theta":0,"phi":0,"q0":0.707107,"q1":0,"q2":0,"q3":0.707107}
2> aeroframe: line 2: theta: expected a number, got a string
[1]

# Usage errors: exit 2.
$ aeroframe matrix q 30
2> aeroframe: unknown Euler sequence "q" (one of xyz xzy yxz yzx zxy zyx xyx xzx yxy yzy zxz zyz)
[2]

$ aeroframe matrix x 30 40
2> aeroframe: matrix x takes 1 angle, got 2
[2]

$ aeroframe matrix x 30 --bogus
2> aeroframe: unknown option or extra argument: --bogus (the command's --help lists its options)
2> Run 'aeroframe --help' or 'aeroframe COMMAND --help' for more.
[2]

$ aeroframe matrix x 30 --format xml
2> aeroframe: --format: xml not in {auto,table,csv,tsv,json,ndjson,latex}
2> Run 'aeroframe --help' or 'aeroframe COMMAND --help' for more.
[2]

$ aeroframe matrix x 30 --fields m11,zz
2> aeroframe: --fields: unknown field "zz" (available: angle,m11,m12,m13,m21,m22,m23,m31,m32,m33)
[2]

$ aeroframe matrix b/0 --psi 30 --theta 10
2> aeroframe: matrix b/0 needs --psi --theta --phi (missing phi); or --chi --gamma --mu --beta --alpha (missing chi, gamma, mu, beta, alpha) (and standard input has no rows)
[2]

$ aeroframe matrix b/0 --as quat --input attitude.ndjson --precision 6 --on-error skip
{"psi":30,"theta":10,"phi":20,"q0":0.951549,"q1":0.144878,"q2":0.127679,"q3":0.239298}
{"psi":90,"theta":0,"phi":0,"q0":0.707107,"q1":0,"q2":0,"q3":0.707107}
2> aeroframe: line 2: theta: expected a number, got a string
[1]

$ aeroframe matrix b/0 --as quat --input attitude.ndjson --precision 6 --on-error abort -f csv
psi,theta,phi,q0,q1,q2,q3
30,10,20,0.951549,0.144878,0.127679,0.239298
2> aeroframe: line 2: theta: expected a number, got a string
[1]
