// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/io/plan.hpp"

#include <fmt/format.h>
#include <simdjson.h>

#include <algorithm>
#include <charconv>
#include <cmath>

#include "aeroframe/io/delimited.hpp"
#include "aeroframe/io/json_array.hpp"
#include "aeroframe/io/json_object.hpp"
#include "aeroframe/io/names.hpp"
#include "aeroframe/io/number.hpp"

namespace aeroframe::io {

// ------------------------------------------------------------ the command line

CommandValues parse_values(const std::vector<std::pair<std::string, std::string>>& values) {
  CommandValues cv;
  double rows = 1;
  for (const auto& [name, text] : values) {
    if (has(cv.names, name)) throw UsageError(fmt::format("{} is given twice", name));
    cv.names.push_back(name);
    try {
      if (is_sweep(text)) {
        cv.sweep.push_back(static_cast<int>(cv.sweeps.size()));
        cv.sweeps.push_back(parse_sweep(text));
        if (std::string w = off_grid(text, cv.sweeps.back()); !w.empty()) cv.warnings.push_back(name + ": " + w);
        cv.constants.push_back(0);
        rows *= static_cast<double>(cv.sweeps.back().count);
      } else {
        cv.sweep.push_back(-1);
        cv.constants.push_back(parse_constant(text));
      }
    } catch (const UsageError&) {
      throw;
    } catch (const Error& e) {
      throw UsageError(fmt::format("{}: {}", name, e.what()));
    }
  }
  if (rows > static_cast<double>(max_sweep_rows))
    throw UsageError(fmt::format("the sweeps give {:.0f} rows, more than the limit of {}", rows, max_sweep_rows));
  cv.rows = static_cast<std::uint64_t>(rows);
  return cv;
}

// ------------------------------------------------------------ the input's columns

namespace {

constexpr std::size_t learn_records = 1000;  // JSON records looked at for their keys
constexpr std::size_t learn_bytes = std::size_t{1} << 20;  // at most this much of what is read

// The first line of `text` that holds a row: its offset and end (past its
// newline), and the lines before and in it.  False when there is none, or
// it is not complete yet (no newline, and more may come).
bool first_data_line(std::string_view text, bool at_end, std::size_t& begin, std::size_t& end, std::uint64_t& lines) {
  std::size_t pos = 0;
  lines = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    if (nl == std::string_view::npos && !at_end) return false;
    const std::size_t e = nl == std::string_view::npos ? text.size() : nl + 1;
    ++lines;
    std::string_view line = text.substr(pos, (nl == std::string_view::npos ? text.size() : nl) - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (!skippable(line)) {
      begin = pos;
      end = e;
      return true;
    }
    pos = e;
  }
  return false;
}

bool looks_numeric(const std::string& s) {
  double v;
  return !s.empty() && parse_number(s, v) == NumStatus::ok;
}

}  // namespace

InputColumns read_columns(InputReader& reader, InputFormat format, const std::vector<std::string>& columns) {
  InputColumns in;
  in.format = format;
  // the first line that holds a row, read whole: one read(2) at a time,
  // so that a pipe's first row is planned as soon as it arrives
  std::string_view text = reader.pending();
  // inputs aeroframe does not read, said as what they are
  if (text.substr(0, 2) == "\x1f\x8b")
    throw UsageError("the input is gzip-compressed: decompress it first (zcat FILE | aeroframe ...)");
  if (text.substr(0, 2) == "\xff\xfe" || text.substr(0, 2) == "\xfe\xff")
    throw UsageError("the input is UTF-16 text: convert it to UTF-8 first (iconv -f UTF-16 -t UTF-8 FILE | aeroframe ...)");
  if (text.find('\n') == std::string_view::npos && text.find('\r') != std::string_view::npos && text.size() > 1)
    throw UsageError("the input's lines end with a lone CR (old Mac text): tr '\\r' '\\n' < FILE | aeroframe ...");
  std::size_t begin = 0, end = 0;
  std::uint64_t lines = 0;
  for (;;) {
    if (first_data_line(text, false, begin, end, lines)) break;
    if (!reader.read_more()) {
      text = reader.pending();
      if (first_data_line(text, true, begin, end, lines)) break;
      in.empty = true;
      if (format == InputFormat::automatic) in.format = InputFormat::csv;
      if (!columns.empty() && in.format != InputFormat::ndjson && in.format != InputFormat::json) in.names = columns;
      return in;
    }
    text = reader.pending();
  }
  std::string_view first = text.substr(begin, end - begin);
  while (!first.empty() && (first.back() == '\n' || first.back() == '\r')) first.remove_suffix(1);
  if (in.format == InputFormat::automatic) in.format = detect_format(first);

  if (in.format != InputFormat::ndjson && in.format != InputFormat::json) {
    if (!columns.empty()) {
      in.names = columns;
      return in;
    }
    if (format == InputFormat::automatic && in.format == InputFormat::csv && first.find(',') == std::string_view::npos &&
        first.find(';') != std::string_view::npos)
      throw UsageError("the header is separated by ';' (a CSV of some locales): aeroframe reads ',' tabs or blanks, "
                       "so convert it first (tr ';' ',' < FILE | aeroframe ...)");
    bool unterminated = false;
    in.names = split_header(first, in.format, unterminated);
    in.header = std::string(first);
    const std::uint64_t line = reader.line() + lines - 1;
    if (unterminated) throw UsageError(fmt::format("line {}: the header has an unterminated quoted name", line));
    if (std::all_of(in.names.begin(), in.names.end(), looks_numeric))
      throw UsageError(fmt::format("line {}: {} is not a header row but data: name the columns with --columns", line,
                                   quote(first)));
    reader.skip(end, lines);
    return in;
  }

  if (!columns.empty()) throw UsageError("--columns is for delimited input; JSON objects name their keys");
  // the keys of the first records that parse, among those read so far
  // (nothing is consumed); more is read only until one record parses
  const std::size_t cap = simdjson::SIMDJSON_PADDING;  // the reader keeps this much readable past its bytes
  simdjson::ondemand::parser parser;
  for (bool at_end = false;;) {
    text = reader.pending().substr(0, learn_bytes);
    std::size_t seen = 0, good = 0;
    if (in.format == InputFormat::ndjson) {
      std::size_t pos = 0;
      std::string_view line;
      while (seen < learn_records && next_line(text, pos, line)) {
        if (pos == text.size() && text.back() != '\n' && !at_end) break;  // not all read yet
        if (skippable(line)) continue;
        ++seen;
        const std::size_t at = static_cast<std::size_t>(line.data() - text.data());
        good += learn_keys(parser, line.data(), line.size(), text.size() - at + cap, in.names);
      }
    } else {
      JsonArrayFramer framer;
      std::vector<Element> elements;
      std::string error;
      framer.feed(text.data(), text.size(), 0, elements, error);
      if (elements.empty() && framer.state() == JsonArrayFramer::State::after_array) {  // []
        in.empty = true;
        return in;
      }
      for (const Element& e : elements) {
        if (++seen > learn_records) break;
        good += learn_keys(parser, text.data() + e.offset, e.length, text.size() - e.offset + cap, in.names);
      }
      if (!error.empty()) break;  // a broken array: its rows say so
    }
    // a file is read on to the limits (its reads never wait); a pipe only to
    // its first good record
    if ((good > 0 && reader.may_wait()) || seen >= learn_records || text.size() >= learn_bytes) break;
    if (!reader.read_more()) {
      if (at_end) break;
      at_end = true;  // once more: the last line is whole
    }
  }
  return in;
}

// ------------------------------------------------------------ binding

namespace {

// "#18": the 18th column (0-based 17); -1 when the text is no such number.
long column_number(std::string_view s) {
  if (s.size() < 2 || s[0] != '#') return -1;
  long n = 0;
  const auto r = std::from_chars(s.data() + 1, s.data() + s.size(), n);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size() || n < 1) return -1;
  return n - 1;
}

// The column a map entry or a --keep name points at: #N, the name exactly
// as written, or (keep only) the name after normalise_name.  -1: none.
long find_column(std::string_view spec, const std::vector<std::string>& names, bool normalised_too) {
  if (const long n = column_number(spec); n >= 0) return n < static_cast<long>(names.size()) ? n : -2;
  for (std::size_t c = 0; c < names.size(); ++c)
    if (names[c] == spec) return static_cast<long>(c);
  if (normalised_too) {
    const std::string w = normalise_name(spec);
    for (std::size_t c = 0; c < names.size(); ++c)
      if (normalise_name(names[c]) == w) return static_cast<long>(c);
  }
  return -1;
}

std::string with_hint(const MissingInputs& e, const InputColumns* input, const std::vector<MapEntry>& map = {}) {
  // a map file's entry whose column this input lacks: say so first
  for (const auto& way : e.missing)
    for (const auto& n : way)
      for (const auto& m : map)
        if (m.from_file && m.name == n && input && find_column(m.column, input->names, false) < 0)
          return fmt::format("the map takes {} from {}, which the input does not have", n, quote(m.column));
  if (!input || input->names.empty() || e.missing.empty()) return e.what();
  // the way whose missing names the columns cover best
  std::string best;
  std::size_t best_covered = 0;
  for (const auto& way : e.missing) {
    std::size_t covered = 0;
    for (const auto& n : way) covered += !likely_columns(n, input->names).empty();
    if (covered > best_covered) {
      best_covered = covered;
      best = column_hint(way, input->names);
    }
  }
  return best.empty() ? std::string(e.what()) : best;
}

}  // namespace

Binding bind_columns(const Planner& planner, const CommandValues& values, const InputColumns* input,
                     const std::vector<MapEntry>& map, const std::vector<std::string>& keep) {
  static const std::vector<std::string> none;
  const std::vector<std::string>& cols = input ? input->names : none;
  std::vector<std::string> norm;
  for (const auto& c : cols) norm.push_back(normalise_name(c));
  const bool batch = input != nullptr;

  // the map: input name -> column
  struct Mapped {
    std::string name;
    long column;
    std::string spec;  // the COLUMN as given: a name, or #N
  };
  std::vector<Mapped> mapped;
  for (const auto& e : map) {
    long c = batch ? find_column(e.column, cols, false) : -1;
    if (batch && c < 0 && !e.from_file)
      throw UsageError(c == -2 ? fmt::format("--map {}={}: the input has {} columns", e.name, e.column, cols.size())
                               : fmt::format("--map {}={}: the input has no column {}{}", e.name, e.column, quote(e.column),
                                             find_column(e.column, cols, true) >= 0
                                                 ? fmt::format(" (it has {})", quote(cols[static_cast<std::size_t>(find_column(e.column, cols, true))]))
                                                 : std::string()));
    auto it = std::find_if(mapped.begin(), mapped.end(), [&](auto& m) { return m.name == e.name; });
    if (it != mapped.end()) {
      if (!e.from_file) *it = {e.name, c, e.column};  // the command line's --map wins over a map file's
      continue;
    }
    mapped.push_back({e.name, c, e.column});
  }
  auto mapped_column = [&](const std::string& name) -> const Mapped* {
    for (const auto& m : mapped)
      if (m.name == name) return &m;
    return nullptr;
  };

  // --- what is known, and the spec for it
  Known known = values.names;
  for (const auto& m : mapped)
    if (m.column >= 0 && !has(known, m.name)) known.push_back(m.name);
  for (const auto& n : norm)
    if (!has(known, n)) known.push_back(n);
  Binding b;
  try {
    b.spec = planner(known);
  } catch (const MissingInputs& e) {
    throw MissingInputs(with_hint(e, input, map), e.missing);
  } catch (const UsageError&) {
    throw;
  } catch (const Error& e) {  // a bad frame name, a bad choice: whatever the input, before any row
    throw UsageError(e.what());
  }

  // --- each input: a constant, a sweep, or a column
  const auto& inputs = b.spec.inputs();
  std::vector<std::string> input_names, lacking;
  for (const auto& f : inputs) {
    input_names.push_back(f.name);
    if (!has(known, f.name)) lacking.push_back(f.name);
  }
  if (!lacking.empty()) {  // a planner that declares what it needs and leaves the check to us
    const MissingInputs e(fmt::format("missing input {}", fmt::join(lacking, ", ")), {lacking});
    throw MissingInputs(with_hint(e, input), e.missing);
  }
  // a value the chosen way does not use is said and left (a peer's operating
  // point carries alpha and beta for every hop); a sweep of it would repeat
  // every row, so that stays an error
  for (std::size_t k = 0; k < values.names.size(); ++k) {
    const std::string& n = values.names[k];
    if (has(input_names, n)) continue;
    if (values.sweep[k] >= 0)
      throw UsageError(fmt::format("{} is swept but not used here (this takes {})", n, fmt::join(input_names, ", ")));
    b.warnings.push_back(fmt::format("warning: {} is not used here (this takes {}); it is ignored", n, fmt::join(input_names, ", ")));
  }
  b.sources.assign(inputs.size(), SlotSource{});
  b.column_of.assign(inputs.size(), -1);
  b.sweep_slot.assign(values.sweeps.size(), 0);
  for (std::size_t s = 0; s < inputs.size(); ++s) {
    const std::string& name = inputs[s].name;
    const auto* m = mapped_column(name);
    long col = m ? m->column : -1;
    if (!m)
      for (std::size_t c = 0; c < norm.size() && col < 0; ++c)
        if (norm[c] == name) col = static_cast<long>(c);
    const auto v = std::find(values.names.begin(), values.names.end(), name);
    if (v != values.names.end()) {
      if (col >= 0) throw UsageError(fmt::format("{} is given both as a column and as --{}", name, name));
      const auto k = static_cast<std::size_t>(v - values.names.begin());
      if (values.sweep[k] >= 0) {
        b.sweep_slot[static_cast<std::size_t>(values.sweep[k])] = s;
      } else {
        b.sources[s] = {SlotSource::Kind::constant, values.constants[k]};
      }
      continue;
    }
    if (col < 0) {
      if (m)  // a map file's entry whose column is not in this input
        throw UsageError(fmt::format("the map takes {} from {}, which the input does not have", name, quote(m->spec)));
      throw UsageError(fmt::format("internal: {} is planned but not given", name));
    }
    b.column_of[s] = static_cast<int>(col);
    // a name repeated in the header: the first is taken, and said so (a
    // --map to a name takes the first too; #N picks one)
    const bool json = input->format == InputFormat::ndjson || input->format == InputFormat::json;
    if (!json && (!m || column_number(m->spec) < 0)) {
      for (std::size_t c = static_cast<std::size_t>(col) + 1; c < norm.size(); ++c)
        if (m ? cols[c] == cols[static_cast<std::size_t>(col)] : norm[c] == name)
          b.warnings.push_back(fmt::format("warning: column {} appears twice (columns {} and {}); the first is used "
                                           "(--map {}=#{} takes the other)",
                                           quote(cols[static_cast<std::size_t>(col)]), col + 1, c + 1, name, c + 1));
    }
  }

  // --- the kept columns
  for (const auto& k : keep) {
    if (k == "all") {
      if (keep.size() > 1) throw UsageError("--keep all keeps every column: name no others with it");
      b.keep_all = true;
      for (std::size_t c = 0; c < cols.size(); ++c) b.kept.push_back(c);
      break;
    }
    if (!batch) throw UsageError("--keep copies input columns: it is for batch input (--input FILE, or rows on stdin)");
    const long c = find_column(k, cols, true);
    if (c < 0)
      throw UsageError(fmt::format("--keep: the input has no column {} (it has {})", quote(k), fmt::join(cols, ",")));
    if (std::find(b.kept.begin(), b.kept.end(), static_cast<std::size_t>(c)) != b.kept.end())
      throw UsageError(fmt::format("--keep: {} is named twice", quote(k)));
    b.kept.push_back(static_cast<std::size_t>(c));
  }
  if (b.keep_all && !batch) throw UsageError("--keep copies input columns: it is for batch input (--input FILE, or rows on stdin)");
  return b;
}

// ------------------------------------------------------------ the record

std::vector<OutColumn> plan_record(const Binding& b, const InputColumns* input, const std::vector<std::string>& fields,
                                   bool table_constants, bool whole_row) {
  const auto& ins = b.spec.inputs();
  const auto& outs = b.spec.outputs();
  const std::size_t nin = ins.size();
  std::vector<OutColumn> all;
  for (std::size_t k = 0; k < b.kept.size(); ++k)
    all.push_back({input->names[b.kept[k]], OutColumn::Kind::text, k, k, b.kept[k] + 1, false});
  // inputs (not with --keep all: the row as it was holds them), a result
  // named as an input replacing it: a record has each name once, and a
  // good row holds the canonical form; an error record shows the input
  if (!b.keep_all)
    for (std::size_t s = 0; s < nin; ++s) {
      if (b.spec.find_output(ins[s].name)) continue;
      const bool constant = table_constants && fields.empty() && b.sources[s].kind == SlotSource::Kind::constant &&
                            b.column_of[s] < 0;
      all.push_back({ins[s].name, ins[s].unit == Unit::flag ? OutColumn::Kind::flag : OutColumn::Kind::value, s, s, 0,
                     constant});
    }
  for (std::size_t o = 0; o < outs.size(); ++o) {
    std::size_t err = nin + o;
    if (const auto in = b.spec.find_input(outs[o].name)) err = in->slot;
    all.push_back({outs[o].name, outs[o].unit == Unit::flag ? OutColumn::Kind::flag : OutColumn::Kind::value, nin + o,
                   err, 0, false});
  }
  // a record has each name once (JSON keys are unique); a kept column named
  // like an input or a result would be there twice
  if (!b.keep_all && fields.empty())
    for (std::size_t k = 0; k < b.kept.size(); ++k)
      for (const auto& c : all)
        if (c.kind != OutColumn::Kind::text && normalise_name(all[k].name) == c.name)
          throw UsageError(fmt::format("--keep {}: {} is in the record already (as {}): leave it out of --keep",
                                       quote(all[k].name), c.name, c.index < nin ? "an input" : "a result"));
  if (fields.empty()) {
    if (b.keep_all && whole_row) {  // the row as it was, then the results
      // index: how many kept cells stand for the row when its line cannot (a wrong field count)
      std::vector<OutColumn> row = {{input->header, OutColumn::Kind::row, b.kept.size(), 0, 0, false}};
      for (const auto& c : all)
        if (c.kind != OutColumn::Kind::text) row.push_back(c);
      all.swap(row);
    }
    if (b.keep_all)
      for (const auto& o : outs)
        for (std::size_t c : b.kept)
          if (normalise_name(input->names[c]) == o.name)
            throw UsageError(fmt::format("--keep all: the result {} is also an input column ({}): choose the fields "
                                         "with --fields",
                                         o.name, quote(input->names[c])));
    return all;
  }
  std::vector<OutColumn> chosen;
  std::vector<std::size_t> picked;
  bool error_picked = false;
  for (const auto& want : fields) {
    std::size_t k = 0;
    if (want == "error") {  // the row's message: empty for a good row
      if (error_picked) throw UsageError("--fields: error is asked twice");
      error_picked = true;
      chosen.push_back({"error", OutColumn::Kind::error, 0, 0, 0, false});
      continue;
    }
    const std::string w = normalise_name(want);
    // results and inputs first, then kept columns; exact first: V (airspeed) is not v
    auto find = [&](auto&& same) {
      for (std::size_t pass = 0; pass < 2; ++pass)
        for (std::size_t j = 0; j < all.size(); ++j)
          if ((all[j].kind == OutColumn::Kind::text) == (pass == 1) && same(all[j].name)) return j;
      return all.size();
    };
    k = find([&](const std::string& n) { return n == want; });
    if (k == all.size()) k = find([&](const std::string& n) { return normalise_name(n) == w; });
    if (k == all.size()) {
      std::vector<std::string> names;
      for (const auto& f : all) names.push_back(f.name);
      throw UsageError(fmt::format("--fields: unknown field \"{}\" (available: {})", want, fmt::join(names, ",")));
    }
    if (std::find(picked.begin(), picked.end(), k) != picked.end())
      throw UsageError(fmt::format("--fields: {} is asked twice", want));
    picked.push_back(k);
    chosen.push_back(all[k]);
  }
  return chosen;
}

}  // namespace aeroframe::io
