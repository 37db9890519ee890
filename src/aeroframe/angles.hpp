// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// The three angle sets of flight mechanics (doc/conventions.md §3), in degrees.
//
//   Attitude  (psi, theta, phi)  body Euler angles,        T_b0 = Tx(phi) Ty(theta) Tz(psi)
//   Path      (chi, gamma, mu)   air-path angles,          T_a0 = Tx(mu)  Ty(gamma) Tz(chi)
//   Incidence (alpha, beta)      angle of attack/sideslip, T_ba = Ty(alpha) Tz(-beta)
//
// Canonical ranges: psi, chi, phi, mu, alpha in (-180, 180]; theta, gamma,
// beta in [-90, 90].  beta > 0 when the air velocity has a positive
// component along y_b (the relative wind comes from the right).
//
// The functions that take these sets accept any finite psi, chi, phi, mu,
// alpha (they are angles on a circle) and |theta|, |gamma|, |beta| up to
// 90 degrees and a slack of 1e-9 (pi/2 rad in degrees is
// 90.00000000000001); they throw Error for anything else.
#pragma once

namespace aeroframe {

struct Attitude {
  double psi;    ///< yaw / heading, degrees
  double theta;  ///< pitch, degrees, [-90, 90]
  double phi;    ///< roll, degrees
};

struct Path {
  double chi;    ///< track azimuth, degrees
  double gamma;  ///< flight-path angle, degrees, [-90, 90]
  double mu;     ///< bank angle about the air velocity, degrees
};

struct Incidence {
  double alpha;  ///< angle of attack, degrees
  double beta;   ///< sideslip, degrees, [-90, 90]
};

}  // namespace aeroframe
