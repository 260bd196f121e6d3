// The six nondimensional numbers of Pramanik, Verstappen & Onck, PRE 107, 014607 (2023),
// Sec. V A (Buckingham-pi on rho, rho_f, L, W, h, E, t_ref, mu, M_r, B_0): fluid number F_n,
// inertia number I_n, magnetic number M_n, flapping and diffusion Reynolds numbers R_n, D_n,
// and the mass number M. The paper defines them inline (no equation numbers).
#pragma once

#include "ephyra/errors.hpp"

namespace ephyra::analysis {

/// \brief The dimensional inputs of the nondimensional numbers; defaults are the reference
/// jellyfishbot (Sec. III B, II E).
///
/// L is the whole swimmer (2 mm; each lappet is L/2): with it R_n = 0.3 as Sec. III B states.
/// t_ref = 1/f_m is the cycle time (Sec. III B, "t_ref = 0.2 s for one swimming cycle").
/// W is the channel width, i.e. the full domain width (Sec. II E; Sec. V calls it "H" once).
/// The paper gives no number for the M_r and B_0 that enter M_n: here M_r defaults to the
/// uniform part M_0 = 30.37 kA/m of the tangential magnetization (Eq. 8; Sec. V varies M_r
/// through M_0) and B_0 to the field range 20 mT (Sec. IV C). Set both to what a study uses.
struct NondimensionalParameters {
  double youngs_modulus = 0.1845e6;    ///< E, Pa
  double thickness = 0.065e-3;         ///< h, m
  double swimmer_length = 2.0e-3;      ///< L (whole swimmer), m
  double density = 1.7e5;              ///< rho of the beam, kg/m^3 (as printed, Sec. III B)
  double fluid_viscosity = 0.1;        ///< mu, Pa s
  double fluid_density = 1500.0;       ///< rho_f, kg/m^3
  double actuation_frequency = 5.0;    ///< f_m, Hz (t_ref = 1/f_m)
  double channel_width = 5.0e-3;       ///< W, m
  double magnetization = 30.37e3;      ///< M_r scale, A/m
  double magnetic_field = 20.0e-3;     ///< B_0 scale, T

  /// \brief Throws InvalidParameter unless every input is finite and > 0 and W > L.
  void validate() const {
    require_positive("nondimensional.youngs_modulus", youngs_modulus, "Pa");
    require_positive("nondimensional.thickness", thickness, "m");
    require_positive("nondimensional.swimmer_length", swimmer_length, "m");
    require_positive("nondimensional.density", density, "kg/m^3");
    require_positive("nondimensional.fluid_viscosity", fluid_viscosity, "Pa s");
    require_positive("nondimensional.fluid_density", fluid_density, "kg/m^3");
    require_positive("nondimensional.actuation_frequency", actuation_frequency, "Hz");
    require_positive("nondimensional.channel_width", channel_width, "m");
    require_positive("nondimensional.magnetization", magnetization, "A/m");
    require_positive("nondimensional.magnetic_field", magnetic_field, "T");
    if (!(channel_width > swimmer_length)) {
      ephyra::detail::throw_invalid("nondimensional.channel_width", channel_width, "m",
                            "> swimmer_length (D_n uses W - L)");
    }
  }

  /// \brief t_ref = 1/f_m, s.
  [[nodiscard]] double reference_time() const { return 1.0 / actuation_frequency; }
};

/// \brief The six numbers of Sec. V A.
struct NondimensionalNumbers {
  double fluid_number = 0.0;        ///< F_n = 12 mu L^3 / (E h^3 t_ref): viscous / elastic
  double inertia_number = 0.0;      ///< I_n = 12 rho L^4 / (E h^2 t_ref^2): solid inertia / elastic
  double magnetic_number = 0.0;     ///< M_n = 12 M_r B_0 L^2 / (E h^2): magnetic / elastic
  double flapping_reynolds = 0.0;   ///< R_n = rho_f L^2 / (mu t_ref): fluid inertia / viscous
  double diffusion_reynolds = 0.0;  ///< D_n = rho_f (W - L)^2 / (mu t_ref): diffusion / cycle time
  double mass_number = 0.0;         ///< M = rho / rho_f
};

/// \brief F_n = 12 mu L^3 / (E h^3 t_ref) (Sec. V A). 12/(E h^3) = 1/EI per unit depth.
[[nodiscard]] inline double fluid_number(const NondimensionalParameters& p) {
  p.validate();
  const double L = p.swimmer_length, h = p.thickness;
  return 12.0 * p.fluid_viscosity * L * L * L / (p.youngs_modulus * h * h * h * p.reference_time());
}

/// \brief I_n = 12 rho L^4 / (E h^2 t_ref^2) (Sec. V A).
[[nodiscard]] inline double inertia_number(const NondimensionalParameters& p) {
  p.validate();
  const double L = p.swimmer_length, h = p.thickness, t = p.reference_time();
  return 12.0 * p.density * L * L * L * L / (p.youngs_modulus * h * h * t * t);
}

/// \brief M_n = 12 M_r B_0 L^2 / (E h^2) (Sec. V A).
[[nodiscard]] inline double magnetic_number(const NondimensionalParameters& p) {
  p.validate();
  const double L = p.swimmer_length, h = p.thickness;
  return 12.0 * p.magnetization * p.magnetic_field * L * L / (p.youngs_modulus * h * h);
}

/// \brief R_n = rho_f L^2 / (mu t_ref) (Sec. V A; 0.3 for the reference case, Sec. III B).
[[nodiscard]] inline double flapping_reynolds_number(const NondimensionalParameters& p) {
  p.validate();
  const double L = p.swimmer_length;
  return p.fluid_density * L * L / (p.fluid_viscosity * p.reference_time());
}

/// \brief D_n = rho_f (W - L)^2 / (mu t_ref) (Sec. V A).
[[nodiscard]] inline double diffusion_reynolds_number(const NondimensionalParameters& p) {
  p.validate();
  const double gap = p.channel_width - p.swimmer_length;
  return p.fluid_density * gap * gap / (p.fluid_viscosity * p.reference_time());
}

/// \brief M = rho / rho_f (Sec. V A).
[[nodiscard]] inline double mass_number(const NondimensionalParameters& p) {
  p.validate();
  return p.density / p.fluid_density;
}

/// \brief All six numbers at once.
[[nodiscard]] inline NondimensionalNumbers nondimensional_numbers(const NondimensionalParameters& p) {
  return {fluid_number(p), inertia_number(p), magnetic_number(p), flapping_reynolds_number(p),
          diffusion_reynolds_number(p), mass_number(p)};
}

}  // namespace ephyra::analysis
