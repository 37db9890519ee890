// CLI11 wiring shared by every command: the global options, numeric value
// options (numbers or sweeps), and the run of a command on the row engine.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "aeroframe/io/engine.hpp"

namespace aeroframe::cli {

/// Options every command takes (they may stand before or after it).
struct Globals {
  std::string format = "auto";
  int precision = 0;
  std::string fields;
  std::string on_error = "record";
  std::string units = "deg";
  std::string heading = "180";
  std::string input;
  std::string input_format = "auto";
  std::string columns;
  bool no_header = false;
  double tol = 1e-9;
  std::string gimbal = "zero-last";
};

/// One subcommand: its numeric options and how it makes its spec.
struct Command {
  CLI::App* app = nullptr;
  std::map<const CLI::Option*, std::string> value_names;  ///< option -> input name
  std::map<std::string, std::string> storage;             ///< input name -> text
  /// Values that do not come from --NAME options (matrix's positional angles).
  std::function<std::vector<std::pair<std::string, std::string>>()> extra_values;
  /// Builds the planner once the command line is parsed.
  std::function<io::Planner(const Globals&)> planner;
};

/// Adds --NAME (a number, or START:STOP:STEP) to the "Inputs" group.  The
/// input is called NAME with '-' turned into '_'.
CLI::Option* add_value(Command& cmd, const std::string& option, const std::string& help);

/// Registers each command; defined in the command's own file.
Command& add_matrix(CLI::App& root, Globals& g, std::vector<Command*>& all);

/// The whole program: parses argv, runs the command, returns the exit status.
int run(int argc, const char* const* argv);

/// Splits "a,b c" into its non-empty parts (commas or blanks).
std::vector<std::string> split_list(const std::string& text);

}  // namespace aeroframe::cli
