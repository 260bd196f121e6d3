// Contract of slot 3 (Coupler) of Swimmer<Beam, Fluid, Coupler, Integrator>: a coupler that
// advances a fluid and an immersed point set (prescribed, or solved on a beam structure) by
// one step with u(X_i) = V_i imposed (Pramanik et al. 2023, Sec. II D), see coupling/.
#pragma once

#include <concepts>
#include <cstddef>
#include <string_view>

#include "ephyra/concepts/fluid.hpp"
#include "ephyra/concepts/integrator.hpp"
#include "ephyra/coupling/immersed_points.hpp"
#include "ephyra/time/velocity_form.hpp"
#include "ephyra/types.hpp"

namespace ephyra::concepts {

/// \brief What a coupler needs of the structure (beam::BeamStructure<Element> models it):
/// the velocity-form step split into residual, Jacobian factorisation and back-solves.
template <class S, class Integrator>
concept coupled_structure = requires(S& s, const S& cs, const Integrator& integrator,
                                     const time::VelocityFormWeights& w, double t, const Vector& v,
                                     Vector& r, Eigen::Index i) {
  // sizes: 3 dofs per node (x, y, theta), dof 3 i + c
  { cs.node_count() } -> std::convertible_to<Eigen::Index>;
  { cs.dof_count() } -> std::convertible_to<Eigen::Index>;
  { cs.is_constrained(i) } -> std::convertible_to<bool>;

  // the step: predictors, residual (and Jacobian) at a velocity guess, its force scale
  s.begin_step(integrator, w, t);
  s.evaluate(v, r);
  { cs.residual_scale() } -> std::convertible_to<double>;
  { cs.predicted_configuration() } -> std::convertible_to<const Vector&>;

  // Newton linear algebra and acceptance of the converged velocity
  s.factorize_jacobian();
  cs.solve_jacobian(r);
  s.commit_step(v);
  { cs.velocity() } -> std::convertible_to<const Vector&>;
};

/// \brief A fluid-structure coupler for a Fluid, a Structure and an Integrator.
template <class C, class Fluid, class Structure, class Integrator>
concept coupler_model = fluid_model<Fluid> && integrator_model<Integrator> &&
                        coupled_structure<Structure, Integrator> &&
                        requires(C& c, const C& cc, Fluid& fluid, Structure& structure, const Integrator& integrator,
                                 const coupling::ImmersedPointSet& points, double t, double dt, std::size_t n) {
  // associated types
  typename C::scalar_type;
  typename C::options_type;
  typename C::diagnostics_type;

  // identity
  { C::name() } -> std::convertible_to<std::string_view>;

  // one coupled step t -> t + dt: fluid with prescribed points only, and fluid + structure
  { c.step(fluid, points, t, dt) } -> std::convertible_to<const typename C::diagnostics_type&>;
  { c.step(fluid, structure, integrator, points, t, dt) } -> std::convertible_to<const typename C::diagnostics_type&>;

  // the coupling forces of the last step (N/m, on the fluid), per point and per group
  { cc.multipliers() } -> std::convertible_to<const Vector&>;
  { cc.force_on_fluid(points, n) } -> std::convertible_to<Vector2>;
  { cc.force_on_body(points, n) } -> std::convertible_to<Vector2>;

  // diagnostics of the last step and the influence cache
  { cc.diagnostics() } -> std::convertible_to<const typename C::diagnostics_type&>;
  { cc.cached_columns() } -> std::convertible_to<std::size_t>;
  c.reserve_influence(n);
};

}  // namespace ephyra::concepts
