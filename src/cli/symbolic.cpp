// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "symbolic.hpp"

#include <fmt/format.h>

#include <cstdio>

#include "aeroframe/io/sink.hpp"
#include "aeroframe/symbolic.hpp"

namespace aeroframe::cli {

namespace sym = aeroframe::symbolic;

namespace {

// Width on a terminal: UTF-8 code points (Greek letters, −, subscripts are
// one column each).
std::size_t columns(const std::string& s) {
  std::size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return n;
}

bool is_name(const std::string& s) {
  if (s.empty()) return false;
  const unsigned char c0 = static_cast<unsigned char>(s[0]);
  if (!(std::isalpha(c0) || c0 == '_' || c0 >= 0x80)) return false;
  for (unsigned char c : s)
    if (!(std::isalnum(c) || c == '_' || c >= 0x80)) return false;
  return true;
}

std::string csv_field(const std::string& s, char delim) {
  if (s.find_first_of(std::string(1, delim) + "\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

int run_symbolic(const SymbolicRequest& r, const Globals& g,
                 const std::vector<std::pair<std::string, std::string>>& values) {
  if (!values.empty())
    throw io::UsageError(fmt::format("--symbolic takes angle names, not values (--{} {}): name the angles positionally "
                                     "(matrix zyx psi theta phi --symbolic)",
                                     values[0].first, values[0].second));
  if (r.as != "matrix") throw io::UsageError("--symbolic prints the matrix: leave out --as");
  if (!g.input.empty()) throw io::UsageError("--symbolic reads no rows: leave out --input");
  for (const auto& n : r.names)
    if (!is_name(n))
      throw io::UsageError(fmt::format("--symbolic takes angle names, not \"{}\" (a name starts with a letter)", n));

  sym::Notation notation = sym::Notation::short_form;
  if (r.notation == "full") notation = sym::Notation::full;
  else if (r.notation == "ascii") notation = sym::Notation::ascii;
  const bool latex = g.format == "latex";
  if (latex) {
    if (!r.notation.empty()) throw io::UsageError("-f latex writes \\cos\\theta: leave out --notation");
    notation = sym::Notation::latex;
  }

  // the matrix, and the name it is shown under
  sym::Matrix M;
  std::string name = "T";
  const MatrixSubject subject = matrix_subject(r.what);
  if (subject.kind == MatrixSubject::Kind::none) {
    throw io::UsageError("--symbolic needs an axis (x|y|z), a sequence (zyx ...) or a frame pair (b/0 ...)");
  } else if (subject.kind == MatrixSubject::Kind::pair) {
    if (!r.names.empty())
      throw io::UsageError(fmt::format("matrix {} --symbolic names its angles as the reference does (psi theta phi, "
                                       "chi gamma mu, alpha beta): no positional names",
                                       r.what));
    const Frame to = parse_frame(subject.to), from = parse_frame(subject.from);
    std::optional<Frame> via;
    if (!r.via.empty()) via = parse_frame(r.via);
    M = sym::transfer(to, from, via);
    name = latex ? fmt::format("T_{{{}{}}}", symbol(to), symbol(from)) : fmt::format("T_{}{}", symbol(to), symbol(from));
  } else {
    if (!r.via.empty()) throw io::UsageError("--via is for a frame pair (a/0 --via b)");
    if (subject.kind == MatrixSubject::Kind::axis) {
      if (r.names.size() > 1) throw io::UsageError(fmt::format("matrix {} --symbolic takes one angle name, got {}",
                                                               r.what, r.names.size()));
      // the reference's names: Tx(a), Ty(b), Tz(c)
      const std::string n =
          r.names.empty() ? std::string(1, static_cast<char>('a' + static_cast<int>(subject.axis))) : r.names[0];
      M = sym::expand({{subject.axis, n}});
    } else {
      const Sequence seq = Sequence::parse(r.what);
      if (!r.names.empty() && r.names.size() != 3)
        throw io::UsageError(fmt::format("matrix {} --symbolic takes three angle names, got {}", r.what, r.names.size()));
      const std::array<std::string, 3> n =
          r.names.empty() ? std::array<std::string, 3>{"a1", "a2", "a3"}
                          : std::array<std::string, 3>{r.names[0], r.names[1], r.names[2]};
      M = sym::sequence(seq, n);
    }
  }
  std::array<std::string, 9> e;
  for (std::size_t k = 0; k < 9; ++k) e[k] = to_string(M.m[k], M.angles, notation);
  const std::string product = to_string(M.product, notation);

  std::string out;
  const std::string format = g.format == "auto" ? "table" : g.format;
  if (format == "latex") {
    // an equation body (amsmath): paste into \[ ... \] or an equation environment
    std::string p = product;
    for (std::size_t at = p.find(") T"); at != std::string::npos; at = p.find(") T", at + 4)) p.replace(at, 3, ")\\, T");
    out = fmt::format("{} = {} =\n\\begin{{bmatrix}}\n", name, p);
    for (int i = 0; i < 3; ++i)
      out += fmt::format("  {} & {} & {}{}\n", e[3 * i], e[3 * i + 1], e[3 * i + 2], i < 2 ? " \\\\" : "");
    out += "\\end{bmatrix}\n";
  } else if (format == "table") {
    std::size_t w[3] = {0, 0, 0};
    for (std::size_t k = 0; k < 9; ++k) w[k % 3] = std::max(w[k % 3], columns(e[k]));
    const bool unicode = notation != sym::Notation::ascii;
    static const char* const left[3] = {"⎡", "⎢", "⎣"};
    static const char* const right[3] = {"⎤", "⎥", "⎦"};
    out = name + " = " + product + "\n";
    for (int i = 0; i < 3; ++i) {
      std::string row = unicode ? left[i] : "[";
      for (int j = 0; j < 3; ++j) {
        const std::string& s = e[static_cast<std::size_t>(3 * i + j)];
        row += (j ? "  " : " ") + s + std::string(w[j] - columns(s), ' ');
      }
      out += row + " " + (unicode ? right[i] : "]") + "\n";
    }
  } else if (format == "csv" || format == "tsv") {
    const char d = format == "csv" ? ',' : '\t';
    if (!g.no_header) out = fmt::format("{}\n", fmt::join(io::matrix_names, std::string(1, d)));
    for (std::size_t k = 0; k < 9; ++k) out += (k ? std::string(1, d) : "") + csv_field(e[k], d);
    out += "\n";
  } else {  // json, ndjson
    std::string rec = "{\"product\":" + io::json_string(product) + ",\"matrix\":[";
    for (int i = 0; i < 3; ++i)
      rec += fmt::format("{}[{},{},{}]", i ? "," : "", io::json_string(e[3 * i]), io::json_string(e[3 * i + 1]),
                         io::json_string(e[3 * i + 2]));
    rec += "]}";
    out = format == "json" ? "[\n" + rec + "\n]\n" : rec + "\n";
  }
  if (std::fputs(out.c_str(), stdout) < 0 || std::fflush(stdout) != 0) {
    std::fprintf(stderr, "aeroframe: cannot write the output\n");
    return 1;
  }
  return 0;
}

}  // namespace aeroframe::cli
