// Contract of slot 2 (Fluid) of Swimmer<Beam, Fluid, Coupler, Integrator>: the core that the
// swimmer itself needs of any fluid, and the named refinements that only some fluids offer and
// the code using them names (odeint's stepper categories): a tensor grid with sides, the
// factorised step operator with point stencils that the fictitious-domain couplers drive, and
// the Q2Q1 fields that io::write_vtu writes as VTK.
#pragma once

#include <concepts>
#include <cstddef>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "ephyra/base/boundary_kind.hpp"
#include "ephyra/concepts/integrator.hpp"
#include "ephyra/types.hpp"

namespace ephyra::concepts {

/// \brief A fluid the Swimmer can hold: set up for an integrator and a step, carried by a frame
/// (the grid of an Eulerian fluid translates with the swimmer's body), queried at lab points.
///
/// Movable because the Swimmer holds it by value. Any integrator_model must be accepted by
/// setup (checked with the archetype). How a step is taken is the coupler's business: the
/// coupler slot states what it needs of the fluid (e.g. stencil_fluid).
template <class F>
concept fluid_model = std::move_constructible<F> &&
                      requires(F& fluid, const F& cfluid, const archetypes::Integrator& integrator, double dt,
                               const Vector2& point) {
  // set-up for a time step and any integrator_model (assemble, factorise: once)
  fluid.setup(integrator, dt);

  // co-moving frame: velocity of the grid over the next step, lab-frame origin of the grid
  fluid.set_frame_velocity(point);
  fluid.set_frame_offset(point);
  { cfluid.frame_velocity() } -> std::convertible_to<Vector2>;
  { cfluid.frame_offset() } -> std::convertible_to<Vector2>;

  // the current time level (s) and point queries in lab coordinates
  { cfluid.time() } -> std::convertible_to<double>;
  { cfluid.contains(point) } -> std::convertible_to<bool>;  // the fluid can be queried at point
  { cfluid.interpolate_velocity(point) } -> std::convertible_to<Vector2>;
};

/// \brief A fluid whose state can be set to an initial level: its velocity dofs and their rate
/// du/dt. Swimmer's consistent start (InitialAcceleration::coupled) reads the rate of a short
/// first step and sets it as the initial rate.
template <class F>
concept initial_state_fluid = fluid_model<F> && requires(F& fluid, const F& cfluid, double t, const Vector& u) {
  { cfluid.velocity() } -> std::convertible_to<const Vector&>;
  { cfluid.velocity_rate() } -> std::convertible_to<const Vector&>;
  fluid.set_initial_state(t, u, u);  // (t0, u0, du/dt at t0)
};

/// \brief The node lines of a rectangular tensor grid (the grid's own frame).
template <class G>
concept tensor_grid = requires(const G& grid) {
  { grid.x_lines() } -> std::convertible_to<const std::vector<double>&>;
  { grid.y_lines() } -> std::convertible_to<const std::vector<double>&>;
};

/// \brief A fluid on a rectangular tensor grid whose four sides impose known kinds of
/// condition. The Swimmer uses it to keep the beam clear of the walls, to space its
/// collocation points by the grid and to check a half domain's symmetry line.
template <class F>
concept gridded_fluid = fluid_model<F> && requires(const F& cfluid, fluid::Side side) {
  requires tensor_grid<std::remove_cvref_t<decltype(cfluid.grid())>>;
  { cfluid.side_kind(side) } -> std::convertible_to<fluid::BoundaryKind>;
};

/// \brief The sparse interpolation row of a velocity at a point: `size` nodes, their x- and
/// y-dof indices and the shape-function weights (9 nodes for a Q2 element).
template <class S>
concept point_stencil = requires(const S& stencil, std::size_t k) {
  { S::size } -> std::convertible_to<std::size_t>;
  { stencil.dof_x[k] } -> std::convertible_to<index_type>;
  { stencil.dof_y[k] } -> std::convertible_to<index_type>;
  { stencil.weight[k] } -> std::convertible_to<double>;
};

/// \brief A fluid with a constant, factorised step operator A, driven one step at a time by a
/// coupler (begin_step -> point forces -> solve -> complete_step), with the interpolation
/// stencils and the unit solves A^{-1} e_j of the influence matrix (coupling/point_coupling.hpp).
template <class F>
concept stencil_fluid = fluid_model<F> &&
                        requires(F& fluid, const F& cfluid, double t, const Vector2& point, const Vector2& force,
                                 Vector& rhs, const Vector& crhs, Vector& x, index_type dof) {
  typename F::stencil_type;
  requires point_stencil<typename F::stencil_type>;

  // sizes: the step set up (s), the unknowns, the Dirichlet-constrained ones
  { cfluid.dt() } -> std::convertible_to<double>;
  { cfluid.num_dofs() } -> std::convertible_to<index_type>;
  { cfluid.is_constrained(dof) } -> std::convertible_to<bool>;

  // one step: right-hand side, point forces (transpose of interpolation), back-solve,
  // influence columns A^{-1} P e_dof, acceptance of the new level
  { fluid.begin_step(t) } -> std::same_as<Vector&>;
  cfluid.add_point_force(point, force, rhs);
  fluid.solve(crhs, x);
  fluid.solve_unit(dof, x);
  fluid.complete_step(crhs);

  // the interpolation row at a lab point
  { cfluid.velocity_stencil(point) } -> std::same_as<typename F::stencil_type>;
};

/// \brief A fluid io::write_vtu (io/fluid_vtu.hpp) writes as a VTK XML frame for ParaView: a Q2
/// velocity / Q1 pressure field on a tensor grid of (2 nx + 1) x (2 ny + 1) velocity nodes,
/// read through its node numbering, lab-frame node positions, dof vectors and time.
template <class F>
concept vtk_fluid = requires(const F& cfluid, int i) {
  { cfluid.grid().elements_x() } -> std::convertible_to<int>;
  { cfluid.grid().elements_y() } -> std::convertible_to<int>;
  { cfluid.grid().width(i) } -> std::convertible_to<double>;
  { cfluid.grid().height(i) } -> std::convertible_to<double>;
  { cfluid.velocity_nodes_x() } -> std::convertible_to<int>;
  { cfluid.velocity_nodes_y() } -> std::convertible_to<int>;
  { cfluid.velocity_node(i, i) } -> std::convertible_to<index_type>;  // dofs 2k, 2k + 1 of velocity()
  { cfluid.pressure_node(i, i) } -> std::convertible_to<index_type>;  // entry of pressure()
  { cfluid.node_position(i, i) } -> std::convertible_to<Vector2>;
  { cfluid.velocity() } -> std::same_as<const Vector&>;
  { cfluid.pressure() } -> std::same_as<const Vector&>;
  { cfluid.time() } -> std::convertible_to<double>;
};

/// \brief Refinement: a fluid whose solve x = A^{-1}(b + f) splits around a coupler's
/// iteration, for a coupler that needs x0 = A^{-1} b only at a few dofs before it knows the
/// (sparse) correction f: solve_forward(b) runs the forward pass, solve_at(dofs, x) writes
/// x0 at those dofs (a backward pass over what they depend on), solve_finish(f, x) writes
/// the whole x (one backward pass), equal to solve(b) + solve(f) to round-off. A step then
/// costs one whole back-solve instead of two (TaylorHoodFluid; see fluid/saddle_factor.hpp).
template <class F>
concept split_solve_fluid = fluid_model<F> && requires(F& fluid, const Vector& crhs, Vector& x,
                                                       std::span<const index_type> dofs) {
  fluid.solve_forward(crhs);
  fluid.solve_at(dofs, x);
  fluid.solve_finish(crhs, x);
};

}  // namespace ephyra::concepts
