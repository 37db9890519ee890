// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Fuzzes START:STOP:STEP: an accepted sweep has 1 to max_sweep_rows finite
// values, starts at START and, when it lands, ends at STOP exactly.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "aeroframe/error.hpp"
#include "aeroframe/io/sweep.hpp"

using namespace aeroframe::io;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const Sweep s = parse_sweep(text);
    if (s.count < 1 || s.count > max_sweep_rows) std::abort();
    if (s.at(0) != s.start) std::abort();
    const double last = s.at(s.count - 1);
    if (!std::isfinite(last)) std::abort();
    if (s.lands && last != s.stop) std::abort();
    if (s.count > 1 && !std::isfinite(s.at(s.count / 2))) std::abort();
  } catch (const aeroframe::Error& e) {
    if (std::string_view(e.what()).empty()) std::abort();
  }
  return 0;
}
