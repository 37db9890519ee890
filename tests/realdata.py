#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# Copyright (c) 2026 the aeroframe authors
"""Real data through the installed tool.

    realdata.py BUILD_DIR SOURCE_DIR

1. cmake --install into a temporary prefix; the installed aeroframe, run
   from there, finds its shipped maps (--map-file nesc, nesc-si) next to
   itself.  A check-case-shaped file (the published 38-column header, a few
   rows written here) gives V, alpha, beta, chi, gamma, mu equal to this
   script's own computation (python's math) to 1e-12, with the time kept.
2. The SI variant: angles and rates in radians, out in degrees.
3. --keep all: the output read back as CSV has every input column
   unchanged, and each line starts with the input line byte for byte.
"""
import csv
import io
import math
import os
import random
import subprocess
import sys
import tempfile

NESC_EN = ("time,eiPosition_ft_X,eiPosition_ft_Y,eiPosition_ft_Z,gePosition_ft_X,gePosition_ft_Y,gePosition_ft_Z,"
           "eiVelocity_ft_s_X,eiVelocity_ft_s_Y,eiVelocity_ft_s_Z,feVelocity_ft_s_X,feVelocity_ft_s_Y,feVelocity_ft_s_Z,"
           "altitudeMsl_ft,longitude_deg,latitude_deg,localGravity_ft_s2,eulerAngle_deg_Yaw,eulerAngle_deg_Pitch,"
           "eulerAngle_deg_Roll,bodyAngularRateWrtEi_deg_s_Roll,bodyAngularRateWrtEi_deg_s_Pitch,"
           "bodyAngularRateWrtEi_deg_s_Yaw,altitudeRateWrtMsl_ft_min,speedOfSound_ft_s,airDensity_slug_ft3,"
           "ambientPressure_lbf_ft2,ambientTemperature_dgR,aero_bodyForce_lbf_X,aero_bodyForce_lbf_Y,"
           "aero_bodyForce_lbf_Z,aero_bodyMoment_ftlbf_L,aero_bodyMoment_ftlbf_M,aero_bodyMoment_ftlbf_N,mach,"
           "dynamicPressure_lbf_ft2,trueAirspeed_nmi_h,feVelocity_ft_s_Z").split(",")
NESC_SI = ("time,gePosition_m_X,gePosition_m_Y,gePosition_m_Z,feVelocity_m_s_X,feVelocity_m_s_Y,feVelocity_m_s_Z,"
           "altitudeMsl_m,longitude_rad,latitude_rad,localGravity_m_s2,eulerAngle_rad_Yaw,eulerAngle_rad_Pitch,"
           "eulerAngle_rad_Roll,bodyAngularRateWrtEi_rad_s_Roll,bodyAngularRateWrtEi_rad_s_Pitch,"
           "bodyAngularRateWrtEi_rad_s_Yaw,altitudeRateWrtMsl_m_s,speedOfSound_m_s,airDensity_kg_m3,ambientPressure_Pa,"
           "ambientTemperature_K,aero_bodyForce_N_X,aero_bodyForce_N_Y,aero_bodyForce_N_Z,aero_bodyMoment_Nm_L,"
           "aero_bodyMoment_Nm_M,aero_bodyMoment_Nm_N,mach,dynamicPressure_Pa,trueAirspeed_m_s").split(",")

failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def T_b0(psi, theta, phi):
    """Tx(phi) Ty(theta) Tz(psi), degrees, written out."""
    c, s = math.cos, math.sin
    p, t, f = (math.radians(x) for x in (psi, theta, phi))
    return [[c(t) * c(p), c(t) * s(p), -s(t)],
            [s(f) * s(t) * c(p) - c(f) * s(p), s(f) * s(t) * s(p) + c(f) * c(p), s(f) * c(t)],
            [c(f) * s(t) * c(p) + s(f) * s(p), c(f) * s(t) * s(p) - s(f) * c(p), c(f) * c(t)]]


def expected_all(psi, theta, phi, vn, ve, vd):
    """V alpha beta chi gamma mu of aeroframe angles --to all, independently:
    the velocity in body axes gives alpha, beta; in earth axes chi, gamma;
    mu from the third angle of T_a0 = T_ab T_b0 (zyx)."""
    V = math.sqrt(vn * vn + ve * ve + vd * vd)
    M = T_b0(psi, theta, phi)
    u, v, w = (sum(M[i][j] * x for j, x in enumerate((vn, ve, vd))) for i in range(3))
    alpha = math.atan2(w, u)
    beta = math.asin(v / V)
    chi = math.atan2(ve, vn)
    gamma = -math.asin(vd / V)
    ca, sa, cb, sb = math.cos(alpha), math.sin(alpha), math.cos(beta), math.sin(beta)
    Tba = [[ca * cb, -ca * sb, -sa], [sb, cb, 0], [sa * cb, -sa * sb, ca]]
    Ta0 = [[sum(Tba[k][i] * M[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    mu = math.atan2(Ta0[1][2], Ta0[2][2])
    return [V] + [math.degrees(x) for x in (alpha, beta, chi, gamma, mu)]


def run(cmd, **kw):
    p = subprocess.run(cmd, capture_output=True, text=True, **kw)
    return p.returncode, p.stdout, p.stderr


def main():
    build, source = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as tmp:
        prefix = os.path.join(tmp, "prefix")
        subprocess.run(["cmake", "--install", build, "--prefix", prefix], check=True, capture_output=True)
        tool = os.path.join(prefix, "bin", "aeroframe")
        check(os.path.exists(os.path.join(prefix, "share", "aeroframe", "maps", "nesc.map")), "nesc.map installed")

        # 1. English units: the full 38-column header, a few rows
        rng = random.Random(15)
        rows, states = [], []
        for k in range(5):
            psi, theta, phi = rng.uniform(-180, 180), rng.uniform(-60, 60), rng.uniform(-90, 90)
            vn, ve, vd = rng.uniform(200, 900), rng.uniform(-300, 300), rng.uniform(-80, 80)
            values = {"time": f"{k * 0.05:.2f}", "eulerAngle_deg_Yaw": repr(psi), "eulerAngle_deg_Pitch": repr(theta),
                      "eulerAngle_deg_Roll": repr(phi), "feVelocity_ft_s_X": repr(vn), "feVelocity_ft_s_Y": repr(ve),
                      "feVelocity_ft_s_Z": repr(vd)}
            row = [values.get(n, repr(round(rng.uniform(-1e4, 1e4), 4))) for n in NESC_EN]
            rows.append(row)
            states.append((psi, theta, phi, vn, ve, vd))
        path = os.path.join(tmp, "case.csv")
        with open(path, "w") as f:
            f.write(",".join(NESC_EN) + "\n" + "".join(",".join(r) + "\n" for r in rows))
        rc, out, err = run([tool, "angles", "--to", "all", "--map-file", "nesc", "--input", path, "--keep", "time",
                            "--fields", "time,V,alpha,beta,chi,gamma,mu"])
        check(rc == 0, f"nesc: status {rc}: {err}")
        check("feVelocity_ft_s_Z" in err and "#38" in err, "nesc: the repeated column is said once: " + err)
        got = list(csv.reader(io.StringIO(out)))
        check(got[0] == ["time", "V", "alpha", "beta", "chi", "gamma", "mu"], f"nesc header {got[0]}")
        check(len(got) == 6, f"nesc: {len(got) - 1} rows for 5")
        for r, row, st in zip(got[1:], rows, states):
            check(r[0] == row[0], f"time kept as it was: {r[0]} {row[0]}")
            want = expected_all(*st)
            for name, g, w in zip(["V", "alpha", "beta", "chi", "gamma", "mu"], r[1:], want):
                d = abs(float(g) - w)
                if name != "V":
                    d = abs((float(g) - w + 180) % 360 - 180)
                check(d <= 1e-12 * max(1, abs(w)), f"nesc {name}: {g} against {w}")

        # 2. SI units: radians in (the map says so), degrees out
        rows = []
        for k in range(3):
            psi, theta, phi = 0.5 + k * 0.1, 0.1, -0.2
            values = {"time": str(k), "eulerAngle_rad_Yaw": repr(psi), "eulerAngle_rad_Pitch": repr(theta),
                      "eulerAngle_rad_Roll": repr(phi), "feVelocity_m_s_X": "250", "feVelocity_m_s_Y": "-10",
                      "feVelocity_m_s_Z": "5"}
            rows.append([values.get(n, "0") for n in NESC_SI])
        path = os.path.join(tmp, "case_si.csv")
        with open(path, "w") as f:
            f.write(",".join(NESC_SI) + "\n" + "".join(",".join(r) + "\n" for r in rows))
        rc, out, err = run([tool, "angles", "--to", "all", "--map-file", "nesc-si", "--input", path, "--keep", "time",
                            "--fields", "time,alpha,beta,mu"])
        check(rc == 0 and not err, f"nesc-si: status {rc}: {err}")
        for r, row in zip(list(csv.reader(io.StringIO(out)))[1:], rows):
            psi, theta, phi = (math.degrees(float(row[NESC_SI.index(n)])) for n in
                               ("eulerAngle_rad_Yaw", "eulerAngle_rad_Pitch", "eulerAngle_rad_Roll"))
            want = expected_all(psi, theta, phi, 250, -10, 5)
            for g, w in zip(r[1:], [want[1], want[2], want[5]]):
                check(abs(float(g) - w) <= 1e-12 * max(1, abs(w)), f"nesc-si: {g} against {w}")

        # 3. --keep all: every input column unchanged
        text = ("time,note,psi,theta,phi,alpha,beta,raw\n"
                '239.89999389648438,"a, ""quoted"" note",30,10,20,5,2,7.155591674745665E-9\n'
                "0.1,plain,-0,1e-3,  2 ,5,2,+5\n"
                "0.2,,30,95,20,5,2,x\n")
        path = os.path.join(tmp, "keep.csv")
        with open(path, "w") as f:
            f.write(text)
        rc, out, err = run([tool, "angles", "--to", "path", "--input", path, "--keep", "all"])
        check(rc == 1, f"keep all: status {rc} (one bad row)")
        in_lines, out_lines = text.splitlines(), out.splitlines()
        check(len(out_lines) == len(in_lines), "keep all: a line for every line")
        for a, b in zip(in_lines, out_lines):
            check(b.startswith(a + ","), f"keep all: {b!r} does not start with {a!r}")
        ins, outs = list(csv.reader(io.StringIO(text))), list(csv.reader(io.StringIO(out)))
        for a, b in zip(ins, outs):
            check(b[:len(a)] == a, f"keep all: columns {b[:len(a)]} against {a}")
        check(outs[0][len(ins[0]):] == ["chi", "gamma", "mu"], f"keep all: result columns {outs[0]}")
    n = 1
    print(f"{n - (1 if failures else 0)} passed, {1 if failures else 0} failed")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
