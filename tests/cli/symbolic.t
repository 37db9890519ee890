# SPDX-License-Identifier: MIT
# Copyright (c) 2026 the aeroframe authors
# matrix --symbolic: the matrices as formulas.  T_b0, T_a0 and T_ba are those written in
# doc/conventions.md §3 (tests/test_symbolic.cpp states them as written and checks every
# sequence and pair numerically); the other cases follow from them by hand, as each comment says.
$ aeroframe matrix b/0 --symbolic
T_b0 = Tx(φ) Ty(θ) Tz(ψ)
⎡ cθ cψ             cθ sψ             −sθ   ⎤
⎢ sφ sθ cψ − cφ sψ  sφ sθ sψ + cφ cψ  sφ cθ ⎥
⎣ cφ sθ cψ + sφ sψ  cφ sθ sψ − sφ cψ  cφ cθ ⎦

# T_a0 has the form of T_b0 with (ψ, θ, φ) -> (χ, γ, μ).
$ aeroframe matrix a/0 --symbolic --notation full
T_a0 = Tx(μ) Ty(γ) Tz(χ)
⎡ cos γ cos χ                      cos γ sin χ                      −sin γ      ⎤
⎢ sin μ sin γ cos χ − cos μ sin χ  sin μ sin γ sin χ + cos μ cos χ  sin μ cos γ ⎥
⎣ cos μ sin γ cos χ + sin μ sin χ  cos μ sin γ sin χ − sin μ cos χ  cos μ cos γ ⎦

# b/a = Ty(α) Tz(−β): the −β of the reference.
$ aeroframe matrix b/a --symbolic
T_ba = Ty(α) Tz(−β)
⎡ cα cβ  −cα sβ  −sα ⎤
⎢ sβ     cβ      0   ⎥
⎣ sα cβ  −sα sβ  cα  ⎦

# 0/b is the transpose of b/0.
$ aeroframe matrix 0/b --symbolic --notation ascii
T_0b = Tz(-psi) Ty(-theta) Tx(-phi)
[ cos(psi)*cos(theta)  cos(psi)*sin(theta)*sin(phi) - sin(psi)*cos(phi)  cos(psi)*sin(theta)*cos(phi) + sin(psi)*sin(phi) ]
[ sin(psi)*cos(theta)  sin(psi)*sin(theta)*sin(phi) + cos(psi)*cos(phi)  sin(psi)*sin(theta)*cos(phi) - cos(psi)*sin(phi) ]
[ -sin(theta)          cos(theta)*sin(phi)                               cos(theta)*cos(phi)                              ]

# Through b: T_ab T_b0.  Its last column is x_a, y_a, z_a dotted with z_0 (first entry checked in test_symbolic.cpp).
$ aeroframe matrix a/0 --via b --symbolic -f json
[
{"product":"Tz(β) Ty(−α) Tx(φ) Ty(θ) Tz(ψ)","matrix":[["cβ sα cφ sθ cψ + sβ sφ sθ cψ + cβ sα sφ sψ + cβ cα cθ cψ − sβ cφ sψ","cβ sα cφ sθ sψ + sβ sφ sθ sψ − cβ sα sφ cψ + cβ cα cθ sψ + sβ cφ cψ","cβ sα cφ cθ + sβ sφ cθ − cβ cα sθ"],["−sβ sα cφ sθ cψ − sβ sα sφ sψ − sβ cα cθ cψ + cβ sφ sθ cψ − cβ cφ sψ","−sβ sα cφ sθ sψ + sβ sα sφ cψ − sβ cα cθ sψ + cβ sφ sθ sψ + cβ cφ cψ","−sβ sα cφ cθ + sβ cα sθ + cβ sφ cθ"],["cα cφ sθ cψ − sα cθ cψ + cα sφ sψ","cα cφ sθ sψ − sα cθ sψ − cα sφ cψ","cα cφ cθ + sα sθ"]]}
]

# The elementary matrices with the reference's default names Tx(a) Ty(b) Tz(c), or a name given.
$ aeroframe matrix x --symbolic
T = Tx(a)
⎡ 1  0    0  ⎤
⎢ 0  ca   sa ⎥
⎣ 0  −sa  ca ⎦

$ aeroframe matrix y theta --symbolic --notation full
T = Ty(θ)
⎡ cos θ  0  −sin θ ⎤
⎢ 0      1  0      ⎥
⎣ sin θ  0  cos θ  ⎦

# A sequence with its angle names, first rotation first; without names a1 a2 a3.
$ aeroframe matrix zyx psi theta phi --symbolic --notation ascii
T = Tx(phi) Ty(theta) Tz(psi)
[ cos(theta)*cos(psi)                               cos(theta)*sin(psi)                               -sin(theta)         ]
[ sin(phi)*sin(theta)*cos(psi) - cos(phi)*sin(psi)  sin(phi)*sin(theta)*sin(psi) + cos(phi)*cos(psi)  sin(phi)*cos(theta) ]
[ cos(phi)*sin(theta)*cos(psi) + sin(phi)*sin(psi)  cos(phi)*sin(theta)*sin(psi) - sin(phi)*cos(psi)  cos(phi)*cos(theta) ]

$ aeroframe matrix zxz --symbolic
T = Tz(a₃) Tx(a₂) Tz(a₁)
⎡ −sa₃ ca₂ sa₁ + ca₃ ca₁  sa₃ ca₂ ca₁ + ca₃ sa₁  sa₃ sa₂ ⎤
⎢ −ca₃ ca₂ sa₁ − sa₃ ca₁  ca₃ ca₂ ca₁ − sa₃ sa₁  ca₃ sa₂ ⎥
⎣ sa₂ sa₁                 −sa₂ ca₁               ca₂     ⎦

# LaTeX: an amsmath bmatrix (tests/symbolic_latex.sh compiles it when pdflatex is installed).
$ aeroframe matrix b/0 --symbolic -f latex
T_{b0} = T_x(\phi)\, T_y(\theta)\, T_z(\psi) =
\begin{bmatrix}
  \cos\theta \cos\psi & \cos\theta \sin\psi & -\sin\theta \\
  \sin\phi \sin\theta \cos\psi - \cos\phi \sin\psi & \sin\phi \sin\theta \sin\psi + \cos\phi \cos\psi & \sin\phi \cos\theta \\
  \cos\phi \sin\theta \cos\psi + \sin\phi \sin\psi & \cos\phi \sin\theta \sin\psi - \sin\phi \cos\psi & \cos\phi \cos\theta
\end{bmatrix}

$ aeroframe matrix b/a --symbolic -f csv
m11,m12,m13,m21,m22,m23,m31,m32,m33
cα cβ,−cα sβ,−sα,sβ,cβ,0,sα cβ,−sα sβ,cα

$ aeroframe matrix b/a --symbolic -f ndjson --notation ascii
{"product":"Ty(alpha) Tz(-beta)","matrix":[["cos(alpha)*cos(beta)","-cos(alpha)*sin(beta)","-sin(alpha)"],["sin(beta)","cos(beta)","0"],["sin(alpha)*cos(beta)","-sin(alpha)*sin(beta)","cos(alpha)"]]}

# Errors.
$ aeroframe matrix b/0 --symbolic --psi 30
2> aeroframe: --symbolic takes angle names, not values (--psi 30): name the angles positionally (matrix zyx psi theta phi --symbolic)
[2]

$ aeroframe matrix zyx 30 10 20 --symbolic
2> aeroframe: --symbolic takes angle names, not "30" (a name starts with a letter)
[2]

$ aeroframe matrix zyx psi theta --symbolic
2> aeroframe: matrix zyx --symbolic takes three angle names, got 2
[2]

$ aeroframe matrix b/0 psi --symbolic
2> aeroframe: matrix b/0 --symbolic names its angles as the reference does (psi theta phi, chi gamma mu, alpha beta): no positional names
[2]

$ aeroframe matrix a/0 --via a --symbolic
2> aeroframe: via a: the way between two frames is through another one (--via)
[2]

$ aeroframe matrix zyx --via b --symbolic
2> aeroframe: --via is for a frame pair (a/0 --via b)
[2]

$ aeroframe matrix b/0 --via b
2> aeroframe: --notation and --via go with --symbolic
[2]

$ aeroframe matrix b/0 --psi 1 --theta 2 --phi 3 -f latex
2> aeroframe: -f latex is for matrix --symbolic
[2]

$ aeroframe matrix b/0 --symbolic -f latex --notation ascii
2> aeroframe: -f latex writes \cos\theta: leave out --notation
[2]

$ aeroframe matrix b/0 --symbolic --as quat
2> aeroframe: --symbolic prints the matrix: leave out --as
[2]
