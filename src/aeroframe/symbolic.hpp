// SPDX-License-Identifier: MIT
// Copyright (c) 2026 the aeroframe authors
// Transfer matrices as formulas: products of elementary rotations expanded
// into sums of products of sines and cosines of named angles, as the
// reference writes T_b0 (doc/conventions.md §2 and §3).
//
// An Expression is a polynomial in sin and cos of the angles with integer
// coefficients -- exactly what a product of elementary matrices gives, so
// the expansion is exact and like terms are collected by their factors.
// Canonical order, so that the printed form is fixed:
// - factors in the order of the angles in the product, leftmost matrix
//   first (T_b0 = Tx(phi) Ty(theta) Tz(psi): phi, theta, psi, as the
//   reference writes sφ sθ cψ), sin before cos for one angle;
// - terms with more factors first, then by their factors in that order;
// - no zero terms; an entry with no terms is 0.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "aeroframe/frames.hpp"
#include "aeroframe/rotation.hpp"

namespace aeroframe::symbolic {

enum class Function { sin = 0, cos = 1 };

/// f(angle)^power; the angle is an index into the matrix's angle names.
struct Factor {
  int angle;
  Function function;
  int power;
};

struct Term {
  long long coefficient;
  std::vector<Factor> factors;  ///< canonical order, one factor per (angle, function)
};

class Expression {
 public:
  Expression() = default;  ///< zero
  static Expression constant(long long c);
  static Expression sin(int angle);
  static Expression cos(int angle);

  Expression operator+(const Expression& o) const;
  Expression operator*(const Expression& o) const;
  Expression operator-() const;
  bool is_zero() const { return terms_.empty(); }
  const std::vector<Term>& terms() const { return terms_; }
  /// @param degrees the angles by index, degrees.
  /// @return the value, in exact degree trigonometry.
  /// @throws std::out_of_range when an index of the expression is not in `degrees`.
  double evaluate(const std::vector<double>& degrees) const;

 private:
  void normalise();  // collect like terms, drop zeros, sort
  std::vector<Term> terms_;
};

/// One factor of a product: T_axis(+angle) or T_axis(-angle).
struct Rotation {
  Axis axis;
  std::string angle;  ///< its name
  bool negated = false;
};

/// A 3x3 matrix of expressions and the names of its angles, in print order.
struct Matrix {
  std::vector<std::string> angles;
  std::vector<Rotation> product;  ///< what was expanded, leftmost first
  std::array<Expression, 9> m;    ///< row by row
  const Expression& operator()(int i, int j) const { return m[static_cast<std::size_t>(3 * i + j)]; }
  /// @param degrees the angles in the order of `angles`, degrees.
  /// @return the numeric matrix.
  /// @throws std::out_of_range when `degrees` is too short.
  Mat3 evaluate(const std::vector<double>& degrees) const;
};

/// The expansion of a product of elementary rotations.  The same name
/// twice is the same angle (its powers add up).
/// @param product the factors, leftmost first (empty: the identity).
/// @return the matrix, its angles in order of first appearance.
Matrix expand(const std::vector<Rotation>& product);
/// T of an Euler sequence: Tx(a3) Ty(a2) Tz(a1) for zyx.
/// @param names the angle names, first rotation first.
Matrix sequence(Sequence seq, const std::array<std::string, 3>& names);
/// T_{to/from} of the named frames, expanded from transfer_chain: ψ θ φ, χ γ μ, α β.
/// @param via as for transfer_chain.
/// @throws Error (Parameter::via) when via is to or from.
Matrix transfer(Frame to, Frame from, std::optional<Frame> via = std::nullopt);

enum class Notation {
  short_form,  ///< cθ sψ  (Unicode: Greek names, − for minus)
  full,        ///< cos θ sin ψ
  ascii,       ///< cos(theta)*sin(psi), to paste into code
  latex,       ///< \cos\theta \sin\psi
};

/// The entry as text.  Names are shown as Greek letters when they name one
/// (psi -> ψ, \psi), a trailing number as a subscript (a1 -> a₁, a_{1}).
/// @param e the entry.  @param names the matrix's angle names (by index).
/// @param n the notation.  @return the text; "0" for a zero entry.
/// @throws std::out_of_range when an index of e is not in `names`.
std::string to_string(const Expression& e, const std::vector<std::string>& names, Notation n);
/// @param name an angle name.  @param n the notation.
/// @return the name as the notation shows it (ascii: unchanged).
std::string display_name(const std::string& name, Notation n);
/// @param product the factors, leftmost first.  @param n the notation.
/// @return the product as text: "Tx(φ) Ty(θ) Tz(ψ)", "Tz(−β)"; "I" when empty.
std::string to_string(const std::vector<Rotation>& product, Notation n);

}  // namespace aeroframe::symbolic
