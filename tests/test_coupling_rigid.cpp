// Rigid immersed bodies through the coupling machinery with prescribed point velocities:
// a plate towed through a Stokes channel (drag convergence under refinement, penalty vs
// multipliers as kappa grows) and the multiplier-point density study behind the rule in
// coupling/point_coupling.hpp.
// ctest-labels: unit;coupling
// ctest-timeout: 300
#include <Eigen/Eigenvalues>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <vector>

#include "check.hpp"
#include "ephyra/coupling.hpp"
#include "ephyra/fluid.hpp"
#include "ephyra/time.hpp"

using namespace ephyra;
using fluid::BoundaryCondition;

namespace {

constexpr double channel_height = 1e-3;  // H (m)
constexpr double half_length = 1.0e-3;   // channel x in [-1, 1] mm (disturbances decay like exp(-pi x / H))
constexpr double plate_low = 0.25e-3, plate_high = 0.75e-3;  // vertical plate, length H/2
constexpr double tow_speed = 1e-3;       // U (m/s)

struct TowResult {
  double drag = 0;           // x-force of the fluid on the plate (N/m)
  double min_eig_ratio = 0;  // smallest / largest eigenvalue of S
  double constraint = 0;     // relative max |u(X) - V|
  std::size_t columns = 0;
  std::size_t bytes = 0;
};

// Steady Stokes: backward-Euler-like Newmark (gamma = 1) with dt = 10 s, so rho/dt is
// 1e-3 of mu/H^2 and four steps from rest reach the steady state to ~1e-12; the grid
// travels with the plate (frame velocity U), walls at rest in the lab.
template <class Coupler>
TowResult tow(int elements_per_mm, double points_per_element, Coupler coupler) {
  const int ny = static_cast<int>(std::lround(elements_per_mm * channel_height * 1e3));
  const int nx = static_cast<int>(std::lround(elements_per_mm * 2 * half_length * 1e3));
  fluid::BoundaryConditions bc;
  bc.bottom = bc.top = bc.left = bc.right = BoundaryCondition::no_slip();
  fluid::StokesFluid f(fluid::RectilinearGrid::uniform(-half_length, half_length, nx, 0.0, channel_height, ny), bc);
  const double dt = 10.0;
  f.setup(time::Newmark{}, dt);
  f.set_frame_velocity(Vector2(tow_speed, 0.0));
  const double h = channel_height / ny;
  const int n_points = static_cast<int>(std::lround((plate_high - plate_low) / h * points_per_element)) + 1;
  std::vector<Vector2> plate;
  for (int i = 0; i < n_points; ++i) plate.emplace_back(0.0, plate_low + (plate_high - plate_low) * i / (n_points - 1));
  coupling::ImmersedPointSet pts;
  const auto g = pts.add_prescribed(plate, coupling::translating(Vector2(tow_speed, 0.0)));
  for (int s = 0; s < 4; ++s) coupler.step(f, pts, s * dt, dt);
  TowResult r;
  r.drag = coupler.force_on_fluid(pts, g).x();  // resisting the tow: the body feels -drag
  Eigen::SelfAdjointEigenSolver<Matrix> eig(coupler.influence_matrix());
  r.min_eig_ratio = eig.eigenvalues().minCoeff() / eig.eigenvalues().maxCoeff();
  r.constraint = coupler.diagnostics().relative_constraint_residual;
  r.columns = coupler.cached_columns();
  r.bytes = coupler.diagnostics().cache_bytes;
  return r;
}

// Drag of the towed plate on three grids (h = 1/8, 1/16, 1/32 mm), two points per element.
void towed_plate_convergence() {
  std::vector<double> drag;
  for (int e : {8, 16, 32}) {
    const auto t0 = std::chrono::steady_clock::now();
    const TowResult r = tow(e, 2.0, coupling::LagrangeMultiplierCoupling{});
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << "towed plate h = 1/" << e << " mm: drag = " << std::setprecision(10) << r.drag
              << " N/m, constraint " << std::setprecision(3) << r.constraint << ", columns " << r.columns << " ("
              << r.bytes / 1024 << " KiB), " << sec << " s\n";
    EPHYRA_CHECK(r.constraint < 1e-9);
    EPHYRA_CHECK(r.drag > 0);  // resists the tow
    drag.push_back(r.drag);
  }
  const double d1 = drag[1] - drag[0], d2 = drag[2] - drag[1];
  const double rate = std::log2(std::abs(d1 / d2));
  std::cout << "towed plate: observed order of the drag " << rate
            << " (edge singularity: the traction of a thin plate grows like r^-1/2 at its edges, so the force "
               "error is O(h^1/2) asymptotically; a smooth body converges faster, see test_coupling_obstacle)\n";
  // convergence: the differences shrink and keep their sign (monotone approach to a limit) ...
  EPHYRA_CHECK(d1 * d2 > 0);
  EPHYRA_CHECK(std::abs(d2) < std::abs(d1));
  // ... at an order no better than the edge singularity allows (1/2), and clearly positive
  EPHYRA_CHECK(rate > 0.1);
  EPHYRA_CHECK(rate < 0.75);
}

// Penalty vs multipliers on the middle grid: the relative drag difference falls like 1/kappa.
void penalty_vs_multipliers() {
  const TowResult lm = tow(16, 2.0, coupling::LagrangeMultiplierCoupling{});
  double previous = 1e300;
  double last = 0;
  for (double kappa : {0.1, 1.0, 10.0, 100.0, 1000.0}) {
    const TowResult p = tow(16, 2.0, coupling::PenaltyCoupling(coupling::PenaltyParameters{kappa}));
    const double err = std::abs(p.drag - lm.drag) / std::abs(lm.drag);
    std::cout << "penalty kappa = " << kappa << " Pa s: drag " << std::setprecision(10) << p.drag
              << " N/m, |D_pen - D_LM| / D_LM = " << std::setprecision(3) << err << "\n";
    EPHYRA_CHECK(err < previous);
    EPHYRA_CHECK(p.drag < lm.drag);  // the penalty lets the plate slip: less drag
    if (previous < 0.1) EPHYRA_CHECK(err < 0.2 * previous);  // ~1/kappa once kappa S >> 1
    previous = err;
    last = err;
  }
  EPHYRA_CHECK(last < 0.02);
}

// Points per element width along the plate (on the element edge x = 0): the conditioning
// of S and the drag (evidence for the rule in coupling/point_coupling.hpp).
void points_per_element_study() {
  std::vector<TowResult> r;
  for (double ppe : {0.5, 1.0, 2.0}) {
    r.push_back(tow(16, ppe, coupling::LagrangeMultiplierCoupling{}));
    std::cout << "points per element " << ppe << ": drag " << std::setprecision(8) << r.back().drag
              << " N/m, lambda_min/lambda_max(S) = " << std::setprecision(3) << r.back().min_eig_ratio << "\n";
  }
  // Two points per element width put a point on every Q2 node of the edge, whose trace
  // is then zero: the plate is sealed. Fewer points let fluid leak between them, so the
  // drag is lower; sealing raises it.
  EPHYRA_CHECK(r[0].drag < r[1].drag);
  EPHYRA_CHECK(r[1].drag < r[2].drag);
  EPHYRA_CHECK(r[2].min_eig_ratio > 1e-3);
  // Four per element: more multipliers than the edge's velocity dofs (rank P <= 2 x 17
  // nodes for 33 points): S is singular and the multiplier coupling must refuse loudly...
  EPHYRA_CHECK_THROWS(tow(16, 4.0, coupling::LagrangeMultiplierCoupling{}), SolverFailure);
  // ...while the penalty (S + I/kappa) stays solvable and its drag approaches the sealed one.
  const TowResult p4 = tow(16, 4.0, coupling::PenaltyCoupling(coupling::PenaltyParameters{1e3}));
  std::cout << "points per element 4, penalty kappa = 1e3 Pa s: drag " << std::setprecision(8) << p4.drag
            << " N/m, lambda_min/lambda_max(S) = " << std::setprecision(3) << p4.min_eig_ratio << "\n";
  EPHYRA_CHECK(p4.min_eig_ratio < 1e-10);
  EPHYRA_CHECK(std::abs(p4.drag - r[2].drag) < 0.01 * r[2].drag);
}

}  // namespace

int main() {
  std::cout << std::unitbuf;
  points_per_element_study();
  towed_plate_convergence();
  penalty_vs_multipliers();
  return ephyra::test::report();
}
