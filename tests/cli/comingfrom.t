# SPDX-License-Identifier: MIT
# Copyright (c) 2026 the aeroframe authors
# Coming from other libraries (issue 21): the rows of doc/coming-from.md that
# its worked lines do not show, unused options for every command, --heading
# 360 for sequences, and quaternion kinematics on the command line. Every
# value is worked out by hand in the comment above it.
# MATLAB angle2dcm(90, 0, 0, 'XYZ') (in degrees): Tx(90) passive = [1 0 0; 0 0 1; 0 -1 0]
$ aeroframe matrix xyz 90 0 0 -f csv --fields m22,m23,m32,m33
m22,m23,m32,m33
0,1,-1,0

# MATLAB alphabeta / dcm2alphabeta: u = w = 10, v = 0: alpha = atan2(10, 10) = 45, beta = 0
$ aeroframe angles --to incidence --u 10 --v 0 --w 10 -f csv --fields alpha,beta --precision 12
alpha,beta
45,0

# JSBSim FGQuaternion(0, 0, pi/2): (cos 45, 0, 0, sin 45)
$ aeroframe matrix b/0 --as quat --units rad --phi 0 --theta 0 --psi 1.5707963267948966 --precision 12 -f csv --fields q0,q3
q0,q3
0.707106781187,0.707106781187

# JSBSim QExp(pi/4, 0, 0) turns by twice |omega|: the rotation vector (90, 0, 0) degrees, Tx(90)
$ aeroframe matrix --rotvec 90,0,0 -f csv --fields m22,m23,m32,m33
m22,m23,m32,m33
0,1,-1,0

# AeroSandbox convert_axes body -> wind at alpha 90, beta 0: x_a is z_b, z_a is -x_b: x_b = (0, 0, -1) in a
$ aeroframe resolve --from b --to a --alpha 90 --beta 0 --x 1 --y 0 --z 0 -f csv --fields x_a,y_a,z_a --precision 12
x_a,y_a,z_a
0,0,-1

# PyFME body2hor at psi = 90: body x points east
$ aeroframe resolve --from b --to 0 --psi 90 --theta 0 --phi 0 --x 1 --y 0 --z 0 -f csv --fields x_0,y_0,z_0
x_0,y_0,z_0
0,1,0

# Eigen's q.normalized(): (2, 0, 0, 0) is (1, 0, 0, 0) with --normalize, an error without
$ aeroframe matrix --quat 2,0,0,0 --normalize --as quat -f csv --fields q0,q1
q0,q1
1,0

$ aeroframe matrix --quat 2,0,0,0 --as quat -f csv --fields q0,q1
q0,q1
2,0
2> aeroframe: quaternion is not a unit quaternion: |q| = 2, off by 1, more than the tolerance 1e-09 (--tol)
[1]

# --- unused options, every command: said, exit 0, the output as without them
$ aeroframe matrix b/0 --psi 30 --theta 10 --phi 20 --alpha 5 -f csv --fields m11
m11
0.8528685319524432
2> aeroframe: warning: alpha is not used here (this takes psi, theta, phi); it is ignored

$ aeroframe matrix b/0 --psi 30 --theta 10 --phi 20 -f csv --fields m11
m11
0.8528685319524432

$ aeroframe rates --to euler --psi 10 --phi 30 --theta 20 --p 1 --q 2 --r 3 -f csv --fields psidot
psidot
3.828992727796541
2> aeroframe: warning: psi is not used here (this takes phi, theta, p, q, r); it is ignored

$ aeroframe rates --to euler --phi 30 --theta 20 --p 1 --q 2 --r 3 -f csv --fields psidot
psidot
3.828992727796541

$ aeroframe resolve --from b --to i --alpha 0 --beta 90 --x 1 --y 2 --z 3 -f csv --fields x_i,y_i,z_i
x_i,y_i,z_i
1,2,3
2> aeroframe: warning: beta is not used here (this takes x, y, z, alpha); it is ignored

$ aeroframe angles --to incidence --u 10 --v 0 --w 10 --psi 30 -f csv --fields alpha --precision 12
alpha
45
2> aeroframe: warning: psi is not used here (this takes u, v, w); it is ignored

# fin uses every input it has (cy-beta, cx0, k, beta): an option of another command stays an error
$ aeroframe fin --cy-beta -1.5 --cx0 0.3 --k 0.2 --beta 5 --alpha 3
2> aeroframe: unknown option or extra arguments: --alpha 3 (the command's --help lists its options)
2> Run 'aeroframe --help' or 'aeroframe COMMAND --help' for more.
[2]

# --- --heading 360: the first angle of a sequence that starts with z is a heading
$ aeroframe matrix zyz -90 30 0 --as euler:zyz --heading 360 -f csv --fields angle1,angle2,angle3 --precision 12
angle1,angle2,angle3
270,30,0

# ... and of one that does not, an angle like any other
$ aeroframe matrix xyz -90 0 0 --as euler:xyz --heading 360 -f csv --fields angle1
angle1
-90

# --- quaternion kinematics: qdot = 1/2 q (x) (0, omega)
# yaw 90 (q = (c, 0, 0, c), c = sqrt(1/2)) at r = 90 deg/s: qdot = 1/2 (-c pi/2, 0, 0, c pi/2) = (-0.555360367270, 0, 0, 0.555360367270)
$ printf 'psi,theta,phi,p,q,r\n90,0,0,0,0,90\n0,0,0,180,0,0\n' | aeroframe rates --to quatdot -f csv --fields q0dot,q1dot,q3dot --precision 12
q0dot,q1dot,q3dot
-0.55536036727,0,0.55536036727
0,1.57079632679,0

# a sweep of p from level: q1dot = 1/2 p (in rad/s)
$ aeroframe rates --to quatdot --quat 1,0,0,0 --p 0:360:180 --q 0 --r 0 -f csv --fields p,q1dot --precision 12
p,q1dot
0,0
180,1.57079632679
360,3.14159265359

# and back: p q r from q and qdot
$ aeroframe rates --to body --quat 1,0,0,0 --q0dot 0 --q1dot 1.5707963267948966 --q2dot 0 --q3dot 0 -f csv --fields p,q,r
p,q,r
180,0,0

# a qdot with a part along q changes |q|: no rotation does that
$ aeroframe rates --to body --quat 1,0,0,0 --q0dot 0.5 --q1dot 0 --q2dot 0 --q3dot 0 -f csv --fields p
p
""
2> aeroframe: q . qdot = 0.5 is not 0 (within the tolerance 1e-09 of |qdot| = 0.5): such a qdot changes |q|, which no rotation does (--tol)
[1]

$ aeroframe rates --to body --psi 0 --theta 0 --phi 0 --q0dot 0 --q1dot 1 --q2dot 0 --q3dot 0
2> aeroframe: rates --to body from --q0dot ... --q3dot needs the attitude as --quat q0,q1,q2,q3 (the quaternion whose derivative they are) (and standard input has no rows)
[2]

# an attitude given twice is an error in kinematics as everywhere
$ aeroframe rates --to quatdot --quat 1,0,0,0 --psi 90 --theta 0 --phi 0 --p 180 --q 0 --r 0
2> aeroframe: the attitude is given twice: as a quaternion and as psi theta phi
[2]

$ aeroframe rates --to body --quat 1,0,0,0 --q0dot 0 --q1dot 1 --q2dot 0 --q3dot 0 --phidot 1
2> aeroframe: the rate of the attitude is given twice: as qdot and as Euler rates
[2]

# an attitude form that the way does not use: said and ignored, as any unused value
$ aeroframe resolve --from b --to i --alpha 0 --x 1 --y 2 --z 3 --quat 1,0,0,0 -f csv --fields x_i,y_i,z_i
x_i,y_i,z_i
1,2,3
2> aeroframe: warning: q0 is not used here (this takes x, y, z, alpha); it is ignored
2> aeroframe: warning: q1 is not used here (this takes x, y, z, alpha); it is ignored
2> aeroframe: warning: q2 is not used here (this takes x, y, z, alpha); it is ignored
2> aeroframe: warning: q3 is not used here (this takes x, y, z, alpha); it is ignored

# --normalize takes q of any size as q / |q|, and its derivative as qdot / |q|: q = 2 (1, 0, 0, 0), qdot = 2 (0, pi/2, 0, 0)
$ aeroframe rates --to body --quat 2,0,0,0 --q0dot 0 --q1dot 3.141592653589793 --q2dot 0 --q3dot 0 --normalize -f csv --fields p,q,r
p,q,r
180,0,0
