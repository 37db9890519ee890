// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/io/names.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>

namespace aeroframe::io {

std::string normalise_name(std::string_view n) {
  while (!n.empty() && (n.front() == ' ' || n.front() == '\t')) n.remove_prefix(1);
  while (!n.empty() && (n.back() == ' ' || n.back() == '\t')) n.remove_suffix(1);
  if (n.size() >= 2 && n.front() == '"' && n.back() == '"') n = n.substr(1, n.size() - 2);
  std::string s(n);
  for (char& c : s) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (c == '-') c = '_';
  }
  return s;
}

namespace {

// The words of a column name, lower case: split at anything that is not a
// letter or digit, and where camelCase turns upper ("eulerAngle_deg_Yaw":
// euler angle deg yaw).
std::vector<std::string> words(std::string_view name) {
  std::vector<std::string> out;
  std::string cur;
  auto flush = [&] {
    if (!cur.empty()) out.push_back(cur);
    cur.clear();
  };
  for (std::size_t i = 0; i < name.size(); ++i) {
    const auto c = static_cast<unsigned char>(name[i]);
    if (!std::isalnum(c)) {
      flush();
      continue;
    }
    // a capital after a small letter starts a word when a small letter
    // follows it: eulerAngle is euler angle, but AoA stays one word
    if (std::isupper(c) && i > 0 && std::islower(static_cast<unsigned char>(name[i - 1])) && i + 1 < name.size() &&
        std::islower(static_cast<unsigned char>(name[i + 1])))
      flush();
    cur += static_cast<char>(std::tolower(c));
  }
  flush();
  return out;
}

bool has_word(const std::vector<std::string>& w, std::string_view x) {
  return std::find(w.begin(), w.end(), x) != w.end();
}

// Words that are units: a column "u_mps" or "Phi (deg)" is u or phi.
bool unit_word(std::string_view w) {
  static constexpr std::array<std::string_view, 24> units = {
      "deg", "degs", "degree", "degrees", "rad", "rads", "radian", "radians", "s", "sec", "m", "ft",
      "mps", "fps", "kt", "kts", "knots", "ms", "km", "h", "nmi", "lbf", "n", "per"};
  return std::find(units.begin(), units.end(), w) != units.end();
}

// Words that make a column a rate: never an angle.
bool rate_words(const std::vector<std::string>& w) {
  for (const char* r : {"rate", "rates", "dot", "deriv", "derivative", "accel", "acc", "dps", "s", "sec", "per"})
    if (has_word(w, r)) return true;  // deg/s, (°/s), deg per sec: a word s or per is a rate's
  // deg_s, rad_s: per second
  for (std::size_t i = 0; i + 1 < w.size(); ++i)
    if ((w[i] == "deg" || w[i] == "rad") && (w[i + 1] == "s" || w[i + 1] == "sec")) return true;
  return false;
}

struct Synonyms {
  std::string_view name;
  std::array<std::string_view, 4> words;  // "" pads
  bool angle;                             // a rate column is never it
  std::string_view rate_of;               // a rate: this axis word with a rate word ("roll" for p)
};

constexpr std::array<Synonyms, 11> synonyms = {{
    {"psi", {"yaw", "heading", "hdg", ""}, true, ""},
    {"theta", {"pitch", "", "", ""}, true, ""},
    {"phi", {"roll", "bank", "", ""}, true, ""},
    {"chi", {"track", "course", "", ""}, true, ""},
    {"gamma", {"fpa", "", "", ""}, true, ""},
    {"mu", {"", "", "", ""}, true, ""},
    {"alpha", {"aoa", "alfa", "", ""}, true, ""},
    {"beta", {"aos", "sideslip", "", ""}, true, ""},
    {"p", {"", "", "", ""}, false, "roll"},
    {"q", {"", "", "", ""}, false, "pitch"},
    {"r", {"", "", "", ""}, false, "yaw"},
}};

// Every input name of the commands: a column so named is that input, never
// a misspelling of another (phi is not a misspelt chi).
bool an_input_name(std::string_view n) {
  static constexpr std::array<std::string_view, 56> names = {
      "psi", "theta", "phi", "chi", "gamma", "mu", "alpha", "beta", "p", "q", "r", "pa", "qa", "ra",
      "phidot", "thetadot", "psidot", "mudot", "gammadot", "chidot", "alphadot", "betadot", "u", "v", "w",
      "vn", "ve", "vd", "wn", "we", "wd", "x", "y", "z", "cd", "cy_a", "cl", "cx", "cy", "cz", "ca", "cn",
      "cx_i", "cy_i", "cz_i", "cy_beta", "cx0", "k", "q0", "q1", "q2", "q3", "angle", "a1", "a2", "a3"};
  return std::find(names.begin(), names.end(), n) != names.end();
}


// How well column `col` matches input `name`: 0 not at all, higher better.
int score(std::string_view name, std::string_view col) {
  const std::vector<std::string> w = words(col);
  if (w.empty()) return 0;
  const Synonyms* syn = nullptr;
  for (const auto& s : synonyms)
    if (s.name == name) syn = &s;
  const bool is_rate = rate_words(w);
  if (syn && syn->angle && is_rate) return 0;
  std::vector<std::string> meaning;  // the words that are not units
  for (const auto& x : w)
    if (!unit_word(x)) meaning.push_back(x);
  if (syn && !syn->rate_of.empty() && is_rate && has_word(w, syn->rate_of)) return 3;  // roll rate for p
  if (name.size() <= 2) return meaning.size() == 1 && meaning[0] == name ? 3 : 0;
  // a column with the words of two inputs (Roll/Pitch/Yaw) is neither's
  int sets = 0;
  for (const auto& other : synonyms) {
    bool any = has_word(w, other.name);
    for (std::string_view s : other.words) any = any || (!s.empty() && has_word(w, s));
    sets += any;
  }
  if (sets > 1) return 0;
  if (syn)
    for (std::string_view s : syn->words)
      if (!s.empty() && has_word(w, s)) return 3;
  if (has_word(w, name)) return 2;
  const std::string norm = normalise_name(col);
  if (an_input_name(norm)) return 0;
  const std::size_t d = edit_distance(norm, name);
  if (name.size() >= 3 && d <= (name.size() >= 6 ? 2u : 1u)) return 1;
  return 0;
}

}  // namespace

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> d(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = d[0];
    d[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = d[j];
      d[j] = std::min({d[j] + 1, d[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return d[b.size()];
}

std::vector<std::size_t> likely_columns(std::string_view name, const std::vector<std::string>& columns) {
  std::vector<std::pair<int, std::size_t>> found;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (normalise_name(columns[c]) == name) continue;  // that is the column itself
    if (const int s = score(name, columns[c])) found.emplace_back(-s, c);
  }
  std::stable_sort(found.begin(), found.end(), [](auto& a, auto& b) { return a.first < b.first; });
  std::vector<std::size_t> out;
  for (const auto& f : found) out.push_back(f.second);
  return out;
}

std::string shell_map_word(std::string_view name, std::string_view column) {
  const std::string word = fmt::format("{}={}", name, column);
  const bool plain = std::all_of(column.begin(), column.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-' || c == '#';
  });
  if (plain && !column.empty()) return word;
  std::string q = "'";
  for (char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string column_hint(const std::vector<std::string>& missing, const std::vector<std::string>& columns) {
  std::vector<std::string> has, maps;
  std::vector<std::size_t> offered;  // a column is offered for one input only
  for (const auto& name : missing) {
    auto c = likely_columns(name, columns);
    c.erase(std::remove_if(c.begin(), c.end(),
                           [&](std::size_t k) { return std::find(offered.begin(), offered.end(), k) != offered.end(); }),
            c.end());
    if (c.empty()) continue;
    offered.push_back(c[0]);
    std::string h = columns[c[0]];
    if (c.size() > 1) {
      std::vector<std::string> more;
      for (std::size_t k = 1; k < c.size() && k < 4; ++k) more.push_back(columns[c[k]]);
      h += fmt::format(" (or {})", fmt::join(more, ", "));
    }
    if (missing.size() > 1) h += " for " + name;
    has.push_back(h);
    maps.push_back(shell_map_word(name, columns[c[0]]));
  }
  if (has.empty()) return {};
  return fmt::format("no column {}; the input has {}: --map {}", fmt::join(missing, ", "), fmt::join(has, ", "),
                     fmt::join(maps, " --map "));
}

}  // namespace aeroframe::io
