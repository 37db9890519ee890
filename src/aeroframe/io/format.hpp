// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// The names of the input and output formats, and how an input's format is
// told from its first line.
#pragma once

#include <string_view>

namespace aeroframe::io {

enum class InputFormat { automatic, csv, tsv, whitespace, ndjson, json };
enum class OutputFormat { automatic, table, csv, tsv, json, ndjson };

InputFormat parse_input_format(std::string_view name);    // throws Error
OutputFormat parse_output_format(std::string_view name);  // throws Error
std::string_view name(InputFormat f);

/// The format of an input whose first non-blank, non-comment line is
/// `line`: '{' NDJSON, '[' a JSON array, else delimited text by its first
/// delimiter (a comma, else a tab, else blanks; one column is CSV).
InputFormat detect_format(std::string_view line);

/// The output format that follows an input's family when none is asked:
/// CSV in, CSV out; TSV and whitespace give TSV; NDJSON; JSON; the rows of
/// the command line give a table.
OutputFormat default_output(InputFormat input);

/// Delimited input: its field separator (' ' for runs of blanks).
char delimiter(InputFormat f);

}  // namespace aeroframe::io
