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

namespace aeroframe {

Frame parse_frame(std::string_view name) {
  std::string n(name);
  for (char& ch : n) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (n == "0" || n == "earth" || n == "ned") return Frame::earth;
  if (n == "b" || n == "body") return Frame::body;
  if (n == "a" || n == "aero" || n == "wind") return Frame::aero;
  if (n == "i" || n == "stability") return Frame::stability;
  throw Error("unknown frame \"" + std::string(name) +
              "\" (0|earth|ned, b|body, a|aero|wind, i|stability)");
}

std::string_view symbol(Frame f) {
  static constexpr std::array<std::string_view, 4> s = {"0", "b", "i", "a"};
  return s[static_cast<int>(f)];
}

Mat3 T_b0(const Attitude& att) { return detail::zyx_matrix(att.psi, att.theta, att.phi); }
Mat3 T_a0(const Path& path) { return detail::zyx_matrix(path.chi, path.gamma, path.mu); }
Mat3 T_ba(const Incidence& inc) { return Ty(inc.alpha) * Tz(-inc.beta); }
Mat3 T_ia(double beta) { return Tz(-beta); }
Mat3 T_bi(double alpha) { return Ty(alpha); }

namespace {

// Edge e of the cycle 0 -> b -> i -> a -> 0 goes from node e to node e+1
// (mod 4); its forward matrix is T_{next/this}.
constexpr std::array<std::array<std::string_view, 3>, 4> edge_angles = {{
    {"psi", "theta", "phi"},  // 0 -> b: T_b0
    {"alpha", "", ""},        // b -> i: T_ib = Ty(-alpha)
    {"beta", "", ""},         // i -> a: T_ai = Tz(beta)
    {"chi", "gamma", "mu"},   // a -> 0: T_0a
}};

bool edge_known(int e, const FrameAngles& k) {
  switch (e) {
    case 0: return k.attitude.has_value();
    case 1: return k.alpha.has_value();
    case 2: return k.beta.has_value();
    default: return k.path.has_value();
  }
}

Mat3 edge_forward(int e, const FrameAngles& k) {
  switch (e) {
    case 0: return T_b0(*k.attitude);
    case 1: return T_bi(*k.alpha).transpose();
    case 2: return T_ia(*k.beta).transpose();
    default: return T_a0(*k.path).transpose();
  }
}

// The edges walked from `from` to `to` going forward (+1) or backward (-1):
// at most three of the four, kept in place (transfer runs once per row).
struct Walk {
  std::array<int, 4> edge{};
  int count = 0;
  int names = 0;  // how many angles the walk needs
};

constexpr std::array<int, 4> edge_name_count = {3, 1, 1, 3};

Walk walk(int from, int to, int dir) {
  Walk w;
  for (int n = from; n != to; n = (n + dir + 4) % 4) {
    const int e = dir > 0 ? n : (n + 3) % 4;
    w.edge[w.count++] = e;
    w.names += edge_name_count[e];
  }
  return w;
}

std::vector<std::string_view> needs_of(const Walk& w) {
  std::vector<std::string_view> names;
  for (int k = 0; k < w.count; ++k)
    for (std::string_view n : edge_angles[w.edge[k]])
      if (!n.empty()) names.push_back(n);
  return names;
}

}  // namespace

std::vector<std::vector<std::string_view>> transfer_needs(Frame to, Frame from) {
  const int f = static_cast<int>(from), t = static_cast<int>(to);
  if (f == t) return {};
  Walk fw = walk(f, t, +1), bw = walk(f, t, -1);
  if (bw.names < fw.names) std::swap(fw, bw);
  return {needs_of(fw), needs_of(bw)};
}

std::vector<ElementaryRotation> transfer_chain(Frame to, Frame from, std::optional<Frame> via) {
  // each edge's forward matrix, leftmost factor first (see edge_forward)
  static const std::array<std::vector<ElementaryRotation>, 4> edges = {{
      {{Axis::x, "phi", 1}, {Axis::y, "theta", 1}, {Axis::z, "psi", 1}},  // T_b0
      {{Axis::y, "alpha", -1}},                                           // T_ib = Ty(-alpha)
      {{Axis::z, "beta", 1}},                                             // T_ai = Tz(beta)
      {{Axis::z, "chi", -1}, {Axis::y, "gamma", -1}, {Axis::x, "mu", -1}},  // T_0a = T_a0^T
  }};
  const int f = static_cast<int>(from), t = static_cast<int>(to);
  if (via && (*via == to || *via == from))
    throw Error("--via " + std::string(symbol(*via)) + ": the way between two frames is through another one");
  if (f == t) return {};
  Walk ways[2] = {walk(f, t, +1), walk(f, t, -1)};
  int dirs[2] = {+1, -1};
  if (ways[1].names < ways[0].names) {
    std::swap(ways[0], ways[1]);
    std::swap(dirs[0], dirs[1]);
  }
  int k = 0;
  if (via) {  // the way whose nodes include via
    auto passes = [&](int d) {
      for (int n = (f + d + 4) % 4; n != t; n = (n + d + 4) % 4)
        if (n == static_cast<int>(*via)) return true;
      return false;
    };
    k = passes(dirs[0]) ? 0 : 1;
  }
  const Walk& w = ways[k];
  std::vector<ElementaryRotation> chain;  // built right to left: the first edge walked is rightmost
  for (int i = 0; i < w.count; ++i) {
    std::vector<ElementaryRotation> e = edges[static_cast<std::size_t>(w.edge[i])];
    if (dirs[k] < 0) {  // backwards: the transpose, factors reversed and angles negated
      std::reverse(e.begin(), e.end());
      for (auto& r : e) r.sign = -r.sign;
    }
    chain.insert(chain.begin(), e.begin(), e.end());
  }
  return chain;
}

Mat3 transfer(Frame to, Frame from, const FrameAngles& known, double tol) {
  const int f = static_cast<int>(from), t = static_cast<int>(to);
  if (f == t) return Mat3::Identity();
  bool all = true;
  for (int e = 0; e < 4; ++e) all = all && edge_known(e, known);
  if (all) {
    Mat3 loop = Mat3::Identity();
    for (int e = 0; e < 4; ++e) loop = edge_forward(e, known) * loop;
    const double d = (loop - Mat3::Identity()).cwiseAbs().maxCoeff();
    if (d > tol) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "attitude, path and incidence disagree: T_0a T_ai T_ib T_b0 differs from I by %.3g "
                    "(> --tol %.3g)",
                    d, tol);
      throw Error(buf);
    }
  }
  // The way with fewer angles first: fewer elementary products, and the one a
  // reader of the reference expects (T_a0 from the path angles, not through b).
  Walk ways[2] = {walk(f, t, +1), walk(f, t, -1)};
  int dirs[2] = {+1, -1};
  if (ways[1].names < ways[0].names) {
    std::swap(ways[0], ways[1]);
    std::swap(dirs[0], dirs[1]);
  }
  for (int k = 0; k < 2; ++k) {
    const Walk& w = ways[k];
    bool ok = true;
    for (int i = 0; i < w.count; ++i) ok = ok && edge_known(w.edge[i], known);
    if (!ok) continue;
    Mat3 T = edge_forward(w.edge[0], known);
    if (dirs[k] < 0) T.transposeInPlace();
    for (int i = 1; i < w.count; ++i)
      T = (dirs[k] > 0 ? edge_forward(w.edge[i], known) : edge_forward(w.edge[i], known).transpose()) * T;
    return T;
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

}  // namespace aeroframe
