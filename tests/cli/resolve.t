# SPDX-License-Identifier: MIT
# Copyright (c) 2026 the aeroframe authors
# aeroframe resolve: vectors and coefficients between frames.
# The weight direction: the unit vertical of R0 in Rb is (-s theta, c theta s phi, c theta c phi)
# = (-0.173648, 0.336824, 0.925417) for theta 10, phi 20.
$ aeroframe resolve --from 0 --to b --psi 0 --theta 10 --phi 20 --x 0 --y 0 --z 1 -f csv --precision 6
x,y,z,psi,theta,phi,x_b,y_b,z_b
0,0,1,0,10,20,-0.173648,0.336824,0.925417

# Wind coefficients to body: F_b = T_ba (-cd, cy_a, -cl).
$ aeroframe resolve --from wind --to body --alpha 5 --beta 2 --cd 0.03 --cy-a 0.1 --cl 0.5 -f csv --precision 8
cd,cy_a,cl,alpha,beta,cx,cy,cz,ca,cn
0.03,0.1,0.5,5,2,0.010233567,0.098892098,-0.5010146,-0.010233567,0.5010146

# The same as a generic vector: (-cd, cy_a, -cl) in a.
$ aeroframe resolve --from a --to b --alpha 5 --beta 2 --x -0.03 --y 0.1 --z -0.5 -f csv --precision 8
x,y,z,alpha,beta,x_b,y_b,z_b
-0.03,0.1,-0.5,5,2,0.010233567,0.098892098,-0.5010146

# Body back to wind, from axial and normal coefficients.
$ aeroframe resolve --to a --alpha 5 --beta 2 --ca -0.010233566719780457 --cy 0.09889209780083455 --cn 0.5010145976962568 -f csv --precision 12
ca,cy,cn,alpha,beta,cd,cy_a,cl
-0.0102335667198,0.0988920978008,0.501014597696,5,2,0.03,0.1,0.5

# The stability frame needs only beta from a, only alpha from b.
$ aeroframe resolve --to i --beta 2 --cd 0.03 --cy-a 0.1 --cl 0.5 -f csv --precision 8
cd,cy_a,cl,beta,cx_i,cy_i,cz_i
0.03,0.1,0.5,2,-0.033471674,0.098892098,-0.5

# x_b seen from Ri = Rb turned by -alpha about y: at alpha 90 it is -z_i.
$ aeroframe resolve --from b --to i --alpha 90 --x 1 --y 0 --z 0 -f csv
x,y,z,alpha,x_i,y_i,z_i
1,0,0,90,0,0,-1

# A moment resolves as a vector: a roll moment about x_b, heading east (psi 90), is about y_0 (east).
$ aeroframe resolve --from b --to 0 --psi 90 --theta 0 --phi 0 --x 1 --y 0 --z 0 -f csv
x,y,z,psi,theta,phi,x_0,y_0,z_0
1,0,0,90,0,0,0,1,0

$ aeroframe resolve --input coefficients.csv --to b --precision 6
cd,cy_a,cl,alpha,beta,cx,cy,cz,ca,cn
0.03,0,0.5,5,0,0.013692,0,-0.500712,-0.013692,0.500712
0.03,0.1,0.5,10,2,0.0538609,0.0988921,-0.498216,-0.0538609,0.498216
0.03,0.1,0.5,10,91,,,,,
2> aeroframe: line 4: beta: 91 is out of range: |beta| must be at most 90 degrees
[1]

# Errors.
$ aeroframe resolve --from b --to a --cd 1 --cy-a 0 --cl 0 --alpha 1 --beta 1
2> aeroframe: cd, cy_a, cl are coefficients in frame a, not --from b
[2]

$ aeroframe resolve --from b --to 0 --x 1 --y 0 --z 0 --psi 30 --theta 0
2> aeroframe: resolve from b to 0 needs --psi --theta --phi (missing phi); or --alpha --beta --chi --gamma --mu (missing alpha, beta, chi, gamma, mu) (and standard input has no rows)
[2]

$ aeroframe resolve --to b --x 1 --y 0 --z 0 --alpha 1
2> aeroframe: resolve --x --y --z needs --from FRAME
[2]

$ aeroframe resolve --to b --cx 1 --cy 0 --cz 0 --ca 1 --cn 0 --alpha 1 --beta 2
2> aeroframe: give the body force as --cx --cy --cz or as --ca --cy --cn, not both
[2]

$ aeroframe resolve --from q --to b --x 1 --y 0 --z 0
2> aeroframe: unknown frame "q" (0|earth|ned, b|body, a|aero|wind, i|stability)
[2]
