// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/io/input.hpp"

#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "aeroframe/error.hpp"

namespace aeroframe::io {

namespace {
constexpr std::size_t max_line = std::size_t{64} << 20;  // a longer line (or element) is an error
constexpr std::size_t padding = simdjson::SIMDJSON_PADDING;
}  // namespace

InputReader::InputReader(int fd, std::size_t chunk) : fd_(fd), chunk_(chunk) {
  struct stat st {};
  may_wait_ = ::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode);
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
    if (pending_.size() < end_ + chunk_ + padding) pending_.resize(end_ + chunk_ + padding);
  }
  for (;;) {
    const ssize_t n = ::read(fd_, pending_.data() + end_, chunk_);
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

bool InputReader::at_end() { return begin_ == end_ && !fill(); }

void InputReader::skip(std::size_t bytes, std::uint64_t lines) {
  begin_ += bytes;
  framed_ = std::max(framed_, begin_);
  line_ += lines;
}

bool InputReader::next_lines(Chunk& c, bool count_lines) {
  c.reset();
  peek(0);  // the BOM
  for (;;) {
    // whole lines: up to the last newline of what is pending
    const char* const b = pending_.data() + begin_;
    const std::size_t n = end_ - begin_;
    const void* nl = n ? memrchr(b, '\n', n) : nullptr;
    if (nl || (eof_ && n)) {
      const std::size_t take = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - b) + 1 : n;
      c.first_line = line_;
      if (count_lines) line_ += static_cast<std::uint64_t>(std::count(b, b + take, '\n')) + (nl ? 0 : 1);
      // the chunk takes the buffer as it is (no copy of its lines); what
      // follows them moves to the chunk's old buffer, the next pending one
      const std::size_t cut = begin_ + take, rest = end_ - cut;
      std::vector<char> next = std::move(c.bytes);
      if (next.size() < rest + chunk_ + padding) next.resize(rest + chunk_ + padding);
      std::memcpy(next.data(), pending_.data() + cut, rest);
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
    if (!found.empty() || !ok) {
      // the complete elements; an element that goes on stays for the next chunk
      const bool partial = ok && framer_.state() == JsonArrayFramer::State::in_element;
      const std::size_t cut = partial ? framer_.element_start() : end_;
      const std::size_t take = cut - begin_;
      if (c.bytes.size() < take + padding) c.bytes.resize(take + padding);
      std::memcpy(c.bytes.data(), pending_.data() + begin_, take);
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
