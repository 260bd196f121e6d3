// The Taylor–Hood Q2Q1 reference element: biquadratic velocity and bilinear pressure
// shape functions on [-1, 1]^2 and the 3 x 3 Gauss rule (exact for the Q2 mass matrix;
// degree 5 per direction, enough for the cubic-in-each-direction convection integrand).
#pragma once

#include <array>
#include <cmath>

namespace ephyra::fluid::detail {

/// 1D quadratic Lagrange basis on nodes -1, 0, 1 and its derivative.
inline double quadratic(int a, double s) {
  switch (a) {
    case 0: return 0.5 * s * (s - 1.0);
    case 1: return 1.0 - s * s;
    default: return 0.5 * s * (s + 1.0);
  }
}
inline double quadratic_derivative(int a, double s) {
  switch (a) {
    case 0: return s - 0.5;
    case 1: return -2.0 * s;
    default: return s + 0.5;
  }
}
/// 1D linear Lagrange basis on nodes -1, 1 and its derivative.
inline double linear(int a, double s) { return a == 0 ? 0.5 * (1.0 - s) : 0.5 * (1.0 + s); }
inline double linear_derivative(int a, double) { return a == 0 ? -0.5 : 0.5; }

/// Gauss–Legendre rules on [-1, 1].
struct GaussRule {
  int n;
  std::array<double, 5> point;
  std::array<double, 5> weight;
};
inline GaussRule gauss_rule(int n) {
  switch (n) {
    case 2: {
      const double a = 1.0 / std::sqrt(3.0);
      return {2, {-a, a, 0, 0, 0}, {1, 1, 0, 0, 0}};
    }
    case 3: {
      const double a = std::sqrt(0.6);
      return {3, {-a, 0, a, 0, 0}, {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0, 0, 0}};
    }
    case 4: {
      const double a = std::sqrt(3.0 / 7.0 - 2.0 / 7.0 * std::sqrt(1.2));
      const double b = std::sqrt(3.0 / 7.0 + 2.0 / 7.0 * std::sqrt(1.2));
      const double wa = (18.0 + std::sqrt(30.0)) / 36.0;
      const double wb = (18.0 - std::sqrt(30.0)) / 36.0;
      return {4, {-b, -a, a, b, 0}, {wb, wa, wa, wb, 0}};
    }
    default: {
      const double a = std::sqrt(5.0 - 2.0 * std::sqrt(10.0 / 7.0)) / 3.0;
      const double b = std::sqrt(5.0 + 2.0 * std::sqrt(10.0 / 7.0)) / 3.0;
      const double wa = (322.0 + 13.0 * std::sqrt(70.0)) / 900.0;
      const double wb = (322.0 - 13.0 * std::sqrt(70.0)) / 900.0;
      return {5, {-b, -a, 0.0, a, b}, {wb, wa, 128.0 / 225.0, wa, wb}};
    }
  }
}

/// Shape-function values and reference gradients at the 9 Gauss points of the element.
/// Local velocity node k = 3 b + a (a along x, b along y); pressure node m = 2 b + a.
struct Q2Q1Tables {
  static constexpr int nq = 9;
  std::array<double, nq> weight{};               // Gauss weight (reference)
  std::array<double, nq> s{};                    // Gauss point, xi
  std::array<double, nq> t{};                    // Gauss point, eta
  std::array<std::array<double, 9>, nq> n{};     // N_k
  std::array<std::array<double, 9>, nq> dn_ds{};  // dN_k / d xi
  std::array<std::array<double, 9>, nq> dn_dt{};  // dN_k / d eta
  std::array<std::array<double, 4>, nq> l{};     // L_m (pressure)
  // 1D factors of the tensor-product rule (sum factorisation)
  double s1[3]{};     // Gauss points
  double w1[3]{};     // Gauss weights
  double n1[3][3]{};  // n1[q][a] = N_a(s_q)
  double d1[3][3]{};  // d1[q][a] = N_a'(s_q)

  Q2Q1Tables() {
    const GaussRule g = gauss_rule(3);
    for (int q = 0; q < 3; ++q) {
      s1[q] = g.point[static_cast<std::size_t>(q)];
      w1[q] = g.weight[static_cast<std::size_t>(q)];
      for (int a = 0; a < 3; ++a) {
        n1[q][a] = quadratic(a, s1[q]);
        d1[q][a] = quadratic_derivative(a, s1[q]);
      }
    }
    for (int qb = 0; qb < 3; ++qb) {
      for (int qa = 0; qa < 3; ++qa) {
        const int q = 3 * qb + qa;
        const double s = g.point[qa];
        const double t = g.point[qb];
        weight[q] = g.weight[qa] * g.weight[qb];
        this->s[q] = s;
        this->t[q] = t;
        for (int b = 0; b < 3; ++b) {
          for (int a = 0; a < 3; ++a) {
            const int k = 3 * b + a;
            n[q][k] = quadratic(a, s) * quadratic(b, t);
            dn_ds[q][k] = quadratic_derivative(a, s) * quadratic(b, t);
            dn_dt[q][k] = quadratic(a, s) * quadratic_derivative(b, t);
          }
        }
        for (int b = 0; b < 2; ++b) {
          for (int a = 0; a < 2; ++a) l[q][2 * b + a] = linear(a, s) * linear(b, t);
        }
      }
    }
  }
};

}  // namespace ephyra::fluid::detail
