// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
#include "aeroframe/symbolic.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "aeroframe/degrees.hpp"
#include "aeroframe/error.hpp"

namespace aeroframe::symbolic {

namespace {

int degree(const Term& t) {
  int d = 0;
  for (const auto& f : t.factors) d += f.power;
  return d;
}

auto key(const Factor& f) { return std::make_tuple(f.angle, static_cast<int>(f.function), -f.power); }

// The print order of terms: more factors first, then factor by factor.
bool before(const Term& a, const Term& b) {
  const int da = degree(a), db = degree(b);
  if (da != db) return da > db;
  return std::lexicographical_compare(a.factors.begin(), a.factors.end(), b.factors.begin(), b.factors.end(),
                                      [](const Factor& x, const Factor& y) { return key(x) < key(y); });
}

bool same_factors(const Term& a, const Term& b) {
  if (a.factors.size() != b.factors.size()) return false;
  for (std::size_t k = 0; k < a.factors.size(); ++k)
    if (key(a.factors[k]) != key(b.factors[k])) return false;
  return true;
}

}  // namespace

Expression Expression::constant(long long c) {
  Expression e;
  if (c != 0) e.terms_.push_back({c, {}});
  return e;
}

Expression Expression::sin(int angle) {
  Expression e;
  e.terms_.push_back({1, {{angle, Function::sin, 1}}});
  return e;
}

Expression Expression::cos(int angle) {
  Expression e;
  e.terms_.push_back({1, {{angle, Function::cos, 1}}});
  return e;
}

void Expression::normalise() {
  std::sort(terms_.begin(), terms_.end(), before);
  std::vector<Term> out;
  for (auto& t : terms_) {
    if (!out.empty() && same_factors(out.back(), t)) out.back().coefficient += t.coefficient;
    else out.push_back(std::move(t));
  }
  out.erase(std::remove_if(out.begin(), out.end(), [](const Term& t) { return t.coefficient == 0; }), out.end());
  terms_ = std::move(out);
}

Expression Expression::operator+(const Expression& o) const {
  Expression e = *this;
  e.terms_.insert(e.terms_.end(), o.terms_.begin(), o.terms_.end());
  e.normalise();
  return e;
}

Expression Expression::operator-() const {
  Expression e = *this;
  for (auto& t : e.terms_) t.coefficient = -t.coefficient;
  return e;
}

Expression Expression::operator*(const Expression& o) const {
  Expression e;
  for (const auto& a : terms_) {
    for (const auto& b : o.terms_) {
      Term t{a.coefficient * b.coefficient, a.factors};
      for (const auto& f : b.factors) {
        auto it = std::find_if(t.factors.begin(), t.factors.end(),
                               [&](const Factor& g) { return g.angle == f.angle && g.function == f.function; });
        if (it != t.factors.end()) it->power += f.power;
        else t.factors.push_back(f);
      }
      std::sort(t.factors.begin(), t.factors.end(), [](const Factor& x, const Factor& y) {
        return std::make_pair(x.angle, static_cast<int>(x.function)) <
               std::make_pair(y.angle, static_cast<int>(y.function));
      });
      e.terms_.push_back(std::move(t));
    }
  }
  e.normalise();
  return e;
}

double Expression::evaluate(const std::vector<double>& degrees) const {
  double sum = 0;
  for (const auto& t : terms_) {
    double p = static_cast<double>(t.coefficient);
    for (const auto& f : t.factors) {
      double s, c;
      sincosd(degrees.at(static_cast<std::size_t>(f.angle)), s, c);
      p *= std::pow(f.function == Function::sin ? s : c, f.power);
    }
    sum += p;
  }
  return sum;
}

Mat3 Matrix::evaluate(const std::vector<double>& degrees) const {
  Mat3 T;
  for (int k = 0; k < 9; ++k) T(k / 3, k % 3) = m[static_cast<std::size_t>(k)].evaluate(degrees);
  return T;
}

Matrix expand(const std::vector<Rotation>& product) {
  Matrix M;
  M.product = product;
  for (const auto& r : product)
    if (std::find(M.angles.begin(), M.angles.end(), r.angle) == M.angles.end()) M.angles.push_back(r.angle);
  for (int k = 0; k < 9; ++k) M.m[static_cast<std::size_t>(k)] = Expression::constant(k % 4 == 0 ? 1 : 0);
  for (const auto& r : product) {  // M = M * T_r, left to right
    const int a = static_cast<int>(std::find(M.angles.begin(), M.angles.end(), r.angle) - M.angles.begin());
    const Expression c = Expression::cos(a), s = r.negated ? -Expression::sin(a) : Expression::sin(a);
    const Expression one = Expression::constant(1), zero;
    // the elementary matrices as the reference writes them (rotation.hpp)
    std::array<Expression, 9> T;
    const int i = static_cast<int>(r.axis);
    const int j = (i + 1) % 3, k = (i + 2) % 3;  // Tx: (y, z); Ty: (z, x); Tz: (x, y)
    T[static_cast<std::size_t>(3 * i + i)] = one;
    T[static_cast<std::size_t>(3 * j + j)] = c;
    T[static_cast<std::size_t>(3 * k + k)] = c;
    T[static_cast<std::size_t>(3 * j + k)] = s;
    T[static_cast<std::size_t>(3 * k + j)] = -s;
    std::array<Expression, 9> P;
    for (int row = 0; row < 3; ++row)
      for (int col = 0; col < 3; ++col) {
        Expression sum;
        for (int n = 0; n < 3; ++n)
          sum = sum + M.m[static_cast<std::size_t>(3 * row + n)] * T[static_cast<std::size_t>(3 * n + col)];
        P[static_cast<std::size_t>(3 * row + col)] = sum;
      }
    M.m = P;
  }
  return M;
}

Matrix sequence(Sequence seq, const std::array<std::string, 3>& names) {
  return expand({{seq.axes[2], names[2]}, {seq.axes[1], names[1]}, {seq.axes[0], names[0]}});
}

Matrix transfer(Frame to, Frame from, std::optional<Frame> via) {
  std::vector<Rotation> product;
  for (const auto& r : transfer_chain(to, from, via)) product.push_back({r.axis, std::string(r.angle), r.sign < 0});
  return expand(product);
}

namespace {

const std::map<std::string, std::pair<const char*, const char*>>& greek() {
  static const std::map<std::string, std::pair<const char*, const char*>> g = {
      {"alpha", {"α", "\\alpha"}}, {"beta", {"β", "\\beta"}},   {"gamma", {"γ", "\\gamma"}},
      {"delta", {"δ", "\\delta"}}, {"epsilon", {"ε", "\\epsilon"}}, {"eta", {"η", "\\eta"}},
      {"theta", {"θ", "\\theta"}}, {"kappa", {"κ", "\\kappa"}}, {"lambda", {"λ", "\\lambda"}},
      {"mu", {"μ", "\\mu"}},       {"nu", {"ν", "\\nu"}},       {"xi", {"ξ", "\\xi"}},
      {"rho", {"ρ", "\\rho"}},     {"sigma", {"σ", "\\sigma"}}, {"tau", {"τ", "\\tau"}},
      {"phi", {"φ", "\\phi"}},     {"chi", {"χ", "\\chi"}},     {"psi", {"ψ", "\\psi"}},
      {"omega", {"ω", "\\omega"}}, {"zeta", {"ζ", "\\zeta"}},   {"iota", {"ι", "\\iota"}},
  };
  return g;
}

std::string digits(int n, bool sub) {
  static const char* const sup[10] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  static const char* const low[10] = {"₀", "₁", "₂", "₃", "₄", "₅", "₆", "₇", "₈", "₉"};
  std::string out;
  for (char ch : std::to_string(n)) out += (sub ? low : sup)[ch - '0'];
  return out;
}

const char* minus(Notation n) { return n == Notation::short_form || n == Notation::full ? "−" : "-"; }

}  // namespace

std::string display_name(const std::string& name, Notation n) {
  if (n == Notation::ascii) return name;
  std::size_t cut = name.size();
  while (cut > 0 && std::isdigit(static_cast<unsigned char>(name[cut - 1]))) --cut;
  std::string stem = name.substr(0, cut), number = name.substr(cut);
  if (stem.empty()) stem = name, number.clear();
  const auto g = greek().find(stem);
  std::string out;
  if (n == Notation::latex) {
    out = g != greek().end() ? g->second.second : stem.size() == 1 ? stem : "\\mathrm{" + stem + "}";
    if (!number.empty()) out += "_{" + number + "}";
  } else {
    out = g != greek().end() ? g->second.first : stem;
    if (!number.empty()) out += digits(std::stoi(number), true);
  }
  return out;
}

std::string to_string(const Expression& e, const std::vector<std::string>& names, Notation n) {
  if (e.is_zero()) return "0";
  std::string out;
  bool first = true;
  for (const auto& t : e.terms()) {
    const bool negative = t.coefficient < 0;
    if (first) out += negative ? minus(n) : "";
    else out += negative ? std::string(" ") + minus(n) + " " : " + ";
    first = false;
    const long long c = negative ? -t.coefficient : t.coefficient;
    std::vector<std::string> parts;
    if (c != 1 || t.factors.empty()) parts.push_back(std::to_string(c));
    for (const auto& f : t.factors) {
      const std::string name = display_name(names.at(static_cast<std::size_t>(f.angle)), n);
      const bool s = f.function == Function::sin;
      std::string p;
      switch (n) {
        case Notation::short_form:
          p = std::string(s ? "s" : "c") + (f.power > 1 ? digits(f.power, false) : "") + name;
          break;
        case Notation::full:
          p = std::string(s ? "sin" : "cos") + (f.power > 1 ? digits(f.power, false) : "") + " " + name;
          break;
        case Notation::ascii:
          p = std::string(s ? "sin(" : "cos(") + name + ")" + (f.power > 1 ? "^" + std::to_string(f.power) : "");
          break;
        case Notation::latex:
          p = std::string(s ? "\\sin" : "\\cos") + (f.power > 1 ? "^{" + std::to_string(f.power) + "}" : "") +
              (name[0] == '\\' ? "" : " ") + name;
          break;
      }
      parts.push_back(p);
    }
    for (std::size_t k = 0; k < parts.size(); ++k) out += (k ? (n == Notation::ascii ? "*" : " ") : "") + parts[k];
  }
  return out;
}

std::string to_string(const std::vector<Rotation>& product, Notation n) {
  if (product.empty()) return n == Notation::latex ? "I" : "I";
  std::string out;
  for (std::size_t k = 0; k < product.size(); ++k) {
    const auto& r = product[k];
    const char axis = static_cast<char>('x' + static_cast<int>(r.axis));
    const std::string name = (r.negated ? minus(n) : "") + display_name(r.angle, n);
    if (k) out += " ";
    out += n == Notation::latex ? std::string("T_") + axis + "(" + name + ")" : std::string("T") + axis + "(" + name + ")";
  }
  return out;
}

}  // namespace aeroframe::symbolic
