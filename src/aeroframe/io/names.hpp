// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Column names: how a header name is matched to an input, and the help a
// user gets when a needed column is missing ("the input has Yaw: --map
// psi=Yaw").  Nothing here maps silently: a hint is only ever printed.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace aeroframe::io {

/// Surrounding blanks and quotes removed, lower case, '-' -> '_': "Cy-Beta"
/// and "cy_beta" name the same input.
std::string normalise_name(std::string_view name);

/// The columns (indexes into `columns`, names as written) that likely hold
/// the input `name` without being called so: a synonym as a word of the
/// name (yaw or heading for psi, pitch for theta, roll or bank for phi, aoa
/// for alpha, aos or sideslip for beta, ...), the name itself as a word
/// (alpha_deg, eulerAngle_deg_Yaw), or a misspelling of it (bta).  An
/// angle is never offered a rate (yaw_rate is no psi), and a name of one
/// or two letters only a column that is that name with units (u_mps).
/// Best first.
std::vector<std::size_t> likely_columns(std::string_view name, const std::vector<std::string>& columns);

/// For the inputs `missing` that no column holds: "no column psi; the
/// input has Yaw: --map psi=Yaw", or "" when no column is likely for any of
/// them.
std::string column_hint(const std::vector<std::string>& missing, const std::vector<std::string>& columns);

/// The edit distance (insertions, deletions, substitutions) of a and b.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// NAME=COLUMN as a shell word: single-quoted when COLUMN holds anything
/// but letters, digits and _ . - #.
std::string shell_map_word(std::string_view name, std::string_view column);

}  // namespace aeroframe::io
