// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/io/compute.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "aeroframe/degrees.hpp"
#include "aeroframe/io/number.hpp"

namespace aeroframe::io {

namespace {
bool angular(Unit u) { return u == Unit::angle || u == Unit::rate; }
}  // namespace

ComputeStage::ComputeStage(Spec spec, std::vector<SlotSource> sources, const UnitOptions& units, DescribeError describe)
    : spec_(std::move(spec)), sources_(std::move(sources)), nin_(spec_.inputs().size()),
      nout_(spec_.outputs().size()), input_radians_(units.input_radians), heading360_(units.heading360),
      precision_(units.precision), describe_(std::move(describe)) {
  if (spec_.units_inside) {
    kernel_units_.in = units.input_radians ? AngleUnit::radians : AngleUnit::degrees;
    kernel_units_.out = units.output_radians ? AngleUnit::radians : AngleUnit::degrees;
    kernel_units_.heading360 = units.heading360;
  }
  in_.assign(nin_, 0.0);
  for (std::size_t k = 0; k < nin_; ++k)
    if (sources_[k].kind == SlotSource::Kind::row) row_slots_.push_back(k);
  out_.assign(nout_ + 1, 0.0);
  // what each slot needs, decided once: the row loop only moves doubles
  for (const auto& f : spec_.inputs()) {
    in_rad_.push_back(units.input_radians && angular(f.unit));
    // the slack of 1e-9: pi/2 rad is 90.00000000000001 degrees
    in_limit_.push_back(f.limit > 0 ? f.limit + 1e-9 : HUGE_VAL);
  }
  for (std::size_t k = 0; k < nout_; ++k) {
    const Field& f = spec_.outputs()[k];
    out_wrap_.push_back(f.wrap == Wrap::heading && !heading360_ ? Wrap::pm180 : f.wrap);
    const bool radians = units.output_radians && angular(f.unit);
    out_scale_.push_back(radians && !spec_.units_inside ? degree : 1.0);
    out_degrees_.push_back(!radians);
    if (f.unit == Unit::flag && !f.warning.empty()) warnings_.emplace_back(k, f.warning);
  }
}

double rounded_in_range(double v, Wrap wrap, int precision, bool radians) {
  if (precision <= 0 || wrap == Wrap::none) return v;
  char buf[max_number_chars + 8];
  char* end = format_number(buf, v, precision);
  double r = v;
  if (parse_number(std::string_view(buf, static_cast<std::size_t>(end - buf)), r) != NumStatus::ok) return v;
  if (!radians) {
    if (wrap == Wrap::pm180 && !(r > -180 && r <= 180)) return wrap180(r);
    if (wrap == Wrap::heading && !(r >= 0 && r < 360)) return wrap360(r);
    return v;
  }
  // radians: v is in range, its printed rounding may not be (6.2831853 at
  // 2 digits is 6.3, -pi's double at 5 is -3.1416): the same direction from
  // the other end
  constexpr double pi = std::numbers::pi;
  if (wrap == Wrap::pm180 && !(r > -pi)) return v + 2 * pi;
  if (wrap == Wrap::heading && !(r < 2 * pi)) return 0.0;
  return v;
}

void ComputeStage::init(double* rec, char* present) const {
  for (std::size_t s = 0; s < nin_; ++s) {
    rec[s] = sources_[s].constant;
    present[s] = 1;
  }
}

// The row's values into its record, checked against their limits (in
// degrees), and into `in`: in degrees, or as given for a kernel that
// converts (units_inside).  False (row.error set) when it cannot be computed.
bool ComputeStage::begin(RowData& row, double* rec, char* present, double* in) {
  for (const std::size_t s : row_slots_) {
    rec[s] = row.value[s];
    present[s] = row.present[s];
  }
  if (!row.error.empty()) return false;
  for (std::size_t s = 0; s < nin_; ++s) {
    const double deg = in_rad_[s] ? to_degrees(rec[s]) : rec[s];
    in[s] = spec_.units_inside ? rec[s] : deg;
    if (!(std::fabs(deg) <= in_limit_[s])) {
      const Field& f = spec_.inputs()[s];
      row.error = fmt::format("{}: {} is out of range: |{}| must be at most {}", f.name, rec[s], f.name,
                              !input_radians_   ? fmt::format("{} degrees", f.limit)
                              : f.limit == 90 ? std::string("pi/2 rad")
                                              : fmt::format("{:.6g} rad", to_radians(f.limit)));
      return false;
    }
  }
  return true;
}

// A computed row's outputs into its record: wrapped (a kernel that converts
// units returns them in range already), scaled to the output unit, rounded
// in range.  Throws Error for a result that is not finite.
void ComputeStage::end(double* rec, const double* out) {
  for (std::size_t k = 0; k < nout_; ++k) {
    double v = out[k];
    if (!std::isfinite(v) && !(spec_.outputs()[k].optional && std::isnan(v)))
      throw Error(spec_.outputs()[k].name + ": the result is not finite");
    if (!spec_.units_inside) {
      if (out_wrap_[k] == Wrap::pm180) v = wrap180(v);
      else if (out_wrap_[k] == Wrap::heading) v = wrap360(v);
    }
    rec[nin_ + k] = rounded_in_range(v * out_scale_[k], out_wrap_[k], precision_, !out_degrees_[k]);
  }
}

void ComputeStage::mark(const RowData& row, char* present) const {
  const char ok = row.error.empty();
  for (std::size_t k = 0; k < nout_; ++k) present[nin_ + k] = ok;
}

void ComputeStage::apply(RowData& row, double* rec, char* present) {
  if (begin(row, rec, present, in_.data())) {
    try {
      notes_.clear();
      spec_.kernel(RowRef(in_.data(), out_.data(), &notes_, &kernel_units_));
      end(rec, out_.data());
    } catch (const Error& e) {
      row.error = describe(e);
    }
  }
  mark(row, present);
}

void ComputeStage::apply_batch(std::span<RowData* const> rows, std::span<double* const> recs,
                               std::span<char* const> presents) {
  const std::size_t n = rows.size();
  batch_in_.resize(n * nin_ + 1);
  batch_out_.resize(n * nout_ + 1);
  refs_.clear();
  computed_.clear();
  notes_.clear();  // a batch kernel has none
  for (std::size_t i = 0; i < n; ++i) {
    if (!begin(*rows[i], recs[i], presents[i], &batch_in_[i * nin_])) continue;
    refs_.emplace_back(&batch_in_[i * nin_], &batch_out_[i * nout_], nullptr, &kernel_units_);
    computed_.push_back(i);
  }
  errors_.assign(refs_.size(), std::nullopt);
  if (!refs_.empty()) spec_.batch(refs_, errors_);
  for (std::size_t j = 0; j < computed_.size(); ++j) {
    const std::size_t i = computed_[j];
    try {
      if (errors_[j]) throw *errors_[j];
      end(recs[i], &batch_out_[i * nout_]);
    } catch (const Error& e) {
      rows[i]->error = describe(e);
    }
  }
  for (std::size_t i = 0; i < n; ++i) mark(*rows[i], presents[i]);
}

}  // namespace aeroframe::io
