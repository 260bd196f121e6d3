// Gauss-Legendre rule on [0, 1] and the Hermite cubic shape functions of a 2-node beam
// element in the element coordinate xi = x / L (textbook, e.g. Cook et al., Sec. 2.4).
#pragma once

#include <array>

namespace ephyra::beam::detail {

/// Five-point Gauss-Legendre rule on [0, 1]: exact for polynomials of degree <= 9, which
/// covers (u' + v'^2/2)^2 of a linear u and a cubic v.
struct GaussRule5 {
  static constexpr int size = 5;
  static constexpr std::array<double, 5> points = {
      0.5 - 0.5 * 0.9061798459386640, 0.5 - 0.5 * 0.5384693101056831, 0.5,
      0.5 + 0.5 * 0.5384693101056831, 0.5 + 0.5 * 0.9061798459386640};
  static constexpr std::array<double, 5> weights = {
      0.5 * 0.2369268850561891, 0.5 * 0.4786286704993665, 0.5 * 0.5688888888888889,
      0.5 * 0.4786286704993665, 0.5 * 0.2369268850561891};
};

/// Hermite cubic v(xi) = N1 v1 + N2 L phi1 + N3 v2 + N4 L phi2 and its xi-derivatives.
struct Hermite {
  // first derivatives d/dxi
  static constexpr double d1(double s) { return -6.0 * s + 6.0 * s * s; }
  static constexpr double d2(double s) { return 1.0 - 4.0 * s + 3.0 * s * s; }
  static constexpr double d3(double s) { return 6.0 * s - 6.0 * s * s; }
  static constexpr double d4(double s) { return -2.0 * s + 3.0 * s * s; }
  // second derivatives d2/dxi2
  static constexpr double dd1(double s) { return -6.0 + 12.0 * s; }
  static constexpr double dd2(double s) { return -4.0 + 6.0 * s; }
  static constexpr double dd3(double s) { return 6.0 - 12.0 * s; }
  static constexpr double dd4(double s) { return -2.0 + 6.0 * s; }
};

}  // namespace ephyra::beam::detail
