// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// aeroframe::Error — the one exception type of the library.
//
// Every domain error (a matrix that is not a rotation, a singular inverse,
// a value outside its range) is thrown as an Error whose message is meant
// to be shown to a user as it is: it names the quantity and says by how
// much it is wrong.  The message speaks of the library's own parameters
// ("tolerance 1e-09", "via b"), never of how a program lets its user set
// them; the tag parameter() says which one a message is about, so that a
// program can add its own name for it (an option, a field of a form).
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace aeroframe {

class Error : public std::runtime_error {
 public:
  /// The caller-settable parameter a message refers to.
  enum class Parameter {
    none,       ///< the message is about the data alone
    tolerance,  ///< the `tol` argument (orthonormality, gimbal lock, loop closure)
    via,        ///< the `via` frame of transfer_chain
  };

  /// @param message shown to a user as it is, without a trailing newline.
  /// @param p the parameter the message refers to, if any.
  explicit Error(std::string message, Parameter p = Parameter::none)
      : std::runtime_error(std::move(message)), parameter_(p) {}

  /// @return the parameter the message refers to (Parameter::none for most).
  Parameter parameter() const noexcept { return parameter_; }

 private:
  Parameter parameter_;
};

}  // namespace aeroframe
