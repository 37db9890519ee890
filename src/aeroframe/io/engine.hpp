// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// The row engine that every command runs on.
//
// A command declares what a row needs and gives (a Spec: named input and
// output fields and a kernel from in[] to out[]); the engine does the rest,
// once for all commands: command-line constants and sweeps, batch input in
// any format, unit conversion (the kernels always see degrees), range
// checks, wrapping of output angles, --fields, --on-error, formatting, and
// exit status.  Names are bound to slots once; the loop moves doubles
// between fixed arrays.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "aeroframe/error.hpp"
#include "aeroframe/io/sink.hpp"
#include "aeroframe/io/source.hpp"

namespace aeroframe::io {

enum class Unit {
  angle,  ///< degrees, or radians with --units rad
  rate,   ///< degrees per second, or radians per second
  plain,  ///< no unit conversion
  flag,   ///< output only: 0 or 1, printed as a boolean
};

enum class Wrap {
  none,
  pm180,    ///< (-180, 180]
  heading,  ///< (-180, 180], or [0, 360) with --heading 360
};

struct Field {
  std::string name;
  Unit unit = Unit::plain;
  Wrap wrap = Wrap::none;
  double limit = 0;     ///< inputs: |value| must be <= limit degrees, when > 0
  std::string warning;  ///< flag outputs: a warning for stderr when set
  bool optional = false;  ///< outputs: NaN means absent (empty in CSV, null in JSON)
};

/// Shorthands for the field kinds the commands use.
Field angle(std::string name, Wrap wrap = Wrap::none);
Field limited_angle(std::string name, double limit);  // theta, gamma, beta: |x| <= 90
Field rate(std::string name);
Field plain(std::string name);
Field flag(std::string name, std::string warning = {});

struct Spec {
  std::vector<Field> inputs;
  std::vector<Field> outputs;
  /// in: inputs in degrees; out: outputs in degrees.  Throws Error for a
  /// row that has no result; the message is shown as it is.
  std::function<void(const double* in, double* out)> kernel;
};

/// A usage error: the CLI exits with status 2.
struct UsageError : Error {
  using Error::Error;
};
/// The inputs are incomplete: a usage error, unless rows can come from stdin.
struct MissingInputs : UsageError {
  using UsageError::UsageError;
};

/// Makes the spec for the names that are known (command line and columns).
/// Throws MissingInputs naming what is missing, UsageError for a conflict.
using Planner = std::function<Spec(const std::vector<std::string>& known)>;

/// Fails unless every name in `known` is among `allowed`; the message lists
/// the allowed names.  For planners that accept optional inputs.
void require_known_subset(const std::vector<std::string>& known, const std::vector<std::string>& allowed,
                          std::string_view what);

/// True when `name` is in `known`.
bool has(const std::vector<std::string>& known, std::string_view name);

enum class OnError { record, skip, abort };

struct RunOptions {
  OutputFormat format = OutputFormat::automatic;
  SinkOptions sink;
  std::vector<std::string> fields;  ///< --fields, empty: all
  OnError on_error = OnError::record;
  bool radians = false;     ///< --units rad
  bool heading360 = false;  ///< --heading 360
  std::string input;        ///< --input: "" none, "-" standard input
  InputFormat input_format = InputFormat::automatic;
  std::vector<std::string> columns;  ///< --columns
  int in_fd = 0, out_fd = 1, err_fd = 2;
  bool stdin_is_terminal = true;
  /// Batch input is parsed in a thread of its own when > 1 (--threads).
  int threads = 1;
  /// Added to batch line numbers in messages and error records
  /// (--line-offset: the place of a chunk in the whole file).
  std::uint64_t line_offset = 0;
  /// Called once the record's fields are known, before anything is written
  /// to out_fd: their names and units, in order (the plotter labels its axes).
  std::function<void(const std::vector<std::pair<std::string, Unit>>&)> on_fields;
};

/// Runs a command.  `values` are the (name, text) pairs of the command line
/// in the order given: numbers or START:STOP:STEP sweeps.  Returns the exit
/// status (0: every row good; 1: a row failed or a runtime error); throws
/// UsageError for a usage error.  Diagnostics go to err_fd as
/// "aeroframe: line N: ...".
int run(const Planner& plan, const std::vector<std::pair<std::string, std::string>>& values,
        const RunOptions& options);

}  // namespace aeroframe::io
