// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// The named frames and the transfer matrix between any two of them
// (reference §1 and §3).
//
// The four frames form one cycle of elementary transfers:
//
//        T_b0 (attitude psi theta phi)
//    0 ------------------------------ b
//    |                                |
//    | T_a0 (path chi gamma mu)       | T_bi = Ty(alpha)
//    |                                |
//    a ------------------------------ i
//        T_ia = Tz(-beta)
//
// so T_ba = T_bi T_ia = Ty(alpha) Tz(-beta).  Between two frames there are
// exactly two ways round the cycle; `transfer` takes the one whose angles
// are known, and when both are known it checks that they agree.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "aeroframe/angles.hpp"
#include "aeroframe/rotation.hpp"

namespace aeroframe {

enum class Frame { earth = 0, body = 1, stability = 2, aero = 3 };

/// "0", "earth", "ned" -> earth; "b", "body"; "a", "aero", "wind"; "i",
/// "stability".  Case-insensitive.  Throws Error for any other name.
Frame parse_frame(std::string_view name);
/// The one-character symbol: "0", "b", "i", "a".
std::string_view symbol(Frame f);

Mat3 T_b0(const Attitude& att);   ///< Tx(phi) Ty(theta) Tz(psi)
Mat3 T_a0(const Path& path);      ///< Tx(mu) Ty(gamma) Tz(chi)
Mat3 T_ba(const Incidence& inc);  ///< Ty(alpha) Tz(-beta)
Mat3 T_ia(double beta);           ///< Tz(-beta): aerodynamic -> stability
Mat3 T_bi(double alpha);          ///< Ty(alpha): stability -> body

/// What is known of the angles on the cycle.  alpha and beta are separate
/// because the stability frame needs only one of them.
struct FrameAngles {
  std::optional<Attitude> attitude;
  std::optional<Path> path;
  std::optional<double> alpha;
  std::optional<double> beta;
};

/// The names of the angles that each way from `from` to `to` needs, the
/// shorter way first (empty when to == from).  E.g. a/0: {chi gamma mu} and
/// {psi theta phi alpha beta}.
std::vector<std::vector<std::string_view>> transfer_needs(Frame to, Frame from);

/// One elementary rotation of a chain: T_axis(sign * angle).
struct ElementaryRotation {
  Axis axis;
  std::string_view angle;  ///< psi theta phi chi gamma mu alpha beta
  int sign;                ///< +1 or -1
};

/// T_{to/from} as the product of elementary rotations along one way round
/// the cycle, leftmost factor first: b/0 is Tx(phi) Ty(theta) Tz(psi), b/a
/// is Ty(alpha) Tz(-beta), 0/b is Tz(-psi) Ty(-theta) Tx(-phi).  The way is
/// the one with fewer angles, or the one through `via`; empty when
/// to == from.  Throws Error when via is to or from.
std::vector<ElementaryRotation> transfer_chain(Frame to, Frame from, std::optional<Frame> via = std::nullopt);

/// T_{to/from}.  Throws Error naming the missing angles when neither way is
/// known, or giving the disagreement when both are known and the loop
/// T_0a T_ai T_ib T_b0 differs from the identity by more than tol.
Mat3 transfer(Frame to, Frame from, const FrameAngles& known, double tol);

}  // namespace aeroframe
