# SPDX-License-Identifier: MIT
# Copyright (c) 2026 the aeroframe authors
# Rotation representations: quaternions, axis-angle, rotation vectors, DCM; in and out, batch, errors.
# Expected values are checked by hand or with python3's math module, as the comments say.
# q = (1/2, 1/2, 1/2, 1/2): 120 degrees about (1,1,1)/sqrt 3.  quat2dcm by hand: rows (0 1 0), (0 0 1), (1 0 0);
# axis 1/sqrt 3 = 0.5773502691896257 (correctly rounded: mpmath; python3 math.sqrt gives 1/1.7320508075688772, one ulp above) and 120/sqrt 3 = 69.2820323027551.
$ aeroframe matrix --quat 0.5,0.5,0.5,0.5 --as matrix,axis-angle,rotvec -f csv
q0,q1,q2,q3,m11,m12,m13,m21,m22,m23,m31,m32,m33,ax,ay,az,angle,rx,ry,rz
0.5,0.5,0.5,0.5,0,1,0,0,0,1,1,0,0,0.5773502691896257,0.5773502691896257,0.5773502691896257,120,69.2820323027551,69.2820323027551,69.2820323027551

# The same matrix in: Shepperd gives the quaternion back exactly.
$ aeroframe matrix --dcm "0 1 0 0 0 1 1 0 0" --as quat,axis-angle -f csv
m11,m12,m13,m21,m22,m23,m31,m32,m33,q0,q1,q2,q3,ax,ay,az,angle
0,1,0,0,0,1,1,0,0,0.5,0.5,0.5,0.5,0.5773502691896257,0.5773502691896257,0.5773502691896257,120

# -q is the same rotation: the canonical one has q0 >= 0.  A result named as an input replaces it in the record.
$ aeroframe matrix --quat -0.5,-0.5,-0.5,-0.5 --as quat -f csv
q0,q1,q2,q3
0.5,0.5,0.5,0.5

# 90 degrees about z (an axis of any length): q0 = q3 = sqrt 0.5 = 0.7071067811865476, r = (0, 0, 90).
$ aeroframe matrix --axis-angle 0,0,2,90 --as quat,rotvec -f csv
ax,ay,az,angle,q0,q1,q2,q3,rx,ry,rz
0,0,2,90,0.7071067811865476,0,0,0.7071067811865476,0,0,90

# A half turn about -y is one about +y: q = (0, 0, 1, 0), the axis (0, 1, 0).
$ aeroframe matrix --axis-angle 0,-1,0,180 --as quat,axis-angle -f csv
q0,q1,q2,q3,ax,ay,az,angle
0,0,1,0,0,1,0,180

# The identity: angle 0, axis (1, 0, 0) by convention.
$ aeroframe matrix --rotvec 0,0,0 --as axis-angle -f csv
rx,ry,rz,ax,ay,az,angle
0,0,0,1,0,0,0

# 1e-9 degrees: q1 = sin(0.5e-9 degrees) = 8.726646259971649e-12 (python3 math), no loss to cancellation.
$ aeroframe matrix --rotvec 1e-9,0,0 --as quat -f csv
rx,ry,rz,q0,q1,q2,q3
1e-09,0,0,1,8.726646259971649e-12,0,0

# Tx(90) exactly, though each component of q is rounded up (sqrt 0.5).
$ aeroframe matrix --rotvec 90,0,0 --as matrix -f csv
rx,ry,rz,m11,m12,m13,m21,m22,m23,m31,m32,m33
90,0,0,1,0,0,0,0,1,0,-1,0

# Rotation vectors and the axis-angle angle follow --units.
$ aeroframe matrix --rotvec 1.5707963267948966,0,0 --units rad --as axis-angle -f csv
rx,ry,rz,ax,ay,az,angle
1.5707963267948966,0,0,1,0,0,1.5707963267948966

# MATLAB quat2angle([1 0 1 0]) = (0, 1.5708, 0) rad after normalising; here the unit quaternion, at gimbal lock.
$ aeroframe matrix --quat 0.7071067811865476,0,0.7071067811865476,0 --as euler:zyx -f csv
q0,q1,q2,q3,angle1,angle2,angle3,gimbal_lock
0.7071067811865476,0,0.7071067811865476,0,0,90,0,1
2> aeroframe: warning: gimbal lock in zyx: only the sum or difference of angle1 and angle3 is defined; angle3 set to 0 (--gimbal zero-last)

# MATLAB angle2quat(0.7854, 0.1, 0) printed to 4 digits is 2.4e-5 from unit norm: an error at --tol 1e-9 ...
$ aeroframe matrix --quat 0.9227,-0.0191,0.0462,0.3822 --as euler:zyx -f csv
q0,q1,q2,q3,angle1,angle2,angle3,gimbal_lock
0.9227,-0.0191,0.0462,0.3822,,,,
2> aeroframe: quaternion is not a unit quaternion: |q| = 0.9999756897, off by -2.43e-05, more than the tolerance 1e-09 (--tol)
[1]

# ... and accepted, normalised, with a looser --tol.  python3 from the normalised q: yaw atan2(2(q1q2+q0q3), q0²+q1²-q2²-q3²)
# = 45.00074191387427, pitch 5.731245493601619, roll 0.003923939000927966 (to 2e-15).
$ aeroframe matrix --quat 0.9227,-0.0191,0.0462,0.3822 --tol 1e-4 --as euler:zyx -f csv
q0,q1,q2,q3,angle1,angle2,angle3,gimbal_lock
0.9227,-0.0191,0.0462,0.3822,45.00074191387426,5.731245493601618,0.0039239390009279795,0

# Batch: each form by its columns.
$ printf 'q0,q1,q2,q3\n1,0,0,0\n0,0,0,1\n0.5,0.5,0.5,0.5\n' | aeroframe matrix --as axis-angle
q0,q1,q2,q3,ax,ay,az,angle
1,0,0,0,1,0,0,0
0,0,0,1,0,0,1,180
0.5,0.5,0.5,0.5,0.5773502691896257,0.5773502691896257,0.5773502691896257,120

$ printf 'ax ay az angle\n1 0 0 90\n0 0 -1 270\n' | aeroframe matrix --as quat,rotvec -f ndjson
{"ax":1,"ay":0,"az":0,"angle":90,"q0":0.7071067811865476,"q1":0.7071067811865476,"q2":0,"q3":0,"rx":90,"ry":0,"rz":0}
{"ax":0,"ay":0,"az":-1,"angle":270,"q0":0.7071067811865476,"q1":0,"q2":0,"q3":0.7071067811865476,"rx":0,"ry":0,"rz":90}

$ printf 'rx,ry,rz\n0,0,90\n0,180,0\n' | aeroframe matrix --as euler:zyx --fields rx,ry,rz,angle1,angle2,angle3
rx,ry,rz,angle1,angle2,angle3
0,0,90,90,0,0
0,180,0,180,0,180

# With a frame pair the rotation is the attitude T_b0.  q of (30, 10, 20) from `matrix b/0 --as quat` (matrix.t);
# the result is that of --psi 30 --theta 10 --phi 20 (below), to 1e-15.  The quaternion is taken as it is
# given, not through its rounded angles: each element is the double nearest T_ab T_b0(q) (mpmath: m31 =
# 0.23680367642129347852; through the angles it printed 0.23680367642129346).
$ aeroframe matrix a/0 --quat 0.9515485246437886,0.14487812541736914,0.12767944069578063,0.2392983377447303 --alpha 5 --beta 2 -f csv
q0,q1,q2,q3,alpha,beta,m11,m12,m13,m21,m22,m23,m31,m32,m33
0.9515485246437886,0.14487812541736914,0.12767944069578063,0.2392983377447303,5,2,0.8617074689278743,0.5009756888327317,-0.08052078733151116,-0.44875857298471283,0.8265129586186227,0.3398412458902171,0.2368036764212935,-0.25670934621485986,0.9370295248279525

$ aeroframe matrix a/0 --psi 30 --theta 10 --phi 20 --alpha 5 --beta 2 -f csv
psi,theta,phi,alpha,beta,m11,m12,m13,m21,m22,m23,m31,m32,m33
30,10,20,5,2,0.8617074689278743,0.5009756888327318,-0.08052078733151119,-0.44875857298471283,0.8265129586186227,0.3398412458902172,0.23680367642129357,-0.2567093462148599,0.9370295248279525

# angles, rates and resolve take the attitude in any form, as given (angles.t has the psi theta phi values:
# 30.17267395694543, 4.618501226213661, 19.93466192874472; mpmath for this q: gamma 4.61850122621365915).
$ aeroframe angles --to path --quat 0.9515485246437886,0.14487812541736914,0.12767944069578063,0.2392983377447303 --alpha 5 --beta 2 -f csv
q0,q1,q2,q3,alpha,beta,chi,gamma,mu
0.9515485246437886,0.14487812541736914,0.12767944069578063,0.2392983377447303,5,2,30.172673956945424,4.6185012262136595,19.934661928744713

$ printf 'q0,q1,q2,q3,alpha,beta\n1,0,0,0,5,0\n0.7071067811865476,0,0,0.7071067811865476,0,3\n' | aeroframe angles --to path
q0,q1,q2,q3,alpha,beta,chi,gamma,mu
1,0,0,0,5,0,0,-5,0
0.7071067811865476,0,0,0.7071067811865476,0,3,93,0,0

$ aeroframe rates --to body --dcm "1 0 0 0 0 1 0 -1 0" --phidot 1 --thetadot 2 --psidot 3 -f csv
m11,m12,m13,m21,m22,m23,m31,m32,m33,phidot,thetadot,psidot,p,q,r
1,0,0,0,0,1,0,-1,0,1,2,3,1,3,-2

$ aeroframe resolve --to 0 --axis-angle 0,1,0,90 --x 1 --y 0 --z 0 --from b -f csv
x,y,z,ax,ay,az,angle,x_0,y_0,z_0
1,0,0,0,1,0,90,0,0,-1

# Errors.
$ aeroframe matrix --quat 1,0,1,0
q0   1
q1   0
q2   1
q3   0
m11  -
m12  -
m13  -
m21  -
m22  -
m23  -
m31  -
m32  -
m33  -
2> aeroframe: quaternion is not a unit quaternion: |q| = 1.414213562, off by 0.414, more than the tolerance 1e-09 (--tol)
[1]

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

$ aeroframe matrix --quat 1,0,0 --as quat
2> aeroframe: --quat takes 4 numbers (q0 q1 q2 q3), got 3
[2]

$ aeroframe matrix --quat 1,0,0,0 --dcm "1 0 0 0 1 0 0 0 1"
2> aeroframe: the rotation is given twice: as a quaternion (q0 q1 q2 q3) and as a matrix (m11 m12 m13 m21 m22 m23 m31 m32 m33)
[2]

$ printf 'q0,q1,q2\n1,0,0\n' | aeroframe matrix
2> aeroframe: a quaternion (--quat, or the columns q0 q1 q2 q3) lacks q3
[2]

$ aeroframe matrix zyx 1 2 3 --quat 1,0,0,0
2> aeroframe: --quat is the rotation itself: give it without zyx (with a frame pair it is the attitude, T_b0)
[2]

# a quaternion of the attitude for a pair that needs none: said and ignored
$ aeroframe matrix i/a --quat 1,0,0,0 --beta 2 -f csv --fields m11,m12
m11,m12
0.9993908270190958,-0.03489949670250097
2> aeroframe: warning: q0 is not used here (this takes beta); it is ignored
2> aeroframe: warning: q1 is not used here (this takes beta); it is ignored
2> aeroframe: warning: q2 is not used here (this takes beta); it is ignored
2> aeroframe: warning: q3 is not used here (this takes beta); it is ignored

$ aeroframe angles --to path --psi 30 --quat 1,0,0,0 --alpha 5 --beta 2
2> aeroframe: the attitude is given twice: as psi and as a quaternion
[2]

$ aeroframe matrix --as rotvec,rotvec --quat 1,0,0,0
2> aeroframe: --as: rotvec is asked twice
[2]

$ aeroframe matrix --as euler:zyx,euler:xyz --quat 1,0,0,0
2> aeroframe: --as: one euler:SEQ at a time (each names its fields angle1 angle2 angle3)
[2]

$ aeroframe matrix --as quaternion --quat 1,0,0,0
2> aeroframe: --as: unknown representation "quaternion" (matrix, quat, axis-angle, rotvec, euler:SEQ)
[2]

# JSON and NDJSON nest m11 ... m33 as "matrix" (rows), as the CLI contract says; --fields that split them stay flat.
$ aeroframe matrix z 90 -f ndjson
{"angle":90,"matrix":[[0,1,0],[-1,0,0],[0,0,1]]}

$ aeroframe matrix z 90 -f json --fields m11,m12
[
{"m11":0,"m12":1}
]

# ... and read back: Tz(90) is 90 degrees about z.
$ aeroframe matrix z 90 -f ndjson --fields m11,m12,m13,m21,m22,m23,m31,m32,m33 | aeroframe matrix --as axis-angle
{"matrix":[[0,1,0],[-1,0,0],[0,0,1]],"ax":0,"ay":0,"az":1,"angle":90}

$ printf '{"matrix":[[1,0,0],[0,1,0]]}\n{"matrix":[[1,0,0],[0,1,0],[0,0,1]],"m11":1}\n{"matrix":[[1,0,0],[0,1,0],[0,0,"x"]]}\n' | aeroframe matrix --as quat
{"line":1,"error":"matrix: expected [[m11,m12,m13],[m21,m22,m23],[m31,m32,m33]]"}
{"line":2,"error":"key \"m11\" appears twice"}
{"line":3,"error":"matrix: expected [[m11,m12,m13],[m21,m22,m23],[m31,m32,m33]]"}
2> aeroframe: line 1: matrix: expected [[m11,m12,m13],[m21,m22,m23],[m31,m32,m33]]
2> aeroframe: line 2: key "m11" appears twice
2> aeroframe: line 3: matrix: expected [[m11,m12,m13],[m21,m22,m23],[m31,m32,m33]]
[1]
