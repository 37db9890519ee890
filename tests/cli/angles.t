# SPDX-License-Identifier: MIT
# Copyright (c) 2026 the aeroframe authors
# aeroframe angles: every --to, exact and small-angle, batch, errors.
# Reference values (issue 3): attitude (30, 10, 20) with incidence (5, 2) gives
# (chi, gamma, mu) = (30.172674, 4.618501, 19.934662); small-angle gamma 4.6175.
# MATLAB alphabeta: (84.3905, 33.7562, 10.1269) -> alpha 0.1194, beta 0.3780 rad.
$ aeroframe angles --to path --psi 30 --theta 10 --phi 20 --alpha 5 --beta 2 --precision 8
psi    30
theta  10
phi    20
alpha  5
beta   2
chi    30.172674
gamma  4.6185012
mu     19.934662

$ aeroframe angles --to path --psi 30 --theta 10 --phi 20 --alpha 5 --beta 2 --approx --precision 6 -f csv
psi,theta,phi,alpha,beta,chi,gamma,mu
30,10,20,5,2,30.1693,4.6175,20.1971

$ aeroframe angles --to path --psi 30 --theta 10 --phi 20 --alpha 5 --beta 2 --compare --precision 4 -f csv
psi,theta,phi,alpha,beta,chi,gamma,mu,chi_approx,gamma_approx,mu_approx,chi_diff,gamma_diff,mu_diff
30,10,20,5,2,30.17,4.619,19.93,30.17,4.617,20.2,-0.003389,-0.001005,0.2624

# Longitudinal flight: theta = alpha + gamma, exactly, and the approximation agrees.
$ aeroframe angles --to path --psi 0 --theta 12 --phi 0 --alpha 0:10:5 --beta 0 --compare -f csv --fields alpha,gamma,gamma_approx,gamma_diff
alpha,gamma,gamma_approx,gamma_diff
0,12,12,0
5,7,7,0
10,2,2,0

$ aeroframe angles --to attitude --chi 30.172673956945424 --gamma 4.61850122621366 --mu 19.93466192874472 --alpha 5 --beta 2 --precision 10 -f csv
chi,gamma,mu,alpha,beta,psi,theta,phi
30.17267396,4.618501226,19.93466193,5,2,30,10,20

$ aeroframe angles --to incidence --psi 30 --theta 10 --phi 20 --chi 30.172673956945424 --gamma 4.61850122621366 --precision 10 -f csv
psi,theta,phi,chi,gamma,alpha,beta,mu
30,10,20,30.17267396,4.618501226,5,2,19.93466193

$ aeroframe angles --to incidence --u 84.3905 --v 33.7562 --w 10.1269 --units rad --precision 4 -f csv
u,v,w,V,alpha,beta
84.39,33.76,10.13,91.45,0.1194,0.378

$ aeroframe angles --to path --vn 100 --ve 100 --vd -10 -f csv --precision 8
vn,ve,vd,V,chi,gamma
100,100,-10,141.77447,45,4.0446912

# Wind: air velocity = ground velocity - wind.
$ aeroframe angles --to path --vn 100 --ve 20 --vd 0 --wn 0 --we 20 --wd 0 -f csv
vn,ve,vd,wn,we,wd,V,chi,gamma
100,20,0,0,20,0,100,0,0

$ aeroframe angles --to all --psi 10 --theta 5 --phi 0 --vn 100 --ve 0 --vd 0 -f csv --precision 8
psi,theta,phi,vn,ve,vd,V,alpha,beta,chi,gamma,mu
10,5,0,100,0,0,100,5,-10,0,0,0

# Headings: (-180, 180] by default, [0, 360) with --heading 360.
$ aeroframe angles --to path --psi -90 --theta 0 --phi 0 --alpha 0 --beta 0 -f csv --fields chi
chi
-90

$ aeroframe angles --to path --psi -90 --theta 0 --phi 0 --alpha 0 --beta 0 -f csv --fields chi --heading 360
chi
270

# Over-determined rows are checked, not silently preferred.
$ aeroframe angles --to path --psi 30 --theta 10 --phi 20 --alpha 5 --beta 2 --chi 30.172673956945424 --gamma 4.61850122621366 --mu 19.93466192874472 -f csv --precision 6
psi,theta,phi,alpha,beta,chi,gamma,mu
30,10,20,5,2,30.1727,4.6185,19.9347

$ aeroframe angles --to path --psi 30 --theta 10 --phi 20 --alpha 5 --beta 2 --chi 30.2 --gamma 4.61850122621366 --mu 19.93466192874472 -f csv --precision 6
psi,theta,phi,alpha,beta,chi,gamma,mu
30,10,20,5,2,30.2,4.6185,19.9347
2> aeroframe: attitude, path and incidence disagree: T_0a T_ai T_ib T_b0 differs from I by 0.000477, more than the tolerance 1e-09 (--tol)
[1]

# Domain errors: one row each, exit 1, the row kept in place.
$ aeroframe angles --to path --psi 30 --theta 95 --phi 20 --alpha 5 --beta 2 -f csv
psi,theta,phi,alpha,beta,chi,gamma,mu
30,95,20,5,2,,,
2> aeroframe: theta: 95 is out of range: |theta| must be at most 90 degrees
[1]

$ aeroframe angles --to incidence --u 0 --v 0 --w 0 -f csv
u,v,w,V,alpha,beta
0,0,0,,,
2> aeroframe: V = 0: alpha and beta are undefined without an air velocity
[1]

$ aeroframe angles --to incidence --u 0 --v 3 --w 0 -f csv
u,v,w,V,alpha,beta
0,3,0,,,
2> aeroframe: u = w = 0: the air velocity is along y_b, so alpha = atan2(w, u) is undefined
[1]

$ aeroframe angles --to path --vn 0 --ve 0 --vd 5 -f csv
vn,ve,vd,V,chi,gamma
0,0,5,,,
2> aeroframe: vertical flight (vn = ve = 0 relative to the air): chi = atan2(ve, vn) is undefined
[1]

# Usage errors: missing inputs are named; --approx where the reference has none.
$ aeroframe angles --to path --psi 30 --theta 10
2> aeroframe: angles --to path needs --psi --theta --phi --alpha --beta (missing phi, alpha, beta); or --vn --ve --vd (missing vn, ve, vd) [--wn --we --wd] (and standard input has no rows)
[2]

$ aeroframe angles --to path --vn 1 --ve 2 --vd 3 --wn 1
vn     1
ve     2
vd     3
wn     1
V      3.605551275463989
chi    90
gamma  -56.309932474020215

$ aeroframe angles --to attitude --chi 1 --gamma 2 --mu 3 --alpha 4 --beta 5 --approx
2> aeroframe: --approx and --compare: the reference has no small-angle form for --to attitude
[2]

# an option the chosen way does not use: said, and the output is that without it
$ aeroframe angles --to path --psi 30 --theta 10 --phi 20 --alpha 5 --beta 2 --u 1 -f csv --fields chi
chi
30.172673956945427
2> aeroframe: warning: u is not used here (this takes psi, theta, phi, alpha, beta); it is ignored

# ... but a sweep of it would repeat every row
$ aeroframe angles --to path --psi 30 --theta 10 --phi 20 --alpha 5 --beta 2 --u 1:3:1
2> aeroframe: u is swept but not used here (this takes psi, theta, phi, alpha, beta)
[2]

$ aeroframe angles --psi 30
2> aeroframe: --to is required
2> Run 'aeroframe --help' or 'aeroframe COMMAND --help' for more.
[2]

$ aeroframe angles --to nowhere --psi 30
2> aeroframe: --to: nowhere not in {path,attitude,incidence,all}
2> Run 'aeroframe --help' or 'aeroframe COMMAND --help' for more.
[2]

# Batch CSV and NDJSON.
$ aeroframe angles --to path --input flight.csv --precision 6
psi,theta,phi,alpha,beta,chi,gamma,mu
30,10,20,5,2,30.1727,4.6185,19.9347
0,0,0,0,0,0,0,0
10,91,0,1,1,,,
-170,5,175,4,-3,-167.325,9.23592,175.437
2> aeroframe: line 4: theta: 91 is out of range: |theta| must be at most 90 degrees
[1]

$ aeroframe angles --to path --input flight.ndjson --precision 6
{"psi":30,"theta":10,"phi":20,"alpha":5,"beta":2,"chi":30.1727,"gamma":4.6185,"mu":19.9347}
{"line":2,"error":"missing key beta"}
{"line":3,"error":"alpha: expected a number, got a string"}
2> aeroframe: line 2: missing key beta
2> aeroframe: line 3: alpha: expected a number, got a string
[1]

# Radians are converted inside the evaluation, not at the edge: with no
# incidence the path is the attitude, to the last bit, and chi is the
# double nearest the exact value (the edge's conversion gave
# 0.17655253801915835 and mu 1.3906933141552247).
$ aeroframe angles --to path --psi 0.73741 --theta 0.725361 --phi 1.771161 --alpha 0 --beta 0 --units rad -f csv
psi,theta,phi,alpha,beta,chi,gamma,mu
0.73741,0.725361,1.771161,0,0,0.73741,0.725361,1.771161

$ aeroframe angles --to path --psi 0.73741 --theta 0.725361 --phi 1.771161 --alpha 0.44245 --beta 0.143939 --units rad -f csv --fields chi,gamma,mu
chi,gamma,mu
0.17655253801915832,0.5838513681777527,1.3906933141552245

# --heading 360 wraps chi before it is rounded (wrapping the rounded
# -98.02419426076403 gave 261.97580573923597).
$ aeroframe angles --to path --psi -90.972965 --theta -23.469777 --phi 164.552782 --alpha -0.520907 --beta 6.73896 --heading 360 -f csv --fields chi
chi
261.9758057392359
