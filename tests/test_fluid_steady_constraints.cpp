// Steady solves with velocity constraints held by multipliers (fluid::solve_steady with
// fluid::VelocityConstraints) and the point sets they are built from:
// - the filled inside of a closed outline (coupling::fill_closed_outline): a square's lattice
//   exactly, a disk's points inside, clear of the outline, on the lattice spacing, as many as
//   the area says;
// - the L2 pairing's rows (add_curve_pairing): normalised weights, each sample in two
//   multipliers' rows per component;
// - Poiseuille flow with collocation points at the exact profile: the field stays exact and
//   the multipliers vanish;
// - points at rest in a driven channel: the steady Newton gives the multipliers (force on the
//   fluid, sign and size) and the field that LagrangeMultiplierCoupling reaches by marching.
// ctest-labels: unit;fluid;coupling
#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <vector>

#include "check.hpp"
#include "ephyra/coupling.hpp"
#include "ephyra/fluid.hpp"
#include "ephyra/time.hpp"

using namespace ephyra;
using fluid::BoundaryCondition;

namespace {

std::vector<Vector2> circle(const Vector2& c, double r, int n) {
  std::vector<Vector2> p;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * std::numbers::pi * (k + 0.5) / n;
    p.push_back(c + r * Vector2(std::cos(a), std::sin(a)));
  }
  return p;
}

void filled_square() {
  // centroid (0.5, 0.5), spacing 0.25: lattice lines at 0, 0.25, ..., 1; those on the sides are
  // closer than the margin, the 3 x 3 inside are kept
  const std::vector<Vector2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const auto p = coupling::fill_closed_outline(square, 0.25, 0.2);
  EPHYRA_CHECK(p.size() == 9);
  for (std::size_t k = 0; k < p.size(); ++k) {
    EPHYRA_CHECK_NEAR(p[k].x(), 0.25 * static_cast<double>(1 + k % 3), 1e-15);
    EPHYRA_CHECK_NEAR(p[k].y(), 0.25 * static_cast<double>(1 + k / 3), 1e-15);
  }
  // a margin above the lattice's distance to the sides keeps the centre alone
  EPHYRA_CHECK(coupling::fill_closed_outline(square, 0.25, 0.3).size() == 1);
  EPHYRA_CHECK(coupling::inside_outline(square, Vector2(0.5, 0.99)));
  EPHYRA_CHECK(!coupling::inside_outline(square, Vector2(1.01, 0.5)));
  EPHYRA_CHECK_NEAR(coupling::distance_to_outline(square, Vector2(0.5, 0.9)), 0.1, 1e-15);
  EPHYRA_CHECK_NEAR(coupling::distance_to_outline(square, Vector2(2, 2)), std::sqrt(2.0), 1e-15);
  EPHYRA_CHECK_THROWS(coupling::fill_closed_outline(square, 0.0, 0.1), InvalidParameter);
  EPHYRA_CHECK_THROWS(coupling::fill_closed_outline(square, 0.1, -0.1), InvalidParameter);
  EPHYRA_CHECK_THROWS(coupling::fill_closed_outline({{0, 0}, {1, 0}}, 0.1, 0.1), InvalidParameter);
}

void filled_disk() {
  const Vector2 c(0.3, -0.2);
  const double r = 1.0, spacing = 0.1, margin = 0.05;
  const auto outline = circle(c, r, 400);
  const auto p = coupling::fill_closed_outline(outline, spacing, margin);
  double nearest = 1e9;
  bool inside = true;
  for (std::size_t i = 0; i < p.size(); ++i) {
    inside = inside && (p[i] - c).norm() < r - margin + 1e-4;  // the polygon's chords lie within 3e-5 of the circle
    for (std::size_t j = 0; j < i; ++j) nearest = std::min(nearest, (p[i] - p[j]).norm());
  }
  EPHYRA_CHECK(inside);
  EPHYRA_CHECK_NEAR(nearest, spacing, 1e-12);
  // one point per spacing^2 of the disk rho = r - margin: the squares of side s centred on the
  // lattice points inside the disk cover the disk rho - s/sqrt2 and lie within rho + s/sqrt2
  const double rho = r - margin, half_diagonal = spacing / std::sqrt(2.0);
  const double fewest = std::numbers::pi * std::pow((rho - half_diagonal) / spacing, 2);
  const double most = std::numbers::pi * std::pow((rho + half_diagonal) / spacing, 2);
  std::cout << "filled disk: " << p.size() << " points, between " << fewest << " and " << most << "\n";
  EPHYRA_CHECK(static_cast<double>(p.size()) >= fewest && static_cast<double>(p.size()) <= most);
  // the lattice passes through the centroid
  EPHYRA_CHECK(std::any_of(p.begin(), p.end(), [&](const Vector2& x) { return (x - c).norm() < 1e-12; }));
}

void curve_pairing_rows() {
  fluid::VelocityConstraints vc;
  vc.add_point(Vector2(5, 5));
  const auto samples = circle(Vector2::Zero(), 1.0, 48);
  const std::size_t first = vc.add_curve_pairing(samples, 6, Vector2(0.5, -0.25));
  EPHYRA_CHECK(first == 1);
  EPHYRA_CHECK(vc.points.size() == 49);
  EPHYRA_CHECK(vc.rows.size() == 2 + 12);
  std::vector<int> appearances(vc.points.size(), 0);
  for (std::size_t r = 2; r < vc.rows.size(); ++r) {
    double sum = 0;
    for (const auto& t : vc.rows[r].terms) {
      sum += t.weight;
      ++appearances[t.point];
    }
    EPHYRA_CHECK_NEAR(sum, 1.0, 1e-14);
    EPHYRA_CHECK(vc.rows[r].terms.size() == 16);  // 8 samples on either side of the node
    EPHYRA_CHECK(vc.rows[r].value == (r % 2 == 0 ? 0.5 : -0.25));
  }
  EPHYRA_CHECK(appearances[0] == 0);
  EPHYRA_CHECK(std::all_of(appearances.begin() + 1, appearances.end(), [](int a) { return a == 4; }));
  EPHYRA_CHECK_THROWS(vc.add_curve_pairing(samples, 5), InvalidParameter);
  EPHYRA_CHECK_THROWS(vc.add_curve_pairing(samples, 2), InvalidParameter);
}

// Poiseuille in a channel with points across it held at the exact profile: exact field, no force.
void poiseuille_points() {
  const double H = 1.0, U = 0.5, L = 3.0;
  auto profile = [=](double, double y, double, const Vector2&) { return Vector2(4 * U * y * (H - y) / (H * H), 0.0); };
  fluid::BoundaryConditions bc;
  bc.bottom = bc.top = BoundaryCondition::no_slip();
  bc.left = BoundaryCondition::velocity(profile);
  bc.right = BoundaryCondition::velocity(profile);
  fluid::TaylorHoodParameters par;
  par.density = 1.0;
  par.viscosity = 0.05;
  fluid::TaylorHoodFluid f(fluid::RectilinearGrid::uniform(0.0, L, 12, 0.0, H, 6), bc, par);
  fluid::VelocityConstraints vc;
  for (int k = 1; k < 10; ++k) {
    const Vector2 x(1.37, 0.1 * k);
    vc.add_point(x, profile(x.x(), x.y(), 0, x));
  }
  const auto s = fluid::solve_steady(f, vc);
  double err = 0;
  for (double x : {0.3, 1.37, 2.1})
    for (double y : {0.15, 0.5, 0.77}) err = std::max(err, (f.interpolate_velocity(Vector2(x, y)) - profile(x, y, 0, Vector2())).norm());
  std::cout << "Poiseuille with held points: error " << err / U << " U, largest multiplier " << s.multipliers.lpNorm<Eigen::Infinity>()
            << " N/m after " << s.iterations << " iterations\n";
  EPHYRA_CHECK(err < 1e-12 * U);
  EPHYRA_CHECK(s.multipliers.lpNorm<Eigen::Infinity>() < 1e-10 * par.viscosity * U);
  EPHYRA_CHECK(s.constraint_residual < 1e-13);
}

// Points at rest (a small ring) in a driven channel: the steady Newton against the steady state
// of the marched coupling (LagrangeMultiplierCoupling).
void steady_against_marched() {
  const double H = 1.0, U = 1.0, L = 2.0;
  auto inflow = [=](double, double y, double, const Vector2&) { return Vector2(4 * U * y * (H - y) / (H * H), 0.0); };
  fluid::BoundaryConditions bc;
  bc.bottom = bc.top = BoundaryCondition::no_slip();
  bc.left = BoundaryCondition::velocity(inflow);
  bc.right = BoundaryCondition::traction_free();
  fluid::TaylorHoodParameters par;
  par.density = 1.0;
  par.viscosity = 0.1;  // Re = U H / nu = 10: the convection counts
  const auto grid = fluid::RectilinearGrid::uniform(0.0, L, 16, 0.0, H, 8);
  const auto ring = circle(Vector2(0.63, 0.52), 0.15, 12);

  fluid::TaylorHoodFluid steady(grid, bc, par);
  fluid::VelocityConstraints vc;
  for (const Vector2& x : ring) vc.add_point(x);
  const auto s = fluid::solve_steady(steady, vc);
  const Vector2 force = s.force_on_fluid(0, ring.size());

  const double dt = 0.01;
  fluid::TaylorHoodFluid march(grid, bc, par);
  march.setup(time::Newmark{}, dt);
  march.set_initial_state(0.0, Vector::Zero(march.num_velocity_dofs()), Vector::Zero(march.num_velocity_dofs()));
  coupling::ImmersedPointSet pts;
  const auto g = pts.add_prescribed(ring, coupling::at_rest());
  coupling::LagrangeMultiplierCoupling lm;
  for (int n = 0; n < 1500; ++n) lm.step(march, pts, n * dt, dt);
  const Vector2 marched = lm.force_on_fluid(pts, g);
  double du = 0;
  for (int j = 0; j <= 2 * 8; ++j)
    for (int i = 0; i <= 2 * 16; ++i) {
      const auto k = steady.velocity_node(i, j);
      du = std::max(du, (steady.velocity().segment<2>(2 * k) - march.velocity().segment<2>(2 * k)).norm());
    }
  std::cout << "ring at rest: steady force on the fluid (" << force.x() << ", " << force.y() << ") N/m in "
            << s.iterations << " Newton iterations, marched (" << marched.x() << ", " << marched.y()
            << "); largest velocity difference " << du / U << " U\n";
  EPHYRA_CHECK(force.x() < 0);  // the ring holds the fluid back: the force on the fluid points upstream
  EPHYRA_CHECK_REL(force, marched, 1e-8);
  EPHYRA_CHECK((s.multipliers - lm.multipliers()).lpNorm<Eigen::Infinity>() < 1e-8 * lm.multipliers().lpNorm<Eigen::Infinity>());
  EPHYRA_CHECK(du < 1e-9 * U);
  EPHYRA_CHECK(s.constraint_residual < 1e-13 * U);
  // a point inside the ring moves with the leak the ring lets through, not with the outer flow
  EPHYRA_CHECK(steady.interpolate_velocity(Vector2(0.63, 0.52)).norm() < 0.5 * U);
}

}  // namespace

int main() {
  filled_square();
  filled_disk();
  curve_pairing_rows();
  poiseuille_points();
  steady_against_marched();
  return ephyra::test::report();
}
