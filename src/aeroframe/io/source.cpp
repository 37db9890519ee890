// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/io/source.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <condition_variable>
#include <cstring>
#include <exception>
#include <mutex>
#include <thread>
#include <unordered_set>

#include "aeroframe/error.hpp"
#include "aeroframe/io/number.hpp"
#include "aeroframe/io/sink.hpp"  // matrix_names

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

std::string normalise_name(std::string_view n) {
  while (!n.empty() && (n.front() == ' ' || n.front() == '\t')) n.remove_prefix(1);
  while (!n.empty() && (n.back() == ' ' || n.back() == '\t')) n.remove_suffix(1);
  if (n.size() >= 2 && n.front() == '"' && n.back() == '"') n = n.substr(1, n.size() - 2);
  std::string s(n);
  for (char& c : s) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (c == '-') c = '_';
  }
  return s;
}

// ---------------------------------------------------------------- LineReader

namespace {
constexpr std::size_t max_line = std::size_t{64} << 20;  // a longer line is an error
}

LineReader::LineReader(int fd, std::size_t chunk) : fd_(fd), buf_(chunk + simdjson::SIMDJSON_PADDING), cap_(chunk) {}

bool LineReader::fill() {
  if (eof_) return false;
  if (begin_ > 0) {  // keep the partial line, at the front
    std::memmove(buf_.data(), buf_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  if (end_ == cap_) {
    if (cap_ >= max_line) throw Error(fmt::format("line {}: longer than {} MiB", line_ + 1, max_line >> 20));
    cap_ *= 2;
    buf_.resize(cap_ + simdjson::SIMDJSON_PADDING);
  }
  if (refill_hook_) refill_hook_();
  for (;;) {
    const ssize_t n = ::read(fd_, buf_.data() + end_, cap_ - end_);
    if (n > 0) {
      end_ += static_cast<std::size_t>(n);
      return true;
    }
    if (n == 0) {
      eof_ = true;
      return false;
    }
    if (errno == EINTR) continue;
    throw Error(std::string("read error: ") + std::strerror(errno));
  }
}

bool LineReader::next(std::string_view& line) {
  if (pending_) {
    pending_ = false;
    line = last_;
    return true;
  }
  std::size_t scan = begin_;
  for (;;) {
    const char* nl = static_cast<const char*>(std::memchr(buf_.data() + scan, '\n', end_ - scan));
    if (nl) {
      const std::size_t pos = static_cast<std::size_t>(nl - buf_.data());
      line = std::string_view(buf_.data() + begin_, pos - begin_);
      begin_ = pos + 1;
      break;
    }
    const std::size_t done = end_ - begin_;
    if (!fill()) {
      if (end_ == begin_) return false;
      line = std::string_view(buf_.data() + begin_, end_ - begin_);  // last line, no newline
      begin_ = end_;
      break;
    }
    scan = begin_ + done;
  }
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  if (first_) {  // a UTF-8 byte-order mark is not part of the first name
    first_ = false;
    if (line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);
  }
  ++line_;
  last_ = line;
  return true;
}

namespace {

bool skippable(std::string_view line) {
  std::size_t i = 0;
  while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
  return i == line.size() || line[i] == '#';
}

// The next line that is neither blank nor a # comment; false at the end.
bool next_data_line(LineReader& reader, std::string_view& line) {
  do {
    if (!reader.next(line)) return false;
  } while (skippable(line));
  return true;
}

// ------------------------------------------------------------ delimited text

// Splits a line into fields.  CSV fields may be quoted ("a,b", "" for ");
// whitespace input splits on runs of blanks.
class Splitter {
 public:
  explicit Splitter(char delim) : delim_(delim) {}

  // The fields of `line` (views into it, or into scratch_ for a quoted one).
  const std::vector<std::string_view>& split(std::string_view line) {
    fields_.clear();
    if (delim_ == ' ') {
      std::size_t i = 0;
      for (;;) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        if (i == line.size()) break;
        const std::size_t b = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
        fields_.push_back(line.substr(b, i - b));
      }
      return fields_;
    }
    if (delim_ == ',' && line.find('"') != std::string_view::npos) return split_quoted(line);
    std::size_t b = 0;
    for (;;) {
      const std::size_t e = line.find(delim_, b);
      if (e == std::string_view::npos) {
        fields_.push_back(line.substr(b));
        return fields_;
      }
      fields_.push_back(line.substr(b, e - b));
      b = e + 1;
    }
  }

  bool unterminated() const { return unterminated_; }

 private:
  const std::vector<std::string_view>& split_quoted(std::string_view line) {
    scratch_.clear();
    scratch_.reserve(line.size());  // views into scratch_ must not move
    unterminated_ = false;
    std::size_t i = 0;
    for (;;) {
      while (i < line.size() && line[i] == ' ') ++i;
      if (i < line.size() && line[i] == '"') {
        const std::size_t b = scratch_.size();
        ++i;
        for (;;) {
          if (i >= line.size()) {
            unterminated_ = true;
            break;
          }
          if (line[i] == '"') {
            if (i + 1 < line.size() && line[i + 1] == '"') {
              scratch_ += '"';
              i += 2;
              continue;
            }
            ++i;
            break;
          }
          scratch_ += line[i++];
        }
        while (i < line.size() && line[i] != ',') scratch_ += line[i++];  // junk after the quote stays
        fields_.push_back(std::string_view(scratch_).substr(b));
      } else {
        const std::size_t e = std::min(line.find(',', i), line.size());
        fields_.push_back(line.substr(i, e - i));
        i = e;
      }
      if (i >= line.size()) return fields_;
      ++i;  // the comma
      if (i == line.size()) {
        fields_.push_back(std::string_view());
        return fields_;
      }
    }
  }

  char delim_;
  std::vector<std::string_view> fields_;
  std::string scratch_;
  bool unterminated_ = false;
};

class DelimitedSource final : public RowSource {
 public:
  DelimitedSource(std::unique_ptr<LineReader> reader, InputFormat fmt, const std::vector<std::string>& columns)
      : reader_(std::move(reader)), fmt_(fmt), split_(delimiter(fmt)) {
    if (!columns.empty()) {
      columns_ = columns;
    } else {
      std::string_view line;
      if (!next_data_line(*reader_, line)) throw Error("the input has no header row");
      for (std::string_view f : split_.split(line)) columns_.push_back(normalise_name(f));
      std::unordered_set<std::string> seen;
      for (const auto& c : columns_) {
        if (c.empty()) throw Error(fmt::format("line {}: empty column name in the header", reader_->line_number()));
        if (!seen.insert(c).second)
          throw Error(fmt::format("line {}: column \"{}\" appears twice in the header", reader_->line_number(), c));
        if (c.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_.") != std::string::npos ||
            !std::isalpha(static_cast<unsigned char>(c[0])))
          throw Error(fmt::format("line {}: {} is not a column name (no header row? name the columns with --columns)",
                                  reader_->line_number(), quote(c)));
      }
    }
  }

  bool next(double* values, bool* present, RowStatus& st) override {
    std::string_view line;
    if (!next_data_line(*reader_, line)) return false;
    st.line = reader_->line_number();
    st.error.clear();
    const std::size_t n = columns_.size();
    if (fmt_ != InputFormat::whitespace && fast_delimited(line, values, present, st)) return true;
    const auto& fields = split_.split(line);
    for (std::size_t c = 0; c < n; ++c) {
      present[c] = false;
      if (c >= fields.size()) continue;
      const NumStatus s = parse_number(fields[c], values[c]);
      if (s == NumStatus::ok) {
        present[c] = true;
      } else if (st.error.empty()) {
        st.error = columns_[c] + ": " + describe(s, fields[c]);
      }
    }
    if (split_.unterminated()) {
      st.error = "unterminated quoted field";
    } else if (fields.size() != n) {
      st.error = fmt::format("expected {} fields ({}), got {}", n, fmt::join(columns_, ","), fields.size());
    }
    return true;
  }

  InputFormat format() const override { return fmt_; }

  // The common case, field by field in place.  False, having done nothing
  // that matters, when a CSV field is quoted: the splitter then undoes quotes.
  bool fast_delimited(std::string_view line, double* values, bool* present, RowStatus& st) {
    const char delim = fmt_ == InputFormat::csv ? ',' : '\t';
    const std::size_t n = columns_.size();
    const char* p = line.data();
    const char* const end = p + line.size();
    std::size_t count = 0;
    for (;; ++count) {
      if (p != end && *p == '"' && fmt_ == InputFormat::csv) {
        st.error.clear();
        return false;
      }
      // a plain number parses straight from the line, and from_chars's end
      // is the field's end: no separate scan for the delimiter
      if (count < n && p != end && ((*p >= '0' && *p <= '9') || *p == '-' || *p == '.')) {
        double v;
        const auto r = std::from_chars(p, end, v, std::chars_format::general);
        if (r.ec == std::errc() && (r.ptr == end || *r.ptr == delim) && r.ptr[-1] >= '0' && r.ptr[-1] <= '9') {
          values[count] = v;  // digits last: never nan or inf
          present[count] = true;
          if (r.ptr == end) break;
          p = r.ptr + 1;
          continue;
        }
      }
      const char* e = p;
      while (e != end && *e != delim) ++e;
      if (count < n) {
        const std::string_view f(p, static_cast<std::size_t>(e - p));
        const NumStatus s = parse_number(f, values[count]);
        present[count] = s == NumStatus::ok;
        if (s != NumStatus::ok && st.error.empty()) st.error = columns_[count] + ": " + describe(s, f);
      }
      if (e == end) break;
      p = e + 1;
    }
    ++count;
    for (std::size_t c = count; c < n; ++c) present[c] = false;
    if (count != n) st.error = fmt::format("expected {} fields ({}), got {}", n, fmt::join(columns_, ","), count);
    return true;
  }

  void on_refill(std::function<void()> hook) override { reader_->on_refill(std::move(hook)); }

 private:
  static char delimiter(InputFormat f) {
    return f == InputFormat::csv ? ',' : f == InputFormat::tsv ? '\t' : ' ';
  }
  std::unique_ptr<LineReader> reader_;
  InputFormat fmt_;
  Splitter split_;
};

// ---------------------------------------------------------------------- JSON

const char* json_type_name(simdjson::ondemand::json_type t) {
  using simdjson::ondemand::json_type;
  switch (t) {
    case json_type::array: return "an array";
    case json_type::object: return "an object";
    case json_type::string: return "a string";
    case json_type::boolean: return "a boolean";
    case json_type::null: return "null";
    default: return "a number";
  }
}

// Reads one JSON object into values by column; shared by NDJSON and JSON arrays.
class ObjectReader {
 public:
  // Parses [p, p+len) (readable to p+capacity).  With `learn`, the keys
  // become the columns (the first object of the input).
  void read(const char* p, std::size_t len, std::size_t capacity, std::vector<std::string>& columns, bool learn,
            double* values, bool* present, std::string& error) {
    const std::size_t n = columns.size();
    for (std::size_t c = 0; c < n; ++c) present[c] = false;
    auto fail = [&](std::string msg) {
      if (error.empty()) error = std::move(msg);
    };
    simdjson::ondemand::document doc;
    if (parser_.iterate(simdjson::padded_string_view(p, len, capacity)).get(doc)) {
      fail("not valid JSON");
      return;
    }
    simdjson::ondemand::object obj;
    if (const auto err = doc.get_object().get(obj)) {
      simdjson::ondemand::json_type t;
      const bool typed = err == simdjson::INCORRECT_TYPE && !doc.type().get(t);
      fail(typed ? fmt::format("not a JSON object but {}", json_type_name(t))
                 : fmt::format("not valid JSON ({})", simdjson::error_message(err)));
      return;
    }
    std::size_t seen = 0;
    for (auto field : obj) {
      std::string_view key;
      if (field.unescaped_key().get(key)) {
        fail("not valid JSON");
        return;
      }
      const std::string k = normalise_name(key);
      if (k == "matrix") {  // the JSON output's "matrix": [[m11, m12, m13], [...], [...]]
        if (!read_matrix(field, columns, learn, values, present, seen, fail)) return;
        continue;
      }
      std::size_t c = 0;
      while (c < columns.size() && columns[c] != k) ++c;
      if (c == columns.size()) {
        if (!learn) {
          fail(fmt::format("unknown key {} (the first object has {})", quote(key), fmt::join(columns, ",")));
          continue;
        }
        columns.push_back(k);
        continue;
      }
      if (learn) {
        fail(fmt::format("key {} appears twice", quote(key)));
        continue;
      }
      if (c < n && present[c]) {
        fail(fmt::format("key {} appears twice", quote(key)));
        continue;
      }
      simdjson::ondemand::value v;
      if (field.value().get(v)) {
        fail("not valid JSON");
        return;
      }
      simdjson::ondemand::json_type t;
      if (v.type().get(t)) {
        fail(k + ": not valid JSON");
        return;
      }
      if (t != simdjson::ondemand::json_type::number) {
        fail(fmt::format("{}: expected a number, got {}", k, json_type_name(t)));
        continue;
      }
      double d;
      if (v.get_double().get(d) || !std::isfinite(d)) {
        std::string_view raw = v.raw_json_token();
        while (!raw.empty() && (raw.back() == ' ' || raw.back() == '\n' || raw.back() == '\r')) raw.remove_suffix(1);
        fail(k + ": not a finite number: " + quote(raw));
        continue;
      }
      values[c] = d;
      present[c] = true;
      ++seen;
    }
    const char* rest = nullptr;  // in bounds after the object: something follows it
    if (doc.current_location().get(rest) == simdjson::SUCCESS) fail("not valid JSON (content after the object)");
    if (learn) return;
    if (error.empty() && seen != n) {
      std::string missing;
      for (std::size_t c = 0; c < n; ++c)
        if (!present[c]) missing += (missing.empty() ? "" : ",") + columns[c];
      fail("missing key " + missing);
    }
  }

 private:
  // "matrix" as the nine columns m11 ... m33.  False when the JSON is broken
  // (the object cannot be read on).
  template <class Field, class Fail>
  bool read_matrix(Field& field, std::vector<std::string>& columns, bool learn, double* values, bool* present,
                   std::size_t& seen, Fail& fail) {
    const auto& m = matrix_names;
    std::size_t at[9];
    for (std::size_t e = 0; e < 9; ++e) {
      at[e] = 0;
      while (at[e] < columns.size() && columns[at[e]] != m[e]) ++at[e];
      if (learn) {
        if (at[e] < columns.size()) {
          fail(fmt::format("key {} appears twice (as itself and in \"matrix\")", m[e]));
          return true;
        }
        columns.emplace_back(m[e]);
      } else if (at[e] == columns.size()) {
        fail(fmt::format("unknown key \"matrix\" (the first object has {})", fmt::join(columns, ",")));
        return true;
      } else if (present[at[e]]) {
        fail(fmt::format("key {} appears twice (as itself and in \"matrix\")", m[e]));
        return true;
      }
    }
    if (learn) return true;
    const char* shape = "matrix: expected [[m11,m12,m13],[m21,m22,m23],[m31,m32,m33]]";
    simdjson::ondemand::array rows;
    if (field.value().get_array().get(rows)) {
      fail(shape);
      return false;
    }
    std::size_t e = 0;
    for (auto row : rows) {
      simdjson::ondemand::array r;
      if (row.get_array().get(r)) {
        fail(shape);
        return false;
      }
      std::size_t j = 0;
      for (auto x : r) {
        double d;
        if (e >= 9 || j >= 3 || x.get_double().get(d)) {
          fail(shape);
          return false;
        }
        if (!std::isfinite(d)) {
          fail(fmt::format("{}: not a finite number", m[e]));
          return false;
        }
        values[at[e]] = d;
        present[at[e]] = true;
        ++e, ++j;
        ++seen;
      }
      if (j != 3) {
        fail(shape);
        return false;
      }
    }
    if (e != 9) fail(shape);
    return e == 9;
  }

  simdjson::ondemand::parser parser_;
};

class NdjsonSource final : public RowSource {
 public:
  explicit NdjsonSource(std::unique_ptr<LineReader> reader) : reader_(std::move(reader)) {
    std::string_view line;
    if (!next_data_line(*reader_, line)) throw Error("the input has no rows");
    std::string error;
    objects_.read(line.data(), line.size(), reader_->capacity_from(line.data()), columns_, true, nullptr, nullptr,
                  error);
    if (!error.empty()) throw Error(fmt::format("line {}: {}", reader_->line_number(), error));
    reader_->unget();
  }

  bool next(double* values, bool* present, RowStatus& st) override {
    std::string_view line;
    if (!next_data_line(*reader_, line)) return false;
    st.line = reader_->line_number();
    st.error.clear();
    objects_.read(line.data(), line.size(), reader_->capacity_from(line.data()), columns_, false, values, present,
                  st.error);
    return true;
  }

  InputFormat format() const override { return InputFormat::ndjson; }
  void on_refill(std::function<void()> hook) override { reader_->on_refill(std::move(hook)); }

 private:
  std::unique_ptr<LineReader> reader_;
  ObjectReader objects_;
};

// A JSON array of objects, framed element by element so that it streams:
// the framer only tracks strings and nesting to find where each element
// ends; simdjson parses the element.
class JsonArraySource final : public RowSource {
 public:
  explicit JsonArraySource(std::unique_ptr<LineReader> reader) : reader_(std::move(reader)) {
    if (!frame_next()) throw Error("the JSON array has no elements");
    std::string error;
    objects_.read(elem_.data(), elem_len_, elem_.capacity(), columns_, true, nullptr, nullptr, error);
    if (!error.empty()) throw Error(fmt::format("line {}: {}", elem_line_, error));
    replay_ = true;
  }

  bool next(double* values, bool* present, RowStatus& st) override {
    if (!replay_ && !frame_next()) return false;
    replay_ = false;
    st.line = elem_line_;
    st.error.clear();
    objects_.read(elem_.data(), elem_len_, elem_.capacity(), columns_, false, values, present, st.error);
    return true;
  }

  InputFormat format() const override { return InputFormat::json; }
  void on_refill(std::function<void()> hook) override { reader_->on_refill(std::move(hook)); }

 private:
  // Next byte of the input, or -1 at the end.
  int get() {
    while (pos_ >= line_.size() + 1) {  // +1: the newline after each line
      if (!reader_->next(line_)) return -1;
      pos_ = 0;
    }
    const int c = pos_ < line_.size() ? static_cast<unsigned char>(line_[pos_]) : '\n';
    ++pos_;
    return c;
  }
  int get_nonblank() {
    int c;
    do c = get();
    while (c == ' ' || c == '\t' || c == '\n' || c == '\r');
    return c;
  }
  [[noreturn]] void fatal(const std::string& msg) {
    throw Error(fmt::format("line {}: {}", reader_->line_number(), msg));
  }

  // Frames the next element into elem_; false after the closing ']'.
  bool frame_next() {
    int c = get_nonblank();
    if (state_ == 0) {
      if (c != '[') fatal("a JSON input must be an array of objects or NDJSON (one object a line)");
      state_ = 1;
      c = get_nonblank();
      if (c == ']') {
        state_ = 3;
        return false;
      }
    } else if (state_ == 2) {
      if (c == ']') {
        state_ = 3;
        if (get_nonblank() != -1) fatal("content after the end of the JSON array");
        return false;
      }
      if (c != ',') fatal(c == -1 ? "the JSON array is not closed at the end of the input"
                                  : "expected ',' or ']' between array elements");
      c = get_nonblank();
    } else if (state_ == 3) {
      return false;
    }
    if (c == -1) fatal("the JSON array is not closed at the end of the input");
    elem_line_ = reader_->line_number();
    elem_.clear();
    int depth = 0;
    bool in_string = false, escape = false;
    for (;; c = get()) {
      if (c == -1) fatal("the JSON array is not closed at the end of the input");
      if (in_string) {
        if (escape) escape = false;
        else if (c == '\\') escape = true;
        else if (c == '"') in_string = false;
      } else if (c == '"') {
        in_string = true;
      } else if (c == '{' || c == '[') {
        ++depth;
      } else if (c == '}' || c == ']') {
        if (depth == 0) {  // the array's own ']': unread it
          --pos_;
          break;
        }
        if (--depth == 0) {  // the element is complete
          elem_.push_back(static_cast<char>(c));
          break;
        }
      } else if (c == ',' && depth == 0) {
        --pos_;
        break;
      }
      if (elem_.size() > max_line) fatal("a JSON array element longer than 64 MiB");
      elem_.push_back(static_cast<char>(c));
    }
    elem_len_ = elem_.size();
    elem_.resize(elem_len_ + simdjson::SIMDJSON_PADDING);
    elem_.resize(elem_len_);  // capacity keeps the padding simdjson reads
    state_ = 2;
    return true;
  }

  std::unique_ptr<LineReader> reader_;
  ObjectReader objects_;
  std::string_view line_;
  std::size_t pos_ = 1;  // past the (absent) line: the first get() reads
  int state_ = 0;        // 0 before '[', 1 after it, 2 after an element, 3 after ']'
  std::string elem_;
  std::size_t elem_len_ = 0;
  std::uint64_t elem_line_ = 0;
  bool replay_ = false;
};

// ------------------------------------------------------------------- sweeps

class SweepSource final : public RowSource {
 public:
  SweepSource(std::vector<std::string> names, std::vector<Sweep> sweeps) : sweeps_(std::move(sweeps)), idx_(sweeps_.size(), 0) {
    columns_ = std::move(names);
  }

  bool next(double* values, bool* present, RowStatus& st) override {
    if (done_) return false;
    st.line = ++row_;
    st.error.clear();
    for (std::size_t k = 0; k < sweeps_.size(); ++k) {
      values[k] = sweeps_[k].at(idx_[k]);
      present[k] = true;
    }
    // advance the odometer, last sweep fastest
    std::size_t k = sweeps_.size();
    for (;;) {
      if (k == 0) {
        done_ = true;
        break;
      }
      --k;
      if (++idx_[k] < sweeps_[k].count) break;
      idx_[k] = 0;
    }
    return true;
  }

  std::string_view unit() const override { return "row"; }
  InputFormat format() const override { return InputFormat::automatic; }

 private:
  std::vector<Sweep> sweeps_;
  std::vector<std::uint64_t> idx_;
  std::uint64_t row_ = 0;
  bool done_ = false;
};

// ------------------------------------------------------------- read-ahead

// The state shared by the reading thread and the caller; the thread owns a
// reference, so that a run that stops early (abort, a closed pipe) can
// leave it blocked in read(2) and exit.
struct ReadAheadState {
  static constexpr std::size_t rows_per_batch = 4096, nslots = 4;

  struct Batch {
    std::vector<double> values;
    std::vector<char> present;
    std::vector<std::uint64_t> lines;
    std::vector<std::string> errors;
    std::size_t count = 0;
    bool finished = false;  // rows through the stage (else as the inner source gave them)
  };

  std::unique_ptr<RowSource> inner;
  std::unique_ptr<RowStage> stage;  // the reader's copy
  std::size_t ncol = 0;    // values of an inner row
  std::size_t width = 0;   // values of a finished row
  std::size_t stride = 0;  // room for either, per row of a batch
  std::size_t batches = 0;  // started by the reader: the even ones it finishes
  Batch slots[nslots];
  // slots[fill % nslots] is being filled; slots[take % nslots] is being
  // read; fill - take batches are published and not yet read.
  std::size_t fill = 0, take = 0;
  bool stop = false, done = false;
  bool owned = false;  // the reading thread holds slots[fill % nslots] (only it reads or writes this)
  std::exception_ptr failure;
  std::mutex m;
  std::condition_variable cv;

  ReadAheadState(std::unique_ptr<RowSource> in, std::unique_ptr<RowStage> st)
      : inner(std::move(in)), stage(std::move(st)), ncol(inner->columns().size()) {
    width = stage ? stage->columns().size() : ncol;
    stride = std::max(ncol, width);
    for (auto& b : slots) {
      b.values.resize(rows_per_batch * stride);
      b.present.resize(rows_per_batch * stride);
      b.lines.resize(rows_per_batch);
      b.errors.resize(rows_per_batch);
    }
  }

  // Makes the batch being filled visible, if the reading thread holds one
  // and it has rows (reading thread only).
  void publish() {
    std::lock_guard<std::mutex> lock(m);
    if (!owned || slots[fill % nslots].count == 0) return;
    ++fill;
    owned = false;
    cv.notify_all();
  }

  void produce() {
    std::unique_ptr<bool[]> p(new bool[ncol + 1]), fp(new bool[width + 1]);
    std::vector<double> v(ncol + 1);
    RowStatus st;
    try {
      while (inner->next(v.data(), p.get(), st)) {
        if (!owned) {  // a free slot to fill: waited for once a batch, not once a row
          std::unique_lock<std::mutex> lock(m);
          cv.wait(lock, [this] { return stop || fill - take < nslots; });
          if (stop) return;
          owned = true;
          slots[fill % nslots].finished = stage && batches++ % 2 == 0;
        }
        Batch& b = slots[fill % nslots];
        const std::size_t r = b.count;
        double* const out = b.values.data() + r * stride;
        if (b.finished) {
          stage->apply(v.data(), p.get(), out, fp.get(), st);
          for (std::size_t c = 0; c < width; ++c) b.present[r * stride + c] = fp[c];
        } else {
          std::copy_n(v.data(), ncol, out);
          for (std::size_t c = 0; c < ncol; ++c) b.present[r * stride + c] = p[c];
        }
        b.lines[r] = st.line;
        b.errors[r] = st.error;
        b.count = r + 1;
        if (b.count == rows_per_batch) publish();
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(m);
      failure = std::current_exception();
    }
    publish();
    std::lock_guard<std::mutex> lock(m);
    done = true;
    cv.notify_all();
  }
};

class ReadAhead final : public RowSource {
 public:
  ReadAhead(std::unique_ptr<RowSource> inner, bool may_block, std::unique_ptr<RowStage> stage)
      : mine_(stage ? stage->clone() : nullptr),
        s_(std::make_shared<ReadAheadState>(std::move(inner), std::move(stage))),
        may_block_(may_block) {
    columns_ = s_->stage ? s_->stage->columns() : s_->inner->columns();
    rawp_.reset(new bool[s_->ncol + 1]);
    // a read that may wait: hand over what is parsed so far first
    s_->inner->on_refill([s = s_.get()] { s->publish(); });
    thread_ = std::thread([s = s_] { s->produce(); });
  }

  ~ReadAhead() override {
    bool finished;
    {
      std::lock_guard<std::mutex> lock(s_->m);
      s_->stop = true;
      finished = s_->done;
    }
    s_->cv.notify_all();
    // It stops at its next row; only a read(2) of a terminal or a slow pipe
    // may never come back: such a reader keeps its state alive and is left
    // to the process's exit.
    if (finished || !may_block_) thread_.join();
    else thread_.detach();
  }

  bool next(double* values, bool* present, RowStatus& st) override {
    if (!cur_ || pos_ == cur_->count) {
      if (cur_) release();
      if (!acquire()) return false;
    }
    const std::size_t r = pos_++, at = r * s_->stride;
    st.line = cur_->lines[r];
    st.error = cur_->errors[r];
    if (!mine_ || cur_->finished) {
      const std::size_t n = s_->width;
      std::copy_n(cur_->values.data() + at, n, values);
      for (std::size_t c = 0; c < n; ++c) present[c] = cur_->present[at + c] != 0;
      return true;
    }
    // a batch left to this thread: finish its rows here
    const std::size_t n = s_->ncol;
    for (std::size_t c = 0; c < n; ++c) rawp_[c] = cur_->present[at + c] != 0;
    mine_->apply(cur_->values.data() + at, rawp_.get(), values, present, st);
    return true;
  }

  std::string_view unit() const override { return s_->inner->unit(); }
  InputFormat format() const override { return s_->inner->format(); }
  void on_refill(std::function<void()> hook) override { before_wait_ = std::move(hook); }

 private:
  bool acquire() {
    std::unique_lock<std::mutex> lock(s_->m);
    if (s_->take == s_->fill && !s_->done && before_wait_) {
      lock.unlock();
      before_wait_();  // about to wait: flush what was written so far
      lock.lock();
    }
    s_->cv.wait(lock, [this] { return s_->take < s_->fill || s_->done; });
    if (s_->take == s_->fill) {
      if (s_->failure) std::rethrow_exception(std::exchange(s_->failure, nullptr));
      return false;
    }
    cur_ = &s_->slots[s_->take % ReadAheadState::nslots];
    pos_ = 0;
    return true;
  }

  void release() {
    std::lock_guard<std::mutex> lock(s_->m);
    cur_->count = 0;
    cur_ = nullptr;
    ++s_->take;
    s_->cv.notify_all();
  }

  std::unique_ptr<RowStage> mine_;  // this thread's copy of the stage
  std::shared_ptr<ReadAheadState> s_;
  bool may_block_;
  std::unique_ptr<bool[]> rawp_;
  ReadAheadState::Batch* cur_ = nullptr;
  std::size_t pos_ = 0;
  std::function<void()> before_wait_;
  std::thread thread_;
};

}  // namespace

std::unique_ptr<RowSource> read_ahead(std::unique_ptr<RowSource> inner, bool may_block,
                                      std::unique_ptr<RowStage> stage) {
  return std::make_unique<ReadAhead>(std::move(inner), may_block, std::move(stage));
}

std::unique_ptr<RowSource> open_batch(int fd, InputFormat format, const std::vector<std::string>& columns,
                                      std::size_t chunk) {
  auto reader = std::make_unique<LineReader>(fd, chunk);
  if (format == InputFormat::automatic) {
    std::string_view line;
    if (!next_data_line(*reader, line)) throw EmptyInput("the input is empty");
    const std::size_t i = line.find_first_not_of(" \t");
    if (line[i] == '{') format = InputFormat::ndjson;
    else if (line[i] == '[') format = InputFormat::json;
    else if (line.find(',') != std::string_view::npos) format = InputFormat::csv;
    else if (line.find('\t') != std::string_view::npos) format = InputFormat::tsv;
    else if (line.find_first_of(" ", i) < line.find_last_not_of(" ")) format = InputFormat::whitespace;
    else format = InputFormat::csv;  // a single column: CSV, the common case
    reader->unget();
  }
  if (format == InputFormat::ndjson || format == InputFormat::json) {
    if (!columns.empty()) throw Error("--columns is for delimited input; JSON objects name their keys");
    if (format == InputFormat::ndjson) return std::make_unique<NdjsonSource>(std::move(reader));
    return std::make_unique<JsonArraySource>(std::move(reader));
  }
  return std::make_unique<DelimitedSource>(std::move(reader), format, columns);
}

std::unique_ptr<RowSource> open_sweeps(std::vector<std::string> names, std::vector<Sweep> sweeps) {
  return std::make_unique<SweepSource>(std::move(names), std::move(sweeps));
}

}  // namespace aeroframe::io
