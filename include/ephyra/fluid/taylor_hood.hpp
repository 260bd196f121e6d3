// TaylorHoodFluid: the incompressible Navier–Stokes solver of the paper (Pramanik et al.
// 2023, Sec. II C, Eq. 5-6), Q2 velocity / Q1 continuous pressure on a graded rectangular
// grid that translates with the swimmer (convective velocity u - w), stress-divergence
// viscous form 2 mu eps(u):eps(v), time levels from a slot-4 velocity-form integrator
// (Chung & Hulbert 1993; Jansen, Whiting & Hulbert 2000 for first-order systems) and
// explicit, extrapolated convection, so the saddle-point operator is constant and is
// factorised once per grid and time step. Its element kernels are fluid/detail/q2q1_kernels.hpp,
// the steady state fluid::solve_steady (fluid/steady.hpp), the VTK frame io::write_vtu
// (io/fluid_vtu.hpp).
//
// ---------------------------------------------------------------------------------
// One time step, as the coupler drives it (t_n = t0 + n dt, never accumulated):
//
//   fluid.setup(integrator, dt);          // once: assemble A, factorise it
//   ...
//   fluid.set_frame_velocity(w);          // grid velocity over this step (lab frame)
//   Vector& b = fluid.begin_step(t_n);    // moves the grid to X_{n+1} = X_n + dt w and
//                                         // builds b: history, explicit convection,
//                                         // body force, Dirichlet lifting at t_{n+1}
//   fluid.add_point_force(p, f, b);       // optional: lab-frame point forces (N/m)
//   fluid.solve(b, x);                    // one back-solve with the cached factor (or the
//                                         // same solve split around a coupler's iteration:
//                                         // solve_forward / solve_at / solve_finish)
//   fluid.complete_step(x);               // x becomes level n+1
//
// The unknown vector x = [velocity dofs; scaled pressure dofs]: velocity node k has
// dofs 2k (u_x) and 2k+1 (u_y) in m/s, lab frame; pressure node m has dof
// num_velocity_dofs() + m holding p / pressure_scale() (pressure() returns p in Pa).
//
// The balance solved for v = u_{n+1} (w_m, w_f, c_a from the integrator; a = du/dt):
//   M [w_m a_{n+1} + (1 - w_m) a_n] + w_f K u_{n+1} + (1 - w_f) K u_n + G p_f
//       + N(u*) = F(t_n + w_f dt) + P C^T lambda,             D u_{n+1} = 0,
// with a_{n+1} = a_hat + c_a u_{n+1}, u* = (1 + w_f) u_n - w_f u_{n-1} the linear
// extrapolation to the force level, N(u*) = rho (u* - w) . grad u* and p_f the pressure
// at the force level t_n + w_f dt (a Lagrange multiplier, like the coupling forces).
//
// Point forces and the influence matrix. A point force f (N per metre depth) at
// lab point p is added by add_point_force as P C(p)^T f, where C(p) is the
// interpolation row of velocity_stencil(p) and P zeroes the rows of Dirichlet-
// constrained dofs (a force on a wall dof is taken by the wall). It is a force at the
// integrator's force level t_n + w_f dt, like every other force of the balance. Then
//     x = A^{-1} (b + P C^T f),   u(q) = C(q) x     for any point q,
// so the velocity response is u(q) = C(q) A^{-1} b + [C(q) A^{-1} P C(p)^T] f. The
// column A^{-1} P e_j is solve_unit(j, column) (zero for a constrained j), so the
// influence matrix S = C A^{-1} P C^T of a point set is assembled from solve_unit
// columns read through the stencils; it is symmetric because A is (Dirichlet rows and
// columns are eliminated symmetrically). The pressure scaling only touches pressure
// entries of x, never the velocity entries C reads, so no scaling enters S.
// ---------------------------------------------------------------------------------
#pragma once

#include <algorithm>
#include <array>
#include <ctime>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "ephyra/concepts/integrator.hpp"
#include "ephyra/errors.hpp"
#include "ephyra/fluid/boundary.hpp"
#include "ephyra/fluid/detail/q2q1_kernels.hpp"
#include "ephyra/fluid/element.hpp"
#include "ephyra/fluid/grid.hpp"
#include "ephyra/fluid/saddle_factor.hpp"
#include "ephyra/io/checkpoint.hpp"
#include "ephyra/base/velocity_form.hpp"
#include "ephyra/types.hpp"

namespace ephyra::fluid {

/// \brief Convection on (Navier–Stokes) or off (Stokes), chosen at compile time.
enum class ConvectionMode { navier_stokes, stokes };

/// \brief Physical and numerical parameters of the fluid. Defaults: the paper's
/// reference fluid (mu = 0.1 Pa s, rho_f = 1500 kg/m^3; Pramanik et al. 2023, Sec. II).
struct TaylorHoodParameters {
  double density = 1500.0;  ///< rho_f (kg/m^3; per unit depth in 2D)
  double viscosity = 0.1;   ///< dynamic viscosity mu (Pa s)
  FluidLinearSolver solver = FluidLinearSolver::ldlt_amd;
  /// Pressure-block regularisation -eps I of the LDL^T solvers, relative to the largest
  /// velocity diagonal (the scaled divergence block has the same size). Perturbs the
  /// divergence constraint by about this relative amount; 0 is allowed only for sparse_lu.
  double regularisation = 1e-14;
  /// Iterative-refinement sweeps against the unregularised operator after each solve.
  int refinement_steps = 0;
  /// Reorder so that no pressure pivot of LDL^T is the bare -eps (see
  /// detail::defer_pressure_pivots); off only to measure what it buys.
  bool defer_pressure_pivots = true;
  /// Scale the pressure unknowns so the divergence block matches the velocity block
  /// (max |s D_ij| = max A_ii); off only to measure what it buys.
  bool scale_pressure = true;
  /// Copy the LDL^T factor into supernodal panels (detail::SupernodalLdlt) for the
  /// back-solves; off only to measure what it buys (Eigen's simplicial solve is used then).
  bool supernodal_solve = true;
  /// Run solve_forward / solve_at / solve_finish as one split solve (a forward pass, a
  /// restricted backward pass, a sparse forward and one full backward pass) rather than as
  /// two whole solves; off only to measure what it buys. Iterative refinement (above) needs
  /// whole solves and turns it off.
  bool split_solve = true;
  /// The explicit convection's stability guard (Navier-Stokes only), checked after every step
  /// with U the largest |u - w| at the velocity nodes: the step stops with a SolverFailure when
  /// dt U^2 / (2 nu) or the Courant number U dt / h_min exceeds this (0: no guard). The first
  /// is the bound of forward-Euler convection against implicit viscosity for a Fourier mode,
  /// dt <= 2 nu / U^2 (nu = mu / rho_f), the second its bound when viscosity is weak.
  /// Off by default: both are estimates for a Fourier mode of an unbounded stream, and a
  /// wall-bounded flow integrated with the dissipative gamma = 1 can run well past them (the
  /// lid-driven cavity of test_fluid_cavity does, to Ghia's steady state). The
  /// jellyfishbot preset turns it on at 1, where a low-viscosity fluid otherwise blows up
  /// into a lappet leaving the grid.
  double convective_limit = 0.0;

  void validate() const {
    require_positive("fluid.density", density, "kg/m^3");
    require_positive("fluid.viscosity", viscosity, "Pa s");
    if (solver == FluidLinearSolver::sparse_lu) {
      require_in_range("fluid.regularisation", regularisation, 0.0, 1e-3);
    } else {
      require_in_open_closed("fluid.regularisation", regularisation, 0.0, 1e-3);
    }
    require_in_range("fluid.refinement_steps", refinement_steps, 0, 10);
    require_in_range("fluid.convective_limit", convective_limit, 0.0, 100.0);
  }
};

/// \brief The sparse interpolation row of the velocity at a point: the 9 Q2 nodes of the
/// element holding it, their x- and y-dof indices, and the shape-function weights.
struct VelocityStencil {
  static constexpr std::size_t size = 9;  ///< the Q2 nodes of one element
  std::array<index_type, 9> dof_x{};
  std::array<index_type, 9> dof_y{};
  std::array<double, 9> weight{};
};

/// \brief Velocity, velocity gradient (G(c, d) = d u_c / d x_d) and pressure at a point.
struct FlowSample {
  Vector2 velocity = Vector2::Zero();
  Matrix2 gradient = Matrix2::Zero();
  double pressure = 0.0;
};

/// \brief Body force per unit volume f(x, y, t) (N/m^3), lab-frame position.
using BodyForceFunction = std::function<Vector2(double x, double y, double t)>;

namespace detail {
struct SteadyAccess;  // the steady Newton's access to the operator pieces (fluid/steady.hpp)
}  // namespace detail

/// \brief Taylor–Hood Q2Q1 fluid on a co-moving rectangular grid; see the file comment
/// for the step protocol and the point-force / influence-matrix relation.
/// \tparam Mode `navier_stokes` (explicit extrapolated convection) or `stokes`.
template <ConvectionMode Mode = ConvectionMode::navier_stokes>
class BasicTaylorHoodFluid {
 public:
  using scalar_type = double;
  using time_type = double;
  using parameters_type = TaylorHoodParameters;
  using stencil_type = VelocityStencil;
  static constexpr bool has_convection = (Mode == ConvectionMode::navier_stokes);

  /// \brief Checks the parameters and boundary conditions and numbers the dofs.
  BasicTaylorHoodFluid(RectilinearGrid grid, BoundaryConditions bcs, const TaylorHoodParameters& p = {})
      : m_grid(std::move(grid)), m_bcs(std::move(bcs)), m_par(p) {
    m_par.validate();
    m_bcs.validate();
    if (m_grid.x_lines().size() < 2 || m_grid.y_lines().size() < 2)
      throw InvalidParameter("fluid.grid: empty grid (must have at least one element)");
    m_nex = m_grid.elements_x();
    m_ney = m_grid.elements_y();
    m_min_element_size = std::numeric_limits<double>::infinity();
    for (int i = 0; i < m_nex; ++i) m_min_element_size = std::min(m_min_element_size, m_grid.width(i));
    for (int j = 0; j < m_ney; ++j) m_min_element_size = std::min(m_min_element_size, m_grid.height(j));
    m_nvx = 2 * m_nex + 1;
    m_nvy = 2 * m_ney + 1;
    m_npx = m_nex + 1;
    m_nv = 2 * static_cast<index_type>(m_nvx) * m_nvy;
    m_np = static_cast<index_type>(m_nex + 1) * (m_ney + 1);
    m_n = m_nv + m_np;
    number_constraints();
    m_u.setZero(m_nv);
    m_a.setZero(m_nv);
    m_u_prev.setZero(m_nv);
    m_a_hat.setZero(m_nv);
    m_history.setZero(m_nv);
    m_u_star.setZero(m_nv);
    m_pressure.setZero(m_np);
    m_rhs.setZero(m_n);
    m_x.setZero(m_n);
    m_unit.setZero(m_n);
    m_refine_rhs.setZero(m_n);
    m_residual.setZero(m_n);
    m_correction.setZero(m_n);
    m_split_rhs.setZero(m_n);
    m_split_x0.setZero(m_n);
    m_constraint_values.setZero(static_cast<index_type>(m_constraints.size()));
  }

  // ---- set-up ------------------------------------------------------------------

  /// \brief Assembles the step operator A = w_m c_a M + w_f K with the divergence
  /// blocks and factorises it once. Call again only if dt or the integrator change.
  template <concepts::integrator_model Integrator>
  void setup(const Integrator& integrator, double dt) {
    require_positive("fluid.dt", dt, "s");
    m_weights = integrator.weights(dt);
    // holds a copy of the integrator, not of `this`: the fluid stays copyable and movable
    m_predict = [integrator](const time::VelocityFormWeights& w, const Vector& v, const Vector& a, Vector& a_hat) {
      integrator.predict_first_order(w, v, a, a_hat);
    };
    const std::clock_t c0 = std::clock();
    assemble_step_operator();
    const std::clock_t c1 = std::clock();
    factorise();
    const std::clock_t c2 = std::clock();
    m_timings.assembly = static_cast<double>(c1 - c0) / CLOCKS_PER_SEC;
    m_timings.factorisation = static_cast<double>(c2 - c1) / CLOCKS_PER_SEC;
    m_ready = true;
  }

  /// \brief Processor seconds (std::clock; the work is single-threaded) of the last setup.
  struct SetupTimings {
    double assembly = 0;
    double factorisation = 0;
  };
  [[nodiscard]] const SetupTimings& setup_timings() const { return m_timings; }

  /// \brief Sets the body force per unit volume (N/m^3), evaluated at the force level.
  void set_body_force(BodyForceFunction f) { m_body_force = std::move(f); }

  /// \brief Initial state: time t0, velocity dofs u0 and their rate a0 = du/dt (m/s^2).
  void set_initial_state(double t0, const Vector& u0, const Vector& a0) {
    require_finite("fluid.t0", t0, "s");
    if (u0.size() != m_nv || a0.size() != m_nv) {
      std::ostringstream os;
      os << "fluid.initial_state size = " << u0.size() << ", " << a0.size() << ": must be " << m_nv;
      throw InvalidParameter(os.str());
    }
    m_t0 = t0;
    m_time = t0;
    m_step = 0;
    m_u = u0;
    m_a = a0;
    m_u_prev = u0;
    m_have_previous = false;
  }

  // ---- checkpoint ----------------------------------------------------------------

  /// \brief Writes what the next step depends on: velocity, its rate, the previous velocity
  /// (the convective extrapolation), pressure, time, step count and the frame (offset and
  /// velocity). The grid, boundary data and the factorised operator are configuration: the
  /// reader rebuilds them by construction and setup().
  void write_state(io::StateWriter& w) const {
    w.write("fluid.dofs", static_cast<std::uint64_t>(m_n));
    w.write("fluid.u", m_u);
    w.write("fluid.a", m_a);
    w.write("fluid.u_prev", m_u_prev);
    w.write("fluid.pressure", m_pressure);
    w.write("fluid.have_previous", m_have_previous);
    w.write("fluid.t0", m_t0);
    w.write("fluid.time", m_time);
    w.write("fluid.steps", static_cast<std::uint64_t>(m_step));
    w.write("fluid.frame_offset", m_offset);
    w.write("fluid.frame_velocity", m_w);
  }
  /// \brief Restores what write_state wrote into a fluid of the same configuration.
  /// \throws io::CheckpointMismatch when the unknowns or a record differ.
  void read_state(io::StateReader& r) {
    r.require_equal("fluid.dofs", static_cast<std::uint64_t>(m_n));
    r.read("fluid.u", m_u);
    r.read("fluid.a", m_a);
    r.read("fluid.u_prev", m_u_prev);
    r.read("fluid.pressure", m_pressure);
    m_have_previous = r.read_bool("fluid.have_previous");
    m_t0 = r.read_double("fluid.t0");
    m_time = r.read_double("fluid.time");
    m_step = static_cast<std::size_t>(r.read_count("fluid.steps"));
    r.read("fluid.frame_offset", m_offset);
    r.read("fluid.frame_velocity", m_w);
  }

  // ---- frame -------------------------------------------------------------------

  /// \brief Velocity w of the grid (lab frame, m/s) over the next step.
  void set_frame_velocity(const Vector2& w) { m_w = w; }
  /// \brief Lab-frame position X of the grid's origin (grid point xi sits at X + xi).
  void set_frame_offset(const Vector2& x) { m_offset = x; }
  [[nodiscard]] const Vector2& frame_velocity() const { return m_w; }
  [[nodiscard]] const Vector2& frame_offset() const { return m_offset; }

  // ---- one step ----------------------------------------------------------------

  /// \brief Opens the step t_n -> t_n + dt: moves the grid to X_n + dt w and returns the
  /// right-hand side b (a reference to a preallocated member vector).
  Vector& begin_step(double t_n) {
    require_ready("begin_step");
    m_t_n = t_n;
    const double dt = m_weights.dt;
    m_offset += dt * m_w;
    m_predict(m_weights, m_u, m_a, m_a_hat);
    m_history = m_weights.w_m * m_a_hat + (1.0 - m_weights.w_m) * m_a;
    if constexpr (has_convection) {
      if (m_have_previous) {
        m_u_star = (1.0 + m_weights.w_f) * m_u - m_weights.w_f * m_u_prev;
      } else {
        m_u_star = m_u;
      }
    }
    m_rhs.setZero();
    add_explicit_terms<has_convection, true>(m_u_star, m_history, m_weights.force_time(t_n), m_rhs);
    if (m_weights.w_f != 1.0) {
      m_rhs.head(m_nv).noalias() -= (1.0 - m_weights.w_f) * (m_viscous * m_u);
    }
    evaluate_constraints(t_n + dt, m_constraint_values);
    m_rhs.noalias() -= m_lift * m_constraint_values;
    for (std::size_t c = 0; c < m_constraints.size(); ++c) {
      const auto dof = m_constraints[c].dof;
      m_rhs[dof] = m_constraint_diagonal[static_cast<index_type>(c)] * m_constraint_values[static_cast<index_type>(c)];
    }
    return m_rhs;
  }

  /// \brief Adds a lab-frame point force (N/m) at lab point p to the momentum rows of rhs
  /// (transpose of interpolation; rows of constrained dofs are left alone).
  void add_point_force(const Vector2& p, const Vector2& force, Vector& rhs) const {
    const VelocityStencil s = velocity_stencil(p);
    for (int k = 0; k < 9; ++k) {
      if (m_constraint_of[static_cast<std::size_t>(s.dof_x[k])] < 0) rhs[s.dof_x[k]] += s.weight[k] * force.x();
      if (m_constraint_of[static_cast<std::size_t>(s.dof_y[k])] < 0) rhs[s.dof_y[k]] += s.weight[k] * force.y();
    }
  }

  /// \brief x = A^{-1} rhs with the cached factor (x and rhs may be the same vector).
  void solve(const Vector& rhs, Vector& x) {
    require_ready("solve");
    if (x.size() != m_n) x.resize(m_n);
    if (m_par.refinement_steps > 0) {
      m_refine_rhs = rhs;  // rhs may alias x
      back_solve(m_refine_rhs, x);
      for (int k = 0; k < m_par.refinement_steps; ++k) {
        residual_of_exact(m_refine_rhs, x, m_residual);
        back_solve(m_residual, m_correction);
        x += m_correction;
      }
    } else {
      back_solve(rhs, x);
    }
  }

  // ---- the split solve (concepts::split_solve_fluid; SaddleFactor's file comment) --------

  /// \brief Starts x = A^{-1}(rhs + correction) with the forward pass of rhs.
  void solve_forward(const Vector& rhs) {
    require_ready("solve_forward");
    if (!splits()) {  // two whole solves
      if (rhs.size() != m_n) {
        std::ostringstream os;
        os << "fluid.solve_forward rhs size = " << rhs.size() << ": must be " << m_n;
        throw InvalidParameter(os.str());
      }
      m_split_rhs = rhs;
      m_split_have_x0 = false;
      m_split_pending = true;
      return;
    }
    m_factor.solve_forward(rhs);
  }

  /// \brief x[d] = (A^{-1} rhs)[d] for every d in dofs, rhs that of solve_forward (the other
  /// entries of x are left alone): a backward pass over the supernodes those values depend
  /// on only, the set cached for the last dof set.
  void solve_at(std::span<const index_type> dofs, Vector& x) {
    require_ready("solve_at");
    if (!splits()) {
      split_x0();
      if (x.size() != m_n) x.resize(m_n);
      for (const index_type d : dofs) {
        if (d < 0 || d >= m_n) {
          std::ostringstream os;
          os << "fluid.solve_at dof = " << d << ": must be in [0, " << m_n << ")";
          throw InvalidParameter(os.str());
        }
        x[d] = m_split_x0[d];
      }
      return;
    }
    m_factor.solve_at(dofs, x);
  }

  /// \brief x = A^{-1}(rhs + correction), rhs that of solve_forward: the forward pass of the
  /// (sparse) correction, then one full backward pass. Equals solve(rhs) + solve(correction)
  /// to round-off.
  void solve_finish(const Vector& correction, Vector& x) {
    require_ready("solve_finish");
    if (!splits()) {
      split_x0();
      solve(correction, x);
      x += m_split_x0;
      m_split_pending = false;
      return;
    }
    m_factor.solve_finish(correction, x);
  }

  /// \brief column = A^{-1} P e_dof: the response to a unit force on dof (zero if the dof
  /// is constrained). Columns of the symmetric influence matrix.
  void solve_unit(index_type dof, Vector& column) {
    require_ready("solve_unit");
    if (dof < 0 || dof >= m_n) {
      std::ostringstream os;
      os << "fluid.solve_unit dof = " << dof << ": must be in [0, " << m_n << ")";
      throw InvalidParameter(os.str());
    }
    if (column.size() != m_n) column.resize(m_n);
    if (m_constraint_of[static_cast<std::size_t>(dof)] >= 0) {
      column.setZero();
      return;
    }
    m_unit.setZero();
    m_unit[dof] = 1.0;
    solve(m_unit, column);
  }

  /// \brief Accepts x as level n+1; throws SolverFailure (time, step) on non-finite values.
  void complete_step(const Vector& x) {
    require_ready("complete_step");
    const double t_new = m_t_n + m_weights.dt;
    if (x.size() != m_n || !x.allFinite()) {
      throw SolverFailure("TaylorHoodFluid: non-finite velocity or pressure", t_new, m_step + 1,
                          std::numeric_limits<double>::quiet_NaN());
    }
    m_u_prev = m_u;
    m_u = x.head(m_nv);
    m_a = m_a_hat + m_weights.c_a * m_u;
    m_pressure = m_pressure_scale * x.tail(m_np);
    m_have_previous = true;
    ++m_step;
    m_time = t_new;
    if constexpr (has_convection) check_convective_stability();
  }

  /// \brief The explicit convection's two numbers at the current level (U the largest |u - w|
  /// at the velocity nodes, h_min the smallest element side): dt U^2 / (2 nu) and U dt / h_min,
  /// and the largest step that keeps both at most 1, min(2 nu / U^2, h_min / U) (s).
  struct ConvectiveNumbers {
    double diffusive = 0;   ///< dt U^2 / (2 nu)
    double courant = 0;     ///< U dt / h_min
    double speed = 0;       ///< U (m/s)
    double stable_dt = std::numeric_limits<double>::infinity();  ///< s
  };
  [[nodiscard]] ConvectiveNumbers convective_numbers() const {
    ConvectiveNumbers c;
    double u2 = 0;
    for (index_type k = 0; k + 1 < m_nv; k += 2)
      u2 = std::max(u2, (m_u[k] - m_w.x()) * (m_u[k] - m_w.x()) + (m_u[k + 1] - m_w.y()) * (m_u[k + 1] - m_w.y()));
    c.speed = std::sqrt(u2);
    const double nu = m_par.viscosity / m_par.density, dt = m_weights.dt;
    c.diffusive = dt * u2 / (2.0 * nu);
    c.courant = c.speed * dt / m_min_element_size;
    if (c.speed > 0) c.stable_dt = std::min(2.0 * nu / u2, m_min_element_size / c.speed);
    return c;
  }

  /// \brief Convenience for a fluid alone: `steps` steps from the current level, at
  /// t_n = t0 + n dt, the frame velocity held.
  void advance(std::size_t steps) {
    for (std::size_t s = 0; s < steps; ++s) {
      const double t_n = m_t0 + static_cast<double>(m_step) * m_weights.dt;
      begin_step(t_n);
      solve(m_rhs, m_x);
      complete_step(m_x);
    }
  }

  // ---- point queries (lab coordinates) -------------------------------------------

  /// \brief Interpolation row of the velocity at lab point p; throws if p is outside.
  [[nodiscard]] VelocityStencil velocity_stencil(const Vector2& p) const {
    int i = 0, j = 0;
    double s = 0, t = 0;
    locate(p, i, j, s, t);
    VelocityStencil st;
    std::array<double, 3> ns{}, nt{};
    for (int a = 0; a < 3; ++a) {
      ns[static_cast<std::size_t>(a)] = detail::quadratic(a, s);
      nt[static_cast<std::size_t>(a)] = detail::quadratic(a, t);
    }
    for (int b = 0; b < 3; ++b) {
      for (int a = 0; a < 3; ++a) {
        const int k = 3 * b + a;
        const index_type node = velocity_node(2 * i + a, 2 * j + b);
        st.dof_x[static_cast<std::size_t>(k)] = 2 * node;
        st.dof_y[static_cast<std::size_t>(k)] = 2 * node + 1;
        st.weight[static_cast<std::size_t>(k)] = ns[static_cast<std::size_t>(a)] * nt[static_cast<std::size_t>(b)];
      }
    }
    return st;
  }

  /// \brief The spatial derivatives of the weights of velocity_stencil(p), in the same node
  /// order: gradient[k] = (d/dx, d/dy) of weight k at lab point p (1/m); throws if p is outside.
  /// The velocity gradient at p is sum_k u_k gradient[k]^T; a point moved by dX changes its
  /// interpolation row by gradient . dX (within its element).
  [[nodiscard]] std::array<Vector2, 9> velocity_stencil_gradient(const Vector2& p) const {
    int i = 0, j = 0;
    double s = 0, t = 0;
    locate(p, i, j, s, t);
    const double gx = 2.0 / m_grid.width(i), gy = 2.0 / m_grid.height(j);
    std::array<Vector2, 9> g{};
    for (int b = 0; b < 3; ++b)
      for (int a = 0; a < 3; ++a)
        g[static_cast<std::size_t>(3 * b + a)] =
            Vector2(detail::quadratic_derivative(a, s) * detail::quadratic(b, t) * gx,
                    detail::quadratic(a, s) * detail::quadratic_derivative(b, t) * gy);
    return g;
  }

  /// \brief True if lab point p lies in the grid (where the fluid can be queried).
  [[nodiscard]] bool contains(const Vector2& p) const {
    const double xi = p.x() - m_offset.x(), eta = p.y() - m_offset.y();
    return std::isfinite(xi) && std::isfinite(eta) && m_grid.locate_x(xi) >= 0 && m_grid.locate_y(eta) >= 0;
  }

  /// \brief Velocity (lab frame) at lab point p.
  [[nodiscard]] Vector2 interpolate_velocity(const Vector2& p) const {
    const VelocityStencil s = velocity_stencil(p);
    Vector2 u(0.0, 0.0);
    for (std::size_t k = 0; k < 9; ++k) u += s.weight[k] * Vector2(m_u[s.dof_x[k]], m_u[s.dof_y[k]]);
    return u;
  }

  /// \brief Velocity, gradient and pressure at lab point p.
  [[nodiscard]] FlowSample evaluate(const Vector2& p) const {
    int i = 0, j = 0;
    double s = 0, t = 0;
    locate(p, i, j, s, t);
    const double hx = m_grid.width(i), hy = m_grid.height(j);
    FlowSample out;
    for (int b = 0; b < 3; ++b) {
      for (int a = 0; a < 3; ++a) {
        const index_type node = velocity_node(2 * i + a, 2 * j + b);
        const Vector2 u(m_u[2 * node], m_u[2 * node + 1]);
        const double n = detail::quadratic(a, s) * detail::quadratic(b, t);
        const double dx = detail::quadratic_derivative(a, s) * detail::quadratic(b, t) * 2.0 / hx;
        const double dy = detail::quadratic(a, s) * detail::quadratic_derivative(b, t) * 2.0 / hy;
        out.velocity += n * u;
        out.gradient.col(0) += dx * u;
        out.gradient.col(1) += dy * u;
      }
    }
    for (int b = 0; b < 2; ++b)
      for (int a = 0; a < 2; ++a)
        out.pressure += detail::linear(a, s) * detail::linear(b, t) * m_pressure[pressure_node(i + a, j + b)];
    return out;
  }

  // ---- accessors -----------------------------------------------------------------

  [[nodiscard]] index_type num_dofs() const { return m_n; }
  [[nodiscard]] index_type num_velocity_dofs() const { return m_nv; }
  [[nodiscard]] index_type num_pressure_dofs() const { return m_np; }
  /// \brief Velocity dofs (m/s): node k = j (2 nx + 1) + i at dofs 2k, 2k+1.
  [[nodiscard]] const Vector& velocity() const { return m_u; }
  /// \brief du/dt of the velocity dofs at the current level (m/s^2).
  [[nodiscard]] const Vector& velocity_rate() const { return m_a; }
  /// \brief Pressure at the Q1 nodes (Pa), the force level of the last step. When the
  /// velocity is given on the whole boundary the level is fixed by p = 0 at the
  /// bottom-left node.
  [[nodiscard]] const Vector& pressure() const { return m_pressure; }
  [[nodiscard]] double time() const { return m_time; }
  [[nodiscard]] std::size_t step_count() const { return m_step; }
  [[nodiscard]] double dt() const { return m_weights.dt; }
  [[nodiscard]] const time::VelocityFormWeights& weights() const { return m_weights; }
  [[nodiscard]] const RectilinearGrid& grid() const { return m_grid; }
  [[nodiscard]] const TaylorHoodParameters& parameters() const { return m_par; }
  [[nodiscard]] const BoundaryConditions& boundary_conditions() const { return m_bcs; }
  /// \brief The kind of condition `side` imposes.
  [[nodiscard]] BoundaryKind side_kind(Side side) const { return m_bcs.on(side).kind; }
  /// \brief The right-hand-side vector built by begin_step.
  [[nodiscard]] Vector& rhs() { return m_rhs; }
  /// \brief Pressure dof = p / pressure_scale().
  [[nodiscard]] double pressure_scale() const { return m_pressure_scale; }
  /// \brief The factorised step operator A (regularised for the LDL^T solvers).
  [[nodiscard]] const SparseMatrix& step_operator() const { return m_operator; }
  /// \brief True if global dof is Dirichlet-constrained (or the pinned pressure).
  [[nodiscard]] bool is_constrained(index_type dof) const { return m_constraint_of[static_cast<std::size_t>(dof)] >= 0; }
  /// \brief Nonzeros of the factor (L of LDL^T, or L + U of the LU).
  [[nodiscard]] index_type factor_nonzeros() const { return m_factor.statistics().nonzeros; }
  /// \brief Memory of the factor's values and indices (bytes, approximate).
  [[nodiscard]] std::size_t factor_bytes() const { return m_factor.statistics().bytes; }
  /// \brief The factorised step operator (statistics, solve counters).
  [[nodiscard]] const SaddleFactor& factor() const { return m_factor; }
  /// \brief Zeroes the solve counters of the factor (SaddleFactor::counters()).
  void reset_solve_counters() { m_factor.reset_counters(); }
  /// \brief Global index of velocity node (i, j), i in [0, 2 nx], j in [0, 2 ny].
  [[nodiscard]] index_type velocity_node(int i, int j) const { return static_cast<index_type>(j) * m_nvx + i; }
  /// \brief Index (within pressure()) of pressure node (i, j), i in [0, nx], j in [0, ny].
  [[nodiscard]] index_type pressure_node(int i, int j) const { return static_cast<index_type>(j) * m_npx + i; }
  /// \brief Lab-frame position of velocity node (i, j).
  [[nodiscard]] Vector2 node_position(int i, int j) const {
    return Vector2(m_grid.node_x(i), m_grid.node_y(j)) + m_offset;
  }
  [[nodiscard]] int velocity_nodes_x() const { return m_nvx; }
  [[nodiscard]] int velocity_nodes_y() const { return m_nvy; }

  /// \brief ||b - K x|| / ||b|| for the exact (unregularised) step operator K.
  [[nodiscard]] double relative_residual(const Vector& b, const Vector& x) const {
    Vector r(m_n);
    residual_of_exact(b, x, r);
    return r.norm() / std::max(b.norm(), std::numeric_limits<double>::min());
  }

 private:
  // fluid::solve_steady assembles the full nonlinear system from the element triplets, the
  // explicit terms, the convection Jacobian and the constraints, and sets the steady level.
  friend struct detail::SteadyAccess;

  void check_convective_stability() const {
    const double limit = m_par.convective_limit;
    if (!(limit > 0)) return;
    const ConvectiveNumbers c = convective_numbers();
    if (c.diffusive <= limit && c.courant <= limit) return;
    std::ostringstream os;
    os.precision(4);
    os << "TaylorHoodFluid: explicit convection unstable: dt U^2 / (2 nu) = " << c.diffusive
       << ", Courant number U dt / h_min = " << c.courant << " (U = " << c.speed << " m/s, h_min = " << m_min_element_size
       << " m, limit " << limit << "); the largest stable dt is about " << c.stable_dt * limit << " s (dt = "
       << m_weights.dt << " s)";
    throw SolverFailure(os.str(), m_time, m_step, std::max(c.diffusive, c.courant));
  }

  struct Constraint {
    index_type dof;
    int component;                         // 0: x, 1: y, -1: pinned pressure
    int side;                              // Side of the velocity function; -1: symmetry (u_n = w_n)
                                           // or pressure pin. An index, not a pointer into m_bcs,
                                           // so a moved or copied fluid stays valid.
    double xi, eta;                        // frame coordinates of the node
  };

  void require_ready(const char* what) const {
    if (!m_ready)
      throw InvalidParameter(std::string("TaylorHoodFluid::") + what + ": setup(integrator, dt) has not been called");
  }

  void number_constraints() {
    m_constraint_of.assign(static_cast<std::size_t>(m_n), -1);
    std::vector<std::pair<int, int>> owner(static_cast<std::size_t>(m_nv), {-1, 0});
    // 0 = free, 1 = velocity function, 2 = symmetry (value w_n)
    auto apply = [&](Side side) {
      const BoundaryCondition& bc = m_bcs.on(side);
      const bool vertical = (side == Side::left || side == Side::right);
      const int line = side == Side::left ? 0 : side == Side::right ? m_nvx - 1 : side == Side::bottom ? 0 : m_nvy - 1;
      const int count = vertical ? m_nvy : m_nvx;
      for (int k = 0; k < count; ++k) {
        const index_type node = vertical ? velocity_node(line, k) : velocity_node(k, line);
        if (bc.kind == BoundaryCondition::Kind::velocity) {
          for (int c = 0; c < 2; ++c) owner[static_cast<std::size_t>(2 * node + c)] = {static_cast<int>(side), 1};
        } else if (bc.kind == BoundaryCondition::Kind::symmetry) {
          const int c = vertical ? 0 : 1;
          owner[static_cast<std::size_t>(2 * node + c)] = {-1, 2};
        }
      }
    };
    for (Side s : {Side::bottom, Side::top, Side::left, Side::right}) apply(s);
    m_constraints.clear();
    for (int j = 0; j < m_nvy; ++j)
      for (int i = 0; i < m_nvx; ++i)
        for (int c = 0; c < 2; ++c) {
          const index_type dof = 2 * velocity_node(i, j) + c;
          const auto& o = owner[static_cast<std::size_t>(dof)];
          if (o.second == 0) continue;
          m_constraint_of[static_cast<std::size_t>(dof)] = static_cast<int>(m_constraints.size());
          m_constraints.push_back({dof, c, o.second == 1 ? o.first : -1, m_grid.node_x(i), m_grid.node_y(j)});
        }
    if (m_bcs.pressure_level_free()) {
      const index_type dof = m_nv + pressure_node(0, 0);
      m_constraint_of[static_cast<std::size_t>(dof)] = static_cast<int>(m_constraints.size());
      m_constraints.push_back({dof, -1, -1, 0.0, 0.0});
    }
  }

  // Dirichlet values at time t, grid at the current offset.
  void evaluate_constraints(double t, Vector& values) const {
    for (std::size_t c = 0; c < m_constraints.size(); ++c) {
      const Constraint& k = m_constraints[c];
      double v = 0.0;
      if (k.component >= 0) {
        if (k.side >= 0) {
          const VelocityFunction& f = m_bcs.on(static_cast<Side>(k.side)).velocity_function;
          v = f(k.xi + m_offset.x(), k.eta + m_offset.y(), t, m_w)[k.component];
        } else {
          v = m_w[k.component];
        }
      }
      values[static_cast<index_type>(c)] = v;
    }
  }

  // Element matrices mass_coef * M + visc_coef * K and the divergence blocks, unscaled,
  // as triplets over all dofs. Records max velocity diagonal and max |divergence| entry.
  void element_triplets(double mass_coef, double visc_coef, std::vector<Triplet>& out, double& max_diag,
                        double& max_div) const {
    const double rho = m_par.density, mu = m_par.viscosity;
    std::array<index_type, 18> vd{};
    std::array<index_type, 4> pd{};
    Eigen::Matrix<double, 18, 18> ae;
    Eigen::Matrix<double, 4, 18> be;
    for (int ej = 0; ej < m_ney; ++ej)
      for (int ei = 0; ei < m_nex; ++ei) {
        element_dofs(ei, ej, vd, pd);
        detail::element_matrices(m_tables, m_grid.width(ei), m_grid.height(ej), rho, mu, mass_coef, visc_coef, ae, be);
        for (int r = 0; r < 18; ++r) {
          max_diag = std::max(max_diag, ae(r, r));
          for (int c = 0; c < 18; ++c) out.emplace_back(static_cast<int>(vd[r]), static_cast<int>(vd[c]), ae(r, c));
        }
        for (int m = 0; m < 4; ++m)
          for (int c = 0; c < 18; ++c) {
            max_div = std::max(max_div, std::abs(be(m, c)));
            out.emplace_back(static_cast<int>(pd[m]), static_cast<int>(vd[c]), be(m, c));
            out.emplace_back(static_cast<int>(vd[c]), static_cast<int>(pd[m]), be(m, c));
          }
      }
  }

  void element_dofs(int ei, int ej, std::array<index_type, 18>& vd, std::array<index_type, 4>& pd) const {
    for (int b = 0; b < 3; ++b)
      for (int a = 0; a < 3; ++a) {
        const index_type node = velocity_node(2 * ei + a, 2 * ej + b);
        const auto k = static_cast<std::size_t>(3 * b + a);
        vd[2 * k] = 2 * node;
        vd[2 * k + 1] = 2 * node + 1;
      }
    for (int b = 0; b < 2; ++b)
      for (int a = 0; a < 2; ++a) pd[static_cast<std::size_t>(2 * b + a)] = m_nv + pressure_node(ei + a, ej + b);
  }

  // The constant step operator: symmetric elimination of the constraints, pressure
  // scaled by s = max A_ii / max |D_ij|, -eps on the free pressure diagonal.
  void assemble_step_operator() {
    std::vector<Triplet> trip;
    trip.reserve(static_cast<std::size_t>(m_nex) * static_cast<std::size_t>(m_ney) * 468);
    double max_diag = 0, max_div = 0;
    element_triplets(m_weights.mass_factor(), m_weights.damping_factor(), trip, max_diag, max_div);
    m_pressure_scale = m_par.scale_pressure ? max_diag / max_div : 1.0;
    m_max_diagonal = max_diag;
    m_eps = m_par.regularisation * max_diag;
    const auto nc = static_cast<index_type>(m_constraints.size());
    m_constraint_diagonal.setZero(nc);
    std::vector<Triplet> op, lift;
    op.reserve(trip.size());
    for (const auto& t : trip) {
      double v = t.value();
      if (t.row() >= m_nv || t.col() >= m_nv) v *= m_pressure_scale;
      const int ci = m_constraint_of[static_cast<std::size_t>(t.row())];
      const int cj = m_constraint_of[static_cast<std::size_t>(t.col())];
      if (ci < 0 && cj < 0) {
        op.emplace_back(t.row(), t.col(), v);
      } else if (ci < 0) {
        lift.emplace_back(t.row(), cj, v);
      } else if (t.row() == t.col()) {
        m_constraint_diagonal[ci] += v;
      }
    }
    for (index_type c = 0; c < nc; ++c) {
      if (m_constraints[static_cast<std::size_t>(c)].component < 0) m_constraint_diagonal[c] = max_diag;
      const auto dof = static_cast<int>(m_constraints[static_cast<std::size_t>(c)].dof);
      op.emplace_back(dof, dof, m_constraint_diagonal[c]);
    }
    if (m_par.solver != FluidLinearSolver::sparse_lu || m_par.regularisation > 0) {
      for (index_type p = m_nv; p < m_n; ++p)
        if (m_constraint_of[static_cast<std::size_t>(p)] < 0) op.emplace_back(static_cast<int>(p), static_cast<int>(p), -m_eps);
    }
    m_operator.resize(m_n, m_n);
    m_operator.setFromTriplets(op.begin(), op.end());
    m_operator.makeCompressed();
    m_lift.resize(m_n, nc);
    m_lift.setFromTriplets(lift.begin(), lift.end());
    m_lift.makeCompressed();
    if (m_weights.w_f != 1.0) {
      // unconstrained viscous matrix for the (1 - w_f) K u_n history term
      std::vector<Triplet> kt;
      kt.reserve(static_cast<std::size_t>(m_nex) * static_cast<std::size_t>(m_ney) * 324);
      double d0 = 0, d1 = 0;
      std::vector<Triplet> all;
      all.reserve(trip.size());
      element_triplets(0.0, 1.0, all, d0, d1);
      for (const auto& t : all)
        if (t.row() < m_nv && t.col() < m_nv) kt.push_back(t);
      m_viscous.resize(m_nv, m_nv);
      m_viscous.setFromTriplets(kt.begin(), kt.end());
      m_viscous.makeCompressed();
    }
  }

  void factorise() {
    SaddleFactorOptions o;
    o.solver = m_par.solver;
    o.defer_pressure_pivots = m_par.defer_pressure_pivots;
    o.supernodal_solve = m_par.supernodal_solve;
    o.elements_x = m_nex;
    o.elements_y = m_ney;
    if (!m_factor.factorise(m_operator, m_nv, o))
      throw SolverFailure("TaylorHoodFluid: factorisation of the step operator failed", m_time, m_step, 0.0);
  }

  void back_solve(const Vector& rhs, Vector& x) { m_factor.solve(rhs, x); }

  [[nodiscard]] bool splits() const { return m_par.split_solve && m_par.refinement_steps == 0; }

  void split_x0() {
    if (!m_split_pending)
      throw InvalidParameter("fluid.solve_at / solve_finish: no split solve pending (call solve_forward first)");
    if (m_split_have_x0) return;
    solve(m_split_rhs, m_split_x0);
    m_split_have_x0 = true;
  }

  // r = b - K x with K the unregularised operator (A + eps on the free pressure diagonal).
  void residual_of_exact(const Vector& b, const Vector& x, Vector& r) const {
    r.noalias() = b - m_operator * x;
    if (m_par.solver != FluidLinearSolver::sparse_lu || m_par.regularisation > 0) {
      for (index_type p = m_nv; p < m_n; ++p)
        if (m_constraint_of[static_cast<std::size_t>(p)] < 0) r[p] -= m_eps * x[p];
    }
  }

  // Adds, into the velocity rows of out, the explicit terms of the balance, element by element
  // (detail::add_explicit_element_terms), f evaluated at the lab-frame Gauss points.
  template <bool Convection, bool History>
  void add_explicit_terms(const Vector& u_star, const Vector& history, double t, Vector& out) const {
    const double rho = m_par.density;
    const bool force = static_cast<bool>(m_body_force);
    for (int ej = 0; ej < m_ney; ++ej) {
      const double hy = m_grid.height(ej);
      for (int ei = 0; ei < m_nex; ++ei) {
        const double hx = m_grid.width(ei);
        const index_type base = velocity_node(2 * ei, 2 * ej);
        auto body_force = [&](int q, int r) {
          const double xq = m_grid.x_lines()[static_cast<std::size_t>(ei)] + 0.5 * (m_tables.s1[q] + 1.0) * hx + m_offset.x();
          const double yq = m_grid.y_lines()[static_cast<std::size_t>(ej)] + 0.5 * (m_tables.s1[r] + 1.0) * hy + m_offset.y();
          return m_body_force(xq, yq, t);
        };
        detail::add_explicit_element_terms<Convection, History>(m_tables, hx, hy, rho, m_w, base, m_nvx, u_star, history,
                                                                force, body_force, out);
      }
    }
  }

  // Jacobian of N(u) = rho (u - w) . grad u at u:  rho phi_i [phi_j du_c/dx_d + delta_cd (u - w) . grad phi_j].
  void convection_jacobian_triplets(const Vector& u, std::vector<Triplet>& out) const {
    const double rho = m_par.density;
    std::array<index_type, 18> vd{};
    std::array<index_type, 4> pd{};
    Eigen::Matrix<double, 18, 18> je;
    for (int ej = 0; ej < m_ney; ++ej)
      for (int ei = 0; ei < m_nex; ++ei) {
        element_dofs(ei, ej, vd, pd);
        detail::convection_jacobian_element(m_tables, m_grid.width(ei), m_grid.height(ej), rho, m_w, u, vd, je);
        for (int r = 0; r < 18; ++r)
          for (int c = 0; c < 18; ++c) out.emplace_back(static_cast<int>(vd[static_cast<std::size_t>(r)]), static_cast<int>(vd[static_cast<std::size_t>(c)]), je(r, c));
      }
  }

  void locate(const Vector2& p, int& i, int& j, double& s, double& t) const {
    const double xi = p.x() - m_offset.x(), eta = p.y() - m_offset.y();
    i = m_grid.locate_x(xi);
    j = m_grid.locate_y(eta);
    if (i < 0 || j < 0 || !std::isfinite(xi) || !std::isfinite(eta)) {
      std::ostringstream os;
      os.precision(9);
      os << "fluid point (" << p.x() << ", " << p.y() << ") m: must lie inside the grid [" << m_grid.x_min() + m_offset.x()
         << ", " << m_grid.x_max() + m_offset.x() << "] x [" << m_grid.y_min() + m_offset.y() << ", "
         << m_grid.y_max() + m_offset.y() << "] m (lab frame)";
      throw OutsideDomain(os.str());
    }
    s = 2.0 * (xi - m_grid.x_lines()[static_cast<std::size_t>(i)]) / m_grid.width(i) - 1.0;
    t = 2.0 * (eta - m_grid.y_lines()[static_cast<std::size_t>(j)]) / m_grid.height(j) - 1.0;
  }

  RectilinearGrid m_grid;
  BoundaryConditions m_bcs;
  TaylorHoodParameters m_par;
  detail::Q2Q1Tables m_tables{};
  int m_nex = 0, m_ney = 0, m_nvx = 0, m_nvy = 0, m_npx = 0;
  index_type m_nv = 0, m_np = 0, m_n = 0;

  std::vector<int> m_constraint_of;  // per dof: index into m_constraints, or -1
  std::vector<Constraint> m_constraints;
  Vector m_constraint_diagonal;
  Vector m_constraint_values;

  time::VelocityFormWeights m_weights{};
  std::function<void(const time::VelocityFormWeights&, const Vector&, const Vector&, Vector&)> m_predict;
  bool m_ready = false;
  SparseMatrix m_operator;
  SparseMatrix m_lift;
  SparseMatrix m_viscous;
  double m_min_element_size = 0.0;  // smallest element side (m), for the convective guard
  double m_pressure_scale = 1.0;
  double m_max_diagonal = 1.0;
  double m_eps = 0.0;
  SetupTimings m_timings{};
  // A value: a copied fluid solves at once, like the original (see SaddleFactor).
  SaddleFactor m_factor;

  BodyForceFunction m_body_force{};
  Vector2 m_w = Vector2::Zero();
  Vector2 m_offset = Vector2::Zero();

  Vector m_u, m_a, m_u_prev, m_a_hat, m_history, m_u_star, m_pressure;
  Vector m_rhs, m_x, m_unit, m_refine_rhs, m_residual, m_correction;
  Vector m_split_rhs, m_split_x0;  // the split solve as two whole solves (split_solve off, refinement)
  bool m_split_have_x0 = false, m_split_pending = false;
  bool m_have_previous = false;
  double m_t0 = 0.0, m_time = 0.0, m_t_n = 0.0;
  std::size_t m_step = 0;
};

/// \brief The paper's fluid: Taylor–Hood Navier–Stokes with explicit convection.
using TaylorHoodFluid = BasicTaylorHoodFluid<ConvectionMode::navier_stokes>;
/// \brief The same element with convection switched off at compile time (Stokes).
using StokesFluid = BasicTaylorHoodFluid<ConvectionMode::stokes>;

}  // namespace ephyra::fluid
