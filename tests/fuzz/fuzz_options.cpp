// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Fuzzes the values of the numeric options through CLI11 as the tool parses
// them (number_option.hpp, the same ranges and types as app.cpp): a value
// that is accepted is finite, in range, whole where asked, and the very
// value the data parser reads from the same text.  (Numbers and sweeps of
// the inputs have their own targets: fuzz_number, fuzz_sweep.)
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "aeroframe/io/number.hpp"
#include "../../src/cli/number_option.hpp"

using namespace aeroframe;

namespace {

template <class T>
void check(const std::string& text, cli::NumberRange range) {
  CLI::App app;
  T value{};
  app.add_option("--opt", value)->transform(cli::number_in(range));
  try {
    app.parse(std::vector<std::string>{text, "--opt"});  // CLI11 takes them reversed
  } catch (const CLI::ParseError&) {
    return;  // refused: fine, whatever it was
  }
  const double v = static_cast<double>(value);
  if (!std::isfinite(v) || v < range.lo || v > range.hi) std::abort();
  if (range.integer && v != std::floor(v)) std::abort();
  double parsed = 0;
  if (io::parse_number(text, parsed) != io::NumStatus::ok) std::abort();  // accepted only in the syntax of data
  if (parsed != v) std::abort();                                           // and read as the same value
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  switch (data[0] % 4) {
    case 0: check<int>(text, cli::precision_range); break;
    case 1: check<int>(text, cli::threads_range); break;
    case 2: check<std::uint64_t>(text, cli::line_offset_range); break;
    default: check<double>(text, cli::tol_range); break;
  }
  return 0;
}
