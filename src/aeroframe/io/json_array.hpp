// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// A JSON array of objects, framed element by element so that it streams:
// the framer tracks only strings and nesting to find where each element
// ends; simdjson parses the element (json_object.hpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace aeroframe::io {

/// One element of the array: bytes [offset, offset + length) of the text
/// fed, starting on `line`.
struct Element {
  std::size_t offset, length;
  std::uint64_t line;
};

class JsonArrayFramer {
 public:
  enum class State {
    before_array,    ///< nothing read yet but blanks
    before_element,  ///< after '[' or a ','
    in_element,      ///< inside an element
    after_element,   ///< after an element: ',' or ']' next
    after_array,     ///< after the closing ']': only blanks may follow
  };

  /// Frames the bytes [text, text + n), which continue what was fed before
  /// (`base` is the offset of text[0] in the caller's buffer: elements are
  /// reported in those offsets, an element cut by the end is carried on).
  /// Appends the complete elements to `out`.  Returns false with `error`
  /// set ("line N: ...") when the input cannot be a JSON array; the
  /// elements before the error are in `out`.
  bool feed(const char* text, std::size_t n, std::size_t base, std::vector<Element>& out, std::string& error);
  /// At the end of the input: false with `error` unless the array closed.
  bool finish(std::string& error) const;

  State state() const { return state_; }
  /// The offset (in the caller's offsets) where the element being framed
  /// started: the bytes from there on must be fed again after a move.
  std::size_t element_start() const { return start_; }
  /// The caller moved its bytes: offsets shift down by `by`.
  void rebase(std::size_t by) { start_ -= by; }
  /// The line of the next byte.
  std::uint64_t line() const { return line_; }
  void set_line(std::uint64_t l) { line_ = l; }

 private:
  State state_ = State::before_array;
  int depth_ = 0;
  bool in_string_ = false, escape_ = false;
  bool any_ = false;           // an element has begun
  bool last_newline_ = false;  // the last byte fed was a newline
  std::size_t start_ = 0;
  std::uint64_t start_line_ = 1, line_ = 1;
};

}  // namespace aeroframe::io
