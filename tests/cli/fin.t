# SPDX-License-Identifier: MIT
# Copyright (c) 2026 the aeroframe authors
# aeroframe fin: the fin sideslip quadratic (alpha = 0).
# The issue's case: k 0.2, Cy_beta -1.5, Cx0 0.3, beta 0.1 rad gives
# Cy_a = -0.120362026, Cx = 0.302897403, other root 49.95.
$ aeroframe fin --cy-beta -1.5 --cx0 0.3 --k 0.2 --beta 0.1 --units rad --precision 9
cy_beta       -1.5
cx0           0.3
k             0.2
beta          0.1
cy_a          -0.120362026
cx            0.302897403
cy            -0.15
discriminant  0.999621288
fx_b          -0.289368026
fy_b          -0.15
cy_a_other    49.9535841

# beta = 0: Cy_a = 0, Cx = Cx0 exactly, no other root (the equation is linear).
$ aeroframe fin --cy-beta -1.5 --cx0 0.3 --k 0.2 --beta 0 -f json
[
{"cy_beta":-1.5,"cx0":0.3,"k":0.2,"beta":0,"cy_a":0,"cx":0.3,"cy":0,"discriminant":1,"fx_b":-0.3,"fy_b":0,"cy_a_other":null}
]

# k = 0: Cy_a = (Cy_beta beta + Cx0 sb) / cb, linear.
$ aeroframe fin --cy-beta -1.5 --cx0 0.3 --k 0 --beta 5 -f csv
cy_beta,cx0,k,beta,cy_a,cx,cy,discriminant,fx_b,fy_b,cy_a_other
-1.5,0.3,0,5,-0.1051531104069678,0.3,-0.13089969389957473,0.9924038765061041,-0.2896937119877779,-0.13089969389957473,

# The natural table of the command: a sweep over beta, constants shown once.
$ aeroframe fin --cy-beta -1.5 --cx0 0.3 --k 0.2 --beta -10:10:1 --precision 6
# cy_beta = -1.5, cx0 = 0.3, k = 0.2
beta        cy_a        cx          cy  discriminant       fx_b        fy_b  cy_a_other
 -10    0.211364  0.308935    0.261799      0.998978  -0.267539    0.261799    -28.5678
  -9    0.189899  0.307212    0.235619      0.999142  -0.273723    0.235619    -31.7587
  -8    0.168537  0.305681     0.20944      0.999301   -0.27925     0.20944    -35.7454
  -7    0.147268  0.304338     0.18326       0.99945  -0.284122     0.18326     -40.869
  -6    0.126079  0.303179     0.15708      0.999587  -0.288339     0.15708    -47.6979
  -5     0.10496  0.302203      0.1309      0.999708  -0.291905      0.1309    -57.2552
  -4    0.083899  0.301408     0.10472       0.99981  -0.294821     0.10472    -71.5872
  -3   0.0628838  0.300791   0.0785398      0.999892  -0.297088   0.0785398    -95.4686
  -2   0.0419033  0.300351   0.0523599      0.999952  -0.298706   0.0523599    -143.223
  -1   0.0209459  0.300088   0.0261799      0.999988  -0.299676   0.0261799    -286.471
   0           0       0.3           0             1       -0.3           0           -
   1  -0.0209459  0.300088  -0.0261799      0.999988  -0.299676  -0.0261799     286.471
   2  -0.0419033  0.300351  -0.0523599      0.999952  -0.298706  -0.0523599     143.223
   3  -0.0628838  0.300791  -0.0785398      0.999892  -0.297088  -0.0785398     95.4686
   4   -0.083899  0.301408    -0.10472       0.99981  -0.294821    -0.10472     71.5872
   5    -0.10496  0.302203     -0.1309      0.999708  -0.291905     -0.1309     57.2552
   6   -0.126079  0.303179    -0.15708      0.999587  -0.288339    -0.15708     47.6979
   7   -0.147268  0.304338    -0.18326       0.99945  -0.284122    -0.18326      40.869
   8   -0.168537  0.305681    -0.20944      0.999301   -0.27925    -0.20944     35.7454
   9   -0.189899  0.307212   -0.235619      0.999142  -0.273723   -0.235619     31.7587
  10   -0.211364  0.308935   -0.261799      0.998978  -0.267539   -0.261799     28.5678

$ aeroframe fin --cy-beta -1.5 --cx0 0.3 --k 0.2 --beta -10:10:5 -f csv --precision 8
cy_beta,cx0,k,beta,cy_a,cx,cy,discriminant,fx_b,fy_b,cy_a_other
-1.5,0.3,0.2,-10,0.21136449,0.30893499,0.26179939,0.99897821,-0.26753851,0.26179939,-28.567774
-1.5,0.3,0.2,-5,0.10496034,0.30220333,0.13089969,0.99970773,-0.29190546,0.13089969,-57.255222
-1.5,0.3,0.2,0,0,0.3,0,1,-0.3,0,
-1.5,0.3,0.2,5,-0.10496034,0.30220333,-0.13089969,0.99970773,-0.29190546,-0.13089969,57.255222
-1.5,0.3,0.2,10,-0.21136449,0.30893499,-0.26179939,0.99897821,-0.26753851,-0.26179939,28.567774

$ aeroframe fin --cy-beta -0.026179938779914945 --cx0 0.3 --k 0.2 --beta 5 --cy-beta-per deg -f csv --fields cy,cy_a --precision 12
cy,cy_a
-0.1308996939,-0.104960343595

$ aeroframe fin --cy-beta -1.5 --cx0 0.3 --k 0.2 --beta 5 -f csv --fields cy,cy_a --precision 12
cy,cy_a
-0.1308996939,-0.104960343595

# No real root, |beta| > 90: errors for their rows, in place.
$ aeroframe fin --input fins.csv --precision 6
cy_beta,cx0,k,beta,cy_a,cx,cy,discriminant,fx_b,fy_b,cy_a_other
-1.5,0.3,0.2,5,-0.10496,0.302203,-0.1309,0.999708,-0.291905,-0.1309,57.2552
30,0.3,50,20,,,,,,,
-1.5,0.3,0.2,95,,,,,,,
-1.5,0.3,0.2,0,0,0.3,0,1,-0.3,0,
2> aeroframe: line 3: no real root: the discriminant cos^2 beta - 4 k sin beta c = -722.461 is negative
2> aeroframe: line 4: beta: 95 is out of range: |beta| must be at most 90 degrees
[1]

$ aeroframe fin --input fins.csv --precision 6 -f ndjson
{"cy_beta":-1.5,"cx0":0.3,"k":0.2,"beta":5,"cy_a":-0.10496,"cx":0.302203,"cy":-0.1309,"discriminant":0.999708,"fx_b":-0.291905,"fy_b":-0.1309,"cy_a_other":57.2552}
{"line":3,"error":"no real root: the discriminant cos^2 beta - 4 k sin beta c = -722.461 is negative"}
{"line":4,"error":"beta: 95 is out of range: |beta| must be at most 90 degrees"}
{"cy_beta":-1.5,"cx0":0.3,"k":0.2,"beta":0,"cy_a":0,"cx":0.3,"cy":0,"discriminant":1,"fx_b":-0.3,"fy_b":0,"cy_a_other":null}
2> aeroframe: line 3: no real root: the discriminant cos^2 beta - 4 k sin beta c = -722.461 is negative
2> aeroframe: line 4: beta: 95 is out of range: |beta| must be at most 90 degrees
[1]

$ aeroframe fin --cy-beta -1.5 --cx0 0.3 --beta 5
2> aeroframe: fin needs --cy_beta --cx0 --k --beta (missing k) (and standard input has no rows)
[2]
