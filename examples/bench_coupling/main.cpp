// bench_coupling: what one coupled step costs. A 1 mm lappet (the paper's section, Sec. III B)
// clamped at its root in a 5 x 4 mm Stokes box (mu = 0.1 Pa s) is swept by an oscillating tip
// force at 5 Hz with dt = 0.1 ms (the paper's step), coupled by Lagrange multipliers at every
// node (node spacing h/2: two points per fluid element width). Printed: the
// fluid factorisation and one back-solve, the warm-up step (influence columns), then per warm
// step the total, the two fluid back-solves, the new columns, and the rest (Newton: beam
// solves, S assembly, dense LDL^T), with the influence cache's column count and memory.
//
//   bench_coupling [--nx N] [--steps S] [--validate] [--help]
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <numbers>
#include <string>

#include "ephyra/beam.hpp"
#include "ephyra/coupling.hpp"
#include "ephyra/fluid.hpp"
#include "ephyra/time.hpp"

using namespace ephyra;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

int run(int nx, int steps, bool validate) {
  const double width = 5e-3, height = 4e-3, lappet = 1e-3, dt = 1e-4, frequency = 5.0, force = 1e-2;
  const int ny = static_cast<int>(std::lround(nx * height / width));
  const double h = width / nx;
  const int beam_elements = static_cast<int>(std::ceil(lappet / (0.5 * h)));
  std::cout << "bench_coupling: Stokes box " << width * 1e3 << " x " << height * 1e3 << " mm, " << nx << " x " << ny
            << " Q2Q1 elements (h = " << h * 1e6 << " um), lappet " << lappet * 1e3 << " mm with " << beam_elements
            << " corotational elements (one multiplier point per node), dt = " << dt * 1e3
            << " ms, tip force " << force << " N/m at " << frequency << " Hz, " << steps << " steps\n";

  fluid::BoundaryConditions bc;
  bc.bottom = bc.left = bc.right = fluid::BoundaryCondition::no_slip();
  bc.top = fluid::BoundaryCondition::traction_free();
  fluid::StokesFluid f(fluid::RectilinearGrid::uniform(-0.5 * width, 0.5 * width, nx, -0.5 * height, 0.5 * height, ny), bc);
  const time::Newmark integrator;
  auto t0 = Clock::now();
  f.setup(integrator, dt);
  const double t_factor = seconds_since(t0);
  Vector x(f.num_dofs());
  const Vector b = f.rhs();
  t0 = Clock::now();
  const int reps = 10;
  for (int k = 0; k < reps; ++k) f.solve(b, x);
  const double t_solve = seconds_since(t0) / reps;
  std::cout << "fluid: " << f.num_dofs() << " dofs, factorisation " << t_factor << " s, one back-solve "
            << t_solve * 1e3 << " ms; a full influence column is " << f.num_dofs() * 8 / 1024 << " KiB\n";

  using Structure = beam::BeamStructure<beam::CorotationalBeam>;
  Structure beam = Structure::straight(Vector2(-0.5 * lappet, 0), Vector2(0.5 * lappet, 0), beam_elements, beam::BeamSection{});
  beam.set_support(0, beam::Support::clamped);
  const Eigen::Index tip = beam.node_count() - 1;
  coupling::ImmersedPointSet pts;
  pts.add_beam_nodes(0, tip);
  coupling::LagrangeMultiplierCoupling lm;

  double t_total = 0, worst = 0;
  long iterations = 0, beam_solves = 0;
  std::size_t warm_columns = 0, new_columns = 0;
  int warm_steps = 0;
  for (int n = 0; n < steps; ++n) {
    const double t = (n + 1) * dt;
    beam.set_nodal_load(tip, Vector2(0.0, force * std::sin(2 * std::numbers::pi * frequency * t)));
    t0 = Clock::now();
    const auto& d = lm.step(f, beam, integrator, pts, n * dt, dt);
    const double s = seconds_since(t0);
    worst = std::max(worst, d.relative_constraint_residual);
    if (n == 0) {
      warm_columns = d.new_columns;
      std::cout << "warm-up step: " << s << " s, " << d.new_columns << " influence columns ("
                << s / std::max<std::size_t>(1, d.new_columns) * 1e3 << " ms each)\n";
      continue;
    }
    t_total += s;
    iterations += d.iterations;
    beam_solves += d.beam_solves;
    new_columns += d.new_columns;
    ++warm_steps;
  }
  if (warm_steps > 0) {
    const double per_step = t_total / warm_steps;
    const double fluid_part = 2 * t_solve;
    const double column_part = t_solve * static_cast<double>(new_columns) / warm_steps;
    std::cout << std::setprecision(4) << "per step (mean of " << warm_steps << "): " << per_step * 1e3
              << " ms = 2 fluid back-solves " << fluid_part * 1e3 << " ms + new columns " << column_part * 1e3
              << " ms (" << static_cast<double>(new_columns) / warm_steps << " per step) + Newton/dense "
              << (per_step - fluid_part - column_part) * 1e3 << " ms (" << double(iterations) / warm_steps
              << " iterations, " << double(beam_solves) / warm_steps << " beam solves per step)\n";
  }
  const auto& cache = lm.influence_cache();
  std::cout << "influence cache: " << cache.columns() << " columns (" << warm_columns << " at warm-up), values "
            << cache.value_bytes() / 1024 << " KiB (n(n+1)/2 doubles; full columns would take "
            << cache.columns() * static_cast<std::size_t>(f.num_dofs()) * 8 / 1024 << " KiB), total "
            << cache.bytes() / 1024 << " KiB; tip at " << beam.node_position(tip).transpose() * 1e3
            << " mm; max relative |u(X) - V| = " << worst << "\n";
  if (validate && !(worst < 1e-9)) {
    std::cerr << "validate: constraint residual " << worst << " >= 1e-9\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}

}  // namespace

int main(int argc, char** argv) {
  int nx = 72, steps = 200;
  bool validate = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help") {
      std::cout << "bench_coupling [--nx N] [--steps S] [--validate]\n"
                   "  per-step cost of the Lagrange-multiplier coupling of a lappet in a Stokes box\n"
                   "  --nx N      elements across the 5 mm width (default 72: about 37k fluid dofs)\n"
                   "  --steps S   coupled steps of 0.1 ms (default 200)\n"
                   "  --validate  small fast run (nx 20, 20 steps) that fails if the constraint is violated\n";
      return EXIT_SUCCESS;
    }
    if (a == "--validate") {
      validate = true;
      nx = 20;
      steps = 20;
    } else if (a == "--nx" && i + 1 < argc) {
      nx = std::atoi(argv[++i]);
    } else if (a == "--steps" && i + 1 < argc) {
      steps = std::atoi(argv[++i]);
    } else {
      std::cerr << "unknown argument " << a << " (try --help)\n";
      return EXIT_FAILURE;
    }
  }
  try {
    require_at_least("--nx", nx, 4);
    require_at_least("--steps", steps, 2);
    return run(nx, steps, validate);
  } catch (const std::exception& e) {
    std::cerr << "bench_coupling: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
