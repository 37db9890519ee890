// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Bytes: the storage of the input chunks and of the output buffers; a
// growable Buffer that sinks format records into; and the Writer that hands
// buffers to write(2) on a file descriptor.
#pragma once

#include <csignal>
#include <cstddef>
#include <algorithm>
#include <cstring>
#include <memory>
#include <type_traits>
#include <string>
#include <string_view>
#include <vector>

#include "aeroframe/error.hpp"

namespace aeroframe::io {

/// Makes a std::vector's new elements default-initialized where it would
/// zero them: resize() leaves new chars unset.
template <class T, class A = std::allocator<T>>
struct Unzeroed : A {
  template <class U>
  struct rebind {
    using other = Unzeroed<U, typename std::allocator_traits<A>::template rebind_alloc<U>>;
  };
  using A::A;
  template <class U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    std::allocator_traits<A>::construct(static_cast<A&>(*this), p, std::forward<Args>(args)...);
  }
};

/// Bytes whose room ahead is not written until it is used.  A page of
/// memory costs most when it is first touched (~3.7 ms a MiB here), so the
/// pipeline's fixed cost is the pages its chunks touch (bench/README.md):
/// zeroing a chunk's capacity ahead of the read, or an output buffer's
/// doubled room ahead of the records, touched pages no byte ever used.
using Bytes = std::vector<char, Unzeroed<char>>;

/// A growable byte buffer with room reserved ahead: reserve(n), write up
/// to n bytes at the pointer, commit(end).
class Buffer {
 public:
  explicit Buffer(std::size_t capacity = 1 << 12) : buf_(capacity), pos_(0) {}
  char* reserve(std::size_t n) {
    if (buf_.size() - pos_ < n) grow(n);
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
  // Moves the bytes written, only those: the room past them was never
  // touched, and a copy of it would touch it.
  void grow(std::size_t n) {
    Bytes bigger(std::max(2 * buf_.size(), pos_ + n));
    std::memcpy(bigger.data(), buf_.data(), pos_);
    buf_.swap(bigger);
  }
  Bytes buf_;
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
