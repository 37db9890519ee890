// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/validate.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>

#include "aeroframe/error.hpp"

namespace aeroframe::detail {

namespace {

// The shortest %g form that reads back as x (at most 17 digits).
std::string shortest(double x) {
  char buf[32];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  return buf;
}

}  // namespace

void throw_not_finite(const char* name) { throw Error(std::string(name) + " is not a finite number"); }

void throw_out_of_range(const char* name, double value, AngleUnit unit) {
  if (!std::isfinite(value)) throw_not_finite(name);
  const std::string n(name);
  throw Error(n + " = " + shortest(value) + " is out of range: |" + n + "| must be at most " +
              (unit == AngleUnit::radians ? "pi/2 rad" : "90 degrees"));
}

}  // namespace aeroframe::detail
