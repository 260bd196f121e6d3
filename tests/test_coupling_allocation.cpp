// No allocation in the coupled step loop once warm (the common brief's rule): a global
// operator new counter (std containers, std::function) and Eigen's own malloc guard
// (EIGEN_RUNTIME_NO_MALLOC, counted through eigen_assert) around steps that touch no new
// fluid dof, for a rigid obstacle (prescribed points) and a coupled cantilever (Newton on
// beam + lambda), with both couplers.
// ctest-labels: unit;coupling
#include "allocation_counter.hpp"  // first: it configures Eigen

#include <iostream>
#include <vector>

#include "check.hpp"
#include "ephyra/beam.hpp"
#include "ephyra/coupling.hpp"
#include "ephyra/fluid.hpp"
#include "ephyra/time.hpp"

using ephyra::test::count_allocations;

using namespace ephyra;
using fluid::BoundaryCondition;

namespace {

fluid::StokesFluid make_fluid() {
  fluid::BoundaryConditions bc;
  bc.bottom = bc.top = bc.left = bc.right = BoundaryCondition::no_slip();
  return fluid::StokesFluid(fluid::RectilinearGrid::uniform(-0.75e-3, 2.25e-3, 12, -1.5e-3, 1.5e-3, 12), bc);
}

void prescribed_points_do_not_allocate() {
  fluid::StokesFluid f = make_fluid();
  const double dt = 1e-3;
  f.setup(time::Newmark{}, dt);
  f.set_frame_velocity(Vector2(1e-3, 0.0));
  std::vector<Vector2> plate;
  for (int i = 0; i <= 8; ++i) plate.emplace_back(0.5e-3, -0.5e-3 + 0.125e-3 * i);
  coupling::ImmersedPointSet pts;
  pts.add_prescribed(plate, coupling::translating(Vector2(1e-3, 0.0)));
  coupling::LagrangeMultiplierCoupling lm;
  lm.step(f, pts, 0.0, dt);  // warm-up: sizes the workspace, computes the columns
  std::size_t new_columns = 0;
  const long count = count_allocations([&] {
    for (int n = 1; n <= 10; ++n) new_columns += lm.step(f, pts, n * dt, dt).new_columns;
  });
  std::cout << "prescribed points: " << count << " allocations in 10 warm steps (" << new_columns
            << " new columns)\n";
  EPHYRA_CHECK(new_columns == 0);
  EPHYRA_CHECK(count == 0);
}

void coupled_beam_does_not_allocate() {
  using Structure = beam::BeamStructure<beam::CorotationalBeam>;
  fluid::StokesFluid f = make_fluid();
  const double dt = 1e-3;
  const time::Newmark integrator;
  f.setup(integrator, dt);
  Structure b = Structure::straight(Vector2(0, 0), Vector2(1e-3, 0), 8, beam::BeamSection{});
  b.set_support(0, beam::Support::clamped);
  b.set_nodal_load(8, Vector2(0.0, -1e-4));
  coupling::ImmersedPointSet pts;
  pts.add_beam_nodes(0, 8);
  coupling::PenaltyCoupling pen(coupling::PenaltyParameters{1e3});
  coupling::LagrangeMultiplierCoupling lm;
  for (auto* c : {static_cast<coupling::detail::SchurPointCoupling*>(&lm),
                  static_cast<coupling::detail::SchurPointCoupling*>(&pen)}) {
    Structure beam = b;
    fluid::StokesFluid fluid = f;
    for (int n = 0; n < 5; ++n) c->step(fluid, beam, integrator, pts, n * dt, dt);
    long count = 0;
    int counted = 0, iterations = 0;
    for (int n = 5; n < 25; ++n) {
      std::size_t new_columns = 0;
      int it = 0;
      const long k = count_allocations([&] {
        const auto& d = c->step(fluid, beam, integrator, pts, n * dt, dt);
        new_columns = d.new_columns;
        it = d.iterations;
      });
      if (new_columns == 0) {
        count += k;
        ++counted;
        iterations += it;
      }
    }
    std::cout << "coupled beam: " << count << " allocations in " << counted << " warm steps without new columns ("
              << iterations << " Newton iterations)\n";
    EPHYRA_CHECK(counted > 10);
    EPHYRA_CHECK(count == 0);
  }
}

}  // namespace

int main() {
  // the counters see both kinds of allocation (so the checks below can fail)
  EPHYRA_CHECK(count_allocations([] { Vector v(100); v.setOnes(); EPHYRA_CHECK(v.sum() == 100); }) > 0);
  EPHYRA_CHECK(count_allocations([] { std::vector<int> v(100, 1); EPHYRA_CHECK(v[99] == 1); }) > 0);
  prescribed_points_do_not_allocate();
  coupled_beam_does_not_allocate();
  return ephyra::test::report();
}
