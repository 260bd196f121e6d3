// Fictitious-domain coupling of an immersed point set to a fluid with a constant factorised
// step operator (Pramanik et al. 2023, Sec. II D): u(X_i) = V_i by Lagrange multipliers, or
// by a stiff penalty lambda = kappa (V - u(X)), with the fluid eliminated by a Schur complement.
//
// ---------------------------------------------------------------------------------------
// The discrete problem of one step (P: interpolation at the points, 2 rows per point, the
// velocity_stencil weights; lambda: force per unit depth ON the fluid, N/m, at the
// integrator's force level like every other force):
//     fluid       A x = b + P^T lambda                (A constant, factorised once)
//     constraint  P x = V  (-lambda / kappa for the penalty)
//     beam        r_b(v) + G^T lambda = 0             (velocity-form residual)
// with V = G v for solved points (G: rows of node translations, interpolated between two
// nodes) and V(t_{n+1}) for prescribed ones. With x0 = A^{-1} b (one back-solve) and the
// influence matrix S = P A^{-1} P^T the fluid drops out: P x = P x0 + S lambda, and Newton
// on (v, lambda) solves
//     [ J_b   G^T      ] [dv     ]     [ r_b + G^T lambda                   ]
//     [ G   -(S + c I) ] [dlambda] = - [ G v - P x0 - (S + c I) lambda      ],
// c = 0 (multipliers) or 1/kappa (penalty), by the Schur complement on lambda:
//     (G J_b^{-1} G^T + S + c I) dlambda = r_c - G J_b^{-1} r_1,  dv = -J_b^{-1}(r_1 + G^T dlambda),
// 2 n_solved banded beam back-solves and one small dense LDL^T per iteration. Then
// x = A^{-1}(b + P^T lambda) (second back-solve). A step costs two fluid back-solves plus
// one per newly touched fluid dof (InfluenceCache), never a refactorisation. The Newton reads
// x0 only at the stencils' dofs (P x0), so a concepts::split_solve_fluid splits the two
// back-solves into one: the forward pass of b before the iteration, x0 at the stencils' dofs
// from a backward pass over what they depend on, and after it the forward pass of the
// point forces and one backward pass for the whole x.
//
// The Jacobian omits dP/dX (the motion of the points through the fluid field during the
// iteration): that term is c_d grad u(X) G, c_d = beta dt / gamma, i.e. the velocity change
// across the distance a point moves in one step. It is small against the identity in G
// whenever dt |grad u| << 1 (a CFL-like number), so the iteration converges linearly with
// a factor of about c_d |grad u| instead of quadratically (the rate measured on the
// lappet: examples/bench_coupling/README.md). P and S are re-evaluated at every
// iterate's positions, so the converged step solves the exact discrete problem at the
// end-of-step positions; only the rate of getting there is affected. Exact dP/dX would need
// the stencil's spatial derivative, which the fluid slot does not expose.
//
// Multiplier-point rule: about TWO points per fluid element width, never more than the local
// velocity nodes of the stencils can honour (more make S singular: the multiplier coupling then
// throws SolverFailure, the penalty still solves). The measurements behind the rule are on the
// results page examples/bench_coupling/README.md. For a beam finer than that, collocate every
// k-th node (ImmersedPointSet::add_beam_nodes(first, last, k)) or place points between nodes
// with add_beam_point (velocity interpolated linearly between two nodes).
// ---------------------------------------------------------------------------------------
#pragma once

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "ephyra/concepts/coupler.hpp"
#include "ephyra/concepts/fluid.hpp"
#include "ephyra/concepts/integrator.hpp"
#include "ephyra/base/immersed_points.hpp"
#include "ephyra/coupling/influence_cache.hpp"
#include "ephyra/errors.hpp"
#include "ephyra/io/checkpoint.hpp"
#include "ephyra/base/velocity_form.hpp"
#include "ephyra/types.hpp"

namespace ephyra::coupling {

/// \brief Options of the coupled Newton iteration.
struct CouplingOptions {
  /// Converged when the beam residual is <= tolerance x its force scale and the constraint
  /// residual <= tolerance x the velocity scale (largest |V|, |P x0|, |G v|).
  double tolerance = 1e-10;
  int max_iterations = 30;
  /// Also accepted: a residual below this that no longer halves per iteration (the round-off
  /// floor of the beam residual, about EA x 1e-16 against a tiny load, e.g. a ramp's start).
  double stagnation_tolerance = 1e-7;
  /// Influence columns to reserve at the first step (0: grow on demand).
  std::size_t reserve_columns = 0;
  /// At most this many influence columns are kept (0: no limit): past it, a step first drops
  /// all but the three quarters most recently used (InfluenceCache::evict_oldest), so points
  /// that travel through a grid at rest hold a bounded cache. 6000 columns hold 144 MB.
  std::size_t max_cached_columns = 6000;

  void validate() const {
    require_in_open_closed("coupling.tolerance", tolerance, 0.0, 1e-2);
    require_at_least("coupling.max_iterations", max_iterations, 1);
    require_in_range("coupling.stagnation_tolerance", stagnation_tolerance, tolerance, 1e-2);
  }
};

/// \brief What one coupled step did.
struct CouplingDiagnostics {
  double time = 0;              ///< t_{n+1} (s)
  std::size_t step = 0;         ///< coupled steps taken, this one included
  int iterations = 0;           ///< Newton iterations (Schur solves)
  double residual = 0;          ///< final relative Newton residual (max of beam and constraint parts)
  double constraint_residual = 0;           ///< max |u(X_i) - V_i| after the final fluid solve (m/s)
  double relative_constraint_residual = 0;  ///< the same over the velocity scale
  double velocity_scale = 0;    ///< max(|V|, |P x0|) of the step (m/s)
  std::size_t cached_columns = 0;  ///< influence columns held
  std::size_t new_columns = 0;     ///< columns computed during this step
  std::size_t cache_bytes = 0;     ///< memory of the influence cache
  /// Fluid solves of this step: 2 + new_columns (with a concepts::split_solve_fluid the two
  /// are the halves of one split solve: one whole back-solve and a partial one).
  int fluid_solves = 0;
  int beam_solves = 0;             ///< banded beam back-solves of this step
  int backtracks = 0;              ///< Newton corrections halved because they carried a point out of the fluid
  std::size_t evicted_columns = 0; ///< influence columns dropped at the start of this step (max_cached_columns)
  /// Relative Newton residual after 0, 1, ... iterations (the first 32 entries are kept).
  std::array<double, 32> residual_history{};
};

namespace detail {

/// Stand-in for "no beam" in the shared step implementation.
struct NoStructure {};

/// The elimination shared by LagrangeMultiplierCoupling (compliance 0) and PenaltyCoupling
/// (compliance 1/kappa). Holds the influence cache and the per-step workspace.
class SchurPointCoupling {
 public:
  using scalar_type = double;
  using options_type = CouplingOptions;
  using diagnostics_type = CouplingDiagnostics;
  using points_type = ImmersedPointSet;

  /// \brief Coupled step of a fluid with prescribed points only (t_n -> t_n + dt).
  template <concepts::stencil_fluid Fluid>
  const CouplingDiagnostics& step(Fluid& fluid, const ImmersedPointSet& points, double t_n, double dt) {
    if (points.has_solved_points())
      throw InvalidParameter("coupling.step: the point set has solved (beam) points; pass the beam and integrator");
    NoStructure none;
    const time::VelocityFormWeights w{};
    return step_impl<false>(fluid, none, w, points, t_n, dt);
  }

  /// \brief Coupled step of fluid + beam (+ prescribed points) by Newton on (v, lambda).
  template <concepts::stencil_fluid Fluid, class Structure, concepts::integrator_model Integrator>
    requires concepts::coupled_structure<Structure, Integrator>
  const CouplingDiagnostics& step(Fluid& fluid, Structure& beam, const Integrator& integrator,
                                  const ImmersedPointSet& points, double t_n, double dt) {
    if (points.max_beam_node() >= static_cast<Eigen::Index>(beam.node_count())) {
      std::ostringstream os;
      os << "coupling.points: beam node " << points.max_beam_node() << " referenced: must be < " << beam.node_count();
      throw InvalidParameter(os.str());
    }
    const time::VelocityFormWeights w = integrator.weights(dt);
    beam.begin_step(integrator, w, t_n);
    return step_impl<true>(fluid, beam, w, points, t_n, dt);
  }

  /// \brief Multipliers of the last step: force per unit depth ON the fluid (N/m) at
  /// point i in entries 2i, 2i+1 (the fluid's force on the body is minus this).
  [[nodiscard]] const Vector& multipliers() const { return m_lambda; }
  /// \brief Sum of the multipliers of a group: total force on the fluid (N/m).
  [[nodiscard]] Vector2 force_on_fluid(const ImmersedPointSet& points, std::size_t group) const {
    return group_force(points, m_lambda, group);
  }
  /// \brief Hydrodynamic force on a group (N/m): minus force_on_fluid.
  [[nodiscard]] Vector2 force_on_body(const ImmersedPointSet& points, std::size_t group) const {
    return -force_on_fluid(points, group);
  }
  /// \brief Positions of the points at the end of the last step (2 per point).
  [[nodiscard]] const Vector& point_positions() const { return m_position; }
  /// \brief The influence matrix S = P A^{-1} P^T of the last iterate (2 rows per point).
  [[nodiscard]] const Matrix& influence_matrix() const { return m_s; }
  [[nodiscard]] const CouplingDiagnostics& diagnostics() const { return m_diag; }
  [[nodiscard]] std::size_t cached_columns() const { return m_cache.columns(); }
  [[nodiscard]] const InfluenceCache& influence_cache() const { return m_cache; }
  /// \brief Reserves storage for this many influence columns (see InfluenceCache).
  void reserve_influence(std::size_t columns) {
    m_reserve = columns;
    if (m_cache.ready()) m_cache.reserve(columns);
  }
  /// \brief Forgets the cached columns (needed after the fluid is set up again).
  void reset_influence() {
    m_cache = InfluenceCache{};
    m_w_valid = false;
  }
  [[nodiscard]] const CouplingOptions& options() const { return m_options; }

  /// \brief Writes what the next step depends on: the step count, the multipliers (the
  /// Newton's first guess) and the influence cache (InfluenceCache::write_state: solving it
  /// again would change the last bits).
  void write_state(io::StateWriter& w) const {
    w.write("coupling.steps", static_cast<std::uint64_t>(m_step));
    w.write("coupling.multipliers", m_lambda);
    m_cache.write_state(w);
  }
  /// \brief Restores what write_state wrote; the multipliers are taken as the next step's first
  /// guess when the next step has as many points (else it starts from zero, as a new coupler).
  void read_state(io::StateReader& r) {
    m_step = static_cast<std::size_t>(r.read_count("coupling.steps"));
    m_lambda = r.read_vector("coupling.multipliers");
    m_lambda_restored = true;
    m_cache.read_state(r);
    if (m_reserve > 0 && m_cache.ready()) m_cache.reserve(m_reserve);
    m_w_valid = false;  // W is gathered again from the restored cache: the same values
  }

  /// \brief 0 for multipliers, 1/kappa for the penalty (1/(Pa s)).
  [[nodiscard]] double compliance() const { return m_compliance; }

 protected:
  SchurPointCoupling(const CouplingOptions& options, double compliance) : m_options(options), m_compliance(compliance) {
    options.validate();
    m_reserve = options.reserve_columns;
  }

 private:
  // ---- the step: open (first back-solve), Newton on (v, lambda), finish (second back-solve) ----

  template <bool HasBeam, class Fluid, class Structure>
  const CouplingDiagnostics& step_impl(Fluid& fluid, Structure& beam, const time::VelocityFormWeights& w,
                                       const ImmersedPointSet& points, double t_n, double dt) {
    const std::size_t step_number = open_step<HasBeam>(fluid, beam, points, t_n, dt);
    const double t_new = t_n + dt;
    // Also converged when the last correction is below tolerance relative to the iterate
    // (then the loop re-evaluates once at the final iterate and stops): the beam residual
    // has a round-off floor of about EA x machine epsilon, which a tiny load cannot beat.
    // Or when the residual is below stagnation_tolerance and stopped halving (its floor).
    bool small_correction = false;
    double previous_residual = std::numeric_limits<double>::infinity();
    for (int it = 0;; ++it) {
      if (HasBeam || it == 0) {  // prescribed points do not move during the iteration
        update_operators_backtracking<HasBeam>(fluid, beam, w, points, t_new, it);
      }
      const double residual = evaluate_residuals<HasBeam>(beam, points, it, t_new, step_number);
      const bool stagnated = residual <= m_options.stagnation_tolerance && residual > 0.5 * previous_residual;
      if (residual <= m_options.tolerance || small_correction || stagnated) break;
      previous_residual = residual;
      if (it == m_options.max_iterations)
        throw SolverFailure("coupling Newton did not converge in " + std::to_string(m_options.max_iterations) +
                                " iterations",
                            t_new, step_number, residual);
      small_correction = newton_correction<HasBeam>(beam, points, t_new, step_number, residual);
    }
    return finish_step<HasBeam>(fluid, beam, points, step_number);
  }

  // Points and fluid operators at the iterate. A Newton correction that carries a point out of
  // the fluid (OutsideDomain: a large first correction when the step starts from rest into a fast
  // motion) is halved, up to `max_backtracks` times, before the point's departure is final; the
  // converged step is unaffected (it is the same discrete problem), only the path to it.
  template <bool HasBeam, class Fluid, class Structure>
  void update_operators_backtracking(Fluid& fluid, const Structure& beam, const time::VelocityFormWeights& w,
                                     const ImmersedPointSet& points, double t_new, int iteration) {
    constexpr int max_backtracks = 10;
    for (int halving = 0;; ++halving) {
      try {
        update_points<HasBeam>(beam, w, points, t_new);
        update_fluid_operators(fluid, points);
        return;
      } catch (const OutsideDomain&) {
        if (!HasBeam || iteration == 0 || halving == max_backtracks) throw;
        m_v += 0.5 * m_dv;  // undo half of the last correction
        m_lambda -= 0.5 * m_dlambda;
        m_dv *= 0.5;
        m_dlambda *= 0.5;
        ++m_diag.backtracks;
      }
    }
  }

  // Checks, sizes the workspace, opens the fluid's step (the grid moves: the stencils below are
  // at X_{n+1}) and solves x0 = A^{-1} b; the beam's current velocity is the first guess.
  template <bool HasBeam, class Fluid, class Structure>
  std::size_t open_step(Fluid& fluid, const Structure& beam, const ImmersedPointSet& points, double t_n, double dt) {
    require_finite("coupling.t_n", t_n, "s");
    require_positive("coupling.dt", dt, "s");
    if (std::abs(fluid.dt() - dt) > 1e-12 * dt) {
      std::ostringstream os;
      os << "coupling.dt = " << dt << " s: must equal the fluid's set-up step " << fluid.dt() << " s";
      throw InvalidParameter(os.str());
    }
    index_type nb = 0;
    if constexpr (HasBeam) nb = static_cast<index_type>(beam.dof_count());
    prepare(fluid, points, nb);
    const std::size_t step_number = m_step + 1;
    m_diag = CouplingDiagnostics{};
    m_diag.time = t_n + dt;
    m_diag.step = step_number;
    m_cache.tick();
    if (m_options.max_cached_columns > 0 && m_cache.columns() > m_options.max_cached_columns) {
      m_diag.evicted_columns = m_cache.evict_oldest(3 * m_options.max_cached_columns / 4);
      m_w_valid = false;  // W is indexed by the old slots
    }
    Vector& b = fluid.begin_step(t_n);  // moves the grid: the stencils are at X_{n+1}
    // x0 = A^-1 b: whole, or (split solve) its forward pass now and its values at the
    // stencils' dofs when they are known (update_fluid_operators)
    if constexpr (concepts::split_solve_fluid<Fluid>) {
      fluid.solve_forward(b);
    } else {
      fluid.solve(b, m_x0);
    }
    ++m_diag.fluid_solves;
    if constexpr (HasBeam) m_v = beam.velocity();
    return step_number;
  }

  // The constraint residual r_c = V - P x0 - (S + c I) lambda and, with a beam, the beam's
  // r_1 = r_b(v) + G^T lambda; returns the relative Newton residual (the larger of the two).
  template <bool HasBeam, class Structure>
  double evaluate_residuals(Structure& beam, const ImmersedPointSet& points, int iteration, double t_new,
                            std::size_t step_number) {
    m_rc.noalias() = m_target - m_u0;
    m_rc.noalias() -= m_s * m_lambda;
    m_rc -= m_compliance * m_lambda;
    const double vscale = std::max(m_target.lpNorm<Eigen::Infinity>(), m_u0.lpNorm<Eigen::Infinity>());
    const double rc = m_rc.lpNorm<Eigen::Infinity>();
    const double rel_c = rc == 0.0 ? 0.0 : rc / std::max(vscale, std::numeric_limits<double>::min());
    double rel_b = 0.0;
    if constexpr (HasBeam) {
      beam.evaluate(m_v, m_r1);
      double force_scale = beam.residual_scale();
      for (std::size_t i = 0; i < points.size(); ++i) {
        const ImmersedPoint& p = points.point(i);
        if (p.kind != PointKind::solved) continue;
        for (int c = 0; c < 2; ++c) {
          const double l = m_lambda[2 * static_cast<index_type>(i) + c];
          add_gt(beam, i, p, c, l, m_r1);
          force_scale = std::max(force_scale, std::abs(l));
        }
      }
      // the structure's rounding floor (N) counts as converged
      force_scale = std::max(force_scale, beam.residual_floor() / m_options.tolerance);
      const double rb = m_r1.lpNorm<Eigen::Infinity>();
      rel_b = rb == 0.0 ? 0.0 : rb / std::max(force_scale, std::numeric_limits<double>::min());
    }
    m_diag.velocity_scale = vscale;
    const double residual = std::max(rel_b, rel_c);
    m_diag.residual = residual;
    m_diag.iterations = iteration;
    if (iteration < static_cast<int>(m_diag.residual_history.size()))
      m_diag.residual_history[static_cast<std::size_t>(iteration)] = residual;
    if (!std::isfinite(residual))
      throw SolverFailure("coupling Newton: non-finite residual", t_new, step_number, residual);
    return residual;
  }

  // One Newton correction by the Schur complement on lambda:
  //   H = G J^{-1} G^T + S + c I,  H dlambda = r_c - G J^{-1} r_1,  dv = -J^{-1}(r_1 + G^T dlambda).
  // Returns whether the correction was negligible against the iterate.
  template <bool HasBeam, class Structure>
  bool newton_correction(Structure& beam, const ImmersedPointSet& points, double t_new, std::size_t step_number,
                         double residual) {
    const index_type m = m_lambda.size();
    const auto np = points.size();
    m_h = m_s;
    m_h.diagonal().array() += m_compliance;
    m_dlambda = m_rc;
    if constexpr (HasBeam) {
      beam.factorize_jacobian();
      m_y = m_r1;
      beam.solve_jacobian(m_y);
      ++m_diag.beam_solves;
      m_z.setZero();
      for (std::size_t i = 0; i < np; ++i) {
        const ImmersedPoint& p = points.point(i);
        if (p.kind != PointKind::solved) continue;
        for (int c = 0; c < 2; ++c) {
          const index_type k = 2 * static_cast<index_type>(i) + c;
          m_dv.setZero();
          add_gt(beam, i, p, c, 1.0, m_dv);  // G^T e_k
          beam.solve_jacobian(m_dv);
          m_z.col(k) = m_dv;
          ++m_diag.beam_solves;
        }
      }
      for (std::size_t i = 0; i < np; ++i) {
        const ImmersedPoint& p = points.point(i);
        if (p.kind != PointKind::solved) continue;
        for (int c = 0; c < 2; ++c) {
          const index_type r = 2 * static_cast<index_type>(i) + c;
          m_dlambda[r] -= apply_g(beam, i, p, c, m_y);
          for (index_type k = 0; k < m; ++k) m_h(r, k) += apply_g(beam, i, p, c, m_z.col(k));
        }
      }
    }
    // G Z is symmetric in exact arithmetic; LDLT reads the lower triangle only
    m_factor.ldlt.compute(m_h);
    m_rc = m_dlambda;
    if (m_factor.ldlt.info() == Eigen::Success) m_dlambda = m_factor.ldlt.solve(m_rc);
    if (m_factor.ldlt.info() != Eigen::Success || !m_dlambda.allFinite())
      throw SolverFailure("coupling: singular Schur complement G J^-1 G^T + S: more collocation points than the "
                          "local fluid velocity space can honour (at most 2 per element width, see "
                          "coupling/point_coupling.hpp), or use PenaltyCoupling",
                          t_new, step_number, residual);
    m_lambda += m_dlambda;
    bool small = m_dlambda.lpNorm<Eigen::Infinity>() <= m_options.tolerance * m_lambda.lpNorm<Eigen::Infinity>();
    if constexpr (HasBeam) {
      // dv = -J^{-1}(r_1 + G^T dlambda) = -(y + Z dlambda)
      m_dv.noalias() = m_z * m_dlambda;
      m_dv += m_y;
      m_v -= m_dv;
      small = small && m_dv.lpNorm<Eigen::Infinity>() <= m_options.tolerance * m_v.lpNorm<Eigen::Infinity>();
    }
    return small;
  }

  // x = A^-1 (b + P^T lambda) = x0 + A^-1 P^T lambda (linearity): a second back-solve of the
  // converged point forces alone, whose right-hand side is nonzero only at the stencils' dofs,
  // so its forward substitution skips most of a sparse direct factor; or (split solve) the
  // forward pass of the forces added to that of b and one backward pass. Then the constraint
  // residual of the accepted field, and the new level of fluid and beam.
  template <bool HasBeam, class Fluid, class Structure>
  const CouplingDiagnostics& finish_step(Fluid& fluid, Structure& beam, const ImmersedPointSet& points,
                                         std::size_t step_number) {
    const auto np = points.size();
    m_point_forces.setZero();
    for (std::size_t i = 0; i < np; ++i) {
      const auto r = 2 * static_cast<index_type>(i);
      fluid.add_point_force(Vector2(m_position[r], m_position[r + 1]), Vector2(m_lambda[r], m_lambda[r + 1]),
                            m_point_forces);
    }
    if constexpr (concepts::split_solve_fluid<Fluid>) {
      fluid.solve_finish(m_point_forces, m_x);
    } else {
      fluid.solve(m_point_forces, m_x);
      m_x += m_x0;
    }
    ++m_diag.fluid_solves;
    double worst = 0;
    for (std::size_t i = 0; i < np; ++i)
      for (int c = 0; c < 2; ++c) {
        const auto r = 2 * static_cast<index_type>(i) + c;
        // penalty: the constraint is u = V - lambda/kappa by design; report u - V itself
        worst = std::max(worst, std::abs(interpolate(m_x, i, c) - m_target[r]));
      }
    m_diag.constraint_residual = worst;
    m_diag.relative_constraint_residual =
        worst == 0.0 ? 0.0 : worst / std::max(m_diag.velocity_scale, std::numeric_limits<double>::min());
    fluid.complete_step(m_x);
    if constexpr (HasBeam) beam.commit_step(m_v);
    m_diag.cached_columns = m_cache.columns();
    m_diag.cache_bytes = m_cache.bytes();
    m_step = step_number;
    return m_diag;
  }

  // ---- workspace, points, stencils, influence matrix ---------------------------------------

  template <class Fluid>
  void prepare(const Fluid& fluid, const ImmersedPointSet& points, index_type beam_dofs) {
    const auto np = static_cast<index_type>(points.size());
    require_at_least("coupling.points.size", np, 1);
    const index_type m = 2 * np;
    if (!m_cache.ready()) {
      m_cache.reset(fluid.num_dofs());
      if (m_reserve > 0) m_cache.reserve(m_reserve);
      m_w_valid = false;
    }
    constexpr std::size_t nodes = Fluid::stencil_type::size;
    if (m_lambda.size() != m || m_nodes != nodes) {
      const bool restored = m_lambda_restored && m_lambda.size() == m;
      m_nodes = nodes;
      if (!restored) m_lambda.setZero(m);
      m_dlambda.setZero(m);
      m_rc.setZero(m);
      m_target.setZero(m);
      m_u0.setZero(m);
      m_position.setZero(m);
      m_arm.setZero(m);
      m_s.setZero(m, m);
      m_h.setZero(m, m);
      const auto entries = static_cast<std::size_t>(np) * 2 * nodes;
      m_stencil_dof.assign(entries, 0);
      m_stencil_slot.assign(entries, 0);
      m_stencil_local.assign(entries, 0);
      m_stencil_weight.assign(static_cast<std::size_t>(np) * nodes, 0.0);
      // Room for every slot the stencils can use (2 x nodes per point), so that W never grows
      // in the time loop, unless that is large (then it grows by half as needed).
      const auto cap = static_cast<index_type>(entries);
      m_union.reserve(entries);
      m_union_w.reserve(entries);
      const bool room = cap <= 2048;
      m_w.resize(room ? cap : 0, room ? cap : 0);
      m_w_next.resize(room ? cap : 0, room ? cap : 0);
      m_old_position.reserve(entries);
      m_t.resize(room ? cap : 0, m);
      m_w_valid = false;
    }
    m_lambda_restored = false;
    if (m_x0.size() != fluid.num_dofs()) {
      m_x0.setZero(fluid.num_dofs());
      m_point_forces.setZero(fluid.num_dofs());
      m_x.setZero(fluid.num_dofs());
    }
    if (m_v.size() != beam_dofs || m_z.cols() != m) {
      m_v.setZero(beam_dofs);
      m_r1.setZero(beam_dofs);
      m_y.setZero(beam_dofs);
      m_dv.setZero(beam_dofs);
      m_z.setZero(beam_dofs, m);
    }
  }

  // Stencil entry k of point i: k < nodes for the x-component dofs, nodes + k for y; weight k.
  [[nodiscard]] std::size_t entry(std::size_t i, std::size_t k) const { return 2 * m_nodes * i + k; }
  [[nodiscard]] double weight(std::size_t i, std::size_t k) const { return m_stencil_weight[m_nodes * i + k]; }

  // Positions and target velocities of every point at the iterate v (solved) or t_{n+1}.
  template <bool HasBeam, class Structure>
  void update_points(const Structure& beam, const time::VelocityFormWeights& w, const ImmersedPointSet& points,
                     double t_new) {
    for (std::size_t i = 0; i < points.size(); ++i) {
      const ImmersedPoint& p = points.point(i);
      const auto r = 2 * static_cast<index_type>(i);
      if (p.kind == PointKind::prescribed) {
        const PointMotion mo = points.prescribed_motion(i, t_new);
        m_position.segment<2>(r) = mo.position;
        m_target.segment<2>(r) = mo.velocity;
      } else {
        if constexpr (HasBeam) {
          // every dof at the iterate; a supported dof holds its own velocity (zero, or the
          // support's prescribed motion), which the Newton does not change
          const Vector& d_hat = beam.predicted_configuration();
          const index_type a = 3 * p.node_a, b = 3 * p.node_b;
          for (int c = 0; c < 2; ++c) {
            const double va = m_v[a + c], vb = m_v[b + c];
            const double xa = d_hat[a + c] + w.c_d * va, xb = d_hat[b + c] + w.c_d * vb;
            m_position[r + c] = (1.0 - p.xi) * xa + p.xi * xb;
            m_target[r + c] = (1.0 - p.xi) * va + p.xi * vb;
          }
          if (!p.offset.isZero()) {  // the arm turns with the cross-section (ImmersedPoint)
            const double theta = (1.0 - p.xi) * (d_hat[a + 2] + w.c_d * m_v[a + 2]) + p.xi * (d_hat[b + 2] + w.c_d * m_v[b + 2]);
            const double omega = (1.0 - p.xi) * m_v[a + 2] + p.xi * m_v[b + 2];
            const Vector2 arm = point_arm(p, theta);
            m_arm.segment<2>(r) = arm;
            m_position.segment<2>(r) += arm;
            m_target.segment<2>(r) += omega * Vector2(-arm.y(), arm.x());
          }
        }
      }
    }
  }

  // Stencils at the current positions, their cache slots (new columns solved here), S and P x0.
  template <class Fluid>
  void update_fluid_operators(Fluid& fluid, const ImmersedPointSet& points) {
    const auto np = points.size();
    const std::size_t nodes = m_nodes;
    for (std::size_t i = 0; i < np; ++i) {
      const auto r = 2 * static_cast<index_type>(i);
      const auto st = fluid.velocity_stencil(Vector2(m_position[r], m_position[r + 1]));
      for (std::size_t k = 0; k < nodes; ++k) {
        m_stencil_dof[entry(i, k)] = st.dof_x[k];
        m_stencil_dof[entry(i, nodes + k)] = st.dof_y[k];
        m_stencil_weight[nodes * i + k] = st.weight[k];
      }
      for (std::size_t k = 0; k < 2 * nodes; ++k) {
        const std::size_t before = m_cache.columns();
        m_stencil_slot[entry(i, k)] = m_cache.touch(fluid, m_stencil_dof[entry(i, k)]);
        if (m_cache.columns() != before) {
          ++m_diag.new_columns;
          ++m_diag.fluid_solves;
        }
      }
    }
    // x0 = A^-1 b at the stencils' dofs: a split-solve fluid computes only those
    if constexpr (concepts::split_solve_fluid<Fluid>) fluid.solve_at(m_stencil_dof, m_x0);
    for (std::size_t i = 0; i < np; ++i)
      for (int c = 0; c < 2; ++c) m_u0[2 * static_cast<index_type>(i) + c] = interpolate(m_x0, i, c);
    assemble_schur(np);
  }

  // S = P A^-1 P^T from the cache. The distinct slots the stencils use (U) index a dense W =
  // A^-1 restricted to U, gathered from the packed cache only when U changes (it stays the same
  // across the Newton iterations of a step, and over most steps); then T = W N and S = N^T T,
  // N the |U| x 2np matrix of stencil weights (`nodes` per column). The cost per call is
  // nodes |U| 2np + nodes (2np)^2 multiply-adds on contiguous memory, instead of nodes^2 random
  // cache reads per entry of S.
  void assemble_schur(std::size_t np) {
    const std::size_t nodes = m_nodes;
    m_union.clear();
    for (int s : m_stencil_slot)
      if (s >= 0) m_union.push_back(s);
    std::sort(m_union.begin(), m_union.end());
    m_union.erase(std::unique(m_union.begin(), m_union.end()), m_union.end());
    const auto nu = static_cast<index_type>(m_union.size());
    if (!m_w_valid || m_union != m_union_w) {
      // The previous W already holds every pair of slots that stayed in the union: copy those
      // from it (a dense block, read almost in order) and read from the influence cache, whose
      // packed triangle is scattered over memory, only the pairs with a new slot.
      if (m_w_next.rows() < nu) {  // only when prepare() left no room for every slot
        const index_type grown = std::max(nu, m_w.rows() + m_w.rows() / 2);
        m_w_next.resize(grown, grown);
      }
      m_old_position.assign(static_cast<std::size_t>(nu), -1);
      if (m_w_valid) {  // both unions are sorted: one merge walk
        std::size_t k = 0;
        for (std::size_t a = 0; a < m_union.size(); ++a) {
          while (k < m_union_w.size() && m_union_w[k] < m_union[a]) ++k;
          if (k < m_union_w.size() && m_union_w[k] == m_union[a]) m_old_position[a] = static_cast<int>(k);
        }
      }
      for (index_type b = 0; b < nu; ++b) {
        const int pb = m_old_position[static_cast<std::size_t>(b)];
        for (index_type a = b; a < nu; ++a) {
          const int pa = m_old_position[static_cast<std::size_t>(a)];
          m_w_next(a, b) = pa >= 0 && pb >= 0 ? m_w(pa, pb)
                                              : m_cache(m_union[static_cast<std::size_t>(a)], m_union[static_cast<std::size_t>(b)]);
        }
      }
      for (index_type b = 0; b < nu; ++b)
        for (index_type a = b + 1; a < nu; ++a) m_w_next(b, a) = m_w_next(a, b);
      m_w.swap(m_w_next);
      m_union_w = m_union;
      m_w_valid = true;
    }
    // local index of every stencil entry in U (-1: a constrained dof, weight dropped)
    for (std::size_t e = 0; e < m_stencil_slot.size(); ++e) {
      const int s = m_stencil_slot[e];
      m_stencil_local[e] = s < 0 ? -1 : static_cast<int>(std::lower_bound(m_union.begin(), m_union.end(), s) - m_union.begin());
    }
    const auto m = static_cast<index_type>(2 * np);
    if (m_t.rows() < nu || m_t.cols() != m) m_t.resize(std::max(nu, m_w.rows()), m);
    for (std::size_t q = 0; q < np; ++q)
      for (std::size_t e = 0; e < 2; ++e) {
        const auto j = static_cast<index_type>(2 * q + e);
        auto col = m_t.col(j).head(nu);
        col.setZero();
        for (std::size_t b = 0; b < nodes; ++b) {
          const int lb = m_stencil_local[entry(q, nodes * e + b)];
          if (lb >= 0) col.noalias() += weight(q, b) * m_w.col(lb).head(nu);
        }
      }
    for (std::size_t p = 0; p < np; ++p)
      for (std::size_t c = 0; c < 2; ++c) {
        const auto i = static_cast<index_type>(2 * p + c);
        for (index_type j = 0; j <= i; ++j) {
          double sum = 0;
          for (std::size_t a = 0; a < nodes; ++a) {
            const int la = m_stencil_local[entry(p, nodes * c + a)];
            if (la >= 0) sum += weight(p, a) * m_t(la, j);
          }
          m_s(i, j) = sum;
          m_s(j, i) = sum;
        }
      }
  }

  // u(X_i) of a fluid vector through the cached stencils.
  double interpolate(const Vector& x, std::size_t i, int c) const {
    double u = 0;
    for (std::size_t k = 0; k < m_nodes; ++k)
      u += weight(i, k) * x[m_stencil_dof[entry(i, m_nodes * static_cast<std::size_t>(c) + k)]];
    return u;
  }

  // G applied to / transposed onto beam dofs, for solved point i and component c: the two
  // (node, weight) pairs of the translations and, for a point off the centreline, the two of the
  // rotations with the arm r (V_x gains -omega r_y, V_y gains omega r_x); constrained beam dofs
  // carry no weight. The arm's own change with the rotation is left out of the Newton (a term
  // of order omega c_d against 1: the iteration converges to the same step, a little slower).
  [[nodiscard]] double arm_weight(std::size_t i, const ImmersedPoint& p, int c) const {
    if (p.offset.isZero()) return 0.0;
    const auto r = 2 * static_cast<index_type>(i);
    return c == 0 ? -m_arm[r + 1] : m_arm[r];
  }
  // Visits the entries of G's row (i, c) as f(beam dof, weight), in a fixed order.
  template <class Structure, class F>
  void for_each_g(const Structure& beam, std::size_t i, const ImmersedPoint& p, int c, F&& f) const {
    const index_type a = 3 * p.node_a + c, b = 3 * p.node_b + c;
    if (!beam.is_constrained(a)) f(a, 1.0 - p.xi);
    if (!beam.is_constrained(b)) f(b, p.xi);
    if (const double arm = arm_weight(i, p, c); arm != 0.0) {
      const index_type ta = 3 * p.node_a + 2, tb = 3 * p.node_b + 2;
      if (!beam.is_constrained(ta)) f(ta, (1.0 - p.xi) * arm);
      if (!beam.is_constrained(tb)) f(tb, p.xi * arm);
    }
  }
  template <class Structure, class Out>
  void add_gt(const Structure& beam, std::size_t i, const ImmersedPoint& p, int c, double value, Out& out) const {
    for_each_g(beam, i, p, c, [&](index_type dof, double weight) { out[dof] += weight * value; });
  }
  template <class Structure, class V>
  double apply_g(const Structure& beam, std::size_t i, const ImmersedPoint& p, int c, const V& v) const {
    double g = 0;
    for_each_g(beam, i, p, c, [&](index_type dof, double weight) { g += weight * v[dof]; });
    return g;
  }

  CouplingOptions m_options;
  double m_compliance = 0;
  std::size_t m_reserve = 0;
  std::size_t m_step = 0;
  InfluenceCache m_cache;
  CouplingDiagnostics m_diag{};
  Vector m_lambda, m_dlambda, m_rc, m_target, m_u0, m_position;
  Vector m_arm;  // per point: R(theta) offset at the iterate (zero on the centreline)
  Vector m_x0, m_x, m_point_forces;
  Vector m_v, m_r1, m_y, m_dv;
  Matrix m_s, m_h, m_z;
  // Eigen's LDLT leaves its info flag uninitialised until compute(), so copying a fresh one
  // reads an indeterminate enum (UBSan): copies of the coupler start with their own factor
  // instead (it is recomputed every iteration anyway).
  struct DenseFactor {
    Eigen::LDLT<Matrix> ldlt;
    DenseFactor() = default;
    DenseFactor(const DenseFactor&) {}
    DenseFactor(DenseFactor&&) noexcept {}
    DenseFactor& operator=(const DenseFactor&) { return *this; }
    DenseFactor& operator=(DenseFactor&&) noexcept { return *this; }
    ~DenseFactor() = default;
  };
  DenseFactor m_factor;
  // Per point i, 2 x m_nodes stencil entries (x dofs, then y dofs) from entry(i, 0) on.
  std::size_t m_nodes = 0;                // nodes of the fluid's stencil
  std::vector<index_type> m_stencil_dof;  // fluid dof of each entry
  std::vector<int> m_stencil_slot;        // its influence-cache slot
  std::vector<int> m_stencil_local;       // index of its slot in m_union
  std::vector<double> m_stencil_weight;   // m_nodes weights per point (the same for x and y)
  std::vector<int> m_union, m_union_w;  // distinct slots of the stencils; those W was gathered for
  Matrix m_w;                           // A^-1 among m_union (leading block)
  Matrix m_w_next;                      // the next W while it is built from the current one
  std::vector<int> m_old_position;      // per slot of m_union: its index in m_union_w, or -1
  Matrix m_t;                           // W N (leading rows)
  bool m_w_valid = false;
  bool m_lambda_restored = false;  // m_lambda came from read_state: prepare keeps it
};

}  // namespace detail

/// \brief Fictitious-domain coupling by Lagrange multipliers: u(X_i) = V_i exactly (to the
/// Newton tolerance) at every immersed point; lambda_i is the point force on the fluid.
class LagrangeMultiplierCoupling : public detail::SchurPointCoupling {
 public:
  explicit LagrangeMultiplierCoupling(const CouplingOptions& options = {}) : SchurPointCoupling(options, 0.0) {}
  [[nodiscard]] static constexpr std::string_view name() { return "LagrangeMultiplierCoupling"; }
};

/// \brief Parameters of the penalty coupling: the feedback force lambda = kappa (V - u(X)).
struct PenaltyParameters {
  double stiffness = 1e3;  ///< kappa, force per unit depth per velocity (N s/m^2 = Pa s)
  void validate() const { require_positive("penalty.stiffness", stiffness, "Pa s"); }
};

/// \brief Stiff feedback-force coupling lambda = kappa (V - u(X)): the multiplier
/// elimination with -S replaced by -(S + I/kappa); tends to LagrangeMultiplierCoupling as
/// kappa -> infinity, with a slip |u - V| = |lambda| / kappa.
class PenaltyCoupling : public detail::SchurPointCoupling {
 public:
  explicit PenaltyCoupling(const PenaltyParameters& p = {}, const CouplingOptions& options = {})
      : SchurPointCoupling(options, (p.validate(), 1.0 / p.stiffness)), m_parameters(p) {}
  [[nodiscard]] static constexpr std::string_view name() { return "PenaltyCoupling"; }
  [[nodiscard]] const PenaltyParameters& parameters() const { return m_parameters; }

 private:
  PenaltyParameters m_parameters;
};

}  // namespace ephyra::coupling
