// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// The stages of planning a run, in order, each with one job:
//
//   parse_values    the command line's constants and sweeps
//   read_columns    the input's format and column names (a header, the
//                   keys of its first good JSON records, or --columns)
//   bind_columns    the command's spec for what is known, and where each
//                   input comes from: a constant, a sweep, a column (by
//                   name, or by --map); the columns kept (--keep)
//   plan_record     the output record: kept columns, inputs, results,
//                   chosen and ordered by --fields
//   make_plan       the whole Plan for the workers (formats, sink)
//
// Every usage error is found here, before the first row is read.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "aeroframe/io/engine.hpp"
#include "aeroframe/io/input.hpp"
#include "aeroframe/io/sweep.hpp"

namespace aeroframe::io {

/// The command line's values, in the order given.
struct CommandValues {
  std::vector<std::string> names;
  std::vector<double> constants;  ///< per name (unused for a sweep)
  std::vector<int> sweep;         ///< per name: its index in sweeps, or -1
  std::vector<Sweep> sweeps;
  std::uint64_t rows = 1;  ///< the product of the sweeps' counts
  std::vector<std::string> warnings;  ///< said once before the rows (a STOP off the grid)
};

/// Throws UsageError for a name given twice, a bad number or sweep, or
/// sweeps of too many rows.
CommandValues parse_values(const std::vector<std::pair<std::string, std::string>>& values);

/// An input's columns, as found before the first row.
struct InputColumns {
  InputFormat format = InputFormat::automatic;
  std::vector<std::string> names;  ///< as written: a header's names, JSON keys, or --columns
  std::string header;              ///< a delimited input's header line as it was
  bool empty = false;              ///< the input holds no row (and no header)
};

/// Looks at the start of the input (nothing of it is lost): detects the
/// format, reads and consumes a header row, or learns the keys of the first
/// JSON records: the union of the keys of the records that parse among the
/// first 1000 (or 1 MiB), so that a bad or short first record plans nothing
/// wrong.  A pipe is not waited on for more than its first good record:
/// there, the records read by then.
/// Throws UsageError for a bad header.
InputColumns read_columns(InputReader& reader, InputFormat format, const std::vector<std::string>& columns);

/// The command's spec, and where each of its inputs comes from.
struct Binding {
  Spec spec;
  std::vector<SlotSource> sources;          ///< per input slot
  std::vector<int> column_of;               ///< per input slot: the column, or -1
  std::vector<std::size_t> sweep_slot;      ///< per sweep: its input slot
  std::vector<std::size_t> kept;            ///< the kept columns, in output order
  bool keep_all = false;
  std::vector<std::string> warnings;        ///< said once on stderr before the rows
};

/// Plans the command for what is known (the command line's names, the
/// input's columns and the map) and binds every input.  Throws
/// MissingInputs (with a hint naming a likely column and the --map that
/// would take it), or UsageError.
Binding bind_columns(const Planner& plan, const CommandValues& values, const InputColumns* input,
                     const std::vector<MapEntry>& map, const std::vector<std::string>& keep);

/// The record's columns: kept columns, inputs (a result named as an input
/// replaces it), results; or those of --fields in its order.  Throws
/// UsageError for an unknown or repeated field, and for --keep all with a
/// result named as an input column.
/// `whole_row`: --keep all copies the row as one piece (a delimited input
/// into the same format).
std::vector<OutColumn> plan_record(const Binding& b, const InputColumns* input, const std::vector<std::string>& fields,
                                   bool table_constants, bool whole_row = false);

}  // namespace aeroframe::io
