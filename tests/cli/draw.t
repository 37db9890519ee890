# SPDX-License-Identifier: MIT
# Copyright (c) 2026 the aeroframe authors
# aeroframe draw (issue 20): what is written and the usage errors.  The
# pictures themselves are checked from their pixels by tests/draw_test.py.

# the state in words, for screen readers: the path follows from attitude and incidence (angles --to path)
$ aeroframe draw --psi 30 --theta 10 --phi 20 --alpha 5 --beta 2 --precision 6 | grep -o '<title>[^<]*</title>'
<title>aeroframe draw: attitude (0 → b): psi 30°, theta 10°, phi 20°; incidence (b → a): alpha 5°, beta 2°; path (0 → a): chi 30.1727°, gamma 4.6185°, mu 19.9347°</title>

# the same path from angles itself
$ aeroframe angles --to path --psi 30 --theta 10 --phi 20 --alpha 5 --beta 2 --precision 6 -f csv --fields chi,gamma,mu
chi,gamma,mu
30.1727,4.6185,19.9347

# radians out: the legend in the user's unit
$ aeroframe draw --psi 0.5 --theta 0.1 --phi -0.25 --units rad | grep -o '<title>[^<]*</title>'
<title>aeroframe draw: attitude (0 → b): psi 0.5 rad, theta 0.1 rad, phi -0.25 rad</title>

# an attitude alone: frames 0 and b, no air velocity
$ aeroframe draw --psi 0 --theta 0 --phi 0 | grep -c '<line'
8

# the attitude as a quaternion: psi theta phi follow (with_attitude_forms)
$ aeroframe draw --quat 1,0,0,0 --alpha 0 --beta 0 | grep -o 'psi 0°, theta 0°, phi 0°' | head -1
psi 0°, theta 0°, phi 0°

# one state per picture: a sweep needs {n} in --output
$ aeroframe draw --psi 0:20:10 --theta 0 --phi 0
2> aeroframe: draw: --psi 0:20:10 is a sweep, one picture per value: put {n} in --output (--output state-{n}.svg)
[2]

# so does batch input, before any row is read
$ printf 'psi,theta,phi\n0,0,0\n10,0,0\n' | aeroframe draw --input -
2> aeroframe: draw --input: one picture per row: put {n} in --output (--output state-{n}.svg)
[2]

# a row's number is its file's, with --on-error skip too; {n} may stand twice
$ printf 'psi,theta,phi\n0,0,0\n0,95,0\n10,0,0\n' | aeroframe draw --input - --on-error skip --output 'row-{n}-of-{n}.svg'; echo "status $?"; ls row-*; rm -f row-*
status 1
row-1-of-1.svg
row-3-of-3.svg
2> aeroframe: line 3: theta: 95 is out of range: |theta| must be at most 90 degrees

# --precision is for the legend: the picture is the state's (the same lines as without it)
$ diff <(aeroframe draw --psi -30.123 --theta 12.3 --phi -25.1 | grep '<line') <(aeroframe --precision 2 draw --psi -30.123 --theta 12.3 --phi -25.1 | grep '<line') && echo same
same

# inputs print as given (angles echoes 370), results wrapped
$ aeroframe draw --psi 370 --theta 0 --phi 0 --alpha 0 --beta 0 | grep -o 'psi 370°\|chi 10°' | head -2
psi 370°
chi 10°

# a closed standard output is an error, as everywhere
$ aeroframe draw --psi 0 --theta 0 --phi 0 >&-
2> aeroframe: write error: Bad file descriptor
[1]

# a failed row is the engine's message, and no picture
$ aeroframe draw --psi 0 --theta 91 --phi 0
2> aeroframe: theta: 91 is out of range: |theta| must be at most 90 degrees
[1]

$ aeroframe draw --psi 0 --theta 0 --phi 0 --frames 0,a
2> aeroframe: --frames a and i need the incidence: give --alpha --beta (or the path, --chi --gamma, or a velocity)
[2]

$ aeroframe draw --psi 0 --theta 0 --phi 0 --frames 0,q
2> aeroframe: --frames: unknown frame "q" (0, b, a, i)
[2]

$ aeroframe draw --psi 0 --theta 0 --phi 0 --view 30
2> aeroframe: --view takes AZIMUTH,ELEVATION in degrees (135,30), not "30"
[2]

$ aeroframe draw --psi 0 --theta 0 --phi 0 --view 30,95
2> aeroframe: --view: the elevation 95 is out of range: |elevation| must be at most 90 degrees
[2]

$ aeroframe draw --psi 0 --theta 0 --phi 0 --output picture.pdf
2> aeroframe: --output: a FILE.svg or FILE.png, not "picture.pdf"
[2]

$ aeroframe draw --psi 0 --theta 0 --phi 0 --fields psi
2> aeroframe: draw makes pictures: leave out --fields, --format, --plot, --chunk and --keep
[2]

$ aeroframe --plot-output x.svg draw --psi 0 --theta 0 --phi 0
2> aeroframe: draw makes pictures: leave out --fields, --format, --plot, --chunk and --keep
[2]

$ aeroframe draw --psi 0 --theta 0 --phi 0 --frames ''
2> aeroframe: --frames: name at least one of 0 b a i
[2]

# an attitude alone is checked (no internal names)
$ aeroframe draw --psi 0 --theta 91 --phi 0
2> aeroframe: theta: 91 is out of range: |theta| must be at most 90 degrees
[1]

# angles in radians enter the evaluation as `angles` takes them (1e308 rad is an angle, 153.038... degrees
# as mpmath reduces it), and the legend's numbers are those `angles` prints: a result rounded once in the
# output unit, an input in another unit converted once and wrapped
$ aeroframe --input-units rad draw --psi 1e308 --theta 0.3 --phi -3 --alpha 0.1 --beta 0.02 | grep -o 'psi [^;]*' | head -1
psi 153.0381910181348°, theta 17.188733853924695°, phi -171.88733853924697°

$ aeroframe --input-units rad angles --to path --psi 1e308 --theta 0.3 --phi -3 --alpha 0.1 --beta 0.02 --fields chi,gamma,mu -f csv
chi,gamma,mu
152.68254092840397,23.02186337569556,-172.06709641540914

$ aeroframe --input-units rad draw --psi 1e308 --theta 0.3 --phi -3 --alpha 0.1 --beta 0.02 | grep -o 'chi [^.]*\.[0-9]*°, gamma [^,]*, mu [^.]*\.[0-9]*°' | head -1
chi 152.68254092840397°, gamma 23.02186337569556°, mu -172.06709641540914°

$ aeroframe draw --theta 0 --phi 0
2> aeroframe: draw needs --psi --theta --phi (missing psi); or --chi --gamma --mu --alpha --beta (missing chi, gamma, mu, alpha, beta) [--alpha --beta | --chi --gamma | --u --v --w | --vn --ve --vd] (and standard input has no rows)
[2]

# an input that draw does not use is said, as everywhere
$ aeroframe draw --psi 0 --theta 0 --phi 0 --alpha 3 | grep -c '<svg'
1
2> aeroframe: warning: alpha is not used here (this takes psi, theta, phi); it is ignored

# mixed units: a given input is in another unit than the legend's, so the legend shows the result (rad)
$ aeroframe --input-units deg --output-units rad draw --psi 30 --theta 0 --phi 0 --precision 6 | grep -o '<title>[^<]*</title>'
<title>aeroframe draw: attitude (0 → b): psi 0.523599 rad, theta 0 rad, phi 0 rad</title>

# mu given with the attitude and chi gamma is checked, as angles --to incidence checks it
$ aeroframe draw --psi 0 --theta 0 --phi 0 --chi 10 --gamma 0 --mu 50
2> aeroframe: attitude, path and incidence disagree: T_0a T_ai T_ib T_b0 differs from I by 0.754, more than the tolerance 1e-09 (--tol)
[1]

# a failed row leaves no file, not an old one either
$ aeroframe draw --psi 0 --theta 0 --phi 0 --output old.svg && aeroframe draw --psi 0 --theta 95 --phi 0 --output old.svg; ls old.svg
2> aeroframe: theta: 95 is out of range: |theta| must be at most 90 degrees
2> ls: cannot access 'old.svg': No such file or directory
[2]

$ aeroframe draw --psi 0 --theta 0 --phi 0 --output no/such/dir/x.svg
2> aeroframe: --output no/such/dir/x.svg: no such directory no/such/dir
[2]

# the picture takes an input wrapped as `angles` prints it (phi 200 is the arc of -160, not the long way
# round), while the legend prints it as given
$ diff <(aeroframe draw --psi 0 --theta 0 --phi 200 | grep -o '<path id="arc-phi"[^>]*>') <(aeroframe draw --psi 0 --theta 0 --phi -160 | grep -o '<path id="arc-phi"[^>]*>') && echo same arc
same arc

$ aeroframe draw --psi 0 --theta 0 --phi 200 | grep -o 'phi [^<]*' | head -1
phi 200°

# a radian input beyond the doubles' degrees is an angle, in the picture too (no nan)
$ aeroframe --units rad draw --psi 0 --theta 0 --phi 0 --chi 1e308 --gamma 0 | grep -c nan || true
0

# --heading 360 for a psi from a rotation form, rounded once (matrix --as euler:zyx gives 350)
$ aeroframe --heading 360 draw --quat=-0.10633735751203427,-0.956622512997462,0.10633735751203421,-0.2495157318109145 | grep -o 'psi [^<]*' | head -1
psi 350°, theta -29.999999999999996°, phi 170°

# degrees in, radians out: the attitude from the rotation rounded once in radians (as matrix --as euler:zyx
# --output-units rad), a given mu shown as given, converted; radians at --precision kept in range
$ aeroframe --input-units deg --output-units rad draw --quat 0.1630679002838959,-0.9772678907512883,-0.06727934995990142,0.11760024945765332 | grep -o 'psi [^<]*' | head -1
psi 0.17453292519943253 rad, theta 0.2094395102393196 rad, phi -2.7925268031909276 rad

$ aeroframe --input-units deg --output-units rad draw --psi -10 --theta -30 --phi -190 --chi -143.06160701391636 --gamma 27.229308641155285 --mu 38.824711331459014 | grep -o 'mu [0-9.]*' | head -1
mu 0.6776190438703114

$ aeroframe --units rad --heading 360 --precision 2 draw --psi -0.001 --theta 0 --phi 0 --alpha 0 --beta 0 | grep -o 'chi [^,]*' | head -1
chi 0 rad
