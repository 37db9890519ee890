// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/io/json_array.hpp"

#include <fmt/format.h>

namespace aeroframe::io {

namespace {
bool blank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
}  // namespace

bool JsonArrayFramer::feed(const char* text, std::size_t n, std::size_t base, std::vector<Element>& out,
                           std::string& error) {
  auto fail = [&](const char* msg) {
    error = fmt::format("line {}: {}", line_, msg);
    return false;
  };
  for (std::size_t i = 0; i < n; ++i) {
    const char c = text[i];
    switch (state_) {
      case State::before_array:
        if (blank(c)) break;
        if (c != '[') return fail("a JSON input must be an array of objects or NDJSON (one object a line)");
        state_ = State::before_element;
        break;
      case State::before_element:
      case State::after_element:
        if (blank(c)) break;
        if (c == ']' && (state_ == State::after_element || !any_)) {
          // "[]", or the end after an element ("[1,]" has a missing element: see below)
          state_ = State::after_array;
          break;
        }
        if (state_ == State::after_element) {
          if (c != ',') return fail("expected ',' or ']' between array elements");
          state_ = State::before_element;
          break;
        }
        if (c == ']' || c == ',') return fail("an array element is missing (\"[a,]\" or \"[,a]\")");
        state_ = State::in_element;
        any_ = true;
        start_ = base + i;
        start_line_ = line_;
        depth_ = 0;
        in_string_ = escape_ = false;
        --i;  // the element's first byte is framed below
        continue;
      case State::in_element:
        if (in_string_) {
          if (escape_) escape_ = false;
          else if (c == '\\') escape_ = true;
          else if (c == '"') in_string_ = false;
        } else if (c == '"') {
          in_string_ = true;
        } else if (c == '{' || c == '[') {
          ++depth_;
        } else if ((c == '}' || c == ']') && depth_ > 0) {
          if (--depth_ == 0) {  // the element is complete
            out.push_back({start_, base + i + 1 - start_, start_line_});
            state_ = State::after_element;
          }
        } else if (depth_ == 0 && (c == ',' || c == ']' || blank(c))) {  // the end of a scalar element
          out.push_back({start_, base + i - start_, start_line_});
          state_ = State::after_element;
          --i;  // the ',' or ']' again, after the element
          continue;
        }
        break;
      case State::after_array:
        if (!blank(c)) return fail("content after the end of the JSON array");
        break;
    }
    if (c == '\n') ++line_;
  }
  if (n) last_newline_ = text[n - 1] == '\n';
  return true;
}

bool JsonArrayFramer::finish(std::string& error) const {
  if (state_ == State::after_array) return true;
  const std::uint64_t last = last_newline_ && line_ > 1 ? line_ - 1 : line_;
  if (state_ == State::in_element && start_line_ < last)
    error = fmt::format("line {}: the JSON array is not closed at the end of the input: the element begun at line {} "
                        "never ends (a missing '}}' or '\"'?)",
                        last, start_line_);
  else
    error = fmt::format("line {}: {}", last,
                        state_ == State::before_array ? "the input is empty" : "the JSON array is not closed at the end of the input");
  return false;
}

}  // namespace aeroframe::io
