// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Other programs the CLI hands work to -- gnuplot (--plot), rsvg-convert
// (draw) -- and the files they write.
#pragma once

#include <string>
#include <vector>

namespace aeroframe::cli {

/// The full path of an executable `name` on $PATH ("" when there is none).
std::string find_in_path(const std::string& name);

/// The extension of the file name in `path`, lower case, without the dot
/// ("" when there is none): "svg" for "out/Turn.SVG".
std::string file_extension(const std::string& path);

/// A file that cannot be written is a usage error, before any row: its
/// directory must exist and be writable.
/// @throws io::UsageError naming `option`.
void check_output_directory(const std::string& option, const std::string& file);

/// A program started with its standard input from a pipe (to), and with
/// `capture` its standard output into one (from, else -1); its messages
/// are ours.
struct Child {
  int pid = 0;
  int to = -1, from = -1;
};
/// @throws Error when the pipes cannot be made or the program not started.
Child spawn(const std::string& path, const std::vector<std::string>& args, bool capture);
/// Waits for the program.  @return its exit status, -1 when it was killed.
int wait_for(int pid);

/// Runs `path` with `args` (argv[1...]), `input` on its standard input, its
/// output and messages ours (spawn, write, wait_for).  @return its exit status (-1 when killed).
/// @throws Error when it cannot be started or its input cannot be written.
int run_with_input(const std::string& path, const std::vector<std::string>& args, const std::string& input);

}  // namespace aeroframe::cli
