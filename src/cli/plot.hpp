// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// --plot: the records of any command drawn by gnuplot, driven through a pipe.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "aeroframe/io/engine.hpp"
#include "app.hpp"

namespace aeroframe::cli {

/// Runs a command whose records go to gnuplot instead of standard output:
/// x is --plot-x or the one swept input, y the fields of --plot; a file
/// (--plot-output FILE.svg|FILE.png) or a text plot sized to the terminal
/// on standard output.  Returns the exit status; throws io::UsageError.
int run_plot(const io::Planner& plan, const std::vector<std::pair<std::string, std::string>>& values,
             io::RunOptions opt, const Globals& g, const std::string& title);

}  // namespace aeroframe::cli
