// bench_fluid — what one time step of the jellyfishbot's fluid costs.
//
// The fluid of Pramanik et al. (2023) in its half-domain form (symmetry on x = 0, no-slip
// side wall and bottom, traction-free top; mu = 0.1 Pa s, rho_f = 1500 kg/m^3, dt = 0.1 ms,
// the paper's Newmark gamma = 1) on a 2.5 x 4 mm grid refined toward the box the lappet
// sweeps. For grids of about 9 k, 36 k and 140 k unknowns and each direct solver (the LDL^T
// ones with the supernodal and with Eigen's simplicial back-solve) it prints
// assembly, factorisation and back-solve time, factor memory, the relative residual of a
// solve against the exact (unregularised) operator, and the cost of one full time step
// (right-hand side with explicit convection + back-solve + history update).
//
//   bench_fluid              all grids, all solvers (LU skipped on the largest grid)
//   bench_fluid --grid 36    one grid (9, 36 or 140)
//   bench_fluid --validate   the 9 k grid, checks the solve accuracy (exit code)
//   bench_fluid --help
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "ephyra/fluid.hpp"
#include "ephyra/time.hpp"

using namespace ephyra;

namespace {

struct Row {
  double assembly, factorisation, solve, step, residual, cold;
  double megabytes;
  index_type dofs;
};

fluid::RectilinearGrid bench_grid(int cells) {
  // refined toward the lappet's box [0, 1.2] x [1.2, 3.0] mm; ~cells x cells elements
  const double mm = 1e-3;
  const double hx = 2.5 * mm / cells, hy = 4.0 * mm / cells;
  fluid::GradedLineParameters gx{0.0, 2.5 * mm, 0.0, 1.2 * mm, 0.75 * hx, 1.6 * hx, 1.1};
  fluid::GradedLineParameters gy{0.0, 4.0 * mm, 1.2 * mm, 3.0 * mm, 0.75 * hy, 1.6 * hy, 1.1};
  return fluid::RectilinearGrid(fluid::graded_lines(gx), fluid::graded_lines(gy));
}

// Processor time (the solver is single-threaded): on a machine shared with other jobs it
// measures the work, where wall-clock time would also measure the neighbours.
template <class F>
double seconds(F&& f) {
  const std::clock_t c0 = std::clock();
  f();
  return static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
}

template <class Integrator = time::Newmark>
Row run(int cells, fluid::TaylorHoodParameters par, int repeats, const Integrator& integrator = {}) {
  fluid::BoundaryConditions bc;
  bc.left = fluid::BoundaryCondition::symmetry();
  bc.right = fluid::BoundaryCondition::no_slip();
  bc.bottom = fluid::BoundaryCondition::no_slip();
  bc.top = fluid::BoundaryCondition::traction_free();
  fluid::TaylorHoodFluid f(bench_grid(cells), bc, par);
  f.set_frame_velocity(Vector2(0.0, 2e-3));
  // Set up twice and report the second: the first also pays the kernel's first touch of
  // freshly mapped pages (system time, about 2-4x the factorisation itself on this
  // machine), which would make whichever solver runs first in a process look slow.
  f.setup(integrator, 1e-4);
  const double cold = f.setup_timings().assembly + f.setup_timings().factorisation;
  f.setup(integrator, 1e-4);
  // start from a swirling flow (a few mm/s) so that convection and solves work on real data
  Vector u0(f.num_velocity_dofs());
  for (int j = 0; j < f.velocity_nodes_y(); ++j)
    for (int i = 0; i < f.velocity_nodes_x(); ++i) {
      const Vector2 p = f.node_position(i, j);
      u0.segment<2>(2 * f.velocity_node(i, j)) =
          Vector2(2e-3 * std::sin(2000.0 * p.x()) * std::cos(1500.0 * p.y()), -1e-3 * std::cos(1300.0 * p.x()));
    }
  f.set_initial_state(0.0, u0, Vector::Zero(u0.size()));
  Row row{};
  row.dofs = f.num_dofs();
  row.assembly = f.setup_timings().assembly;
  row.factorisation = f.setup_timings().factorisation;
  row.megabytes = static_cast<double>(f.factor_bytes()) / (1024.0 * 1024.0);
  row.cold = cold;
  f.advance(3);  // warm up, non-trivial history
  Vector x(f.num_dofs());
  Vector b = f.begin_step(f.time());
  row.solve = seconds([&] {
                for (int k = 0; k < repeats; ++k) f.solve(b, x);
              }) / repeats;
  row.residual = f.relative_residual(b, x);
  row.step = seconds([&] { f.advance(static_cast<std::size_t>(repeats)); }) / repeats;
  return row;
}

void print_header() {
  std::printf("%-8s %-30s %9s %9s %10s %9s %9s %10s %9s %9s\n", "unknowns", "solver", "assemb(s)", "factor(s)",
              "cold(s)", "solve(ms)", "step(ms)", "step/solve", "factorMB", "residual");
}

void print(const Row& r, const std::string& name) {
  std::printf("%-8lld %-30s %9.3f %9.3f %10.3f %9.2f %9.2f %10.2f %9.1f %9.1e\n", static_cast<long long>(r.dofs),
              name.c_str(), r.assembly, r.factorisation, r.cold, 1e3 * r.solve, 1e3 * r.step, r.step / r.solve,
              r.megabytes, r.residual);
}

}  // namespace

int main(int argc, char** argv) {
  bool validate = false;
  int only = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--validate") validate = true;
    else if (a == "--grid" && i + 1 < argc) only = std::atoi(argv[++i]);
    else {
      std::cout << "usage: bench_fluid [--grid 9|36|140] [--validate]\n"
                   "Times assembly, factorisation, back-solve and a full time step of the Taylor-Hood fluid\n"
                   "(half-domain jellyfishbot set-up, mu = 0.1 Pa s, rho = 1500 kg/m^3, dt = 0.1 ms).\n";
      return a == "--help" ? 0 : 1;
    }
  }
  std::cout << "times are processor seconds (std::clock), single thread; assemb/factor: second set-up,\n"
               "cold: assembly + factorisation of the first set-up in the process (page first-touch included)\n";
  std::cout << "fluid: mu = 0.1 Pa s, rho_f = 1500 kg/m^3, dt = 1e-4 s, Newmark gamma = 1, domain 2.5 x 4 mm (half)\n";
  if (validate) {
    fluid::TaylorHoodParameters par;
    print_header();
    const Row r = run(29, par, 5);
    print(r, "SimplicialLDLT+AMD");
    const bool ok = r.residual < 1e-10;
    std::cout << (ok ? "validate: solve accurate to " : "validate: FAILED, residual ") << r.residual << "\n";
    return ok ? 0 : 1;
  }
  struct Grid {
    int tag, cells;
  };
  const std::vector<Grid> grids = {{9, 29}, {36, 62}, {140, 126}};
  print_header();
  for (const auto& g : grids) {
    if (only != 0 && only != g.tag) continue;
    const int repeats = g.tag == 140 ? 10 : 30;
    for (auto solver : {fluid::FluidLinearSolver::ldlt_amd, fluid::FluidLinearSolver::ldlt_nested_dissection,
                        fluid::FluidLinearSolver::sparse_lu}) {
      if (solver == fluid::FluidLinearSolver::sparse_lu && g.tag == 140) continue;
      fluid::TaylorHoodParameters par;
      par.solver = solver;
      if (solver == fluid::FluidLinearSolver::sparse_lu) par.regularisation = 0.0;
      print(run(g.cells, par, repeats), std::string(fluid::solver_name(solver)));
      if (solver != fluid::FluidLinearSolver::sparse_lu) {
        // the same factor, back-solved column by column by Eigen instead of by supernodes
        par.supernodal_solve = false;
        print(run(g.cells, par, repeats), std::string(fluid::solver_name(solver)) + " simplicial");
      }
    }
    if (g.tag == 36) {
      // generalized-alpha adds the (1 - w_f) K u_n history term (one sparse product)
      print(run(g.cells, fluid::TaylorHoodParameters{}, repeats, time::GeneralizedAlpha{}), "LDLT+AMD gen-alpha");
    }
    if (g.tag == 9) {
      // what the two devices of the LDL^T buy, on the small grid
      fluid::TaylorHoodParameters par;
      par.defer_pressure_pivots = false;
      print(run(g.cells, par, repeats), "LDLT+AMD no deferral");
      par.defer_pressure_pivots = true;
      par.scale_pressure = false;
      print(run(g.cells, par, repeats), "LDLT+AMD unscaled");
      par.scale_pressure = true;
      par.regularisation = 1e-8;
      print(run(g.cells, par, repeats), "LDLT+AMD eps=1e-8");
      par.refinement_steps = 1;
      print(run(g.cells, par, repeats), "LDLT+AMD eps=1e-8 +1 ref");
    }
  }
  return 0;
}
