// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/io/sink.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "aeroframe/io/number.hpp"

namespace aeroframe::io {

std::string json_string(std::string_view s) {
  std::string o = "\"";
  const auto* u = reinterpret_cast<const unsigned char*>(s.data());
  const std::size_t n = s.size();
  for (std::size_t i = 0; i < n;) {
    const unsigned char c = u[i];
    if (c == '"' || c == '\\') {
      o += '\\';
      o += static_cast<char>(c);
      ++i;
    } else if (c == '\n' || c == '\r' || c == '\t') {  // the short escapes, as jq writes them
      o += c == '\n' ? "\\n" : c == '\r' ? "\\r" : "\\t";
      ++i;
    } else if (c < 0x20) {
      o += fmt::format("\\u{:04x}", c);
      ++i;
    } else if (c < 0x80) {
      o += static_cast<char>(c);
      ++i;
    } else if (const std::size_t len = utf8_length(s, i)) {
      o.append(s.substr(i, len));
      i += len;
    } else {  // not UTF-8: the replacement character
      o += "\xEF\xBF\xBD";
      ++i;
    }
  }
  return o + "\"";
}

bool is_json_number(std::string_view s) {
  std::size_t i = 0;
  auto digits = [&] {
    const std::size_t b = i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
    return i > b;
  };
  if (i < s.size() && s[i] == '-') ++i;
  if (i < s.size() && s[i] == '0') {
    ++i;
  } else if (!digits()) {
    return false;
  }
  if (i < s.size() && s[i] == '.') {
    ++i;
    if (!digits()) return false;
  }
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (!digits()) return false;
  }
  return i == s.size();
}

namespace {

// The text of a quoted CSV field: "a ""b""" -> a "b".  Junk after the
// closing quote is kept (it was part of the field).
std::string unquote_csv(std::string_view raw) {
  std::string s;
  std::size_t i = raw.find('"');
  if (i == std::string_view::npos) return std::string(raw);
  for (++i; i < raw.size(); ++i) {
    if (raw[i] == '"') {
      if (i + 1 < raw.size() && raw[i + 1] == '"') {
        s += '"';
        ++i;
        continue;
      }
      s.append(raw.substr(i + 1));
      break;
    }
    s += raw[i];
  }
  return s;
}

// The text of a JSON string token ("a\"b" -> a"b); other tokens as written.
std::string json_text(std::string_view raw) {
  if (raw.empty() || raw.front() != '"') return std::string(raw);
  std::string s;
  for (std::size_t i = 1; i + 1 < raw.size(); ++i) {
    if (raw[i] != '\\' || i + 2 >= raw.size()) {
      s += raw[i];
      continue;
    }
    const char e = raw[++i];
    switch (e) {
      case 'n': s += '\n'; break;
      case 't': s += '\t'; break;
      case 'r': s += '\r'; break;
      case 'b': s += '\b'; break;
      case 'f': s += '\f'; break;
      case 'u': {  // \uXXXX as UTF-8 (surrogate pairs joined)
        unsigned cp = 0;
        if (i + 4 < raw.size() && std::sscanf(std::string(raw.substr(i + 1, 4)).c_str(), "%4x", &cp) == 1) {
          i += 4;
          if (cp >= 0xD800 && cp < 0xDC00 && i + 6 < raw.size() && raw[i + 1] == '\\' && raw[i + 2] == 'u') {
            unsigned lo = 0;
            if (std::sscanf(std::string(raw.substr(i + 3, 4)).c_str(), "%4x", &lo) == 1 && lo >= 0xDC00 && lo < 0xE000) {
              cp = 0x10000 + ((cp - 0xD800) << 10) + (lo - 0xDC00);
              i += 6;
            }
          }
          if (cp < 0x80) {
            s += static_cast<char>(cp);
          } else if (cp < 0x800) {
            s += static_cast<char>(0xC0 | (cp >> 6));
            s += static_cast<char>(0x80 | (cp & 0x3F));
          } else if (cp < 0x10000) {
            s += static_cast<char>(0xE0 | (cp >> 12));
            s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
            s += static_cast<char>(0x80 | (cp & 0x3F));
          } else {
            s += static_cast<char>(0xF0 | (cp >> 18));
            s += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
            s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
            s += static_cast<char>(0x80 | (cp & 0x3F));
          }
        }
        break;
      }
      default: s += e;  // \" \\ \/
    }
  }
  return s;
}

std::string csv_quoted(std::string_view s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

// One pass over the bytes (find_first_of would call memchr once a byte).
bool needs_csv_quotes(std::string_view s) {
  for (const char c : s)
    if (c == ',' || c == '"' || c == '\n' || c == '\r') return true;
  return false;
}

void put_csv_text(Buffer& out, std::string_view s) {
  if (needs_csv_quotes(s)) out.put(csv_quoted(s));
  else out.put(s);
}

// Whether a quoted CSV field as read is well formed: blanks, a quote, the
// content with its quotes doubled, the closing quote last.  An unterminated
// field ("a) or junk after the closing quote ("a"b) is not: copied as it was,
// it would make the output's quotes unbalanced.
bool well_formed_quoted(std::string_view raw) {
  std::size_t i = 0;
  while (i < raw.size() && raw[i] == ' ') ++i;
  if (i == raw.size() || raw[i] != '"') return false;
  for (++i; i < raw.size(); ++i) {
    if (raw[i] != '"') continue;
    if (i + 1 == raw.size()) return true;  // the closing quote, last
    if (raw[i + 1] != '"') return false;   // something after the closing quote
    ++i;                                   // "" inside
  }
  return false;  // never closed
}

// A cell's text as a person reads it (TSV, table): quotes and escapes removed.
std::string plain_text(const Cell& c) {
  switch (c.kind) {
    case Cell::Kind::csv_quoted: return unquote_csv(c.text);
    case Cell::Kind::json: return json_text(c.text);
    default: return std::string(c.text);
  }
}

}  // namespace

void write_cell(Buffer& out, const Cell& c, OutputFormat format) {
  if (c.kind == Cell::Kind::absent) {
    if (format == OutputFormat::json || format == OutputFormat::ndjson) out.put("null");
    return;
  }
  switch (format) {
    case OutputFormat::csv:
      if (c.kind == Cell::Kind::csv_quoted && well_formed_quoted(c.text)) out.put(c.text);  // a CSV field into CSV, as it was
      else if (c.kind == Cell::Kind::csv_quoted) put_csv_text(out, c.text);  // its bytes, quoted again
      else if (c.kind == Cell::Kind::json) put_csv_text(out, json_text(c.text));
      else put_csv_text(out, c.text);
      return;
    case OutputFormat::json:
    case OutputFormat::ndjson: {
      if (c.kind == Cell::Kind::json) {  // a JSON value into JSON, as it was
        out.put(c.text);
        return;
      }
      const std::string t = c.kind == Cell::Kind::csv_quoted ? unquote_csv(c.text) : std::string(c.text);
      if (t.empty()) out.put("null");
      else if (is_json_number(t)) out.put(t);  // the number's own digits: 7.155591674745665E-9 stays so
      else out.put(json_string(t));
      return;
    }
    default: {
      // TSV and tables hold no tab or line break in a field: each becomes a blank
      std::string t = c.kind == Cell::Kind::text ? std::string(c.text) : plain_text(c);
      for (char& ch : t)
        if (ch == '\t' || ch == '\n' || ch == '\r') ch = ' ';
      out.put(t);
    }
  }
}

namespace {

// One number, or a flag, as text.
inline void put_value(Buffer& out, double v, bool flag, bool json, int precision) {
  if (std::isnan(v)) {  // an absent optional value (the engine lets no other NaN through)
    if (json) out.put("null");
    return;
  }
  if (flag) {
    out.put(json ? (v != 0 ? std::string_view("true") : std::string_view("false"))
                 : (v != 0 ? std::string_view("1") : std::string_view("0")));
    return;
  }
  char* p = out.reserve(max_number_chars);
  out.commit(format_number(p, v, precision));
}

class DelimitedSink final : public Sink {
 public:
  DelimitedSink(OutputFormat format, std::vector<OutColumn> c, const SinkOptions& o)
      : format_(format), delim_(format == OutputFormat::tsv ? '\t' : ','), cols_(std::move(c)), opt_(o) {
    row_first_ = !cols_.empty() && cols_[0].kind == OutColumn::Kind::row;
    for (std::size_t k = row_first_ ? 1 : 0; k < cols_.size(); ++k) {
      const OutColumn& col = cols_[k];
      numbers_only_ = numbers_only_ && (col.kind == OutColumn::Kind::value || col.kind == OutColumn::Kind::flag);
      numbers_.emplace_back(col.index, col.kind == OutColumn::Kind::flag);
    }
  }

  void begin(Buffer& out) override {
    if (!opt_.header) return;
    const std::size_t start = out.size();
    for (std::size_t k = 0; k < cols_.size(); ++k) {
      if (k) out.put(delim_);
      if (delim_ == ',' && cols_[k].kind != OutColumn::Kind::row) put_csv_text(out, cols_[k].name);
      else out.put(cols_[k].name);  // the header line as it was
    }
    if (out.size() == start) out.put("\"\"");  // never an empty line: a reader would skip it
    out.put('\n');
  }

  void record(Buffer& out, const Record& r) override {
    const std::size_t start = out.size();
    const bool good = r.error.empty();
    if (good && numbers_only_ && !cols_.empty() && (!row_first_ || r.text.data())) {  // numbers only, one reservation
      if (row_first_) out.put(r.text);  // --keep all: the line as it was, then the results
      char* p = out.reserve(numbers_.size() * (max_number_chars + 1) + 1);
      for (std::size_t k = 0; k < numbers_.size(); ++k) {
        if (k || row_first_) *p++ = delim_;
        const auto [index, flag] = numbers_[k];
        const double v = r.values[index];
        if (flag) *p++ = v != 0 ? '1' : '0';
        else if (!std::isnan(v)) p = format_number(p, v, opt_.precision);  // NaN: an absent optional result
      }
      out.commit(p);
      if (out.size() == start) out.put("\"\"");  // one absent optional result: never an empty line
      out.put('\n');
      return;
    }
    for (std::size_t k = 0; k < cols_.size(); ++k) {
      if (k) out.put(delim_);
      const OutColumn& c = cols_[k];
      switch (c.kind) {
        case OutColumn::Kind::text: write_cell(out, r.kept[c.index], format_); break;
        case OutColumn::Kind::row:
          if (r.text.data()) {
            out.put(r.text);
          } else {  // a line of another field count: its cells, so that every record has the header's width
            for (std::size_t j = 0; j < c.index; ++j) {
              if (j) out.put(delim_);
              write_cell(out, r.kept[j], format_);
            }
          }
          break;
        case OutColumn::Kind::error:
          if (!good) {
            if (delim_ == ',') put_csv_text(out, r.error);
            else out.put(r.error);
          }
          break;
        default: {
          const std::size_t i = good ? c.index : c.error_index;
          if (r.present[i]) put_value(out, r.values[i], c.kind == OutColumn::Kind::flag, false, opt_.precision);
        }
      }
    }
    // a record with nothing in it is "" (RFC 4180's empty field): CSV
    // readers skip an empty line, which would shift every row after it
    if (out.size() == start) out.put("\"\"");
    out.put('\n');
  }

  void finish(Buffer&, bool) override {}
  std::unique_ptr<Sink> clone() const override { return std::make_unique<DelimitedSink>(*this); }

 private:
  OutputFormat format_;
  char delim_;
  std::vector<OutColumn> cols_;
  SinkOptions opt_;
  bool numbers_only_ = true;  // no kept text, no error column: a good row is numbers only
  bool row_first_ = false;    // --keep all: the row as it was comes first
  std::vector<std::pair<std::size_t, bool>> numbers_;  // (value index, flag) of each column
};

class JsonSink final : public Sink {
 public:
  JsonSink(bool array, std::vector<OutColumn> c, const SinkOptions& o)
      : array_(array), format_(array ? OutputFormat::json : OutputFormat::ndjson), cols_(std::move(c)), opt_(o) {
    // m11 ... m33 in a row, in order, are one field: "matrix": [[m11, m12, m13], [...], [...]]
    for (std::size_t k = 0; k + 9 <= cols_.size() && matrix_at_ == npos; ++k) {
      bool run = true;
      for (std::size_t e = 0; e < 9; ++e)
        run = run && cols_[k + e].name == matrix_names[e] && cols_[k + e].kind == OutColumn::Kind::value;
      if (run) matrix_at_ = k;
    }
    std::vector<std::string> seen;
    for (std::size_t k = 0; k < cols_.size(); ++k) {
      std::string key = k == matrix_at_ ? "matrix" : cols_[k].name;
      if (std::find(seen.begin(), seen.end(), key) != seen.end() && cols_[k].kind == OutColumn::Kind::text)
        key += "#" + std::to_string(cols_[k].input_column);  // a repeated input column: JSON keys are unique
      seen.push_back(key);
      keys_.push_back(json_string(key) + ":");
    }
  }

  void begin(Buffer& out) override {
    if (array_) out.put('[');
  }

  void record(Buffer& out, const Record& r) override {
    out.put(array_ ? ",\n{" : "{");
    bool first = true;
    auto key = [&](std::size_t k) {
      if (!first) out.put(',');
      first = false;
      out.put(keys_[k]);
    };
    const bool good = r.error.empty();
    for (std::size_t k = 0; k < cols_.size(); ++k) {
      const OutColumn& c = cols_[k];
      if (c.kind == OutColumn::Kind::text) {
        if (r.kept[c.index].kind == Cell::Kind::absent) continue;  // a key the row does not have
        key(k);
        write_cell(out, r.kept[c.index], format_);
        continue;
      }
      if (!good) continue;  // a failed row: its kept columns, then line and error
      if (c.kind == OutColumn::Kind::error) {
        key(k);
        out.put("null");
        continue;
      }
      key(k);
      if (k == matrix_at_) {
        for (std::size_t e = 0; e < 9; ++e) {
          out.put(e == 0 ? "[[" : e % 3 == 0 ? "],[" : ",");
          put_value(out, r.values[cols_[k + e].index], false, true, opt_.precision);
        }
        out.put("]]");
        k += 8;
        continue;
      }
      put_value(out, r.values[c.index], c.kind == OutColumn::Kind::flag, true, opt_.precision);
    }
    if (!good) {
      if (!first) out.put(',');
      out.put(fmt::format("\"{}\":{},\"error\":{}", r.unit, r.line, json_string(r.error)));
    }
    out.put(array_ ? "}" : "}\n");
  }

  void finish(Buffer& out, bool any) override {
    if (array_) out.put(any ? "\n]\n" : "]\n");
  }
  std::size_t separator() const override { return array_ ? 1 : 0; }
  std::unique_ptr<Sink> clone() const override { return std::make_unique<JsonSink>(*this); }

 private:
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
  bool array_;
  OutputFormat format_;
  std::vector<OutColumn> cols_;
  SinkOptions opt_;
  std::size_t matrix_at_ = npos;  // where m11 ... m33 start, when they are together
  std::vector<std::string> keys_;
};

// For people: right-aligned columns.  Widths come from the first
// `buffered` rows, then rows stream with those widths (a wider value just
// widens its line).  A single record prints as a "name  value" list.
class TableSink final : public Sink {
 public:
  TableSink(std::vector<OutColumn> c, const SinkOptions& o) : cols_(std::move(c)), opt_(o), width_(cols_.size()) {
    for (std::size_t k = 0; k < cols_.size(); ++k) width_[k] = cols_[k].name.size();
  }

  void begin(Buffer&) override {}

  void record(Buffer& out, const Record& r) override {
    std::vector<std::string> cells(cols_.size());
    for (std::size_t k = 0; k < cols_.size(); ++k) {
      const OutColumn& c = cols_[k];
      char buf[max_number_chars];
      if (c.kind == OutColumn::Kind::text) {
        cells[k] = r.kept[c.index].kind == Cell::Kind::absent ? "-" : plain_text(r.kept[c.index]);
      } else if (c.kind == OutColumn::Kind::error) {
        cells[k] = r.error.empty() ? "-" : std::string(r.error);
      } else {
        const std::size_t i = r.error.empty() ? c.index : c.error_index;
        if (!r.present[i] || std::isnan(r.values[i])) cells[k] = "-";
        else if (c.kind == OutColumn::Kind::flag) cells[k] = r.values[i] != 0 ? "true" : "false";
        else cells[k].assign(buf, format_number(buf, r.values[i], opt_.precision));
      }
    }
    if (streaming_) {
      line(out, cells);
      return;
    }
    for (std::size_t k = 0; k < cells.size(); ++k) width_[k] = std::max(width_[k], cells[k].size());
    rows_.push_back(std::move(cells));
    if (rows_.size() == buffered) start_streaming(out);
  }

  void finish(Buffer& out, bool) override {
    if (streaming_) return;
    if (rows_.size() == 1) {
      std::size_t w = 0;
      for (const auto& f : cols_) w = std::max(w, f.name.size());
      for (std::size_t k = 0; k < cols_.size(); ++k) out.put(fmt::format("{:<{}}  {}\n", cols_[k].name, w, rows_[0][k]));
      return;
    }
    start_streaming(out);
  }

  std::unique_ptr<Sink> clone() const override { return nullptr; }

 private:
  static constexpr std::size_t buffered = 256;

  void start_streaming(Buffer& out) {
    streaming_ = true;
    if (!rows_.empty()) {  // the constants, once
      std::string pre;
      for (std::size_t k = 0; k < cols_.size(); ++k)
        if (cols_[k].constant) pre += fmt::format("{}{} = {}", pre.empty() ? "# " : ", ", cols_[k].name, rows_[0][k]);
      if (!pre.empty()) out.put(pre + "\n");
    }
    std::vector<std::string> head;
    for (const auto& f : cols_) head.push_back(f.name);
    line(out, head);
    for (const auto& r : rows_) line(out, r);
    rows_.clear();
  }

  void line(Buffer& out, const std::vector<std::string>& cells) {
    std::string s;
    for (std::size_t k = 0; k < cells.size(); ++k) {
      if (cols_[k].constant) continue;
      if (!s.empty()) s += "  ";
      s.append(width_[k] > cells[k].size() ? width_[k] - cells[k].size() : 0, ' ');
      s += cells[k];
    }
    s += '\n';
    out.put(s);
  }

  std::vector<OutColumn> cols_;
  SinkOptions opt_;
  std::vector<std::size_t> width_;
  std::vector<std::vector<std::string>> rows_;
  bool streaming_ = false;
};

}  // namespace

std::unique_ptr<Sink> make_sink(OutputFormat format, std::vector<OutColumn> columns, const SinkOptions& options) {
  switch (format) {
    case OutputFormat::csv:
    case OutputFormat::tsv: return std::make_unique<DelimitedSink>(format, std::move(columns), options);
    case OutputFormat::json: return std::make_unique<JsonSink>(true, std::move(columns), options);
    case OutputFormat::ndjson: return std::make_unique<JsonSink>(false, std::move(columns), options);
    default: return std::make_unique<TableSink>(std::move(columns), options);
  }
}

}  // namespace aeroframe::io
