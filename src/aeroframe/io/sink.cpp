// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/io/sink.hpp"

#include <fmt/format.h>
#include <pthread.h>
#include <unistd.h>

#include <csignal>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "aeroframe/error.hpp"
#include "aeroframe/io/number.hpp"

namespace aeroframe::io {

OutputFormat parse_output_format(std::string_view n) {
  if (n == "table") return OutputFormat::table;
  if (n == "csv") return OutputFormat::csv;
  if (n == "tsv") return OutputFormat::tsv;
  if (n == "json") return OutputFormat::json;
  if (n == "ndjson" || n == "jsonl") return OutputFormat::ndjson;
  throw Error("unknown output format \"" + std::string(n) + "\" (table, csv, tsv, json, ndjson)");
}

// -------------------------------------------------------------------- Writer

Writer::Writer(int fd, std::size_t capacity) : fd_(fd), buf_(capacity), pos_(buf_.data()) {}

void Writer::put(std::string_view s) {
  char* p = reserve(s.size());
  std::memcpy(p, s.data(), s.size());
  pos_ = p + s.size();
}

void Writer::make_room(std::size_t n) {
  // Write out the complete lines only and keep the partial last one, so
  // that whatever stops the process (SIGINT, a kill) leaves whole rows.
  const std::size_t used = static_cast<std::size_t>(pos_ - buf_.data());
  const char* nl = static_cast<const char*>(memrchr(buf_.data(), '\n', used));
  const std::size_t whole = nl ? static_cast<std::size_t>(nl - buf_.data()) + 1 : 0;
  const std::size_t rest = used - whole;
  if (whole > 0) {
    pos_ = buf_.data() + whole;
    flush();
    std::memmove(buf_.data(), buf_.data() + whole, rest);
    pos_ = buf_.data() + rest;
  }
  if (buf_.size() - rest < n) {  // a line longer than the buffer: grow it
    buf_.resize(std::max(2 * buf_.size(), rest + n));
    pos_ = buf_.data() + rest;
  }
}

void Writer::flush() {
  // Linux cuts a large write(2) short when a fatal signal arrives during it;
  // with the usual stop signals held until the buffer is out, SIGINT or
  // SIGTERM kills the process between writes, which end on whole lines.
  sigset_t stop, old;
  sigemptyset(&stop);
  sigaddset(&stop, SIGINT);
  sigaddset(&stop, SIGTERM);
  sigaddset(&stop, SIGHUP);
  pthread_sigmask(SIG_BLOCK, &stop, &old);
  const char* p = buf_.data();
  int error = 0;
  while (p < pos_) {
    const ssize_t w = ::write(fd_, p, static_cast<std::size_t>(pos_ - p));
    if (w < 0) {
      if (errno == EINTR) continue;
      error = errno;
      break;
    }
    p += w;
  }
  pos_ = buf_.data();
  pthread_sigmask(SIG_SETMASK, &old, nullptr);  // a held signal is delivered here
  if (error == EPIPE) throw BrokenPipe{};
  if (error) throw WriteError(std::string("write error: ") + std::strerror(error));
}

// ---------------------------------------------------------------- helpers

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
    } else if (c < 0x20) {
      o += fmt::format("\\u{:04x}", c);
      ++i;
    } else if (c < 0x80) {
      o += static_cast<char>(c);
      ++i;
    } else {
      // validate one UTF-8 sequence (no overlongs, no surrogates)
      std::size_t len = c >= 0xF0 && c <= 0xF4 ? 4 : c >= 0xE0 ? 3 : c >= 0xC2 && c <= 0xDF ? 2 : 0;
      bool ok = len > 0 && i + len <= n;
      for (std::size_t k = 1; ok && k < len; ++k) ok = (u[i + k] & 0xC0) == 0x80;
      if (ok && len == 3) ok = !(c == 0xE0 && u[i + 1] < 0xA0) && !(c == 0xED && u[i + 1] >= 0xA0);
      if (ok && len == 4) ok = !(c == 0xF0 && u[i + 1] < 0x90) && !(c == 0xF4 && u[i + 1] >= 0x90);
      if (ok) {
        o.append(s.substr(i, len));
        i += len;
      } else {
        o += "\xEF\xBF\xBD";
        ++i;
      }
    }
  }
  return o + "\"";
}

namespace {

// Appends one value as text.
inline void put_value(Writer& out, double v, bool flag, bool json, int precision) {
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
  DelimitedSink(char delim, std::vector<OutField> f, Writer& out, const SinkOptions& o)
      : delim_(delim), fields_(std::move(f)), out_(out), precision_(o.precision) {
    if (!o.header) return;
    for (std::size_t k = 0; k < fields_.size(); ++k) {
      if (k) out_.put(delim_);
      out_.put(fields_[k].name);
    }
    out_.put('\n');
  }

  void record(const double* v) override {
    const std::size_t n = fields_.size();
    for (std::size_t k = 0; k < n; ++k) {
      if (k) out_.put(delim_);
      put_value(out_, v[k], fields_[k].flag, false, precision_);
    }
    out_.put('\n');
  }

  void error_record(const double* v, const bool* present, std::string_view, std::uint64_t, std::string_view) override {
    for (std::size_t k = 0; k < fields_.size(); ++k) {
      if (k) out_.put(delim_);
      if (present[k]) put_value(out_, v[k], fields_[k].flag, false, precision_);
    }
    out_.put('\n');
  }

  void finish() override {}

 private:
  char delim_;
  std::vector<OutField> fields_;
  Writer& out_;
  int precision_;
};

class JsonSink final : public Sink {
 public:
  JsonSink(bool array, std::vector<OutField> f, Writer& out, const SinkOptions& o)
      : array_(array), fields_(std::move(f)), out_(out), precision_(o.precision) {
    // m11 ... m33 in a row, in order, are one field: "matrix": [[m11, m12, m13], [...], [...]]
    for (std::size_t k = 0; k + 9 <= fields_.size() && matrix_at_ == npos; ++k) {
      bool run = true;
      for (std::size_t e = 0; e < 9; ++e) run = run && fields_[k + e].name == matrix_names[e];
      if (run) matrix_at_ = k;
    }
    for (std::size_t k = 0; k < fields_.size(); ++k)
      keys_.push_back((k ? "," : "{") + json_string(k == matrix_at_ ? "matrix" : fields_[k].name) + ":");
    if (array_) out_.put('[');
  }

  void record(const double* v) override {
    begin();
    for (std::size_t k = 0; k < fields_.size(); ++k) {
      out_.put(keys_[k]);
      if (k == matrix_at_) {
        for (std::size_t e = 0; e < 9; ++e) {
          out_.put(e == 0 ? "[[" : e % 3 == 0 ? "],[" : ",");
          put_value(out_, v[k + e], false, true, precision_);
        }
        out_.put("]]");
        k += 8;
        continue;
      }
      put_value(out_, v[k], fields_[k].flag, true, precision_);
    }
    if (fields_.empty()) out_.put('{');
    out_.put('}');
    end();
  }

  void error_record(const double*, const bool*, std::string_view unit, std::uint64_t line,
                    std::string_view message) override {
    begin();
    out_.put(fmt::format("{{\"{}\":{},\"error\":{}}}", unit, line, json_string(message)));
    end();
  }

  void finish() override {
    if (array_) out_.put(count_ ? "\n]\n" : "]\n");
  }

 private:
  void begin() {
    if (array_) out_.put(count_ ? ",\n" : "\n");
    ++count_;
  }
  void end() {
    if (!array_) out_.put('\n');
  }
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
  bool array_;
  std::size_t matrix_at_ = npos;  // where m11 ... m33 start, when they are together
  std::vector<OutField> fields_;
  std::vector<std::string> keys_;
  Writer& out_;
  int precision_;
  std::uint64_t count_ = 0;
};

// For people: right-aligned columns.  Widths come from the first
// `buffered` rows, then rows stream with those widths (a wider value just
// widens its line).  A single record prints as a "name  value" list.
class TableSink final : public Sink {
 public:
  TableSink(std::vector<OutField> f, Writer& out, const SinkOptions& o)
      : fields_(std::move(f)), out_(out), opt_(o), width_(fields_.size()) {
    for (std::size_t k = 0; k < fields_.size(); ++k) width_[k] = fields_[k].name.size();
  }

  void record(const double* v) override { cells(v, nullptr); }

  void error_record(const double* v, const bool* present, std::string_view, std::uint64_t,
                    std::string_view) override {
    cells(v, present);
  }

  void finish() override {
    if (streaming_) return;
    if (rows_.size() == 1) {
      std::size_t w = 0;
      for (const auto& f : fields_) w = std::max(w, f.name.size());
      for (std::size_t k = 0; k < fields_.size(); ++k)
        out_.put(fmt::format("{:<{}}  {}\n", fields_[k].name, w, rows_[0][k]));
      return;
    }
    start_streaming();
  }

 private:
  static constexpr std::size_t buffered = 256;

  // One row of cells; an absent value (NaN, or not present) is "-".
  void cells(const double* v, const bool* present) {
    std::vector<std::string> c(fields_.size());
    for (std::size_t k = 0; k < fields_.size(); ++k) {
      char buf[max_number_chars];
      if ((present && !present[k]) || std::isnan(v[k])) c[k] = "-";
      else if (fields_[k].flag) c[k] = v[k] != 0 ? "true" : "false";
      else c[k].assign(buf, format_number(buf, v[k], opt_.precision));
    }
    add(std::move(c));
  }

  bool hidden(std::size_t k) const { return k < opt_.constant.size() && opt_.constant[k]; }

  void add(std::vector<std::string> cells) {
    if (streaming_) {
      line(cells);
      return;
    }
    for (std::size_t k = 0; k < cells.size(); ++k) width_[k] = std::max(width_[k], cells[k].size());
    rows_.push_back(std::move(cells));
    if (rows_.size() == buffered) start_streaming();
  }

  void start_streaming() {
    streaming_ = true;
    if (!rows_.empty()) {  // the constants, once
      std::string pre;
      for (std::size_t k = 0; k < fields_.size(); ++k)
        if (hidden(k)) pre += fmt::format("{}{} = {}", pre.empty() ? "# " : ", ", fields_[k].name, rows_[0][k]);
      if (!pre.empty()) out_.put(pre + "\n");
    }
    std::vector<std::string> head;
    for (const auto& f : fields_) head.push_back(f.name);
    line(head);
    for (const auto& r : rows_) line(r);
    rows_.clear();
  }

  void line(const std::vector<std::string>& cells) {
    std::string s;
    for (std::size_t k = 0; k < cells.size(); ++k) {
      if (hidden(k)) continue;
      if (!s.empty()) s += "  ";
      s.append(width_[k] > cells[k].size() ? width_[k] - cells[k].size() : 0, ' ');
      s += cells[k];
    }
    s += '\n';
    out_.put(s);
  }

  std::vector<OutField> fields_;
  Writer& out_;
  SinkOptions opt_;
  std::vector<std::size_t> width_;
  std::vector<std::vector<std::string>> rows_;
  bool streaming_ = false;
};

}  // namespace

std::unique_ptr<Sink> make_sink(OutputFormat format, std::vector<OutField> fields, Writer& out,
                                const SinkOptions& options) {
  switch (format) {
    case OutputFormat::csv: return std::make_unique<DelimitedSink>(',', std::move(fields), out, options);
    case OutputFormat::tsv: return std::make_unique<DelimitedSink>('\t', std::move(fields), out, options);
    case OutputFormat::json: return std::make_unique<JsonSink>(true, std::move(fields), out, options);
    case OutputFormat::ndjson: return std::make_unique<JsonSink>(false, std::move(fields), out, options);
    default: return std::make_unique<TableSink>(std::move(fields), out, options);
  }
}

}  // namespace aeroframe::io
