// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Output bytes: a growable Buffer that sinks format records into, and the
// Writer that hands buffers to write(2) on a file descriptor.
#pragma once

#include <csignal>
#include <cstddef>
#include <algorithm>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "aeroframe/error.hpp"

namespace aeroframe::io {

/// A growable byte buffer with room reserved ahead: reserve(n), write up
/// to n bytes at the pointer, commit(end).
class Buffer {
 public:
  explicit Buffer(std::size_t capacity = 1 << 12) : buf_(capacity), pos_(0) {}
  char* reserve(std::size_t n) {
    if (buf_.size() - pos_ < n) buf_.resize(std::max(2 * buf_.size(), pos_ + n));
    return buf_.data() + pos_;
  }
  void commit(char* end) { pos_ = static_cast<std::size_t>(end - buf_.data()); }
  void put(std::string_view s) {
    char* p = reserve(s.size());
    std::memcpy(p, s.data(), s.size());
    pos_ += s.size();
  }
  void put(char c) {
    *reserve(1) = c;
    ++pos_;
  }
  std::string_view view() const { return {buf_.data(), pos_}; }
  std::size_t size() const { return pos_; }
  bool empty() const { return pos_ == 0; }
  void clear() { pos_ = 0; }
  /// Keeps the first n bytes.
  void truncate(std::size_t n) { pos_ = n < pos_ ? n : pos_; }

 private:
  std::vector<char> buf_;
  std::size_t pos_;
};

/// Thrown by write_all when the reader of a pipe has gone away.
struct BrokenPipe {};
/// Thrown by write_all when a write fails for any other reason (a full disk).
struct WriteError : Error {
  using Error::Error;
};

/// SIGINT, SIGTERM and SIGHUP: the signals that stop a run, held while a
/// buffer is written (and kept off every thread but the writer's).
void stop_signals(sigset_t& set);

/// Writes all of `bytes` to fd with SIGINT, SIGTERM and SIGHUP held, so that
/// a stop signal ends the process between writes: the buffers handed here
/// end on whole lines, and so does the output.  Throws BrokenPipe or
/// WriteError.
void write_all(int fd, std::string_view bytes);

/// A Buffer in front of a file descriptor: whole lines reach write(2), one
/// call per `capacity` bytes or so.
class Writer {
 public:
  explicit Writer(int fd, std::size_t capacity = std::size_t{1} << 16) : fd_(fd), capacity_(capacity) {}
  Buffer& buffer() { return buf_; }
  void put(std::string_view s) { buf_.put(s); }
  /// Writes out the complete lines when the buffer is past its capacity.
  void maybe_flush() {
    if (buf_.size() >= capacity_) flush_lines();
  }
  /// Writes out every complete line, keeps a partial last one.
  void flush_lines();
  /// Writes out everything.
  void flush();

 private:
  int fd_;
  std::size_t capacity_;
  Buffer buf_{std::size_t{1} << 16};
};

}  // namespace aeroframe::io
