# SPDX-License-Identifier: MIT
# Copyright (c) 2026 the aeroframe authors
# Real data: extra columns, --map, --map-file, --keep, units per side,
# --normalize, wind defaults, the error field.  nesc.csv has the published
# 38-column header of a NESC check case (feVelocity_ft_s_Z twice) and rows
# made up here: psi theta phi 30 5 10, velocity (800, 100, -20) ft/s.
# Path angles of (30, 10, 20; 5, 2): see angles.t (checked there with python).
# --- columns the command does not use are ignored, in every input format
$ printf 'time,psi,theta,phi,alpha,beta,alt\n0.5,30,10,20,5,2,1000\n' | aeroframe angles --to path --fields chi,gamma,mu
chi,gamma,mu
30.172673956945427,4.61850122621366,19.93466192874472

$ printf 'time\tpsi\ttheta\tphi\talpha\tbeta\n0.5\t30\t10\t20\t5\t2\n' | aeroframe angles --to path --fields chi
chi
30.172673956945427

$ printf '{"time":0.5,"psi":30,"theta":10,"phi":20,"alpha":5,"beta":2,"note":"x"}\n' | aeroframe angles --to path --fields chi
{"chi":30.172673956945427}

$ printf '[{"time":0.5,"psi":30,"theta":10,"phi":20,"alpha":5,"beta":2,"tags":[1,2]}]' | aeroframe angles --to path --fields chi
[
{"chi":30.172673956945427}
]

# rates --to euler on a file that also holds psi
$ printf 'psi,phi,theta,p,q,r\n99,30,10,0.479055467,3.209262437,1.558605596\n' | aeroframe rates --to euler --precision 8 --fields phidot,thetadot,psidot
phidot,thetadot,psidot
1,2,3

# --- a missing column: a usage error naming a likely column and the --map that takes it
$ printf 'time,Yaw,Pitch,Roll,AoA,AoS\n0.1,30,10,20,5,2\n' | aeroframe angles --to path
2> aeroframe: no column psi, theta, phi, alpha, beta; the input has Yaw for psi, Pitch for theta, Roll for phi, AoA for alpha, AoS for beta: --map psi=Yaw --map theta=Pitch --map phi=Roll --map alpha=AoA --map beta=AoS
[2]

$ printf 'phi_deg,theta_deg,psi_deg\n20,10,30\n' | aeroframe matrix b/0
2> aeroframe: no column psi, theta, phi; the input has psi_deg for psi, theta_deg for theta, phi_deg for phi: --map psi=psi_deg --map theta=theta_deg --map phi=phi_deg
[2]

$ aeroframe rates --to euler --input nesc.csv
2> aeroframe: no column phi, theta, p, q, r; the input has eulerAngle_deg_Roll for phi, eulerAngle_deg_Pitch for theta, bodyAngularRateWrtEi_deg_s_Roll for p, bodyAngularRateWrtEi_deg_s_Pitch for q, bodyAngularRateWrtEi_deg_s_Yaw for r: --map phi=eulerAngle_deg_Roll --map theta=eulerAngle_deg_Pitch --map p=bodyAngularRateWrtEi_deg_s_Roll --map q=bodyAngularRateWrtEi_deg_s_Pitch --map r=bodyAngularRateWrtEi_deg_s_Yaw
[2]

# a rate is never offered for an angle: only psi_deg is
$ printf 'psi_deg,yaw_rate,yawRate\n30,1,1\n' | aeroframe matrix b/0
2> aeroframe: no column psi, theta, phi; the input has psi_deg for psi: --map psi=psi_deg
[2]

# a misspelt column is named
$ printf 'alpha,bta\n5,2\n' | aeroframe matrix b/a
2> aeroframe: no column beta; the input has bta: --map beta=bta
[2]

# a name that needs quoting in a shell is quoted
$ printf 'Phi (deg),Theta (deg),Psi (deg)\n20,10,30\n' | aeroframe matrix b/0
2> aeroframe: no column psi, theta, phi; the input has Psi (deg) for psi, Theta (deg) for theta, Phi (deg) for phi: --map 'psi=Psi (deg)' --map 'theta=Theta (deg)' --map 'phi=Phi (deg)'
[2]

# --- --map NAME=COLUMN: as written, a JSON key, #N, a list, repeated
$ printf 'Phi (deg),Theta (deg),Psi (deg)\n20,10,30\n' | aeroframe matrix b/0 --map 'psi=Psi (deg)' --map 'theta=Theta (deg)' --map 'phi=Phi (deg)' --as euler:zyx --fields angle1,angle2,angle3 --precision 12
angle1,angle2,angle3
30,10,20

$ printf '"yaw, deg",Pitch,Roll\n30,10,20\n' | aeroframe matrix b/0 --map 'psi=yaw, deg' --map theta=Pitch,phi=Roll --as quat --fields q0 --precision 6
q0
0.951549

$ printf 'time,a,b,c\n0,30,10,20\n' | aeroframe matrix b/0 --map psi=#2,theta=#3,phi=#4 --as quat --fields q3 --precision 6
q3
0.239298

$ printf '{"t":0,"Yaw":30,"Pitch":10,"Roll":20}\n' | aeroframe matrix b/0 --map psi=Yaw,theta=Pitch,phi=Roll --as quat --fields q0 --precision 6
{"q0":0.951549}

# a map entry for an input the command does not use is fine
$ printf 'Yaw,Pitch,Roll\n30,10,20\n' | aeroframe matrix b/0 --map psi=Yaw,theta=Pitch,phi=Roll,alpha=AoA --as quat --fields q0 --precision 6
2> aeroframe: --map alpha=AoA: the input has no column "AoA"
[2]

$ printf 'Yaw,Pitch,Roll\n30,10,20\n' | aeroframe matrix b/0 --map psi=Yaw,theta=Pitch,phi=yaw
2> aeroframe: --map phi=yaw: the input has no column "yaw" (it has "Yaw")
[2]

$ printf 'Yaw,Pitch,Roll\n30,10,20\n' | aeroframe matrix b/0 --map psi=#9
2> aeroframe: --map psi=#9: the input has 3 columns
[2]

$ printf 'Yaw\n30\n' | aeroframe matrix b/0 --map psi
2> aeroframe: --map takes NAME=COLUMN (psi=Yaw, or psi=#18 for the 18th column), not "psi"
[2]

# a repeated name: the first is used, and said so
$ printf 'psi,theta,phi,psi\n30,10,20,99\n' | aeroframe matrix b/0 --as quat --fields q0 --precision 6
q0
0.951549
2> aeroframe: warning: column "psi" appears twice (columns 1 and 4); the first is used (--map psi=#4 takes the other)

$ printf 'psi,theta,phi,psi\n30,10,20,99\n' | aeroframe matrix b/0 --map psi=#4 --as euler:zyx --fields angle1 --precision 6
angle1
99

# --- --map-file: a file of its own, and the shipped nesc map
$ printf '# my simulator\ninput-units = rad\npsi = Yaw\ntheta=Pitch\n\nphi = Roll\n' > /tmp/aeroframe-my.map; printf 'Yaw,Pitch,Roll\n0.5235987755982988,0,0\n' | aeroframe matrix b/0 --map-file /tmp/aeroframe-my.map --as quat --fields q0,q3 --precision 12; rm /tmp/aeroframe-my.map
q0,q3
0.965925826289,0.258819045103

$ printf 'psi == Yaw\n' > /tmp/aeroframe-bad.map; printf 'Yaw\n1\n' | aeroframe matrix b/0 --map-file /tmp/aeroframe-bad.map; s=$?; rm /tmp/aeroframe-bad.map; exit $s
2> aeroframe: /tmp/aeroframe-bad.map: line 1: expected NAME = COLUMN, not "psi == Yaw"
[2]

$ aeroframe matrix b/0 --map-file nosuchmap --input nesc.csv
2> aeroframe: --map-file nosuchmap: no such map (a shipped one: nesc, nesc-si; or a path to a file)
[2]

# V alpha beta checked with python: (u, v, w) = T_b0 (800, 100, -20), atan2, asin (math module)
$ aeroframe angles --to all --map-file nesc --input nesc.csv --keep time --fields time,V,alpha,beta --precision 10
time,V,alpha,beta
0,806.4738061,7.568757402,-21.90374838
0.1,806.4738061,8.947544535,-23.04009799
0.2,806.4738061,10.4297623,-24.10632333
2> aeroframe: warning: column "feVelocity_ft_s_Z" appears twice (columns 13 and 38); the first is used (--map vd=#38 takes the other)

# the aerodynamic force in earth axes, T_0b (-150, 20, -9000) lbf at psi theta phi 30 5 10 (python)
$ aeroframe resolve --from b --to 0 --map-file nesc --input nesc.csv --keep time --fields time,x_0,y_0,z_0 --precision 6 2>/dev/null | head -2
time,x_0,y_0,z_0
0,-1589.4,909.705,-8813.01

# --- --keep: input columns copied as they were, first; a failed row keeps them
$ printf 'time,note,psi,theta,phi\n239.89999389648438,"a, ""b""",30,10,20\n7.155591674745665E-9,x,30,95,20\n' > /tmp/aeroframe-k.csv; for m in record skip abort; do aeroframe matrix b/0 --input /tmp/aeroframe-k.csv --keep time,note --as quat --precision 4 --on-error $m; echo "status $?"; done; rm /tmp/aeroframe-k.csv
time,note,psi,theta,phi,q0,q1,q2,q3
239.89999389648438,"a, ""b""",30,10,20,0.9515,0.1449,0.1277,0.2393
7.155591674745665E-9,x,30,95,20,,,,
status 1
time,note,psi,theta,phi,q0,q1,q2,q3
239.89999389648438,"a, ""b""",30,10,20,0.9515,0.1449,0.1277,0.2393
status 1
time,note,psi,theta,phi,q0,q1,q2,q3
239.89999389648438,"a, ""b""",30,10,20,0.9515,0.1449,0.1277,0.2393
status 1
2> aeroframe: line 3: theta: 95 is out of range: |theta| must be at most 90 degrees
2> aeroframe: line 3: theta: 95 is out of range: |theta| must be at most 90 degrees
2> aeroframe: line 3: theta: 95 is out of range: |theta| must be at most 90 degrees

# into JSON: a number keeps its digits, a text becomes a string; the error record keeps them
$ printf 'time,note,psi,theta,phi\n239.89999389648438,"a, ""b""",30,10,20\n7.155591674745665E-9,x,30,95,20\n' | aeroframe matrix b/0 --keep time,note --as quat --precision 4 -f ndjson
{"time":239.89999389648438,"note":"a, \"b\"","psi":30,"theta":10,"phi":20,"q0":0.9515,"q1":0.1449,"q2":0.1277,"q3":0.2393}
{"time":7.155591674745665E-9,"note":"x","line":3,"error":"theta: 95 is out of range: |theta| must be at most 90 degrees"}
2> aeroframe: line 3: theta: 95 is out of range: |theta| must be at most 90 degrees
[1]

# from JSON: a value keeps its JSON type and text (a string stays a string)
$ printf '{"t":"2026-12-14T10:00:00Z","psi":30,"theta":10,"phi":20,"cfg":{"run":3}}\n{"t":"2026-12-14T10:00:01Z","psi":30,"theta":"x","phi":20,"cfg":null}\n' | aeroframe matrix b/0 --keep t,cfg --as quat --fields t,cfg,q0 --precision 4
{"t":"2026-12-14T10:00:00Z","cfg":{"run":3},"q0":0.9515}
{"t":"2026-12-14T10:00:01Z","cfg":null,"line":2,"error":"theta: expected a number, got a string"}
2> aeroframe: line 2: theta: expected a number, got a string
[1]

$ printf '[{"t":"a,b","psi":30,"theta":10,"phi":20}]' | aeroframe matrix b/0 --keep t --as quat --fields t,q0 --precision 4 -f csv
t,q0
"a,b",0.9515

$ printf 'time\tpsi\ttheta\tphi\n1.5e3\t30\t10\t20\n' | aeroframe matrix b/0 --keep time --as quat --fields time,q0 --precision 4
time	q0
1.5e3	0.9515

# --keep all: the row as it was, then the results (the inputs are not repeated)
$ printf 'time,psi,theta,phi,alpha,beta,alt\n0.5,30,10,20,5,2,1000\n0.6,30,10,20,5,abc,1001\n' | aeroframe angles --to path --keep all --precision 6
time,psi,theta,phi,alpha,beta,alt,chi,gamma,mu
0.5,30,10,20,5,2,1000,30.1727,4.6185,19.9347
0.6,30,10,20,5,abc,1001,,,
2> aeroframe: line 3: beta: not a number: "abc"
[1]

$ printf 'psi,theta,phi,chi,gamma,alpha\n30,10,20,30,5,0\n' | aeroframe angles --to incidence --keep all
2> aeroframe: --keep all: the result alpha is also an input column ("alpha"): choose the fields with --fields
[2]

$ printf 'time,psi,theta,phi\n0,30,10,20\n' | aeroframe matrix b/0 --keep nope
2> aeroframe: --keep: the input has no column "nope" (it has time,psi,theta,phi)
[2]

$ aeroframe matrix x 30 --keep time
2> aeroframe: --keep copies input columns: it is for batch input (--input FILE, or rows on stdin)
[2]

# kept names take part in --fields; so does error (empty for a good row)
$ printf 'time,psi,theta,phi,alpha,beta\n1.5,30,10,20,5,2\n1.6,30,95,20,5,2\n' > /tmp/aeroframe-e.csv; for f in csv tsv table ndjson; do aeroframe angles --to path --input /tmp/aeroframe-e.csv --keep time --fields chi,time,error --precision 6 -f $f 2>/dev/null; done; rm /tmp/aeroframe-e.csv
chi,time,error
30.1727,1.5,
,1.6,theta: 95 is out of range: |theta| must be at most 90 degrees
chi	time	error
30.1727	1.5	
	1.6	theta: 95 is out of range: |theta| must be at most 90 degrees
    chi  time                                                          error
30.1727   1.5                                                              -
      -   1.6  theta: 95 is out of range: |theta| must be at most 90 degrees
{"chi":30.1727,"time":1.5,"error":null}
{"time":1.6,"line":3,"error":"theta: 95 is out of range: |theta| must be at most 90 degrees"}

$ printf 'psi,theta,phi,alpha,beta\n30,10,20,5,2\n' | aeroframe angles --to path --fields chi,chi
2> aeroframe: --fields: chi is asked twice
[2]

# --- a record with one field of nothing is "", never an empty line (CSV readers skip those)
$ printf 'psi,theta,phi,alpha,beta\n30,10,20,5,2\n30,95,20,5,2\n30,10,20,5,2\n' | aeroframe angles --to path --fields chi -f csv --precision 6
chi
30.1727
""
30.1727
2> aeroframe: line 3: theta: 95 is out of range: |theta| must be at most 90 degrees
[1]

$ printf 'psi,theta,phi,alpha,beta\n30,95,20,5,2\n' | aeroframe angles --to path --fields chi -f tsv
chi
""
2> aeroframe: line 2: theta: 95 is out of range: |theta| must be at most 90 degrees
[1]

# --- units per side: radians in, degrees out (pi/6 = 0.5235987755982988)
$ aeroframe matrix zyx 0.5235987755982988 0 0 --input-units rad --as euler:zyx --fields angle1 --precision 15
angle1  30

# 90 degrees out in radians: math.pi / 2 = 1.5707963267948966
$ aeroframe matrix zyx 90 0 0 --output-units rad --as euler:zyx --fields a1,angle1
a1      90
angle1  1.5707963267948966

$ printf 'phi,theta,p,q,r\n0,0,0.1,0.2,0.3\n' | aeroframe rates --to euler --input-units rad --output-units deg --fields phidot,thetadot,psidot --precision 10
phidot,thetadot,psidot
5.729577951,11.4591559,17.18873385

# --- --normalize: any non-zero quaternion, as MATLAB and scipy take it.
# (10, 0, 0, 0) is the identity: T_a0 = T_ab = (Ty(5) Tz(-2))^T, its zyx angles by python's math
$ aeroframe matrix --quat 2,0,0,2 --normalize --as axis-angle --fields ax,ay,az,angle
ax     0
ay     0
az     1
angle  90

$ aeroframe matrix --quat 2,0,0,2 --as axis-angle
q0     2
q1     0
q2     0
q3     2
ax     -
ay     -
az     -
angle  -
2> aeroframe: quaternion is not a unit quaternion: |q| = 2.828427125, off by 1.83, more than the tolerance 1e-09 (--tol)
[1]

$ printf 'q0,q1,q2,q3,alpha,beta\n10,0,0,0,5,2\n0,0,0,0,5,2\n' | aeroframe angles --to path --normalize --fields chi,gamma,mu --precision 6
chi,gamma,mu
2.00763,-4.99695,-0.174941
,,
2> aeroframe: line 3: quaternion (0, 0, 0, 0) has no direction
[1]

# --- wind: the components not given are zero
$ aeroframe angles --to path --vn 100 --ve 0 --vd 0 --we 10 -f csv
vn,ve,vd,we,V,chi,gamma
100,0,0,10,100.4987562112089,-5.710593137499642,0

# --- every input format, every --on-error mode: extra columns ignored, --keep time, a bad row in the middle
$ printf 'time,psi,theta,phi,alt\n1.5,30,10,20,100\n1.6,30,95,20,101\n1.7,0,0,90,102\n' > /tmp/af.csv; tr , '\t' < /tmp/af.csv > /tmp/af.tsv; printf '{"time":1.5,"psi":30,"theta":10,"phi":20,"alt":100}\n{"time":1.6,"psi":30,"theta":95,"phi":20,"alt":101}\n{"time":1.7,"psi":0,"theta":0,"phi":90,"alt":102}\n' > /tmp/af.ndjson; (printf '['; paste -sd, /tmp/af.ndjson; printf ']') > /tmp/af.json; for f in csv tsv ndjson json; do for m in record skip abort; do echo "== $f $m"; aeroframe matrix b/0 --input /tmp/af.$f --keep time --as quat --fields time,q0,q1 --precision 6 --on-error $m 2>/tmp/af.err; echo "status $?"; cat /tmp/af.err; done; done; rm /tmp/af.*
== csv record
time,q0,q1
1.5,0.951549,0.144878
1.6,,
1.7,0.707107,0.707107
status 1
aeroframe: line 3: theta: 95 is out of range: |theta| must be at most 90 degrees
== csv skip
time,q0,q1
1.5,0.951549,0.144878
1.7,0.707107,0.707107
status 1
aeroframe: line 3: theta: 95 is out of range: |theta| must be at most 90 degrees
== csv abort
time,q0,q1
1.5,0.951549,0.144878
status 1
aeroframe: line 3: theta: 95 is out of range: |theta| must be at most 90 degrees
== tsv record
time	q0	q1
1.5	0.951549	0.144878
1.6		
1.7	0.707107	0.707107
status 1
aeroframe: line 3: theta: 95 is out of range: |theta| must be at most 90 degrees
== tsv skip
time	q0	q1
1.5	0.951549	0.144878
1.7	0.707107	0.707107
status 1
aeroframe: line 3: theta: 95 is out of range: |theta| must be at most 90 degrees
== tsv abort
time	q0	q1
1.5	0.951549	0.144878
status 1
aeroframe: line 3: theta: 95 is out of range: |theta| must be at most 90 degrees
== ndjson record
{"time":1.5,"q0":0.951549,"q1":0.144878}
{"time":1.6,"line":2,"error":"theta: 95 is out of range: |theta| must be at most 90 degrees"}
{"time":1.7,"q0":0.707107,"q1":0.707107}
status 1
aeroframe: line 2: theta: 95 is out of range: |theta| must be at most 90 degrees
== ndjson skip
{"time":1.5,"q0":0.951549,"q1":0.144878}
{"time":1.7,"q0":0.707107,"q1":0.707107}
status 1
aeroframe: line 2: theta: 95 is out of range: |theta| must be at most 90 degrees
== ndjson abort
{"time":1.5,"q0":0.951549,"q1":0.144878}
status 1
aeroframe: line 2: theta: 95 is out of range: |theta| must be at most 90 degrees
== json record
[
{"time":1.5,"q0":0.951549,"q1":0.144878},
{"time":1.6,"line":1,"error":"theta: 95 is out of range: |theta| must be at most 90 degrees"},
{"time":1.7,"q0":0.707107,"q1":0.707107}
]
status 1
aeroframe: line 1: theta: 95 is out of range: |theta| must be at most 90 degrees
== json skip
[
{"time":1.5,"q0":0.951549,"q1":0.144878},
{"time":1.7,"q0":0.707107,"q1":0.707107}
]
status 1
aeroframe: line 1: theta: 95 is out of range: |theta| must be at most 90 degrees
== json abort
[
{"time":1.5,"q0":0.951549,"q1":0.144878}
]
status 1
aeroframe: line 1: theta: 95 is out of range: |theta| must be at most 90 degrees

# the hint and --map for JSON keys; units per side on NDJSON and a JSON array
$ printf '{"t":0,"Yaw":30,"Pitch":10,"Roll":20}\n' | aeroframe matrix b/0
2> aeroframe: no column psi, theta, phi; the input has Yaw for psi, Pitch for theta, Roll for phi: --map psi=Yaw --map theta=Pitch --map phi=Roll
[2]

$ printf '{"phi":0,"theta":0,"p":0.1,"q":0.2,"r":0.3}\n' | aeroframe rates --to euler --input-units rad --fields psidot --precision 10
{"psidot":17.18873385}

$ printf '[{"phi":0,"theta":0,"p":5.729577951308232,"q":0,"r":0}]' | aeroframe rates --to euler --output-units rad --fields phidot --precision 12
[
{"phidot":0.1}
]
