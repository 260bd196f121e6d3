// fluid::solve_steady: the steady flow of a Taylor–Hood fluid (fluid/taylor_hood.hpp) in its
// grid frame, by Newton's method on the full nonlinear system. For steady problems (the
// verification flows of the tests), not the time loop.
#pragma once

#include <Eigen/SparseLU>
#include <algorithm>
#include <cstddef>
#include <vector>

#include "ephyra/errors.hpp"
#include "ephyra/fluid/taylor_hood.hpp"
#include "ephyra/types.hpp"

namespace ephyra::fluid {

/// \brief Options of the steady (Newton) solver.
struct SteadySolveOptions {
  double tolerance = 1e-10;  ///< on max|delta u| / max(1, max|u|)
  int max_iterations = 30;
  void validate() const {
    require_positive("steady.tolerance", tolerance);
    require_at_least("steady.max_iterations", max_iterations, 1);
  }
};

namespace detail {

// The pieces of BasicTaylorHoodFluid the steady Newton needs beyond its public interface (the
// class befriends this struct, and nothing else uses it).
struct SteadyAccess {
  template <class F>
  static void element_triplets(const F& f, std::vector<Triplet>& out, double& max_diag, double& max_div) {
    f.element_triplets(0.0, 1.0, out, max_diag, max_div);
  }
  // F - N(u) into the velocity rows of out, at time t.
  template <class F>
  static void explicit_terms(const F& f, const Vector& u, const Vector& none, double t, Vector& out) {
    f.template add_explicit_terms<F::has_convection, false>(u, none, t, out);
  }
  template <class F>
  static void convection_jacobian(const F& f, const Vector& u, std::vector<Triplet>& out) {
    f.convection_jacobian_triplets(u, out);
  }
  template <class F>
  static const auto& constraints(const F& f) {
    return f.m_constraints;
  }
  template <class F>
  static void constraint_values(const F& f, double t, Vector& values) {
    f.evaluate_constraints(t, values);
  }
  // The converged iterate x (pressure dofs p / s) becomes the current, steady level.
  template <class F>
  static void set_steady_level(F& f, const Vector& x, double s) {
    f.m_u = x.head(f.m_nv);
    f.m_u_prev = f.m_u;
    f.m_a.setZero();
    f.m_pressure = s * x.tail(f.m_np);
  }
};

// The full nonlinear steady system of a fluid, R(x) = K x + N(u) - F with the Dirichlet rows
// replaced by x_c = g_c (held in the iterate, their residual zero), and its Newton matrix: what
// solve_steady iterates on, and the fluid block of the coupled steady solve
// (coupling/steady.hpp). x = [velocity dofs; pressure dofs p / s], s = pressure_scale().
template <class F>
class SteadyFluidSystem {
 public:
  explicit SteadyFluidSystem(const F& fluid) : m_fluid(&fluid) {
    const index_type nv = fluid.num_velocity_dofs(), n = fluid.num_dofs();
    m_nv = nv;
    const int nex = fluid.grid().elements_x(), ney = fluid.grid().elements_y();
    m_base.reserve(static_cast<std::size_t>(nex) * ney * 468);
    double max_diag = 0;
    double max_div = 0;
    SteadyAccess::element_triplets(fluid, m_base, max_diag, max_div);
    m_scale = max_diag / max_div;
    for (auto& t : m_base) {
      if (t.row() >= nv || t.col() >= nv) t = Triplet(t.row(), t.col(), m_scale * t.value());
    }
    m_k.resize(n, n);
    m_k.setFromTriplets(m_base.begin(), m_base.end());
    m_force.setZero(n);
    m_none.setZero(nv);
  }

  [[nodiscard]] index_type size() const { return m_fluid->num_dofs(); }
  /// The pressure scale s of the unknowns (x holds p / s).
  [[nodiscard]] double pressure_scale() const { return m_scale; }

  /// The fluid's current level as an iterate, with the Dirichlet values at fluid.time().
  [[nodiscard]] Vector initial_iterate() const {
    const F& f = *m_fluid;
    const index_type nv = f.num_velocity_dofs(), np = f.num_pressure_dofs();
    Vector x = Vector::Zero(f.num_dofs());
    x.head(nv) = f.velocity();
    x.tail(np) = f.pressure() / m_scale;
    const auto& constraints = SteadyAccess::constraints(f);
    Vector values(static_cast<index_type>(constraints.size()));
    SteadyAccess::constraint_values(f, f.time(), values);
    for (std::size_t c = 0; c < constraints.size(); ++c) x[constraints[c].dof] = values[static_cast<index_type>(c)];
    return x;
  }

  /// R = K x + N(u) - F into `residual`, zero in the constrained rows.
  void residual(const Vector& x, Vector& residual) {
    // the explicit terms add -N + F into `force`
    m_force.setZero();
    const Vector u = x.head(m_nv);
    SteadyAccess::explicit_terms(*m_fluid, u, m_none, m_fluid->time(), m_force);
    residual.noalias() = m_k * x;
    residual -= m_force;
    for (const auto& c : SteadyAccess::constraints(*m_fluid)) residual[c.dof] = 0.0;
  }
  /// F - N(u) of the last residual() (velocity rows; zero elsewhere).
  [[nodiscard]] const Vector& last_force() const { return m_force; }
  /// K (pressure rows and columns scaled by s), constrained rows included.
  [[nodiscard]] const SparseMatrix& linear_operator() const { return m_k; }

  /// dR/dx at x as triplets appended to `out`: K + dN/du among the free dofs, 1 on the
  /// diagonal of each constrained one.
  void jacobian(const Vector& x, std::vector<Triplet>& out) {
    m_trip = m_base;
    if constexpr (F::has_convection) {
      const Vector u = x.head(m_nv);
      SteadyAccess::convection_jacobian(*m_fluid, u, m_trip);
    }
    out.reserve(out.size() + m_trip.size());
    for (const auto& t : m_trip) {
      if (!m_fluid->is_constrained(t.row()) && !m_fluid->is_constrained(t.col())) out.push_back(t);
    }
    for (const auto& c : SteadyAccess::constraints(*m_fluid)) out.emplace_back(static_cast<int>(c.dof), static_cast<int>(c.dof), 1.0);
  }

 private:
  const F* m_fluid;
  index_type m_nv = 0;
  double m_scale = 1.0;
  std::vector<Triplet> m_base, m_trip;
  SparseMatrix m_k;
  Vector m_force, m_none;
};

}  // namespace detail

/// \brief Steady flow in the grid frame (frame velocity w held, boundary data and body force at
/// fluid.time()) by Newton's method on the full nonlinear system, from the current level as the
/// first iterate; the system is reassembled and LU-factorised per iteration. On convergence the
/// steady field becomes the current level (du/dt = 0). Returns the iterations used; throws
/// SolverFailure if Newton does not converge in options.max_iterations.
template <ConvectionMode Mode>
int solve_steady(BasicTaylorHoodFluid<Mode>& fluid, const SteadySolveOptions& opt = {}) {
  opt.validate();
  const index_type nv = fluid.num_velocity_dofs(), n = fluid.num_dofs();
  detail::SteadyFluidSystem<BasicTaylorHoodFluid<Mode>> system(fluid);
  Vector x = system.initial_iterate();
  Vector residual(n);
  Eigen::SparseLU<SparseMatrix> lu;
  std::vector<Triplet> filtered;
  for (int it = 1; it <= opt.max_iterations; ++it) {
    system.residual(x, residual);
    filtered.clear();
    system.jacobian(x, filtered);
    SparseMatrix jac(n, n);
    jac.setFromTriplets(filtered.begin(), filtered.end());
    if (it == 1) lu.analyzePattern(jac);  // the pattern is the same every iteration
    lu.factorize(jac);
    if (lu.info() != Eigen::Success)
      throw SolverFailure("fluid::solve_steady: LU failed", fluid.time(), static_cast<std::size_t>(it), residual.norm());
    const Vector delta = lu.solve(-residual);
    x += delta;
    const double change = delta.head(nv).lpNorm<Eigen::Infinity>();
    const double scale = std::max(1.0, x.head(nv).lpNorm<Eigen::Infinity>());
    if (!x.allFinite())
      throw SolverFailure("fluid::solve_steady: non-finite iterate", fluid.time(), static_cast<std::size_t>(it), change);
    if (change <= opt.tolerance * scale) {
      detail::SteadyAccess::set_steady_level(fluid, x, system.pressure_scale());
      return it;
    }
  }
  throw SolverFailure("fluid::solve_steady: Newton did not converge", fluid.time(),
                      static_cast<std::size_t>(opt.max_iterations), residual.norm());
}

}  // namespace ephyra::fluid
