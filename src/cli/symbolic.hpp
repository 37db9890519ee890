// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// matrix --symbolic: a transfer matrix printed as formulas (symbolic.hpp).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "app.hpp"

namespace aeroframe::cli {

struct SymbolicRequest {
  std::string what;                ///< x|y|z, a sequence, or TO/FROM
  std::vector<std::string> names;  ///< angle names given positionally
  std::string via;                 ///< --via FRAME, or empty
  std::string notation;            ///< short|full|ascii, or empty (short)
  std::string as;                  ///< --as: must be matrix
};

/// Prints the matrix in the format of -f; returns the exit status.  Throws
/// io::UsageError for values given (names are wanted) or a bad request.
int run_symbolic(const SymbolicRequest& r, const Globals& g,
                 const std::vector<std::pair<std::string, std::string>>& values);

}  // namespace aeroframe::cli
