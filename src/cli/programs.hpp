// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Other programs the CLI hands work to: gnuplot (--plot), rsvg-convert (draw).
#pragma once

#include <string>
#include <vector>

namespace aeroframe::cli {

/// The full path of an executable `name` on $PATH ("" when there is none).
std::string find_in_path(const std::string& name);

/// Runs `path` with `args` (argv[1...]), `input` on its standard input, its
/// output and messages ours.  @return its exit status (-1 when killed).
/// @throws Error when it cannot be started or its input cannot be written.
int run_with_input(const std::string& path, const std::vector<std::string>& args, const std::string& input);

}  // namespace aeroframe::cli
