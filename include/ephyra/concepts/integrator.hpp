// Contract of slot 4 (Integrator) of Swimmer<Beam, Fluid, Coupler, Integrator>.
#pragma once

#include <concepts>
#include <string_view>

#include "ephyra/time/velocity_form.hpp"
#include "ephyra/types.hpp"

namespace ephyra::concepts {

/// \brief A velocity-form time integrator: supplies weights, knows nothing about elements.
template <class I>
concept integrator_model = requires(const I& integrator, double dt, const time::VelocityFormWeights& w,
                                    const Vector& d, const Vector& v, const Vector& a, Vector& d_hat,
                                    Vector& a_hat) {
  // associated types
  typename I::scalar_type;
  typename I::parameters_type;

  // identity and accuracy
  { I::name() } -> std::convertible_to<std::string_view>;
  { integrator.order() } -> std::convertible_to<int>;

  // coefficients of one step: a = a_hat + c_a v, d = d_hat + c_d v, evaluation levels
  { integrator.weights(dt) } -> std::same_as<time::VelocityFormWeights>;

  // predictors from the history of level n (in place, no allocation once sized)
  integrator.predict_second_order(w, d, v, a, d_hat, a_hat);
  integrator.predict_first_order(w, v, a, a_hat);
};

}  // namespace ephyra::concepts
