// Symmetric banded matrix with an in-place LDL^T factorisation (no pivoting), for the beam's
// chain of 2-node elements: half-bandwidth 5 with 3 dofs per node. O(n b^2) work, no
// allocation after construction (Golub & Van Loan, Matrix Computations, Sec. 4.3).
#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "ephyra/types.hpp"

namespace ephyra::beam::detail {

class BandedSymmetricMatrix {
 public:
  BandedSymmetricMatrix() = default;
  BandedSymmetricMatrix(Eigen::Index size, Eigen::Index bandwidth) { resize(size, bandwidth); }

  void resize(Eigen::Index size, Eigen::Index bandwidth) {
    m_size = size;
    m_band = bandwidth;
    m_lower.setZero(bandwidth + 1, size);
  }

  [[nodiscard]] Eigen::Index size() const { return m_size; }
  [[nodiscard]] Eigen::Index bandwidth() const { return m_band; }
  void set_zero() { m_lower.setZero(); }

  /// Entry (i, j) with |i - j| <= bandwidth (symmetric access).
  [[nodiscard]] double operator()(Eigen::Index i, Eigen::Index j) const {
    if (i < j) std::swap(i, j);
    return (i - j <= m_band) ? m_lower(i - j, j) : 0.0;
  }
  /// Adds v to entry (i, j), i >= j, inside the band (the symmetric entry is implied).
  void add_lower(Eigen::Index i, Eigen::Index j, double v) { m_lower(i - j, j) += v; }

  /// Replaces row and column i by those of the identity.
  void set_identity_row(Eigen::Index i) {
    for (Eigen::Index k = 1; k <= m_band; ++k) {
      if (i + k < m_size) m_lower(k, i) = 0.0;
      if (i - k >= 0) m_lower(k, i - k) = 0.0;
    }
    m_lower(0, i) = 1.0;
  }

  /// y += A x.
  template <class X, class Y>
  void multiply_add(const X& x, Y& y) const {
    for (Eigen::Index j = 0; j < m_size; ++j) {
      y(j) += m_lower(0, j) * x(j);
      const Eigen::Index kmax = std::min(m_band, m_size - 1 - j);
      for (Eigen::Index k = 1; k <= kmax; ++k) {
        y(j + k) += m_lower(k, j) * x(j);
        y(j) += m_lower(k, j) * x(j + k);
      }
    }
  }

  /// In-place A = L D L^T. Returns false on a non-finite pivot or one that has lost all but
  /// ~2 digits of its own diagonal entry (|d_j| <= 1e-14 |A_jj|): the test is per column, so
  /// dofs of very different units (translations, rotations, identity rows of constraints)
  /// do not judge each other.
  bool factorize() {
    const Eigen::Index b = m_band;
    for (Eigen::Index j = 0; j < m_size; ++j) {
      double d = m_lower(0, j);
      const double tiny = 1e-14 * std::abs(d);
      for (Eigen::Index k = std::max<Eigen::Index>(0, j - b); k < j; ++k) {
        const double l = m_lower(j - k, k);
        d -= l * l * m_lower(0, k);
      }
      if (!std::isfinite(d) || std::abs(d) <= tiny || d == 0.0) return false;
      m_lower(0, j) = d;
      const Eigen::Index imax = std::min(m_size - 1, j + b);
      for (Eigen::Index i = j + 1; i <= imax; ++i) {
        double v = m_lower(i - j, j);
        for (Eigen::Index k = std::max<Eigen::Index>(0, i - b); k < j; ++k)
          v -= m_lower(i - k, k) * m_lower(j - k, k) * m_lower(0, k);
        m_lower(i - j, j) = v / d;
      }
    }
    return true;
  }

  /// x <- A^{-1} x with the factors of factorize().
  template <class X>
  void solve_in_place(X& x) const {
    const Eigen::Index b = m_band;
    for (Eigen::Index i = 0; i < m_size; ++i)
      for (Eigen::Index k = std::max<Eigen::Index>(0, i - b); k < i; ++k) x(i) -= m_lower(i - k, k) * x(k);
    for (Eigen::Index i = 0; i < m_size; ++i) x(i) /= m_lower(0, i);
    for (Eigen::Index i = m_size - 1; i >= 0; --i) {
      const Eigen::Index kmax = std::min(m_size - 1, i + b);
      for (Eigen::Index k = i + 1; k <= kmax; ++k) x(i) -= m_lower(k - i, i) * x(k);
    }
  }

  /// Number of negative pivots after factorize() (the inertia: negative eigenvalues).
  [[nodiscard]] Eigen::Index negative_pivots() const {
    Eigen::Index n = 0;
    for (Eigen::Index j = 0; j < m_size; ++j) n += (m_lower(0, j) < 0);
    return n;
  }

 private:
  Eigen::Index m_size = 0;
  Eigen::Index m_band = 0;
  Matrix m_lower;  // m_lower(k, j) = A(j + k, j)
};

}  // namespace ephyra::beam::detail
