// The --integrator option of the jellyfishbot examples: the paper's Newmark (gamma = 1, beta = 1/2,
// first order), trapezoidal Newmark (gamma = 1/2, beta = 1/4, second order, no damping of the
// highest modes) or the generalized-alpha method of Chung & Hulbert (1993) (second order, spectral
// radius p.rho_infinity at large steps), written into the preset's parameters; the run then builds
// its swimmer through presets::with_integrator.
#pragma once

#include <string>

#include "ephyra/errors.hpp"
#include "ephyra/presets.hpp"

namespace ephyra::examples {

/// \brief Sets p's integrator from `value`: newmark (the paper's), trapezoidal or generalized-alpha.
inline void apply_integrator_option(presets::JellyfishbotParameters& p, const std::string& option,
                                    const std::string& value) {
  const presets::JellyfishbotParameters d;
  if (value == "newmark") {
    p.integrator = presets::TimeIntegrator::newmark;
    p.newmark_gamma = d.newmark_gamma;
    p.newmark_beta = d.newmark_beta;
  } else if (value == "trapezoidal") {
    p.integrator = presets::TimeIntegrator::newmark;
    p.newmark_gamma = 0.5;
    p.newmark_beta = 0.25;
  } else if (value == "generalized-alpha") {
    p.integrator = presets::TimeIntegrator::generalized_alpha;
  } else {
    throw InvalidParameter(option + " = '" + value + "': must be newmark, trapezoidal or generalized-alpha");
  }
}

/// \brief The --integrator value that apply_integrator_option reads back to p's integrator (one
/// of the three it offers; a Newmark of other gamma and beta reads as newmark).
inline const char* integrator_option(const presets::JellyfishbotParameters& p) {
  if (p.integrator == presets::TimeIntegrator::generalized_alpha) return "generalized-alpha";
  return p.newmark_gamma == 0.5 && p.newmark_beta == 0.25 ? "trapezoidal" : "newmark";
}

}  // namespace ephyra::examples
