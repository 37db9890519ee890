// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// The named frames and the transfer matrix between any two of them
// (doc/conventions.md §1 and §3).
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
// are known, and when both are known it checks that they agree.  The cycle
// is written once, in `frame_edges`; everything else here walks it.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "aeroframe/angles.hpp"
#include "aeroframe/given_rotation.hpp"
#include "aeroframe/rotation.hpp"

namespace aeroframe {

/// The four frames.  The values are the positions on the cycle
/// 0 -> b -> i -> a -> 0 (edge e of frame_edges joins frame e and frame
/// e + 1 mod 4): walking the cycle is counting modulo 4, so the order must
/// not change.  They also index symbol().
enum class Frame { earth = 0, body = 1, stability = 2, aero = 3 };

/// A name of a frame, as parse_frame accepts it.
struct FrameName {
  std::string_view name;  ///< lower case
  Frame frame;
};

/// Every accepted frame name, grouped by frame: 0 earth ned, b body, a aero
/// wind, i stability (the order of the error message of parse_frame, not of
/// the enum).  The first name of each group is the frame's symbol.  For a
/// program to list or complete the names.
inline constexpr std::array<FrameName, 10> frame_names = {{
    {"0", Frame::earth},
    {"earth", Frame::earth},
    {"ned", Frame::earth},
    {"b", Frame::body},
    {"body", Frame::body},
    {"a", Frame::aero},
    {"aero", Frame::aero},
    {"wind", Frame::aero},
    {"i", Frame::stability},
    {"stability", Frame::stability},
}};

/// @param name one of frame_names, in any case.
/// @return the frame it names.
/// @throws Error for any other name; the message lists the valid ones.
Frame parse_frame(std::string_view name);

/// @return the one-character symbol of f: "0", "b", "i" or "a", as in T_b0.
std::string_view symbol(Frame f);

/// The eight angles of the cycle in this fixed order: the attitude (psi
/// theta phi), the path (chi gamma mu), then alpha and beta.  Programs that
/// read the angles of a transfer by name use this order for their slots.
inline constexpr std::array<std::string_view, 8> frame_angle_names = {"psi", "theta", "phi", "chi",
                                                                     "gamma", "mu", "alpha", "beta"};

/// The transfer matrices of the cycle's edges, as the reference writes them.
/// @param att the attitude: psi, phi any value (degrees); |theta| <= 90.
/// @return T_b0 = Tx(phi) Ty(theta) Tz(psi).
/// @throws Error when an angle is not finite or |theta| > 90 (+1e-9).
Mat3 T_b0(const Attitude& att);
/// @param path chi, mu any value; |gamma| <= 90 (degrees).
/// @return T_a0 = Tx(mu) Ty(gamma) Tz(chi).
/// @throws Error when an angle is not finite or |gamma| > 90 (+1e-9).
Mat3 T_a0(const Path& path);
/// @param inc alpha any value; |beta| <= 90 (degrees).
/// @return T_ba = Ty(alpha) Tz(-beta).
/// @throws Error when an angle is not finite or |beta| > 90 (+1e-9).
Mat3 T_ba(const Incidence& inc);
/// @param beta sideslip, |beta| <= 90 degrees.
/// @return T_ia = Tz(-beta): aerodynamic -> stability.
/// @throws Error when beta is not finite or |beta| > 90 (+1e-9).
Mat3 T_ia(double beta);
/// @param alpha angle of attack, degrees, any finite value.
/// @return T_bi = Ty(alpha): stability -> body.
/// @throws Error when alpha is not finite.
Mat3 T_bi(double alpha);

/// What is known of the angles on the cycle.  alpha and beta are separate
/// because the stability frame needs only one of them.
struct FrameAngles {
  std::optional<Attitude> attitude;
  std::optional<Path> path;
  std::optional<double> alpha;
  std::optional<double> beta;
  /// The attitude as a rotation in another form (a quaternion, a matrix, an
  /// axis-angle, a rotation vector), in place of `attitude`: a transfer
  /// through it is evaluated from the rotation as it was given
  /// (transfer_rotation), not from its rounded angles.  Last, so that
  /// {attitude, path, alpha, beta} reads as it did.
  std::optional<GivenRotation> T_b0{};
};

/// One elementary rotation of a chain: T_axis(sign * angle).
struct ElementaryRotation {
  Axis axis;
  std::string_view angle;  ///< one of frame_angle_names
  int sign;                ///< +1 or -1
};

/// Which member of FrameAngles an edge needs.
enum class EdgeAngles { attitude, alpha, beta, path };

/// One edge of the cycle: the matrix T_{to/from} as the reference names and
/// writes it (T_b0, T_bi, T_ia, T_a0), a product of elementary rotations.
struct FrameEdge {
  Frame to, from;
  EdgeAngles angles;
  std::array<ElementaryRotation, 3> rotations;  ///< leftmost factor first
  int count;                                    ///< how many of `rotations` are used
};

/// The cycle.  Edge e joins frame e and frame e + 1 (mod 4); the matrix of
/// an edge walked against its (to, from) is its transpose.
inline constexpr std::array<FrameEdge, 4> frame_edges = {{
    {Frame::body, Frame::earth, EdgeAngles::attitude,
     {{{Axis::x, "phi", 1}, {Axis::y, "theta", 1}, {Axis::z, "psi", 1}}}, 3},  // T_b0
    {Frame::body, Frame::stability, EdgeAngles::alpha, {{{Axis::y, "alpha", 1}}}, 1},  // T_bi
    {Frame::stability, Frame::aero, EdgeAngles::beta, {{{Axis::z, "beta", -1}}}, 1},   // T_ia
    {Frame::aero, Frame::earth, EdgeAngles::path,
     {{{Axis::x, "mu", 1}, {Axis::y, "gamma", 1}, {Axis::z, "chi", 1}}}, 3},  // T_a0
}};

/// The angles each way round the cycle from `from` to `to` needs.
/// @return the names (of frame_angle_names) of the two ways, the one with
///   fewer angles first (forward round the cycle when they tie); empty when
///   to == from.  E.g. a/0: {chi gamma mu} and {psi theta phi alpha beta}.
std::vector<std::vector<std::string_view>> transfer_needs(Frame to, Frame from);

/// T_{to/from} as the product of elementary rotations along one way round
/// the cycle: b/0 is Tx(phi) Ty(theta) Tz(psi), b/a is Ty(alpha) Tz(-beta),
/// 0/b is Tz(-psi) Ty(-theta) Tx(-phi).
/// @param to, from the frames.
/// @param via a frame on the way wanted; without it, the way with fewer
///   angles (the first of transfer_needs).
/// @return the rotations, leftmost factor first; empty when to == from.
/// @throws Error (Parameter::via) when via is to or from.
std::vector<ElementaryRotation> transfer_chain(Frame to, Frame from, std::optional<Frame> via = std::nullopt);

/// T_{to/from}, from the first way of transfer_needs whose angles are all
/// known.  The product is formed edge by edge from `from`, each new factor
/// on the left.
/// @param known the angles (degrees, or `unit`): every one given must be
///   finite, and |theta|, |gamma|, |beta| <= 90 degrees (+1e-9), whether the
///   way uses it or not; the attitude as angles or as T_b0, not both.
/// @param tol when every angle is known, the largest element of
///   T_0a T_ai T_ib T_b0 - I accepted (the sets must describe one state).
/// @return T_{to/from}, each element the double nearest its exact value;
///   the identity when to == from.
/// @throws Error naming the missing angles when neither way is known;
///   Error (Parameter::tolerance) giving the disagreement when the loop
///   differs from I by more than tol; Error for an angle out of its domain.
/// @param unit the unit of the angles in `known`.
Mat3 transfer(Frame to, Frame from, const FrameAngles& known, double tol, AngleUnit unit = AngleUnit::degrees);

/// The same rotation as transfer, as its elementary turns (rotation.hpp), for
/// its other forms (Euler angles, quaternion) evaluated from the angles.
/// The turns hold the angles as given, in `unit` (whoever evaluates them
/// takes that unit: matrix(t, unit), GivenRotation(t, units)).
/// @throws Error as transfer does, and when the way taken goes through
///   known.T_b0, which is no turns (transfer_rotation takes it).
Turns transfer_turns(Frame to, Frame from, const FrameAngles& known, double tol, AngleUnit unit = AngleUnit::degrees);

/// The same rotation as transfer, as a GivenRotation: its turns, or the
/// product of turns and known.T_b0 (T_a0 = Tz(beta) Ty(-alpha) T_b0), each
/// of its forms evaluated from what was given and rounded once.
/// @param units units.in: of the angles in `known`, and of known.T_b0's
///   (T_b0.units().in must be the same); units.out: of the angles the
///   GivenRotation's methods return.
/// @throws Error as transfer does, and when T_b0's unit is not units.in.
GivenRotation transfer_rotation(Frame to, Frame from, const FrameAngles& known, double tol, const Units& units = {});

/// A vector resolved in another frame: v_to = T_{to/from} v_from.
/// @param v the components in `from` (any unit; finite).
/// @param unit the unit of the angles in `known`.
/// @return T_{to/from} v, each component the double nearest its exact value.
/// @throws Error as transfer does, and when a component of v is not finite.
Vec3 resolve(const Vec3& v, Frame to, Frame from, const FrameAngles& known, double tol,
             AngleUnit unit = AngleUnit::degrees);

}  // namespace aeroframe
