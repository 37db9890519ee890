// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// CLI11 wiring shared by every command: the global options, numeric value
// options (numbers or sweeps), and the run of a command on the row engine.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <list>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "aeroframe/frames.hpp"
#include "aeroframe/io/engine.hpp"

namespace aeroframe::cli {

/// Options every command takes (they may stand before or after it).
struct Globals {
  std::string format = "auto";
  int precision = 0;
  std::string fields;
  std::string on_error = "record";
  std::string units = "deg";
  std::string input_units, output_units;  ///< empty: --units
  std::string heading = "180";
  std::string input;
  std::string input_format = "auto";
  std::string columns;
  std::vector<std::string> map;  ///< --map NAME=COLUMN, repeated
  std::string map_file;          ///< --map-file FILE or a shipped map's name
  std::string keep;              ///< --keep COLUMNS|all
  bool normalize = false;        ///< --normalize: any non-zero quaternion is made unit
  bool no_header = false;
  double tol = 1e-9;
  std::string gimbal = "zero-last";
  int threads = 0;  ///< 0: automatic
  std::uint64_t line_offset = 0;
  std::string chunk;  ///< --chunk K/N
  std::string plot, plot_x, plot_output;
};

/// --gimbal as the library's policy.
GimbalPolicy gimbal_policy(const Globals& g);

/// One subcommand: its numeric options and how it makes its spec.  A
/// command's own options live in a struct derived from this one, owned by
/// the program's list of commands (no statics).
struct Command {
  virtual ~Command() = default;
  CLI::App* app = nullptr;
  std::map<const CLI::Option*, std::string> value_names;  ///< option -> input name
  std::map<std::string, std::string> storage;             ///< input name -> text
  /// Options that give several inputs at once: --quat "q0,q1,q2,q3".
  struct Vector {
    std::string option;
    std::vector<std::string> names;
    std::string text;
  };
  std::list<Vector> vectors;  // a list: CLI11 keeps pointers to the texts
  /// Values that do not come from --NAME options (matrix's positional angles).
  std::function<std::vector<std::pair<std::string, std::string>>()> extra_values;
  /// A run that does not go through the row engine (matrix --symbolic):
  /// given the globals and the --NAME values, an exit status, or nothing to
  /// run as usual.
  std::function<std::optional<int>(const Globals&, const std::vector<std::pair<std::string, std::string>>&)>
      run_instead;
  /// Builds the planner once the command line is parsed.
  std::function<io::Planner(const Globals&)> planner;
  /// Only the name and the description: the command line asks for another
  /// command (see Commands).
  bool bare = false;
};

/// The commands, and which of them get their options.  A run needs the
/// options of its own command only; the others need just their name and
/// description (the list of commands, the messages about the command word).
/// Building every command's options was a third of the start-up of a
/// one-liner.
struct Commands {
  std::vector<std::unique_ptr<Command>> list;
  std::string built;  ///< the command whose options are built; "completion": all (its scripts list them all)
  bool builds(const std::string& name) const { return built == "completion" || name == built; }
};

/// A command of type C (derived from Command), kept in `all`; `footer`
/// ends its help (what it converts, an example).  Its add_ function returns
/// at once, before adding options, when `bare` is set.
template <class C>
C& new_command(CLI::App& root, Commands& all, const std::string& name, const std::string& description,
               const std::string& footer) {
  auto c = std::make_unique<C>();
  C& ref = *c;
  ref.app = root.add_subcommand(name, description);
  ref.app->footer(footer);
  ref.bare = !all.builds(name);
  all.list.push_back(std::move(c));
  return ref;
}

/// Adds --NAME (a number, or START:STOP:STEP) to the "Inputs" group.  The
/// input is called NAME with '-' turned into '_'.
CLI::Option* add_value(Command& cmd, const std::string& option, const std::string& help);

/// Adds --OPTION "a,b,c" (numbers or sweeps, commas or blanks) giving the
/// inputs `names` in order.
CLI::Option* add_vector(Command& cmd, const std::string& option, std::vector<std::string> names,
                        const std::string& help);

/// Registers each command; defined in the command's own file.
Command& add_matrix(CLI::App& root, Globals& g, Commands& all);
Command& add_angles(CLI::App& root, Globals& g, Commands& all);
Command& add_rates(CLI::App& root, Globals& g, Commands& all);
Command& add_resolve(CLI::App& root, Globals& g, Commands& all);
Command& add_fin(CLI::App& root, Globals& g, Commands& all);
Command& add_draw(CLI::App& root, Globals& g, Commands& all);

/// An angle input named as the reference does; theta, gamma and beta must
/// lie in [-90, 90] degrees.
io::Field angle_in(const std::string& name);
/// An angle output, wrapped as the contract says: psi and chi as headings,
/// phi, mu and alpha to (-180, 180]; theta, gamma, beta are in [-90, 90].
io::Field angle_out(const std::string& name);

/// The angles that a transfer between two frames takes from each row: the
/// way round the frame cycle whose angles are all known, or both ways when
/// both are (transfer() then checks that they agree).
struct FramePath {
  Frame to = Frame::body, from = Frame::earth;
  std::vector<std::string> angles;  ///< input names, in the order of frame_angle_names
  /// Declares the angles as inputs of spec; read() then takes them from a row.
  void declare(io::Spec& spec);
  FrameAngles read(io::RowRef r) const;

 private:
  std::array<std::optional<io::In>, frame_angle_names.size()> in_;
};
/// Throws MissingInputs, starting with `what`, when no way is known.
FramePath plan_frames(Frame to, Frame from, const io::Known& known, const std::string& what);

/// What matrix's first positional names, told by its shape: nothing, an
/// axis (x|y|z, any case), a frame pair TO/FROM, or else an Euler sequence.
/// The names are parsed (parse_frame, Sequence::parse) where they are used.
struct MatrixSubject {
  enum class Kind { none, axis, pair, sequence } kind = Kind::none;
  Axis axis = Axis::x;   ///< for an axis
  std::string to, from;  ///< for a pair: the two frame names
};
MatrixSubject matrix_subject(const std::string& what);

/// --approx and --compare, shared by the commands that have small-angle forms.
enum class Approximation { exact, approx, compare };
Approximation approximation(bool approx, bool compare);  // throws UsageError for both

/// The spec whose inputs and outputs are declared, with its kernel for
/// `mode`: `exact` and `approx` write the same outputs; compare adds
/// NAME_approx and NAME_diff (approx - exact, angles wrapped to
/// (-180, 180]) for each output.
io::Spec approximated(io::Spec spec, io::Kernel exact, io::Kernel approx, Approximation mode);

/// Appends the line on the options common to all commands to a command's help.
void finish_help(CLI::App& app);

/// Choices that the completion scripts offer for an option (or positional)
/// that has no IsMember validator.
void add_completion_choices(const CLI::Option* option, std::vector<std::string> choices);
/// The completion script for "bash", "zsh" or "fish".
std::string completion_script(const CLI::App& root, const std::string& shell);

/// The whole program: parses argv, runs the command, returns the exit status.
int run(int argc, const char* const* argv);

/// Writes text to standard output; false (with the message said) when it fails.
bool write_stdout(const std::string& text);
/// The engine's options from the global ones.
io::RunOptions run_options(const Globals& g);

/// Splits "a,b c" into its non-empty parts (commas or blanks).
std::vector<std::string> split_list(const std::string& text);

/// The frame names, for help and completion (from the library's table).
std::vector<std::string> frame_choices();

}  // namespace aeroframe::cli
