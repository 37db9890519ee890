// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/frames.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>
#include <string>
#include <utility>

#include "aeroframe/error.hpp"
#include "aeroframe/extended/forms.hpp"
#include "aeroframe/extended/rotation.hpp"
#include "aeroframe/extended/rounding.hpp"
#include "aeroframe/validate.hpp"

namespace aeroframe {

Frame parse_frame(std::string_view name) {
  std::string n(name);
  for (char& ch : n) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  for (const FrameName& f : frame_names)
    if (n == f.name) return f.frame;
  std::string valid;  // "0|earth|ned, b|body, ...": a group per frame
  for (std::size_t k = 0; k < frame_names.size(); ++k) {
    if (k) valid += frame_names[k].frame == frame_names[k - 1].frame ? "|" : ", ";
    valid.append(frame_names[k].name);
  }
  throw Error("unknown frame \"" + std::string(name) + "\" (" + valid + ")");
}

std::string_view symbol(Frame f) {
  static constexpr std::array<std::string_view, 4> s = {"0", "b", "i", "a"};
  return s[static_cast<int>(f)];
}

Mat3 T_b0(const Attitude& att) {
  FrameAngles k;
  k.attitude = att;
  return transfer(Frame::body, Frame::earth, k, 0);
}
Mat3 T_a0(const Path& path) {
  FrameAngles k;
  k.path = path;
  return transfer(Frame::aero, Frame::earth, k, 0);
}
Mat3 T_ba(const Incidence& inc) {
  FrameAngles k;
  k.alpha = inc.alpha;
  k.beta = inc.beta;
  return transfer(Frame::body, Frame::aero, k, 0);
}
Mat3 T_ia(double beta) {
  detail::check_pitch(beta, "beta");
  return Tz(-beta);
}
Mat3 T_bi(double alpha) {
  detail::check_finite(alpha, "alpha");
  return Ty(alpha);
}

namespace {

// ---- the cycle, derived from frame_edges

constexpr int node(Frame f) { return static_cast<int>(f); }

constexpr bool edges_are_the_cycle() {
  for (int e = 0; e < 4; ++e) {
    const FrameEdge& E = frame_edges[static_cast<std::size_t>(e)];
    const int a = node(E.to), b = node(E.from), next = (e + 1) % 4;
    if (!((a == e && b == next) || (a == next && b == e))) return false;
    // a three-angle edge is Tx(a3) Ty(a2) Tz(a1) with + signs: zyx_matrix forms it
    if (E.count == 3)
      for (int r = 0; r < 3; ++r)
        if (E.rotations[static_cast<std::size_t>(r)].axis != static_cast<Axis>(r) ||
            E.rotations[static_cast<std::size_t>(r)].sign != 1)
          return false;
    if (E.count != 1 && E.count != 3) return false;
  }
  return true;
}
static_assert(edges_are_the_cycle(), "frame_edges must be the cycle 0 -> b -> i -> a -> 0, edge e at frame e");

// Whether walking edge e forward round the cycle (frame e -> frame e+1)
// goes along its (from -> to): then the step's matrix is the edge's own,
// else its transpose.
constexpr bool along(int e) { return node(frame_edges[static_cast<std::size_t>(e)].from) == e; }

bool edge_known(int e, const FrameAngles& k) {
  switch (frame_edges[static_cast<std::size_t>(e)].angles) {
    case EdgeAngles::attitude: return k.attitude.has_value() || k.T_b0.has_value();
    case EdgeAngles::alpha: return k.alpha.has_value();
    case EdgeAngles::beta: return k.beta.has_value();
    default: return k.path.has_value();
  }
}

double angle_of(std::string_view name, const FrameAngles& k) {
  if (name == "psi") return k.attitude->psi;
  if (name == "theta") return k.attitude->theta;
  if (name == "phi") return k.attitude->phi;
  if (name == "chi") return k.path->chi;
  if (name == "gamma") return k.path->gamma;
  if (name == "mu") return k.path->mu;
  return name == "alpha" ? *k.alpha : *k.beta;
}

// The edges walked from `from` to `to` going forward (+1) or backward (-1):
// at most three of the four, kept in place (transfer runs once per row).
struct Walk {
  std::array<int, 4> edge{};
  int count = 0;
  int names = 0;  // how many angles the walk needs
  int dir = +1;
};

Walk walk(int from, int to, int dir) {
  Walk w;
  w.dir = dir;
  for (int n = from; n != to; n = (n + dir + 4) % 4) {
    const int e = dir > 0 ? n : (n + 3) % 4;
    w.edge[static_cast<std::size_t>(w.count++)] = e;
    w.names += frame_edges[static_cast<std::size_t>(e)].count;
  }
  return w;
}

// The two ways, the one with fewer angles first; forward first on a tie.
// transfer, transfer_needs and transfer_chain all choose through this.
std::array<Walk, 2> ways(Frame from, Frame to) {
  std::array<Walk, 2> w = {walk(node(from), node(to), +1), walk(node(from), node(to), -1)};
  if (w[1].names < w[0].names) std::swap(w[0], w[1]);
  return w;
}

// The rotations of edge e walked in direction dir, leftmost first.
void append_rotations(int e, int dir, std::vector<ElementaryRotation>& out) {
  const FrameEdge& E = frame_edges[static_cast<std::size_t>(e)];
  std::vector<ElementaryRotation> r(E.rotations.begin(), E.rotations.begin() + E.count);
  if ((dir > 0) != along(e)) {  // against (from -> to): the transpose, factors reversed and angles negated
    std::reverse(r.begin(), r.end());
    for (auto& x : r) x.sign = -x.sign;
  }
  out.insert(out.begin(), r.begin(), r.end());  // the first edge walked is rightmost
}

// The turns of the edges first..last - 1 of a walk whose angles are known:
// each edge walked against its (from -> to) is its transpose (factors
// reversed, angles negated), and the first edge walked is rightmost.
Turns walk_turns(const Walk& w, const FrameAngles& k, int first = 0, int last = -1) {
  std::vector<ElementaryRotation> chain;
  for (int i = first; i < (last < 0 ? w.count : last); ++i)
    append_rotations(w.edge[static_cast<std::size_t>(i)], w.dir, chain);
  Turns t;
  for (const ElementaryRotation& r : chain) t.push(r.axis, r.sign < 0 ? -angle_of(r.angle, k) : angle_of(r.angle, k));
  return t;
}

// Where the walk goes through the attitude edge given as k.T_b0, or -1.
int through_T_b0(const Walk& w, const FrameAngles& k) {
  if (!k.T_b0) return -1;
  for (int i = 0; i < w.count; ++i)
    if (frame_edges[static_cast<std::size_t>(w.edge[static_cast<std::size_t>(i)])].angles == EdgeAngles::attitude)
      return i;
  return -1;
}

// The rotation of a walk: its turns, or the turns of the edges walked after
// T_b0 (on the left), T_b0 (transposed when walked from b to 0), and the
// turns of those walked before it (on the right).
GivenRotation walk_rotation(const Walk& w, const FrameAngles& k, const Units& units) {
  const int at = through_T_b0(w, k);
  if (at < 0) return GivenRotation(walk_turns(w, k), units);
  const int e = w.edge[static_cast<std::size_t>(at)];
  const bool transposed = (w.dir > 0) != along(e);
  return GivenRotation::product(walk_turns(w, k, at + 1), *k.T_b0, transposed, walk_turns(w, k, 0, at), units);
}

std::vector<std::string_view> needs_of(const Walk& w) {
  std::vector<std::string_view> names;
  for (int k = 0; k < w.count; ++k) {
    const FrameEdge& E = frame_edges[static_cast<std::size_t>(w.edge[static_cast<std::size_t>(k)])];
    // in the edge's order of frame_angle_names: psi theta phi, not phi theta psi
    for (int r = E.count - 1; r >= 0; --r) names.push_back(E.rotations[static_cast<std::size_t>(r)].angle);
  }
  return names;
}

void check_known(const FrameAngles& k, AngleUnit u) {
  if (k.attitude && k.T_b0) throw Error("the attitude is given twice: as psi theta phi and as the rotation T_b0");
  if (k.T_b0 && k.T_b0->units().in != u)
    throw Error(std::string("T_b0 takes its angles in ") + (u == AngleUnit::degrees ? "radians" : "degrees") +
                ", the other angles are in " + (u == AngleUnit::degrees ? "degrees" : "radians"));
  if (k.attitude) {
    detail::check_finite(k.attitude->psi, "psi");
    detail::check_pitch(k.attitude->theta, "theta", u);
    detail::check_finite(k.attitude->phi, "phi");
  }
  if (k.path) {
    detail::check_finite(k.path->chi, "chi");
    detail::check_pitch(k.path->gamma, "gamma", u);
    detail::check_finite(k.path->mu, "mu");
  }
  if (k.alpha) detail::check_finite(*k.alpha, "alpha");
  if (k.beta) detail::check_pitch(*k.beta, "beta", u);
}

}  // namespace

std::vector<std::vector<std::string_view>> transfer_needs(Frame to, Frame from) {
  if (to == from) return {};
  const auto w = ways(from, to);
  return {needs_of(w[0]), needs_of(w[1])};
}

std::vector<ElementaryRotation> transfer_chain(Frame to, Frame from, std::optional<Frame> via) {
  if (via && (*via == to || *via == from))
    throw Error("via " + std::string(symbol(*via)) + ": the way between two frames is through another one",
                Error::Parameter::via);
  if (to == from) return {};
  const auto w = ways(from, to);
  std::size_t k = 0;
  if (via) {  // the way whose nodes include via
    auto passes = [&](const Walk& x) {
      for (int n = (node(from) + x.dir + 4) % 4; n != node(to); n = (n + x.dir + 4) % 4)
        if (n == node(*via)) return true;
      return false;
    };
    k = passes(w[0]) ? 0 : 1;
  }
  std::vector<ElementaryRotation> chain;
  for (int i = 0; i < w[k].count; ++i) append_rotations(w[k].edge[static_cast<std::size_t>(i)], w[k].dir, chain);
  return chain;
}

namespace {

// The way transfer takes, after the checks of the angles and of the loop.
Walk transfer_way(Frame to, Frame from, const FrameAngles& known, double tol, AngleUnit unit) {
  check_known(known, unit);
  bool all = true;
  for (int e = 0; e < 4; ++e) all = all && edge_known(e, known);
  if (to != from && all) {
    Walk loop;  // 0 -> b -> i -> a -> 0
    loop.count = 4;
    loop.edge = {0, 1, 2, 3};
    const Mat3 loop_matrix =
        known.T_b0 ? walk_rotation(loop, known, {unit, unit, false}).matrix() : matrix(walk_turns(loop, known), unit);
    const double d = (loop_matrix - Mat3::Identity()).cwiseAbs().maxCoeff();
    if (d > tol) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "attitude, path and incidence disagree: T_0a T_ai T_ib T_b0 differs from I by %.3g, "
                    "more than the tolerance %.3g",
                    d, tol);
      throw Error(buf, Error::Parameter::tolerance);
    }
  }
  if (to == from) return Walk{};
  // The way with fewer angles first: the one a reader of the reference
  // expects (T_a0 from the path angles, not through b).
  for (const Walk& w : ways(from, to)) {
    bool ok = true;
    for (int i = 0; i < w.count; ++i) ok = ok && edge_known(w.edge[static_cast<std::size_t>(i)], known);
    if (ok) return w;
  }
  std::string msg = "T_";
  msg.append(symbol(to)).append(symbol(from)).append(" needs ");
  const auto needs = transfer_needs(to, from);
  for (std::size_t w = 0; w < needs.size(); ++w) {
    if (w) msg += ", or ";
    for (std::size_t n = 0; n < needs[w].size(); ++n) {
      if (n) msg += ' ';
      msg.append(needs[w][n]);
    }
  }
  throw Error(msg);
}

}  // namespace

Turns transfer_turns(Frame to, Frame from, const FrameAngles& known, double tol, AngleUnit unit) {
  const Walk w = transfer_way(to, from, known, tol, unit);
  if (through_T_b0(w, known) >= 0)
    throw Error("internal: T_" + std::string(symbol(to)) + std::string(symbol(from)) +
                " goes through the attitude given as a rotation, which transfer_rotation takes");
  return walk_turns(w, known);
}

GivenRotation transfer_rotation(Frame to, Frame from, const FrameAngles& known, double tol, const Units& units) {
  return walk_rotation(transfer_way(to, from, known, tol, units.in), known, units);
}

Mat3 transfer(Frame to, Frame from, const FrameAngles& known, double tol, AngleUnit unit) {
  const Walk w = transfer_way(to, from, known, tol, unit);
  if (through_T_b0(w, known) >= 0) return walk_rotation(w, known, {unit, unit, false}).matrix();
  return matrix(walk_turns(w, known), unit);
}

Vec3 resolve(const Vec3& v, Frame to, Frame from, const FrameAngles& known, double tol, AngleUnit unit) {
  detail::check_finite(v.x(), "x");
  detail::check_finite(v.y(), "y");
  detail::check_finite(v.z(), "z");
  const GivenRotation t = transfer_rotation(to, from, known, tol, {unit, unit, false});
  const auto r = extended::round_once<3>([&](auto zero) {
    using R = decltype(zero.v);
    const extended::M3<R> M = extended::matrix_of<R>(t);
    std::array<extended::Bounded<R>, 3> out;
    for (int i = 0; i < 3; ++i)
      out[static_cast<std::size_t>(i)] =
          (M(i, 0) * extended::Bounded<R>(v.x()) + M(i, 1) * extended::Bounded<R>(v.y())) +
          M(i, 2) * extended::Bounded<R>(v.z());
    return out;
  });
  return {r[0], r[1], r[2]};
}

}  // namespace aeroframe
