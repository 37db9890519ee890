// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Fuzzes the strict number parser: anything it accepts is finite, and the
// shortest formatting of it reads back to the same double.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "aeroframe/io/number.hpp"

using namespace aeroframe::io;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  double v = 0;
  const NumStatus st = parse_number(text, v);
  if (st != NumStatus::ok) {
    if (describe(st, text).empty()) std::abort();
    return 0;
  }
  if (!std::isfinite(v)) std::abort();
  char buf[max_number_chars];
  char* end = format_number(buf, v, 0);
  double w = 1;
  if (parse_number(std::string_view(buf, static_cast<std::size_t>(end - buf)), w) != NumStatus::ok) std::abort();
  if (!(w == v)) std::abort();  // -0 prints as 0: still equal
  end = format_number(buf, v, 1 + static_cast<int>(size % 17));
  if (parse_number(std::string_view(buf, static_cast<std::size_t>(end - buf)), w) != NumStatus::ok) std::abort();
  return 0;
}
