// The magnetic body couple per unit volume on a hard-magnetic beam and its load stiffness:
// N = M x B (paper Sec. II B), with M = R(theta) (M_t, M_n) carried by the material frame.
// It derives from the energy density -M.B, so couple = -dE/dtheta and d couple/dtheta = -(M.B).
#pragma once

#include <cmath>

#include "ephyra/magnetics/magnetization.hpp"
#include "ephyra/types.hpp"

namespace ephyra::magnetics {

/// \brief Magnetic couple per unit volume (N m / m^3) and its derivative with respect to the
/// tangent angle theta (N m / m^3 per rad), the load stiffness of the Newton tangent.
struct BodyCouple {
  double couple = 0;     ///< (M_lab x B)_z
  double stiffness = 0;  ///< d couple / d theta = -(M_lab . B)
};

/// \brief Lab-frame magnetization R(theta) (M_t, M_n) (A/m) of a material point whose tangent
/// makes the angle theta (rad) with the x axis.
[[nodiscard]] inline Vector2 lab_magnetization(const MaterialMagnetization& m, double theta) {
  const double c = std::cos(theta);
  const double s = std::sin(theta);
  return {c * m.tangential - s * m.normal, s * m.tangential + c * m.normal};
}

/// \brief Magnetic energy per unit volume, -M_lab . B (J/m^3).
[[nodiscard]] inline double magnetic_energy(const MaterialMagnetization& m, double theta, const Vector2& field) {
  return -lab_magnetization(m, theta).dot(field);
}

/// \brief Body couple per unit volume and its load stiffness.
///
/// \f$ N_z = (\mathbf M \times \mathbf B)_z \f$ with \f$ \mathbf M = R(\theta)(M_t, M_n) \f$; for
/// \f$ \mathbf B = B_0 \hat y \f$ this is \f$ B_0 (M_t\cos\theta - M_n\sin\theta) \f$.
/// Because dM/dtheta = M rotated by +90 deg, d N_z / d theta = -(M . B).
/// \param m      material-frame magnetization (A/m)
/// \param theta  angle of the material tangent (rad)
/// \param field  lab-frame flux density B (T)
[[nodiscard]] inline BodyCouple body_couple(const MaterialMagnetization& m, double theta, const Vector2& field) {
  const Vector2 lab = lab_magnetization(m, theta);
  return {lab.x() * field.y() - lab.y() * field.x(), -lab.dot(field)};
}

}  // namespace ephyra::magnetics
