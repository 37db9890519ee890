// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/io/format.hpp"

#include <string>

#include "aeroframe/error.hpp"

namespace aeroframe::io {

InputFormat parse_input_format(std::string_view n) {
  if (n == "auto") return InputFormat::automatic;
  if (n == "csv") return InputFormat::csv;
  if (n == "tsv") return InputFormat::tsv;
  if (n == "ws" || n == "whitespace") return InputFormat::whitespace;
  if (n == "ndjson" || n == "jsonl") return InputFormat::ndjson;
  if (n == "json") return InputFormat::json;
  throw Error("unknown input format \"" + std::string(n) + "\" (auto, csv, tsv, ws, ndjson, json)");
}

OutputFormat parse_output_format(std::string_view n) {
  if (n == "table") return OutputFormat::table;
  if (n == "csv") return OutputFormat::csv;
  if (n == "tsv") return OutputFormat::tsv;
  if (n == "json") return OutputFormat::json;
  if (n == "ndjson" || n == "jsonl") return OutputFormat::ndjson;
  throw Error("unknown output format \"" + std::string(n) + "\" (table, csv, tsv, json, ndjson)");
}

std::string_view name(InputFormat f) {
  switch (f) {
    case InputFormat::csv: return "csv";
    case InputFormat::tsv: return "tsv";
    case InputFormat::whitespace: return "ws";
    case InputFormat::ndjson: return "ndjson";
    case InputFormat::json: return "json";
    default: return "auto";
  }
}

InputFormat detect_format(std::string_view line) {
  const std::size_t i = line.find_first_not_of(" \t");
  if (i == std::string_view::npos) return InputFormat::csv;
  if (line[i] == '{') return InputFormat::ndjson;
  if (line[i] == '[') return InputFormat::json;
  if (line.find(',') != std::string_view::npos) return InputFormat::csv;
  if (line.find('\t') != std::string_view::npos) return InputFormat::tsv;
  if (line.find_first_of(' ', i) < line.find_last_not_of(' ')) return InputFormat::whitespace;
  return InputFormat::csv;  // a single column: CSV, the common case
}

OutputFormat default_output(InputFormat input) {
  switch (input) {
    case InputFormat::csv: return OutputFormat::csv;
    case InputFormat::tsv:
    case InputFormat::whitespace: return OutputFormat::tsv;
    case InputFormat::ndjson: return OutputFormat::ndjson;
    case InputFormat::json: return OutputFormat::json;
    default: return OutputFormat::table;
  }
}

char delimiter(InputFormat f) { return f == InputFormat::tsv ? '\t' : f == InputFormat::whitespace ? ' ' : ','; }

}  // namespace aeroframe::io
