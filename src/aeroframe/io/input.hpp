// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Reading the input in chunks: whole lines (delimited text, NDJSON) or
// whole elements (a JSON array), each chunk handed to a worker as it is.
//
// The reader owns no row: it only cuts.  The start of the input can be
// looked at before anything is cut (peek), which is how the header and the
// keys of the first good JSON records are found before planning.
#pragma once

#include <simdjson.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "aeroframe/io/buffer.hpp"
#include "aeroframe/io/json_array.hpp"

namespace aeroframe::io {

/// A piece of the input and what became of it.
struct Chunk {
  std::uint64_t seq = 0;
  /// Input bytes, whole lines or elements; readable SIMDJSON_PADDING past size.
  Bytes bytes;
  std::size_t offset = 0;  ///< where the chunk's text starts in bytes
  std::size_t size = 0;
  std::uint64_t first_line = 1;   ///< the line number of bytes[0]
  std::vector<Element> elements;  ///< JSON array: the elements, at offsets into bytes
  std::string fatal;              ///< the input cannot go on after this chunk: why ("line N: ...")
  std::uint64_t sweep_begin = 0, sweep_end = 0;  ///< sweeps: the row indexes [begin, end)
  // what the worker made of it
  Buffer out, err;
  std::uint64_t lines = 0;  ///< lines seen (delimited and NDJSON)
  bool failed = false;      ///< a row failed
  bool stop = false;        ///< --on-error abort stopped in this chunk
  bool records = false;     ///< out holds a record
  /// Notes said once a run (RowRef::note): the line of the first row, the text.
  std::vector<std::pair<std::uint64_t, std::string>> notes;

  std::string_view text() const { return {bytes.data() + offset, size}; }
  void reset() {
    offset = size = 0;
    elements.clear();
    fatal.clear();
    out.clear();
    err.clear();
    lines = 0;
    failed = stop = records = false;
    notes.clear();
  }
};

class InputReader {
 public:
  /// `chunk`: the bytes one read(2) asks for.
  explicit InputReader(int fd, std::size_t chunk = std::size_t{1} << 18);

  /// The input from the current position on, at least n bytes unless it
  /// ends first; nothing is consumed.  Throws Error on a read error.
  std::string_view peek(std::size_t n);
  /// What is read and not consumed; reads once when that is nothing.
  std::string_view pending() { return peek(1); }
  /// One more read(2) onto what is pending (it may wait for a pipe); false
  /// at the end of the input.
  bool read_more() { return fill(); }
  /// True when nothing is left to read.
  bool at_end();
  /// True when a read may wait for its bytes (a pipe, a terminal), not a file.
  bool may_wait() const { return may_wait_; }
  /// True when the input is a file and more than one read of it is left
  /// (a hint: the file may change).
  bool more_than_a_chunk() const;
  /// Consumes the first `bytes` of what peek shows, holding `lines` lines.
  void skip(std::size_t bytes, std::uint64_t lines);
  /// The line number of the next byte.
  std::uint64_t line() const { return line_; }
  /// Sets the line number of the next byte (after a chunk's lines were
  /// counted by the worker that handled it).
  void set_line(std::uint64_t l) { line_ = l; }

  /// Cuts the next chunk of whole lines (the last line of the input may
  /// lack its newline): one read(2), more only for a line longer than that.
  /// With count_lines, the lines are counted here and line() moves on
  /// (threads); else the caller counts them.  False at the end.
  bool next_lines(Chunk& c, bool count_lines);
  /// The file offset of the next byte (of what peek shows).
  std::uint64_t offset() const { return read_ - (end_ - begin_); }
  /// --chunk, lines: from here on only the lines of the file's bytes
  /// [lo, hi), lo and hi at record starts, the line at lo numbered `line`
  /// (the bytes after hi are read, not handed out, so that records are cut
  /// as in one run).  What is pending is dropped; the input must be a file
  /// (it seeks).  Throws Error.
  void restrict_lines(std::uint64_t lo, std::uint64_t hi, std::uint64_t line);
  /// --chunk, a JSON array: only the elements that start in [lo, hi) are
  /// handed out; the array is still framed from its start, so that every
  /// part knows where elements begin.  A break in the array is said by the
  /// part that holds the end of the last good element before it; the parts
  /// after it end with no element and broken() true.
  void restrict_elements(std::uint64_t lo, std::uint64_t hi, bool last_part);
  /// True when a part of a JSON array ended at a break said by an earlier part.
  bool broken_before() const { return broken_before_; }
  /// CSV records: a chunk is cut only where no quoted field is open, so
  /// that a record whose quoted field holds a line break stays whole.
  void set_quoted_records(bool on) { quoted_ = on; }
  /// Cuts the next chunk of whole JSON array elements.  False at the end;
  /// c.fatal is set when the array is broken (its earlier elements are in c).
  bool next_elements(Chunk& c);

 private:
  bool fill();  // one read(2) into pending_; false at the end
  void room(Bytes& b, std::size_t n) const;  // b.size() at least n
  std::size_t record_cut(std::string_view text, std::size_t whole_lines) const;
  int fd_;
  std::size_t chunk_;
  Bytes pending_;  // read and not yet handed out
  std::size_t begin_ = 0, end_ = 0;
  bool eof_ = false, broken_ = false;
  bool may_wait_ = true;
  bool quoted_ = false;
  std::uint64_t read_ = 0;                      // bytes read from fd_ (its offset)
  std::uint64_t stop_at_ = UINT64_MAX;          // hand out no line from here on (--chunk)
  std::uint64_t elements_lo_ = 0, elements_hi_ = UINT64_MAX;  // --chunk of a JSON array
  bool last_part_ = true, broken_before_ = false;
  std::uint64_t last_good_ = 0;                 // the file offset past the last good element
  std::uint64_t line_ = 1;
  JsonArrayFramer framer_;
  std::size_t framed_ = 0;  // pending_ bytes [begin_, framed_) are already fed to the framer
};

/// The next line of `text` from `pos` (without '\n' and a final '\r'); pos
/// moves past it.  False at the end.
inline bool next_line(std::string_view text, std::size_t& pos, std::string_view& line) {
  if (pos >= text.size()) return false;
  const std::size_t nl = text.find('\n', pos);
  const std::size_t e = nl == std::string_view::npos ? text.size() : nl;
  line = text.substr(pos, e - pos);
  pos = nl == std::string_view::npos ? text.size() : nl + 1;
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  return true;
}

/// The number of '\n' in the n bytes at p: sixteen bytes a step, where
/// std::count takes one (the reader counts every line of every chunk, and
/// it is the pipeline's serial part).
std::uint64_t count_newlines(const char* p, std::size_t n);

/// Whether a CSV line ends inside a quoted field, given whether it began
/// in one.  RFC 4180: a quote opens a field only at the field's start (after
/// blanks), and inside a quoted field "" is a quote.
bool csv_ends_open(std::string_view line, bool open);

/// How a CSV record whose first line leaves a quoted field open goes on.
enum class QuotedRecord {
  closed,          ///< a later line closes the field: one record of several lines
  open_at_end,     ///< the text ends with the field open
  too_many_lines,  ///< still open after max_quoted_lines: the first line alone is the record
};

/// A quoted field may hold this many line breaks, less one: so that an
/// unbalanced quote costs one bad record, not the rest of the input.
constexpr std::uint64_t max_quoted_lines = 1000;

/// Extends `line`, the first line of a CSV record (from next_line, pos just
/// past it) that leaves a quoted field open, over the next lines of text
/// until one closes it, at most `max_lines` lines in all.  Then `line`
/// spans them (their line breaks inside), pos is past them and `added` is
/// the number of lines added.  On too_many_lines nothing moves.
QuotedRecord extend_csv_record(std::string_view text, std::size_t& pos, std::string_view& line, std::uint64_t& added,
                               std::uint64_t max_lines);

/// The next record of a chunk's text (cut by next_lines) from pos: a line,
/// or, for CSV (`quoted`), a line that leaves a quoted field open together
/// with the lines up to the one that closes it (the chunk ends where no
/// field is open, so the record ends in it).  `more` is the number of lines
/// after the first.  A blank or comment line is a record of its own.  This
/// is how the workers read a chunk, and how --chunk finds record starts.
/// False at the end.
bool next_record(std::string_view text, std::size_t& pos, std::string_view& record, std::uint64_t& more, bool quoted);

/// A line that holds no row: blank, or a # comment.
inline bool skippable(std::string_view line) {
  std::size_t i = 0;
  while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
  return i == line.size() || line[i] == '#';
}

}  // namespace aeroframe::io
