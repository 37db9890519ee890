// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// What a command declares to the row engine: named inputs and outputs, and
// a kernel that reads and writes them through handles.
//
// A command builds a Spec at plan time, once the names that a row will
// provide are known:
//
//     io::Spec s;
//     const io::In psi = s.input(angle_in("psi")), ...;
//     const io::Out chi = s.output(angle_out("chi")), ...;
//     s.kernel = [=](io::RowRef r) { ... r[chi] = path_from({r[psi], ...}).chi; };
//
// The handles are bound once; the kernel never depends on the order in
// which fields were declared, so adding an input cannot shift another.
// Kernels see angles in degrees and rates in degrees per second whatever
// the user's units; the engine converts at the edges.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "aeroframe/error.hpp"
#include "aeroframe/given_rotation.hpp"
#include "aeroframe/units.hpp"

namespace aeroframe::io {

enum class Unit {
  angle,  ///< degrees, or radians with --units rad
  rate,   ///< degrees per second, or radians per second
  plain,  ///< no unit conversion
  flag,   ///< output only: 0 or 1, printed as a boolean
};

/// How an output angle is brought into its documented range.
enum class Wrap {
  none,
  pm180,    ///< (-180, 180]
  heading,  ///< (-180, 180], or [0, 360) with --heading 360
};

struct Field {
  std::string name;
  Unit unit = Unit::plain;
  Wrap wrap = Wrap::none;
  double limit = 0;       ///< inputs: |value| must be <= limit degrees, when > 0
  std::string warning;    ///< flag outputs: a warning for stderr when set
  bool optional = false;  ///< outputs: NaN means absent (empty in CSV, null in JSON)
};

/// Shorthands for the field kinds the commands use.
Field angle(std::string name, Wrap wrap = Wrap::none);
Field limited_angle(std::string name, double limit);  // theta, gamma, beta: |x| <= 90
Field rate(std::string name);
Field plain(std::string name);
Field flag(std::string name, std::string warning = {});

/// Handles of a declared input and output.
struct In {
  std::uint32_t slot;
};
struct Out {
  std::uint32_t slot;
};

/// One row as a kernel sees it: the inputs (degrees), the outputs to write.
class RowRef {
 public:
  RowRef(const double* in, double* out, std::vector<std::string>* notes = nullptr, const Units* units = nullptr)
      : in_(in), out_(out), notes_(notes), units_(units) {}
  double operator[](In i) const { return in_[i.slot]; }
  double& operator[](Out o) const { return out_[o.slot]; }
  const double* inputs() const { return in_; }
  double* outputs() const { return out_; }
  /// A row a kernel completes with a result left out for a reason worth
  /// knowing (a root too large for a double): said once a run on stderr,
  /// at the first row it happens.
  void note(std::string_view text) const {
    if (notes_) notes_->emplace_back(text);
  }
  /// The same row with the outputs from `out` on (the second half of --compare).
  RowRef shifted(std::size_t by) const {
    RowRef r(in_, out_ + by, notes_, units_);
    r.T_b0_ = T_b0_;
    return r;
  }
  /// The same row with other inputs, and the attitude as the rotation T_b0
  /// (a command's attitude forms: representations.hpp in the CLI).
  RowRef with_inputs(const double* in, const GivenRotation* T_b0) const {
    RowRef r(in, out_, notes_, units_);
    r.T_b0_ = T_b0;
    return r;
  }
  /// The attitude as the row gave it in another form (a quaternion, a
  /// matrix...), or null.  Where it is set, the inputs psi theta phi hold
  /// its zyx angles, rounded, for what takes angles; what takes the
  /// attitude as a rotation takes this, unrounded.
  const GivenRotation* T_b0() const { return T_b0_; }
  /// The units of the row's angles and rates, for the library's functions
  /// that take Units: the run's for a spec with `units_inside`, else
  /// degrees (the engine converts).
  const Units& units() const { return units_ ? *units_ : degrees_; }

 private:
  static constexpr Units degrees_{};
  const double* in_;
  double* out_;
  std::vector<std::string>* notes_;
  const Units* units_;
  const GivenRotation* T_b0_ = nullptr;
};

/// Throws Error for a row that has no result; the message is shown as it is.
using Kernel = std::function<void(RowRef)>;
/// The kernel of many rows at once, where the library has a batch form
/// that is faster than one call a row: the outputs of rows[i], or what
/// Kernel would throw for it in errors[i] (each errors[i] comes empty).
using BatchKernel = std::function<void(std::span<const RowRef> rows, std::span<std::optional<Error>> errors)>;

class Spec {
 public:
  /// Declares an input or output; a name declared twice on one side is a
  /// programming error (std::logic_error).
  In input(Field f);
  Out output(Field f);
  /// The handle of a declared name, if any.
  std::optional<In> find_input(std::string_view name) const;
  std::optional<Out> find_output(std::string_view name) const;

  const std::vector<Field>& inputs() const { return inputs_; }
  const std::vector<Field>& outputs() const { return outputs_; }

  Kernel kernel;
  /// Optional: the same results as `kernel`, for many rows at once.
  BatchKernel batch;
  /// The kernel converts units itself: it reads its angles and rates in
  /// RowRef::units().in and writes them in units().out, in range (the
  /// library's functions that take Units, which round once in the user's
  /// unit).  Else (false) the engine converts at the edge: the kernel sees
  /// degrees and writes degrees, which rounds twice more in radians.
  bool units_inside = false;

 private:
  std::vector<Field> inputs_, outputs_;
};

/// A usage error: found before the first row; the CLI exits with status 2.
struct UsageError : Error {
  using Error::Error;
};

/// The inputs are incomplete: a usage error, unless rows can come from
/// stdin.  `missing` holds, for each way the command could have taken, the
/// names it lacked (the engine looks for likely columns for them).
struct MissingInputs : UsageError {
  explicit MissingInputs(const std::string& message, std::vector<std::vector<std::string>> lacking = {})
      : UsageError(message), missing(std::move(lacking)) {}
  std::vector<std::vector<std::string>> missing;
};

/// The names a row will provide: command-line values and input columns.
using Known = std::vector<std::string>;

/// Makes the spec for the names that are known.  Throws MissingInputs
/// naming what is missing, UsageError for a conflict.
using Planner = std::function<Spec(const Known& known)>;

/// True when `name` is in `known`.
bool has(const Known& known, std::string_view name);
/// True when every name is known.
bool all_known(const std::vector<std::string>& names, const Known& known);

/// Throws MissingInputs: "WHAT needs --a --b (missing b); or --c (missing c)SUFFIX",
/// one alternative per way the command can take.
[[noreturn]] void throw_missing(const std::string& what, const std::vector<std::vector<std::string>>& ways,
                                const Known& known, const std::string& suffix = {});

}  // namespace aeroframe::io
