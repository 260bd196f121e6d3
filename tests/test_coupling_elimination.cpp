// The Schur-complement elimination of the coupling against a direct solve of the assembled
// monolithic saddle system [A, -P_f^T; C, -c I] [x; lambda] = [b; V] (SparseLU, independent of
// the fluid's LDL^T), for multipliers (c = 0) and the penalty (c = 1/kappa); the cached
// influence entries against fresh back-solves and against SparseLU columns of A.
// ctest-labels: unit;coupling
#include <Eigen/SparseLU>
#include <cmath>
#include <iostream>
#include <vector>

#include "check.hpp"
#include "ephyra/beam.hpp"
#include "ephyra/coupling.hpp"
#include "ephyra/fluid.hpp"
#include "ephyra/time.hpp"

using namespace ephyra;
using fluid::BoundaryCondition;

namespace {

using Fluid = fluid::StokesFluid;
using Structure = beam::BeamStructure<beam::CorotationalBeam>;
static_assert(concepts::coupler_model<coupling::LagrangeMultiplierCoupling, Fluid, Structure, time::Newmark>,
              "LagrangeMultiplierCoupling must model coupler_model");
static_assert(concepts::coupler_model<coupling::PenaltyCoupling, fluid::TaylorHoodFluid, Structure, time::GeneralizedAlpha>,
              "PenaltyCoupling must model coupler_model");

// A lid-driven box (lid speed 1 mm/s) with a short towed plate of 4 points moving up.
Fluid make_fluid() {
  fluid::BoundaryConditions bc;
  bc.bottom = bc.left = bc.right = BoundaryCondition::no_slip();
  bc.top = BoundaryCondition::constant_velocity(Vector2(1e-3, 0.0));
  return Fluid(fluid::RectilinearGrid::uniform(0.0, 1e-3, 6, 0.0, 1e-3, 5), bc, fluid::TaylorHoodParameters{});
}

coupling::ImmersedPointSet make_points(std::size_t& group) {
  coupling::ImmersedPointSet pts;
  std::vector<Vector2> plate;
  for (int i = 0; i < 4; ++i) plate.push_back(Vector2(0.3e-3 + 0.13e-3 * i, 0.41e-3 + 0.02e-3 * i));
  group = pts.add_prescribed(plate, coupling::translating(Vector2(0.2e-3, 0.5e-3)));
  return pts;
}

// Monolithic reference: one step from the same state, assembled and solved by SparseLU.
void monolithic(double compliance, const char* label) {
  const double dt = 2e-3;
  time::Newmark integrator;
  std::size_t group = 0;
  const auto pts = make_points(group);

  Fluid reference = make_fluid();
  reference.setup(integrator, dt);
  reference.advance(1);  // a non-trivial history
  Fluid coupled = reference;  // same state; the copy refactorises on first use

  const double t_n = reference.time();
  const Vector b = reference.begin_step(t_n);
  const index_type n = reference.num_dofs(), np = static_cast<index_type>(pts.size());
  std::vector<Triplet> trip;
  const SparseMatrix& A = reference.step_operator();
  for (int k = 0; k < A.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(A, k); it; ++it) trip.emplace_back(int(it.row()), int(it.col()), it.value());
  Vector rhs = Vector::Zero(n + 2 * np);
  rhs.head(n) = b;
  for (index_type i = 0; i < np; ++i) {
    const auto mo = pts.prescribed_motion(static_cast<std::size_t>(i), t_n + dt);
    const auto st = reference.velocity_stencil(mo.position);
    for (int c = 0; c < 2; ++c) {
      const int row = int(n + 2 * i + c);
      for (int k = 0; k < 9; ++k) {
        const index_type dof = c == 0 ? st.dof_x[k] : st.dof_y[k];
        trip.emplace_back(row, int(dof), st.weight[k]);  // C x (boundary values included)
        if (!reference.is_constrained(dof)) trip.emplace_back(int(dof), row, -st.weight[k]);  // -P_f^T lambda
      }
      if (compliance > 0) trip.emplace_back(row, row, compliance);
      rhs[row] = mo.velocity[c];
    }
  }
  SparseMatrix K(n + 2 * np, n + 2 * np);
  K.setFromTriplets(trip.begin(), trip.end());
  Eigen::SparseLU<SparseMatrix> lu;
  lu.compute(K);
  EPHYRA_CHECK(lu.info() == Eigen::Success);
  const Vector sol = lu.solve(rhs);
  const Vector lambda_ref = sol.tail(2 * np);
  const Vector u_ref = sol.head(reference.num_velocity_dofs());

  coupling::CouplingOptions opt;
  coupling::LagrangeMultiplierCoupling lm(opt);
  coupling::PenaltyCoupling pen(coupling::PenaltyParameters{compliance > 0 ? 1.0 / compliance : 1.0}, opt);
  const auto& d = compliance > 0 ? pen.step(coupled, pts, t_n, dt) : lm.step(coupled, pts, t_n, dt);
  const Vector& lambda = compliance > 0 ? pen.multipliers() : lm.multipliers();
  const double lscale = lambda_ref.lpNorm<Eigen::Infinity>();
  const double uscale = u_ref.lpNorm<Eigen::Infinity>();
  const double el = (lambda - lambda_ref).lpNorm<Eigen::Infinity>() / lscale;
  const double eu = (coupled.velocity() - u_ref).lpNorm<Eigen::Infinity>() / uscale;
  std::cout << label << ": |lambda - lambda_mono|/|lambda| = " << el << ", |u - u_mono|/|u| = " << eu
            << ", Newton iterations " << d.iterations << ", fluid solves " << d.fluid_solves << ", columns "
            << d.cached_columns << "\n";
  EPHYRA_CHECK(el < 1e-10);
  EPHYRA_CHECK(eu < 1e-10);
  EPHYRA_CHECK(d.iterations == 1);  // linear in lambda: one Schur solve
  EPHYRA_CHECK(d.fluid_solves == 2 + static_cast<int>(d.new_columns));
  if (compliance == 0) {
    EPHYRA_CHECK(d.relative_constraint_residual < 1e-10);
    // the fluid's own interpolation (not the coupler's stencils) sees u = V at the points
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const auto mo = pts.prescribed_motion(i, coupled.time());
      EPHYRA_CHECK_NEAR(coupled.interpolate_velocity(mo.position), mo.velocity, 1e-10 * mo.velocity.norm());
    }
  } else {
    // penalty slip: u(X) - V = -lambda / kappa
    const double slip = (lambda * compliance).lpNorm<Eigen::Infinity>();
    EPHYRA_CHECK_REL(d.constraint_residual, slip, 1e-8);
  }

  // cached influence entries = fresh back-solves (the fluid's LDL^T) = SparseLU columns of A
  const auto& cache = compliance > 0 ? pen.influence_cache() : lm.influence_cache();
  Eigen::SparseLU<SparseMatrix> alu;
  alu.compute(A);
  Vector column, e = Vector::Zero(n);
  double worst_fresh = 0, worst_lu = 0, scale = 0;
  for (std::size_t s = 0; s < cache.columns(); ++s) {
    const index_type j = cache.dof(static_cast<int>(s));
    reference.solve_unit(j, column);
    e.setZero();
    e[j] = 1.0;
    const Vector lu_col = alu.solve(e);
    for (std::size_t r = 0; r < cache.columns(); ++r) {
      const index_type i = cache.dof(static_cast<int>(r));
      worst_fresh = std::max(worst_fresh, std::abs(cache.entry(i, j) - column[i]));
      worst_lu = std::max(worst_lu, std::abs(cache.entry(i, j) - lu_col[i]));
      scale = std::max(scale, std::abs(column[i]));
    }
  }
  std::cout << label << ": " << cache.columns() << " cached columns, max |cache - fresh solve| / max = "
            << worst_fresh / scale << ", vs SparseLU columns " << worst_lu / scale << "\n";
  EPHYRA_CHECK(cache.columns() > 0);
  EPHYRA_CHECK(worst_fresh <= 1e-12 * scale);
  EPHYRA_CHECK(worst_lu <= 1e-10 * scale);
  // S = P A^{-1} P^T is symmetric and positive semi-definite
  const Matrix& S = compliance > 0 ? pen.influence_matrix() : lm.influence_matrix();
  EPHYRA_CHECK((S - S.transpose()).norm() <= 1e-14 * S.norm());
  Eigen::SelfAdjointEigenSolver<Matrix> eig(S);
  EPHYRA_CHECK(eig.eigenvalues().minCoeff() > -1e-12 * eig.eigenvalues().maxCoeff());
}

void bad_input() {
  EPHYRA_CHECK_THROWS(coupling::PenaltyCoupling(coupling::PenaltyParameters{-1.0}), InvalidParameter);
  coupling::CouplingOptions o;
  o.max_iterations = 0;
  EPHYRA_CHECK_THROWS(coupling::LagrangeMultiplierCoupling{o}, InvalidParameter);
  coupling::ImmersedPointSet pts;
  EPHYRA_CHECK_THROWS(pts.add_prescribed({}, coupling::at_rest()), InvalidParameter);
  EPHYRA_CHECK_THROWS(pts.add_prescribed({Vector2(0, 0)}, coupling::PrescribedMotion{}), InvalidParameter);
  EPHYRA_CHECK_THROWS(pts.add_beam_nodes(3, 1), InvalidParameter);
  // a point outside the grid is a bad parameter, not a crash
  Fluid f = make_fluid();
  f.setup(time::Newmark{}, 1e-3);
  pts.add_prescribed({Vector2(5e-3, 0.5e-3)}, coupling::at_rest());
  coupling::LagrangeMultiplierCoupling lm;
  EPHYRA_CHECK_THROWS(lm.step(f, pts, 0.0, 1e-3), InvalidParameter);
  // dt must be the fluid's
  coupling::ImmersedPointSet ok;
  ok.add_prescribed({Vector2(0.5e-3, 0.5e-3)}, coupling::at_rest());
  EPHYRA_CHECK_THROWS(lm.step(f, ok, 0.0, 2e-3), InvalidParameter);
}

}  // namespace

int main() {
  monolithic(0.0, "Lagrange multipliers");
  monolithic(1.0 / 0.5, "penalty kappa = 0.5 Pa s");
  bad_input();
  return ephyra::test::report();
}
