// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// One chunk from bytes to bytes: each row of the chunk parsed (one parser
// per input format), through the compute stage, and formatted by the sink
// into the chunk's output; messages into the chunk's error text, in order.
// A Worker belongs to one thread; every thread makes its own from the Plan.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aeroframe/io/compute.hpp"
#include "aeroframe/io/delimited.hpp"
#include "aeroframe/io/input.hpp"
#include "aeroframe/io/json_object.hpp"
#include "aeroframe/io/sink.hpp"
#include "aeroframe/io/sweep.hpp"

namespace aeroframe::io {

enum class OnError { record, skip, abort };

/// Where rows come from, as planned.
enum class RowKind { delimited, ndjson, json_array, sweeps };

/// Everything a worker needs, decided once before the first row.
struct Plan {
  RowKind kind = RowKind::sweeps;
  InputFormat input_format = InputFormat::automatic;
  // delimited input
  std::vector<Target> column_targets;
  std::vector<std::string> column_labels;
  // JSON input
  KeyTable keys;
  // sweeps: (input slot, sweep), the last varying fastest
  std::vector<std::pair<std::size_t, Sweep>> sweeps;
  std::uint64_t sweep_rows = 1;
  bool one_liner = false;  ///< the single row of the command line: messages have no "row N:"
  // the computing
  Spec spec;
  std::vector<SlotSource> sources;
  UnitOptions units;
  DescribeError describe_error;
  std::size_t kept = 0;  ///< kept columns
  // the record
  std::vector<OutColumn> columns;
  OutputFormat output_format = OutputFormat::csv;
  SinkOptions sink;
  OnError on_error = OnError::record;
  std::uint64_t line_offset = 0;
};

class Worker {
 public:
  /// `sink`: this thread's sink (the plan's table sink is the one and only).
  Worker(const Plan& plan, Sink& sink);
  /// Every row of c; false when --on-error abort stopped at a bad row.
  bool process(Chunk& c);

 private:
  bool handle(Chunk& c, std::uint64_t line);
  bool emit(Chunk& c, RowData& row, double* rec, char* present, std::uint64_t line);
  RowData& next_row();
  bool parsed(Chunk& c, std::uint64_t line);
  bool flush(Chunk& c);
  const Plan& plan_;
  Sink& sink_;
  ComputeStage stage_;
  std::optional<DelimitedParser> delimited_;
  bool quoted_records_ = false;  // CSV: a record may go on over line breaks in a quoted field
  std::optional<JsonObjectParser> json_;
  RowData row_;
  std::vector<double> rec_;
  std::vector<char> present_;
  // With a batch kernel (Spec::batch), rows wait here to be computed
  // together, up to batch_rows_, then go to the sink in order.
  struct Waiting {
    RowData row;
    std::vector<double> rec;
    std::vector<char> present;
    std::uint64_t line = 0;
  };
  std::vector<Waiting> waiting_;
  std::size_t waiting_count_ = 0;
  std::vector<RowData*> batch_rows_;
  std::vector<double*> batch_recs_;
  std::vector<char*> batch_presents_;
  std::string_view unit_;
};

/// "aeroframe: line N: message" (row N for sweeps, no place for a one-liner):
/// a row's diagnostic, or a note said once (RowRef::note).
std::string message_line(const Plan& plan, std::uint64_t line, std::string_view message);

}  // namespace aeroframe::io
