// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// The row engine that every command runs on.
//
// A command declares what a row needs and gives (a Spec: named inputs and
// outputs and a kernel, spec.hpp); the engine does the rest, once for all
// commands: command-line constants and sweeps, batch input in any format,
// column names and maps, unit conversion (kernels always see degrees),
// range checks, wrapping of output angles, --keep, --fields, --on-error,
// formatting, threads, and the exit status.  run() is a few named stages,
// each in plan.hpp; the rows then go through pipeline.hpp.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "aeroframe/io/compute.hpp"
#include "aeroframe/io/format.hpp"
#include "aeroframe/io/map.hpp"
#include "aeroframe/io/sink.hpp"
#include "aeroframe/io/spec.hpp"
#include "aeroframe/io/worker.hpp"

namespace aeroframe::io {

struct RunOptions {
  OutputFormat format = OutputFormat::automatic;
  SinkOptions sink;
  std::vector<std::string> fields;  ///< --fields, empty: all
  OnError on_error = OnError::record;
  UnitOptions units;
  /// How a library error of a row reads (the CLI names its option for the
  /// parameter the error is about); empty: its message as it is.
  DescribeError describe_error;
  std::string input;  ///< --input: "" none, "-" standard input
  InputFormat input_format = InputFormat::automatic;
  std::vector<std::string> columns;  ///< --columns: the names of a headerless input
  std::vector<MapEntry> map;         ///< --map and --map-file
  std::vector<std::string> keep;     ///< --keep: column names, #N, or "all"
  int in_fd = 0, out_fd = 1, err_fd = 2;
  bool stdin_is_terminal = true;
  /// Threads for batch input and sweeps (1: this thread only), no more
  /// than `cores` (0: the cores available to the process).
  int threads = 1;
  int cores = 0;
  /// --chunk K/N (chunk_parts 0: none): the K-th of N byte ranges of the
  /// input file, each moved forward to a line start (a JSON array: an
  /// element start), so that the N outputs concatenated are one run's.
  std::uint64_t chunk_index = 0, chunk_parts = 0;
  /// Added to batch line numbers in messages and error records
  /// (--line-offset: the place of a chunk in the whole file).
  std::uint64_t line_offset = 0;
  /// The bytes one read(2) of the input asks for.
  std::size_t chunk_bytes = std::size_t{1} << 17;
  /// Called once the record's fields are known, before anything is written
  /// to out_fd: their names and units, in order (the plotter labels its axes).
  std::function<void(const std::vector<std::pair<std::string, Unit>>&)> on_fields;
};

/// Runs a command.  `values` are the (name, text) pairs of the command line
/// in the order given: numbers or START:STOP:STEP sweeps.  Returns the exit
/// status: 0 every row good; 1 a row failed or a runtime error (reported on
/// err_fd as "aeroframe: line N: ...").  Throws UsageError for a usage
/// error, before anything is written to out_fd.
int run(const Planner& plan, const std::vector<std::pair<std::string, std::string>>& values,
        const RunOptions& options);

}  // namespace aeroframe::io
