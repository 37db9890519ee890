// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// aeroframe::Error — the one exception type of the library.
//
// Every domain error (a matrix that is not a rotation, a singular inverse,
// a value outside its range) is thrown as an Error whose message is meant
// to be shown to a user as it is: it names the quantity and says by how
// much it is wrong.  The CLI adds the "aeroframe: line N:" prefix.
#pragma once

#include <stdexcept>
#include <string>

namespace aeroframe {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace aeroframe
