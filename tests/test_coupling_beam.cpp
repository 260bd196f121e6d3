// A flexible cantilever (the paper's lappet section: E = 0.1845 MPa, h = 65 um, rho = 1.7e5
// kg/m^3, L = 1 mm; Pramanik et al. 2023 Sec. III B) immersed in a Stokes fluid (mu = 0.1 Pa s)
// and coupled by Lagrange multipliers at its nodes, loaded by a smoothly ramped tip force.
// Checks: (1) the fluid velocity at every beam node equals the beam node velocity to solver
// precision each step (the fluid's own interpolation vs the beam's committed state);
// (2) energy balance with the trapezoidal rule (Newmark 1/2, 1/4): work of the load =
// beam energy + fluid kinetic energy + viscous dissipation int 2 mu eps:eps; (3) quasi-static
// limit: the coupled motion settles on the static beam solution (BeamStructure::solve_static)
// (Newmark of the paper and generalized-alpha with Navier-Stokes); Newton iterations of the coupled step are reported and bounded.
// ctest-labels: unit;coupling
// ctest-timeout: 300
#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <vector>

#include "check.hpp"
#include "ephyra/beam.hpp"
#include "ephyra/coupling.hpp"
#include "ephyra/fluid.hpp"
#include "ephyra/time.hpp"

using namespace ephyra;
using fluid::BoundaryCondition;
using Structure = beam::BeamStructure<beam::CorotationalBeam>;

namespace {

constexpr double beam_length = 1e-3;
constexpr int beam_elements = 16;    // node spacing h_fluid / 2: two points per fluid element width
constexpr int fluid_elements = 24;   // on 3 mm: h = 0.125 mm
constexpr double tip_force = -2.5e-3;  // N/m (per unit depth): static tip deflection ~ 0.2 L
constexpr double ramp_time = 0.05;

double load(double t) {
  if (t >= ramp_time) return tip_force;
  return tip_force * 0.5 * (1.0 - std::cos(std::numbers::pi * t / ramp_time));
}

template <class Fluid = fluid::StokesFluid>
Fluid make_fluid() {
  fluid::BoundaryConditions bc;
  bc.bottom = bc.top = bc.left = bc.right = BoundaryCondition::no_slip();
  return Fluid(
      fluid::RectilinearGrid::uniform(-0.75e-3, 2.25e-3, fluid_elements, -1.5e-3, 1.5e-3, fluid_elements), bc);
}

Structure make_beam() {
  Structure b = Structure::straight(Vector2(0, 0), Vector2(beam_length, 0), beam_elements, beam::BeamSection{});
  b.set_support(0, beam::Support::clamped);
  return b;
}

// Fluid kinetic energy 1/2 int rho |u|^2 and the velocity gradients at 3x3 Gauss points
// (exact for the Q2 integrands).
struct FluidSampler {
  std::vector<Vector2> points;
  std::vector<double> weights;
  explicit FluidSampler(const fluid::StokesFluid& f) {
    const double g[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, w[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
    const auto& xs = f.grid().x_lines();
    const auto& ys = f.grid().y_lines();
    for (std::size_t j = 0; j + 1 < ys.size(); ++j)
      for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
        const double hx = xs[i + 1] - xs[i], hy = ys[j + 1] - ys[j];
        for (int b = 0; b < 3; ++b)
          for (int a = 0; a < 3; ++a) {
            points.emplace_back(xs[i] + 0.5 * (g[a] + 1) * hx, ys[j] + 0.5 * (g[b] + 1) * hy);
            weights.push_back(w[a] * w[b] * 0.25 * hx * hy);
          }
      }
  }
  void sample(const fluid::StokesFluid& f, std::vector<Matrix2>& grad, double& kinetic) const {
    grad.resize(points.size());
    kinetic = 0;
    const double rho = f.parameters().density;
    for (std::size_t q = 0; q < points.size(); ++q) {
      const auto s = f.evaluate(points[q]);
      grad[q] = s.gradient;
      kinetic += 0.5 * rho * weights[q] * s.velocity.squaredNorm();
    }
  }
  // int 2 mu eps(u):eps(u) of the average of two sampled fields
  double dissipation(const std::vector<Matrix2>& g0, const std::vector<Matrix2>& g1, double mu) const {
    double d = 0;
    for (std::size_t q = 0; q < points.size(); ++q) {
      const Matrix2 G = 0.5 * (g0[q] + g1[q]);
      const Matrix2 eps = 0.5 * (G + G.transpose());
      d += weights[q] * 2 * mu * (eps.array() * eps.array()).sum();
    }
    return d;
  }
};

// Checks the coupling at the nodes after a step; returns max |u_fluid(x_i) - v_i| / max |v|.
double node_mismatch(const fluid::StokesFluid& f, const Structure& b) {
  double worst = 0, scale = 0;
  for (Eigen::Index i = 0; i < b.node_count(); ++i) {
    worst = std::max(worst, (f.interpolate_velocity(b.node_position(i)) - b.node_velocity(i)).norm());
    scale = std::max(scale, b.node_velocity(i).norm());
  }
  return scale > 0 ? worst / scale : worst;
}

void energy_balance() {
  const double dt = 1e-3;
  const int steps = 120;
  const time::Newmark trapezoidal(time::NewmarkParameters{0.5, 0.25});
  fluid::StokesFluid f = make_fluid();
  f.setup(trapezoidal, dt);
  Structure b = make_beam();
  const Eigen::Index tip = b.node_count() - 1;
  coupling::ImmersedPointSet pts;
  pts.add_beam_nodes(0, tip);
  coupling::LagrangeMultiplierCoupling lm;
  const FluidSampler sampler(f);
  std::vector<Matrix2> g_old, g_new;
  double ke_fluid = 0;
  sampler.sample(f, g_old, ke_fluid);
  const double mu = f.parameters().viscosity;
  double work = 0, dissipated = 0, worst_mismatch = 0, worst_constraint = 0;
  int max_it = 0, total_it = 0;
  double f_old = load(0.0);
  double v_tip_old = 0;
  std::size_t columns_after_half = 0;
  for (int n = 0; n < steps; ++n) {
    const double t_n = n * dt;
    const double f_new = load(t_n + dt);
    b.set_nodal_load(tip, Vector2(0.0, f_new));
    const auto& d = lm.step(f, b, trapezoidal, pts, t_n, dt);
    max_it = std::max(max_it, d.iterations);
    total_it += d.iterations;
    worst_constraint = std::max(worst_constraint, d.relative_constraint_residual);
    worst_mismatch = std::max(worst_mismatch, node_mismatch(f, b));
    const double v_tip = b.node_velocity(tip).y();
    work += dt * 0.5 * (f_old + f_new) * 0.5 * (v_tip_old + v_tip);  // trapezoidal power
    sampler.sample(f, g_new, ke_fluid);
    dissipated += dt * sampler.dissipation(g_old, g_new, mu);
    std::swap(g_old, g_new);
    f_old = f_new;
    v_tip_old = v_tip;
    if (n == steps / 2) {
      columns_after_half = lm.cached_columns();
      std::cout << "  Newton residuals at step " << n + 1 << ":";
      for (int k = 0; k <= d.iterations; ++k) std::cout << " " << d.residual_history[static_cast<std::size_t>(k)];
      std::cout << "\n";
      // contraction at least x100 per iteration until the round-off floor (the omitted dP/dX
      // term, c_d |grad u| ~ 1e-3 here, bounds the rate; see coupling/point_coupling.hpp)
      for (int k = 1; k <= d.iterations; ++k)
        if (d.residual_history[static_cast<std::size_t>(k)] > 1e-9)
          EPHYRA_CHECK(d.residual_history[static_cast<std::size_t>(k)] < 1e-2 * d.residual_history[static_cast<std::size_t>(k - 1)]);
    }
  }
  const double e_beam = b.kinetic_energy() + b.strain_energy();
  const double balance = work - (e_beam + ke_fluid + dissipated);
  std::cout << std::setprecision(6) << "energy (trapezoidal, dt = " << dt << " s, " << steps
            << " steps): work " << work << ", beam " << e_beam << ", fluid kinetic " << ke_fluid << ", dissipated "
            << dissipated << " J/m; imbalance / work = " << balance / work << "\n"
            << "  Newton iterations per step: max " << max_it << ", mean " << double(total_it) / steps
            << "; max |u(x_i) - v_i| / max|v| = " << worst_mismatch << " (coupler's own " << worst_constraint
            << "); columns " << lm.cached_columns() << " (" << columns_after_half << " at mid-run), "
            << lm.diagnostics().cache_bytes / 1024 << " KiB\n";
  EPHYRA_CHECK(worst_mismatch < 1e-9);
  EPHYRA_CHECK(worst_constraint < 1e-9);
  EPHYRA_CHECK(dissipated > 0.2 * work);  // the fluid takes a large share (overdamped lappet)
  EPHYRA_CHECK(std::abs(balance) < 0.01 * work);
  EPHYRA_CHECK(max_it <= 8);
}

template <class Fluid, class Integrator>
void quasi_static_limit(const Integrator& integrator, const char* label, double lambda_bound) {
  // the static reference: the same beam and tip force in vacuum, no fluid
  Structure s = make_beam();
  const Eigen::Index tip = s.node_count() - 1;
  s.set_nodal_load(tip, Vector2(0.0, tip_force));
  s.solve_static(10, 1e-12);
  const Vector2 tip_static = s.node_position(tip);

  const double dt = 1e-2;
  const int steps = 250;  // 2.5 s: the slow (viscous) relaxation time of the lappet is ~0.1 s
  Fluid f = make_fluid<Fluid>();
  f.setup(integrator, dt);
  Structure b = make_beam();
  coupling::ImmersedPointSet pts;
  pts.add_beam_nodes(0, tip);
  coupling::LagrangeMultiplierCoupling lm;
  int max_it = 0;
  double v_previous = 0;
  for (int n = 0; n < steps; ++n) {
    b.set_nodal_load(tip, Vector2(0.0, load((n + 1) * dt)));
    const auto& d = lm.step(f, b, integrator, pts, n * dt, dt);
    max_it = std::max(max_it, d.iterations);
    if (n == steps - 2) v_previous = b.node_velocity(tip).y();
  }
  const double err = (b.node_position(tip) - tip_static).norm() / std::abs(tip_static.y());
  const double lambda = lm.multipliers().lpNorm<Eigen::Infinity>();
  std::cout << "quasi-static limit (" << label << "): tip " << b.node_position(tip).transpose() << " vs static "
            << tip_static.transpose() << " m, relative error " << err << ", max |lambda| / |F| = "
            << lambda / std::abs(tip_force) << ", tip velocity of the last two steps " << v_previous << ", "
            << b.node_velocity(tip).y() << " m/s, max Newton iterations " << max_it << "\n";
  EPHYRA_CHECK(err < 1e-6);
  // Newmark(1, 1/2) moves positions by the trapezoidal rule, d_{n+1} - d_n = dt (v_n + v_{n+1})/2,
  // so a velocity alternating in sign from step to step leaves the beam where it is; coupled
  // to the fluid that mode decays only by ~0.4 % per 10 ms step here (the velocities and
  // multipliers ring at ~1e-4 of the load after 2.5 s). Generalized-alpha damps it.
  EPHYRA_CHECK(lambda < lambda_bound * std::abs(tip_force));
  EPHYRA_CHECK(max_it <= 8);
  // it did deflect (a large-rotation, nonlinear static state)
  EPHYRA_CHECK(std::abs(tip_static.y()) > 0.1 * beam_length);
}

// Every node of a 32-element beam is 4 points per fluid element width on the grid line
// y = 0: more multipliers than the edge's Q2 velocity nodes. S is singular; the beam's own
// mobility G J^-1 G^T keeps the Schur complement solvable, but the multipliers then carry
// an arbitrary null-space pattern that alternates in sign from node to node. Collocating
// every second node (the rule: two per element width) gives a regular S and smooth forces.
struct CollocationResult {
  double constraint = 0, eig_ratio = 0, max_lambda = 0;
  int sign_changes = 0, points = 0;
};

void over_collocation() {
  const double dt = 1e-3;
  const time::Newmark integrator;
  auto run = [&](Eigen::Index stride) {
    fluid::StokesFluid f = make_fluid();
    f.setup(integrator, dt);
    Structure b = Structure::straight(Vector2(0, 0), Vector2(beam_length, 0), 32, beam::BeamSection{});
    b.set_support(0, beam::Support::clamped);
    coupling::ImmersedPointSet pts;
    pts.add_beam_nodes(0, 32, stride);
    coupling::LagrangeMultiplierCoupling lm;
    CollocationResult r;
    for (int n = 0; n < 5; ++n) {
      b.set_nodal_load(32, Vector2(0.0, load((n + 1) * dt)));
      r.constraint = std::max(r.constraint, lm.step(f, b, integrator, pts, n * dt, dt).relative_constraint_residual);
    }
    const Vector& l = lm.multipliers();
    r.points = static_cast<int>(l.size() / 2);
    for (int i = 1; i < r.points; ++i) {
      if (l[2 * i + 1] * l[2 * i - 1] < 0) ++r.sign_changes;
      r.max_lambda = std::max(r.max_lambda, std::abs(l[2 * i + 1]));
    }
    Eigen::SelfAdjointEigenSolver<Matrix> eig(lm.influence_matrix());
    r.eig_ratio = eig.eigenvalues().minCoeff() / eig.eigenvalues().maxCoeff();
    std::cout << "32-element beam, every " << stride << " node(s) collocated (" << r.points
              << " points): lambda_min/lambda_max(S) = " << r.eig_ratio << ", sign changes of lambda_y "
              << r.sign_changes << ", max |lambda_y| " << r.max_lambda << " N/m, constraint " << r.constraint << "\n";
    return r;
  };
  const CollocationResult all = run(1), every2 = run(2);
  EPHYRA_CHECK(std::abs(all.eig_ratio) < 1e-12);
  EPHYRA_CHECK(all.sign_changes > all.points / 3);
  EPHYRA_CHECK(every2.eig_ratio > 1e-2);
  EPHYRA_CHECK(every2.sign_changes < every2.points / 4);
  EPHYRA_CHECK(all.max_lambda > 3 * every2.max_lambda);
  EPHYRA_CHECK(every2.constraint < 1e-9);
}

}  // namespace

int main() {
  std::cout << std::unitbuf;
  energy_balance();
  quasi_static_limit<fluid::StokesFluid>(time::Newmark{}, "Stokes, Newmark 1, 1/2 (paper)", 1e-2);
  quasi_static_limit<fluid::TaylorHoodFluid>(time::GeneralizedAlpha(time::GeneralizedAlphaParameters{0.5}),
                                             "Navier-Stokes, generalized-alpha rho_inf 0.5", 1e-10);
  over_collocation();
  return ephyra::test::report();
}
