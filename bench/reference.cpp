// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// The single-purpose baseline of bench/run: attitude + incidence -> path
// angles, CSV in (psi,theta,phi,alpha,beta with a header), CSV out
// (chi,gamma,mu), written the way a careful programmer would write this one
// job: 1 MiB chunked reads, std::from_chars, the formulas expanded by hand,
// fmt into a reused buffer, one write(2) per 1 MiB.  No error handling
// beyond stopping at the first bad line: it is a yardstick, not a tool.
#include <fmt/compile.h>
#include <fmt/format.h>
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

namespace {

constexpr double deg = std::numbers::pi / 180;

struct Out {
  std::vector<char> buf = std::vector<char>(1 << 20);
  std::size_t n = 0;
  void flush() {
    for (std::size_t o = 0; o < n;) {
      const ssize_t w = ::write(1, buf.data() + o, n - o);
      if (w <= 0) std::exit(1);
      o += static_cast<std::size_t>(w);
    }
    n = 0;
  }
  void room(std::size_t k) {
    if (n + k > buf.size()) flush();
  }
};

// chi, gamma, mu of T_a0 = T_ab T_b0, as the zyx angles of that matrix.
void path(const double* in, double* out) {
  double sps, cps, st, ct, sph, cph, sa, ca, sb, cb;
  sincos(in[0] * deg, &sps, &cps);
  sincos(in[1] * deg, &st, &ct);
  sincos(in[2] * deg, &sph, &cph);
  sincos(in[3] * deg, &sa, &ca);
  sincos(in[4] * deg, &sb, &cb);
  // T_b0 rows
  const double b[3][3] = {{ct * cps, ct * sps, -st},
                          {sph * st * cps - cph * sps, sph * st * sps + cph * cps, sph * ct},
                          {cph * st * cps + sph * sps, cph * st * sps - sph * cps, cph * ct}};
  // T_ab = T_ba^T = [ca cb, sb, sa cb; -ca sb, cb, -sa sb; -sa, 0, ca]
  const double ab[3][3] = {{ca * cb, sb, sa * cb}, {-ca * sb, cb, -sa * sb}, {-sa, 0, ca}};
  double a[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a[i][j] = ab[i][0] * b[0][j] + ab[i][1] * b[1][j] + ab[i][2] * b[2][j];
  out[0] = std::atan2(a[0][1], a[0][0]) / deg;
  out[1] = std::atan2(-a[0][2], std::hypot(a[0][0], a[0][1])) / deg;
  out[2] = std::atan2(a[1][2], a[2][2]) / deg;
}

}  // namespace

int main() {
  std::vector<char> in(1 << 20);
  std::size_t have = 0;
  bool header = true, eof = false;
  Out out;
  const char head[] = "chi,gamma,mu\n";
  std::memcpy(out.buf.data(), head, sizeof head - 1);
  out.n = sizeof head - 1;
  while (!eof) {
    const ssize_t r = ::read(0, in.data() + have, in.size() - have);
    if (r <= 0) eof = true;
    else have += static_cast<std::size_t>(r);
    char* p = in.data();
    char* end = in.data() + have;
    for (;;) {
      char* nl = static_cast<char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
      if (!nl) {
        if (!eof || p == end) break;
        nl = end;  // last line without a newline
      }
      if (header) {
        header = false;
      } else if (nl > p) {
        double v[5], o[3];
        const char* q = p;
        for (int k = 0; k < 5; ++k) {
          const auto res = std::from_chars(q, nl, v[k]);
          if (res.ec != std::errc()) return 1;
          q = res.ptr + 1;
        }
        path(v, o);
        out.room(100);
        char* w = out.buf.data() + out.n;
        w = fmt::format_to(w, FMT_COMPILE("{},{},{}\n"), o[0], o[1], o[2]);
        out.n = static_cast<std::size_t>(w - out.buf.data());
      }
      if (nl == end) {
        p = end;
        break;
      }
      p = nl + 1;
    }
    have = static_cast<std::size_t>(end - p);
    std::memmove(in.data(), p, have);
  }
  out.flush();
}
