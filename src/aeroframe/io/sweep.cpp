// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/io/sweep.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "aeroframe/error.hpp"
#include "aeroframe/io/number.hpp"

namespace aeroframe::io {

double Sweep::at(std::uint64_t i) const {
  if (lands && i + 1 == count) return stop;
  const double d = static_cast<double>(i) * step;
  if (std::isfinite(d)) return start + d;
  return std::fma(static_cast<double>(i), step, start);  // i step alone overflows (-1e308:1e308:1e307)
}

bool is_sweep(std::string_view text) { return text.find(':') != std::string_view::npos; }

double parse_constant(std::string_view text) {
  double v = 0;
  const NumStatus st = parse_number(text, v);
  if (st != NumStatus::ok) throw Error(describe(st, text));
  return v;
}

Sweep parse_sweep(std::string_view text) {
  const auto c1 = text.find(':');
  const auto c2 = text.find(':', c1 + 1);
  if (c2 == std::string_view::npos || text.find(':', c2 + 1) != std::string_view::npos)
    throw Error("a sweep is START:STOP:STEP, not " + quote(text));
  const char* part[3] = {"START", "STOP", "STEP"};
  const std::string_view piece[3] = {text.substr(0, c1), text.substr(c1 + 1, c2 - c1 - 1), text.substr(c2 + 1)};
  double v[3];
  for (int k = 0; k < 3; ++k) {
    const NumStatus st = parse_number(piece[k], v[k]);
    if (st != NumStatus::ok) throw Error(fmt::format("sweep {}: {}", part[k], describe(st, piece[k])));
  }
  Sweep s;
  s.start = v[0];
  s.stop = v[1];
  s.step = v[2];
  if (s.step == 0) throw Error("sweep " + std::string(text) + ": STEP is 0");
  // a step too small to move from START would repeat values
  if (s.start + s.step == s.start || s.stop - s.step == s.stop)
    throw Error(fmt::format("sweep {}: STEP {} is below the spacing of the doubles near START and STOP (the values "
                            "would repeat)",
                            text, piece[2]));
  // the number of steps to STOP, without overflow (-1e308:1e308:1e307 is 21 values)
  double q = (s.stop - s.start) / s.step;
  if (!std::isfinite(q)) q = s.stop / s.step - s.start / s.step;
  if (!std::isfinite(q)) throw Error("sweep " + std::string(text) + ": too many values");
  if (q < -1e-9)
    throw Error("sweep " + std::string(text) + ": STEP " + std::string(piece[2]) + " leads away from STOP");
  const double n = std::floor(q + 1e-9);
  if (n + 1 > static_cast<double>(max_sweep_rows))
    throw Error(fmt::format("sweep {} has {:.0f} values, more than the limit of {}", text, n + 1, max_sweep_rows));
  s.count = static_cast<std::uint64_t>(n) + 1;
  // STOP is the last value when it is reached to within 1e-9 steps; with
  // no step taken, only if it is START (0:30:1e80 is the single value 0)
  s.lands = std::fabs(q - n) <= 1e-9 && (n >= 1 || s.stop == s.start);
  return s;
}

std::string off_grid(std::string_view text, const Sweep& s) {
  if (s.lands || s.start == s.stop) return {};
  return fmt::format("warning: sweep {} does not reach STOP: its last value is {}", text, s.at(s.count - 1));
}

}  // namespace aeroframe::io
