// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// A row's inputs through the command's kernel: the values of the columns and
// the command-line constants, checked against their ranges, the kernel,
// then each result checked (finite).  A kernel that takes the user's units
// (Spec::units_inside) gets the values as given and returns its results in
// range; for any other, the inputs are converted from the user's unit to
// degrees and the results wrapped to their documented range and converted
// back.  One ComputeStage per thread.
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "aeroframe/io/row.hpp"
#include "aeroframe/io/spec.hpp"

namespace aeroframe::io {

/// The angle unit of each side (--input-units, --output-units).
struct UnitOptions {
  bool input_radians = false;
  bool output_radians = false;
  bool heading360 = false;  ///< --heading 360: psi and chi in [0, 360)
  /// --precision: the digits a wrapped angle is printed with, so that its
  /// rounded value stays in range (round, then wrap: 359.96 at 3 digits is 0)
  int precision = 0;
};

/// Where an input slot's value comes from.
struct SlotSource {
  enum class Kind { row, constant } kind = Kind::row;  ///< row: a column, or a sweep, fills RowData
  double constant = 0;
};

/// How a library error reads in a row's message: a program may name its own
/// way of setting the parameter the error is about (the CLI adds "--tol").
using DescribeError = std::function<std::string(const Error&)>;

/// v as it prints with `precision` significant digits (0: shortest), wrapped
/// again when the rounding carried it out of its range (179.96 at 3 digits
/// is 180; 359.96 with --heading 360 is 360, so 0).  In radians, v is
/// carried to the other end where its printed rounding falls out of (-pi,
/// pi] or [0, 2 pi) (6.2831853 at 2 digits is 0).
double rounded_in_range(double v, Wrap wrap, int precision, bool radians = false);

class ComputeStage {
 public:
  ComputeStage(Spec spec, std::vector<SlotSource> sources, const UnitOptions& units, DescribeError describe = {});

  /// Writes the constants into a record buffer, once: apply() then fills
  /// only what the rows give.
  void init(double* rec, char* present) const;
  /// The record of a row: rec[0, n_in) the inputs as given (user units),
  /// rec[n_in, n_in + n_out) the results (user units); present[k] says
  /// which are known.  A row that fails gets row.error and no results.
  void apply(RowData& row, double* rec, char* present);
  /// apply() for many rows through the spec's batch kernel (which it must
  /// have): the same records and errors, row for row.
  void apply_batch(std::span<RowData* const> rows, std::span<double* const> recs, std::span<char* const> presents);

  std::size_t inputs() const { return nin_; }
  std::size_t width() const { return nin_ + nout_; }
  const Spec& spec() const { return spec_; }
  /// Flag outputs that warn when set: (index among outputs, message).
  const std::vector<std::pair<std::size_t, std::string>>& warnings() const { return warnings_; }
  /// The notes of the last row (RowRef::note).
  const std::vector<std::string>& notes() const { return notes_; }

 private:
  bool begin(RowData& row, double* rec, char* present, double* in);
  void end(double* rec, const double* out);
  void mark(const RowData& row, char* present) const;
  std::string describe(const Error& e) const { return describe_ ? describe_(e) : std::string(e.what()); }

  Spec spec_;
  std::vector<SlotSource> sources_;
  std::vector<std::size_t> row_slots_;  // the slots the rows fill (columns, sweeps)
  std::size_t nin_, nout_;
  bool input_radians_;
  std::vector<double> in_, out_, in_limit_, out_scale_;
  std::vector<char> in_rad_, out_degrees_;
  Units kernel_units_;  // the run's for a spec with units_inside, else degrees
  std::vector<Wrap> out_wrap_;  // none, pm180, or heading as pm180 / wrap360
  bool heading360_;
  int precision_;
  std::vector<std::pair<std::size_t, std::string>> warnings_;
  DescribeError describe_;
  std::vector<std::string> notes_;
  // apply_batch's rows: their inputs and outputs, and the kernel's view
  std::vector<double> batch_in_, batch_out_;
  std::vector<RowRef> refs_;
  std::vector<std::size_t> computed_;
  std::vector<std::optional<Error>> errors_;
};

}  // namespace aeroframe::io
