// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Values given on the command line: a number, or a sweep START:STOP:STEP.
//
// A sweep is inclusive of STOP when STOP is reached to within 1e-9 steps,
// and its i-th value is START + i*STEP computed afresh (no drift from
// repeated addition), the last one being STOP itself.  STEP = 0, a STEP
// that leads away from STOP, and more than `max_rows` values are errors.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace aeroframe::io {

struct Sweep {
  double start = 0, stop = 0, step = 0;
  std::uint64_t count = 1;  ///< number of values, >= 1
  bool lands = false;       ///< the last value is STOP exactly

  double at(std::uint64_t i) const;
};

/// Most rows a command line may ask for (product of all its sweeps).
inline constexpr std::uint64_t max_sweep_rows = 100'000'000;

/// True when text has the shape of a sweep (contains ':').
bool is_sweep(std::string_view text);

/// Parses START:STOP:STEP; throws aeroframe::Error saying what is wrong.
Sweep parse_sweep(std::string_view text);

/// "warning: sweep 0:1:0.3 does not reach STOP: its last value is 0.9" when
/// STOP is not on the grid, else "".
std::string off_grid(std::string_view text, const Sweep& s);

/// Parses a constant; throws aeroframe::Error saying what is wrong.
double parse_constant(std::string_view text);

}  // namespace aeroframe::io
