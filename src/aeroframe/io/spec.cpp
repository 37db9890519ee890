// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/io/spec.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace aeroframe::io {

Field angle(std::string name, Wrap wrap) { return Field{std::move(name), Unit::angle, wrap, 0, {}}; }
Field limited_angle(std::string name, double limit) {
  return Field{std::move(name), Unit::angle, Wrap::none, limit, {}};
}
Field rate(std::string name) { return Field{std::move(name), Unit::rate, Wrap::none, 0, {}}; }
Field plain(std::string name) { return Field{std::move(name), Unit::plain, Wrap::none, 0, {}}; }
Field flag(std::string name, std::string warning) {
  return Field{std::move(name), Unit::flag, Wrap::none, 0, std::move(warning)};
}

namespace {

template <class Handle>
std::optional<Handle> find(const std::vector<Field>& fields, std::string_view name) {
  for (std::size_t k = 0; k < fields.size(); ++k)
    if (fields[k].name == name) return Handle{static_cast<std::uint32_t>(k)};
  return std::nullopt;
}

}  // namespace

In Spec::input(Field f) {
  if (find_input(f.name)) throw std::logic_error("input " + f.name + " declared twice");
  inputs_.push_back(std::move(f));
  return In{static_cast<std::uint32_t>(inputs_.size() - 1)};
}

Out Spec::output(Field f) {
  if (find_output(f.name)) throw std::logic_error("output " + f.name + " declared twice");
  outputs_.push_back(std::move(f));
  return Out{static_cast<std::uint32_t>(outputs_.size() - 1)};
}

std::optional<In> Spec::find_input(std::string_view name) const { return find<In>(inputs_, name); }
std::optional<Out> Spec::find_output(std::string_view name) const { return find<Out>(outputs_, name); }

bool has(const Known& known, std::string_view name) {
  return std::find(known.begin(), known.end(), name) != known.end();
}

bool all_known(const std::vector<std::string>& names, const Known& known) {
  return std::all_of(names.begin(), names.end(), [&](const std::string& n) { return has(known, n); });
}

void throw_missing(const std::string& what, const std::vector<std::vector<std::string>>& ways, const Known& known,
                   const std::string& suffix) {
  std::string msg = what + " needs ";
  std::vector<std::vector<std::string>> missing;
  for (std::size_t w = 0; w < ways.size(); ++w) {
    std::vector<std::string> lack;
    for (const auto& n : ways[w])
      if (!has(known, n)) lack.push_back(n);
    msg += fmt::format("{}--{}{}", w ? "; or " : "", fmt::join(ways[w], " --"),
                       lack.empty() ? "" : fmt::format(" (missing {})", fmt::join(lack, ", ")));
    missing.push_back(std::move(lack));
  }
  throw MissingInputs(msg + suffix, std::move(missing));
}

}  // namespace aeroframe::io
