#include "aeroframe/io/number.hpp"

#include <fmt/compile.h>
#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <system_error>

namespace aeroframe::io {

namespace {
bool blank(char c) { return c == ' ' || c == '\t'; }
}  // namespace

NumStatus parse_number_careful(std::string_view t, double& out) {
  while (!t.empty() && blank(t.front())) t.remove_prefix(1);
  while (!t.empty() && blank(t.back())) t.remove_suffix(1);
  if (t.empty()) return NumStatus::empty;
  if (t.front() == '+') {
    t.remove_prefix(1);
    if (t.empty() || t.front() == '-' || t.front() == '+') return NumStatus::not_number;
  }
  double v;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v, std::chars_format::general);
  if (ec == std::errc::result_out_of_range) {
    // libstdc++ also says out_of_range for an underflow to 0 or a subnormal;
    // those are finite and harmless, strtod tells them apart.
    if (end != t.data() + t.size()) return NumStatus::not_number;
    const std::string copy(t);
    const double w = std::strtod(copy.c_str(), nullptr);
    if (std::isinf(w)) return NumStatus::out_of_range;
    out = w;
    return NumStatus::ok;
  }
  if (ec != std::errc() || end != t.data() + t.size()) return NumStatus::not_number;
  if (!std::isfinite(v)) return NumStatus::not_finite;
  out = v;
  return NumStatus::ok;
}

std::string quote(std::string_view text) {
  std::string q = "\"";
  const std::size_t n = text.size() > 40 ? 40 : text.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c == 0x7f || c >= 0x80 || c == '"' || c == '\\') {
      if (c == '"' || c == '\\') {
        q += '\\';
        q += static_cast<char>(c);
      } else {
        q += fmt::format("\\x{:02x}", c);
      }
    } else {
      q += static_cast<char>(c);
    }
  }
  if (text.size() > n) q += "...";
  return q + "\"";
}

std::string describe(NumStatus status, std::string_view text) {
  switch (status) {
    case NumStatus::ok: return "ok";
    case NumStatus::empty: return "empty value";
    case NumStatus::not_number: return "not a number: " + quote(text);
    case NumStatus::out_of_range: return "out of the range of a double: " + quote(text);
    default: return "not a finite number: " + quote(text);
  }
}

char* format_number(char* p, double v, int precision) {
  if (v == 0) v = 0.0;  // no -0
  if (precision <= 0) return fmt::format_to(p, FMT_COMPILE("{}"), v);
  return fmt::format_to(p, "{:.{}g}", v, precision);
}

}  // namespace aeroframe::io
