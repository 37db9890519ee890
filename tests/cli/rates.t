# SPDX-License-Identifier: MIT
# Copyright (c) 2026 the aeroframe authors
# aeroframe rates: every --to, exact and small-angle, singularities, batch.
# Checked by hand: at phi = theta = 0, p = phidot - psidot sin 0 = phidot,
# q = thetadot, r = psidot; at phi = 90, q = psidot cos theta, r = -thetadot.
$ aeroframe rates --to body --phi 0 --theta 0 --phidot 1 --thetadot 2 --psidot 3 -f csv
phi,theta,phidot,thetadot,psidot,p,q,r
0,0,1,2,3,1,2,3

$ aeroframe rates --to body --phi 90 --theta 0 --phidot 1 --thetadot 2 --psidot 3 -f csv
phi,theta,phidot,thetadot,psidot,p,q,r
90,0,1,2,3,1,3,-2

$ aeroframe rates --to body --phi 30 --theta 10 --phidot 1 --thetadot 2 --psidot 3 -f csv --precision 10
phi,theta,phidot,thetadot,psidot,p,q,r
30,10,1,2,3,0.479055467,3.209262437,1.558605596

# The body case above, back: (1, 2, 3).
$ aeroframe rates --to euler --phi 30 --theta 10 --p 0.479055467 --q 3.209262437 --r 1.558605596 -f csv --precision 8
phi,theta,p,q,r,phidot,thetadot,psidot
30,10,0.47905547,3.2092624,1.5586056,1,2,3

# The inverse is singular at cos theta = 0: an error for that row, never inf or 0.
$ aeroframe rates --to euler --input body_rates.csv
phi,theta,p,q,r,phidot,thetadot,psidot
10,20,1,2,3,2.2017276615237407,1.4486709730236251,3.51361662456081
0,90,1,2,3,,,
30,-89.99,0,0,1,-4961.960008410274,-0.5,4961.960083985248
2> aeroframe: line 3: theta = 90: the rates are singular at cos theta = 0 (gimbal lock), |cos theta| = 0 is not above the tolerance 1e-09 (--tol)
[1]

$ aeroframe rates --to path --mu 0 --gamma 90 --pa 1 --qa 2 --ra 3 -f csv
mu,gamma,pa,qa,ra,mudot,gammadot,chidot
0,90,1,2,3,,,
2> aeroframe: gamma = 90: the rates are singular at cos gamma = 0 (gimbal lock), |cos gamma| = 0 is not above the tolerance 1e-09 (--tol)
[1]

$ aeroframe rates --to path --mu 10 --gamma 5 --pa 1 --qa 2 --ra 3 -f csv --precision 8
mu,gamma,pa,qa,ra,mudot,gammadot,chidot
10,5,1,2,3,1.288863,1.448671,3.3143316

$ aeroframe rates --to aero --alpha 5 --beta 2 --alphadot 1 --betadot 0.5 --p 10 --q 3 --r 2 -f csv --precision 8
alpha,beta,alphadot,betadot,p,q,r,pa,qa,ra
5,2,1,0.5,10,3,2,10.199883,1.6450313,1.620832

$ aeroframe rates --to aero --alpha 5 --beta 2 --alphadot 1 --betadot 0.5 --p 10 --q 3 --r 2 --compare -f csv --precision 4
alpha,beta,alphadot,betadot,p,q,r,pa,qa,ra,pa_approx,qa_approx,ra_approx,pa_diff,qa_diff,ra_diff
5,2,1,0.5,10,3,2,10.2,1.645,1.621,10.17,2,1.627,-0.02535,0.355,0.006503

$ aeroframe rates --to aero --mu 10 --gamma 5 --mudot 1 --gammadot 2 --chidot 3 -f csv --precision 8
mu,gamma,mudot,gammadot,chidot,pa,qa,ra
10,5,1,2,3,0.73853277,2.4885777,2.5958844

# Radians per second with --units rad.
$ aeroframe rates --to body --phi 0 --theta 0 --phidot 0.1 --thetadot 0.2 --psidot 0.3 --units rad -f csv
phi,theta,phidot,thetadot,psidot,p,q,r
0,0,0.1,0.2,0.3,0.1,0.2,0.3

$ aeroframe rates --to body --phi 30 --theta 10
2> aeroframe: rates --to body needs --phi --theta --phidot --thetadot --psidot (missing phidot, thetadot, psidot) (and standard input has no rows)
[2]

$ aeroframe rates --to euler --phi 30 --theta 10 --p 1 --q 2 --r 3 --approx
2> aeroframe: --approx and --compare: the reference's small-angle forms are for --to aero from body rates
[2]
