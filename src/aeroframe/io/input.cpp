// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/io/input.hpp"

#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "aeroframe/error.hpp"

namespace aeroframe::io {

namespace {
constexpr std::size_t max_line = std::size_t{64} << 20;  // a longer line (or element) is an error
constexpr std::size_t padding = simdjson::SIMDJSON_PADDING;
}  // namespace

std::uint64_t count_newlines(const char* p, std::size_t n) {
  std::uint64_t total = 0;
#if defined(__SSE2__)
  // each byte lane counts its matches (cmpeq gives -1) up to 255 of them,
  // then psadbw sums the lanes
  const __m128i nl = _mm_set1_epi8('\n');
  while (n >= 16) {
    const std::size_t blocks = std::min<std::size_t>(n / 16, 255);
    __m128i lanes = _mm_setzero_si128();
    for (std::size_t k = 0; k < blocks; ++k, p += 16)
      lanes = _mm_sub_epi8(lanes, _mm_cmpeq_epi8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)), nl));
    const __m128i sums = _mm_sad_epu8(lanes, _mm_setzero_si128());
    total += static_cast<std::uint64_t>(_mm_cvtsi128_si32(sums)) + static_cast<std::uint64_t>(_mm_extract_epi16(sums, 4));
    n -= blocks * 16;
  }
#endif
  for (; n > 0; --n) total += *p++ == '\n' ? 1 : 0;
  return total;
}

InputReader::InputReader(int fd, std::size_t chunk) : fd_(fd), chunk_(chunk) {
  struct stat st {};
  may_wait_ = ::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode);
}

// The capacity is set once, for a read onto what a cut left over (two
// reads), so that the buffer is not moved (its pages touched again) when a
// longer partial line is left over; resizing writes nothing (Bytes).
void InputReader::room(Bytes& b, std::size_t n) const {
  if (b.size() >= n) return;
  if (b.capacity() < n) b.reserve(std::max(n, 2 * chunk_ + padding));
  b.resize(n);
}

bool InputReader::fill() {
  if (eof_) return false;
  if (begin_ > 0 && begin_ == end_) begin_ = end_ = framed_ = 0;
  if (pending_.size() < end_ + chunk_ + padding) {
    if (begin_ > 0) {  // move the rest to the front first
      std::memmove(pending_.data(), pending_.data() + begin_, end_ - begin_);
      end_ -= begin_;
      framed_ -= begin_;
      framer_.rebase(begin_);
      begin_ = 0;
    }
    room(pending_, end_ + chunk_ + padding);
  }
  for (;;) {
    const ssize_t n = ::read(fd_, pending_.data() + end_, chunk_);
    if (n > 0) {
      end_ += static_cast<std::size_t>(n);
      read_ += static_cast<std::uint64_t>(n);
      std::memset(pending_.data() + end_, 0, padding);  // what simdjson reads past the text: set, not stale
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

std::string_view InputReader::peek(std::size_t n) {
  while (end_ - begin_ < n && fill()) {
  }
  std::string_view v(pending_.data() + begin_, end_ - begin_);
  if (v.size() >= 3 && begin_ == 0 && line_ == 1 && v.substr(0, 3) == "\xEF\xBB\xBF") {  // a UTF-8 BOM is no part of the input
    begin_ += 3;
    framed_ = std::max(framed_, begin_);
    v.remove_prefix(3);
  }
  return v;
}

void InputReader::restrict_lines(std::uint64_t lo, std::uint64_t hi, std::uint64_t line) {
  if (::lseek(fd_, static_cast<off_t>(lo), SEEK_SET) < 0) throw Error(std::string("cannot seek the input: ") + std::strerror(errno));
  begin_ = end_ = framed_ = 0;
  read_ = lo;
  stop_at_ = hi;
  line_ = line;
}

void InputReader::restrict_elements(std::uint64_t lo, std::uint64_t hi, bool last_part) {
  elements_lo_ = lo;
  elements_hi_ = hi;
  last_part_ = last_part;
}

bool InputReader::more_than_a_chunk() const {
  struct stat st {};
  if (may_wait_ || ::fstat(fd_, &st) != 0) return false;
  const std::uint64_t size = std::min(static_cast<std::uint64_t>(st.st_size), stop_at_);
  return size > offset() && size - offset() > chunk_;
}

bool InputReader::at_end() { return begin_ == end_ && !fill(); }

void InputReader::skip(std::size_t bytes, std::uint64_t lines) {
  begin_ += bytes;
  framed_ = std::max(framed_, begin_);
  line_ += lines;
}

bool csv_ends_open(std::string_view line, bool open) {
  bool field_start = true;  // only blanks since the last delimiter
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (open) {
      if (ch == '"') {
        if (i + 1 < line.size() && line[i + 1] == '"') ++i;
        else open = field_start = false;
      }
    } else if (ch == ',') {
      field_start = true;
    } else if (ch == '"' && field_start) {
      open = true;
    } else if (ch != ' ') {
      field_start = false;
    }
  }
  return open;
}

QuotedRecord extend_csv_record(std::string_view text, std::size_t& pos, std::string_view& line, std::uint64_t& added,
                               std::uint64_t max_lines) {
  std::size_t at = pos;
  std::string_view next;
  for (std::uint64_t k = 1; next_line(text, at, next); ++k) {
    if (k >= max_lines) return QuotedRecord::too_many_lines;
    if (!csv_ends_open(next, true)) {
      line = std::string_view(line.data(), static_cast<std::size_t>(next.data() + next.size() - line.data()));
      pos = at;
      added = k;
      return QuotedRecord::closed;
    }
  }
  // the text ends inside the field: the record is all of it (less a final line break)
  std::string_view rest(line.data(), static_cast<std::size_t>(text.data() + text.size() - line.data()));
  added = count_newlines(text.data() + pos, text.size() - pos) + (pos < text.size() && text.back() != '\n' ? 1 : 0);
  if (rest.back() == '\n') rest.remove_suffix(1);
  if (!rest.empty() && rest.back() == '\r') rest.remove_suffix(1);
  line = rest;
  pos = text.size();
  return QuotedRecord::open_at_end;
}

bool next_record(std::string_view text, std::size_t& pos, std::string_view& record, std::uint64_t& more, bool quoted) {
  more = 0;
  if (!next_line(text, pos, record)) return false;
  if (quoted && !skippable(record) && std::memchr(record.data(), '"', record.size()) && csv_ends_open(record, false))
    extend_csv_record(text, pos, record, more, UINT64_MAX);
  return true;
}

// How much of text (the pending bytes; its first `whole_lines` bytes end
// with a newline) makes whole CSV records: a cut inside a quoted field would
// split a record between two chunks.  0: none yet, read more.
std::size_t InputReader::record_cut(std::string_view text, std::size_t whole_lines) const {
  if (!eof_) text = text.substr(0, whole_lines);  // a partial last line may go on
  std::size_t pos = 0, cut = 0;
  std::string_view line;
  for (;;) {
    if (!std::memchr(text.data() + pos, '"', text.size() - pos)) return text.size();  // no quote left: every line is a record
    if (!next_line(text, pos, line)) return cut;
    if (skippable(line) || !csv_ends_open(line, false)) {
      cut = pos;
      continue;
    }
    std::uint64_t added = 0;
    switch (extend_csv_record(text, pos, line, added, max_quoted_lines)) {
      case QuotedRecord::closed: cut = pos; break;
      case QuotedRecord::too_many_lines: return pos;  // the first line alone, and the chunk ends there
      case QuotedRecord::open_at_end: return eof_ ? text.size() : cut;
    }
  }
}

bool InputReader::next_lines(Chunk& c, bool count_lines) {
  c.reset();
  peek(0);  // the BOM
  if (offset() >= stop_at_) return false;
  for (;;) {
    // whole lines: up to the last newline of what is pending
    const char* const b = pending_.data() + begin_;
    const std::size_t n = end_ - begin_;
    const void* nl = n ? memrchr(b, '\n', n) : nullptr;
    std::size_t take = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - b) + 1 : eof_ ? n : 0;
    if (quoted_ && take) take = record_cut(std::string_view(b, n), nl ? take : 0);
    // --chunk: the part ends at a record start; what follows was read only to
    // decide records as one run does (a quoted field open for 1000 lines)
    if (take && offset() + take > stop_at_) take = static_cast<std::size_t>(stop_at_ - offset());
    if (take) {
      c.first_line = line_;
      if (count_lines) line_ += count_newlines(b, take) + (b[take - 1] == '\n' ? 0 : 1);
      // the chunk takes the buffer as it is (no copy of its lines); what
      // follows them moves to the chunk's old buffer, the next pending one
      const std::size_t cut = begin_ + take, rest = end_ - cut;
      Bytes next = std::move(c.bytes);
      room(next, rest + chunk_ + padding);
      std::memcpy(next.data(), pending_.data() + cut, rest);
      std::memset(next.data() + rest, 0, padding);
      c.bytes = std::move(pending_);
      c.offset = begin_;
      c.size = take;
      pending_ = std::move(next);
      begin_ = framed_ = 0;
      end_ = rest;
      return true;
    }
    if (n >= max_line) throw Error(fmt::format("line {}: longer than {} MiB", line_, max_line >> 20));
    if (!fill() && begin_ == end_) return false;
  }
}

bool InputReader::next_elements(Chunk& c) {
  c.reset();
  peek(0);
  if (broken_) return false;
  for (;;) {
    std::vector<Element> found;  // in pending_'s offsets
    std::string error;
    bool ok = framer_.feed(pending_.data() + framed_, end_ - framed_, framed_, found, error);
    framed_ = end_;
    if (ok && eof_ && !framer_.finish(error)) ok = false;  // at the end, the array must be closed
    // --chunk: the elements that start in this part only
    const std::uint64_t base = read_ - end_;  // the file offset of pending_[0]
    bool past = false;
    std::size_t keep = 0;
    for (const Element& e : found) {
      const std::uint64_t at = base + e.offset;
      if (at >= elements_hi_) {
        past = true;
        break;
      }
      last_good_ = at + e.length;
      if (at >= elements_lo_) found[keep++] = e;
    }
    const bool dropped = keep < found.size() && !past;
    found.resize(keep);
    if (past) {  // the next part's first element: this part ends before it
      ok = true;
      error.clear();
      broken_ = true;
      if (found.empty()) return false;
    } else if (!ok && (last_good_ < elements_lo_ || (last_good_ >= elements_hi_ && !last_part_))) {
      broken_before_ = last_good_ < elements_lo_;  // said by the part that holds it
      broken_ = true;
      if (found.empty()) return false;
      ok = true;
      error.clear();
    } else if (ok && found.empty() && dropped) {  // elements of an earlier part: consumed, not handed out
      begin_ = framer_.state() == JsonArrayFramer::State::in_element ? framer_.element_start() : end_;
    }
    if (!found.empty() || !ok) {
      // the complete elements; an element that goes on stays for the next chunk
      const bool partial = ok && framer_.state() == JsonArrayFramer::State::in_element;
      const std::size_t cut = partial ? framer_.element_start() : end_;
      const std::size_t take = cut - begin_;
      room(c.bytes, take + padding);
      std::memcpy(c.bytes.data(), pending_.data() + begin_, take);
      std::memset(c.bytes.data() + take, 0, padding);
      c.size = take;
      for (Element e : found) {
        e.offset -= begin_;
        c.elements.push_back(e);
      }
      c.first_line = c.elements.empty() ? framer_.line() : c.elements.front().line;
      begin_ = cut;
      if (!ok) {
        c.fatal = error;
        broken_ = true;
      }
      return true;
    }
    if (eof_) return false;  // the array closed, and nothing follows
    if (end_ - begin_ >= max_line) {
      c.fatal = fmt::format("line {}: a JSON array element longer than {} MiB", framer_.line(), max_line >> 20);
      broken_ = true;
      return true;
    }
    fill();
  }
}

}  // namespace aeroframe::io
