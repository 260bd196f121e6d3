// bench_swimmer: what the reference jellyfishbot (Pramanik, Verstappen & Onck 2023, Sec. II G:
// 100 beam elements, dt = 0.1 ms; presets::jellyfishbot, half domain) costs per step, and how that
// compares with a naive monolithic solve that refactorises the coupled fluid + constraint saddle
// matrix [A -P^T; P 0] every step (the point-coupling problem of coupling/point_coupling.hpp).
// The fluid's back-solves are counted and timed inside the loop, where the Newton's working set
// evicts the factor between them, by the factor's own pass counters (fluid::SolveCounters):
// whole solves (influence columns), and the pieces of the step's split solve (a full forward
// pass, the backward pass restricted to the stencils' supernodes, the sparse forward pass of
// the point forces, a full backward pass), each also as a fraction of the memory's read
// bandwidth (examples/common/read_bandwidth.hpp).
//
//   bench_swimmer [--steps N | --cycles C] [--naive-steps M] [--fine-size H_um] [--validate] [--help]
#include <Eigen/SparseLU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "../common/read_bandwidth.hpp"
#include "ephyra/presets.hpp"
#include "ephyra/swimmer.hpp"

using namespace ephyra;

namespace {

// Processor seconds: the work is single-threaded, and processor time is less disturbed than
// wall time by other jobs on a loaded machine.
double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

struct NaiveResult {
  double assembly = 0;       // building the monolithic triplets and matrix (s)
  double factorisation = 0;  // SparseLU analyzePattern + factorize (s)
  double solve = 0;          // one back-solve (s)
  double velocity_error = 0; // max |P x_naive - u_schur(X_i)| / max |u_schur(X_i)|
  double multiplier_error = 0;  // max |lambda_naive - lambda_schur| / max |lambda_schur|
  Eigen::Index size = 0;
  Eigen::Index factor_nonzeros = 0;
};

// The naive baseline, after a Schur step of `s` has been taken: the same linear problem of that
// step, the fluid step operator A (fluid.step_operator(), the matrix the Schur path factorises
// once) bordered by the interpolation rows P at the end-of-step point positions,
//     [ A  -P^T ] [ x      ]   [ b ]
//     [ P   0   ] [ lambda ] = [ V ],
// b the step's right-hand side without the point forces, V the beam velocities at the points.
// It is assembled, SparseLU-factorised (pattern analysis included: the pattern of P changes as
// the points move) and back-solved from scratch. It solves the fluid part only for the
// converged beam velocities: a real monolithic Newton would repeat this every iteration and also
// carry the beam block, so this under-states the naive cost.
template <class S>
NaiveResult naive_monolithic(S& s) {
  NaiveResult r;
  auto& fluid = s.fluid();
  const auto& points = s.points();
  const auto& beam = s.beam();
  const Vector& lambda = s.coupler().multipliers();
  const index_type n = fluid.num_dofs();
  const auto np = points.size();
  const index_type m = 2 * static_cast<index_type>(np);

  // right-hand side: the fluid's last rhs is b (the coupler solves the point forces apart)
  Vector rhs = Vector::Zero(n + m);
  Vector b = fluid.rhs();
  std::vector<Vector2> position(np), target(np);
  for (std::size_t i = 0; i < np; ++i) {
    const auto& p = points.point(i);
    position[i] = (1.0 - p.xi) * beam.node_position(p.node_a) + p.xi * beam.node_position(p.node_b);
    Vector2 v(0, 0);
    for (int c = 0; c < 2; ++c) {
      const double va = beam.is_constrained(3 * p.node_a + c) ? 0.0 : beam.node_velocity(p.node_a)[c];
      const double vb = beam.is_constrained(3 * p.node_b + c) ? 0.0 : beam.node_velocity(p.node_b)[c];
      v[c] = (1.0 - p.xi) * va + p.xi * vb;
    }
    target[i] = v;
  }
  rhs.head(n) = b;
  for (std::size_t i = 0; i < np; ++i) rhs.segment<2>(n + 2 * static_cast<index_type>(i)) = target[i];

  double t0 = cpu_seconds();
  const SparseMatrix& a = fluid.step_operator();
  std::vector<Triplet> trip;
  trip.reserve(static_cast<std::size_t>(a.nonZeros()) + 36 * np);
  for (int k = 0; k < a.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(a, k); it; ++it) trip.emplace_back(static_cast<int>(it.row()), static_cast<int>(it.col()), it.value());
  for (std::size_t i = 0; i < np; ++i) {
    const auto st = fluid.velocity_stencil(position[i]);
    const int row = static_cast<int>(n + 2 * static_cast<index_type>(i));
    for (std::size_t k = 0; k < 9; ++k) {
      const int dx = static_cast<int>(st.dof_x[k]), dy = static_cast<int>(st.dof_y[k]);
      trip.emplace_back(row, dx, st.weight[k]);
      trip.emplace_back(row + 1, dy, st.weight[k]);
      // -P^T only on free momentum rows, as fluid.add_point_force does
      if (!fluid.is_constrained(dx)) trip.emplace_back(dx, row, -st.weight[k]);
      if (!fluid.is_constrained(dy)) trip.emplace_back(dy, row + 1, -st.weight[k]);
    }
  }
  SparseMatrix k(n + m, n + m);
  k.setFromTriplets(trip.begin(), trip.end());
  k.makeCompressed();
  double t1 = cpu_seconds();
  Eigen::SparseLU<SparseMatrix, Eigen::COLAMDOrdering<int>> lu;
  lu.analyzePattern(k);
  lu.factorize(k);
  double t2 = cpu_seconds();
  if (lu.info() != Eigen::Success) throw SolverFailure("bench_swimmer: naive SparseLU failed", s.time(), s.step_count(), 0.0);
  const Vector y = lu.solve(rhs);
  double t3 = cpu_seconds();
  r.assembly = t1 - t0;
  r.factorisation = t2 - t1;
  r.solve = t3 - t2;
  r.size = n + m;
  r.factor_nonzeros = lu.nnzL() + lu.nnzU();

  double umax = 0, du = 0, lmax = 0, dl = 0;
  for (std::size_t i = 0; i < np; ++i) {
    const auto st = fluid.velocity_stencil(position[i]);
    Vector2 un(0, 0);
    for (std::size_t q = 0; q < 9; ++q) un += st.weight[q] * Vector2(y[st.dof_x[q]], y[st.dof_y[q]]);
    const Vector2 us = fluid.interpolate_velocity(position[i]);
    umax = std::max(umax, us.cwiseAbs().maxCoeff());
    du = std::max(du, (un - us).cwiseAbs().maxCoeff());
    const auto r2 = 2 * static_cast<index_type>(i);
    const Vector2 ls(lambda[r2], lambda[r2 + 1]), ln(y[n + r2], y[n + r2 + 1]);
    lmax = std::max(lmax, ls.cwiseAbs().maxCoeff());
    dl = std::max(dl, (ln - ls).cwiseAbs().maxCoeff());
  }
  r.velocity_error = umax > 0 ? du / umax : du;
  r.multiplier_error = lmax > 0 ? dl / lmax : dl;
  return r;
}

// Observer of the run: body position, speed and tip into preallocated arrays (no allocation).
struct Recorder {
  std::vector<double> body_y, body_v, tip_x;
  std::size_t count = 0;
  explicit Recorder(std::size_t n) : body_y(n), body_v(n), tip_x(n) {}
  template <class S>
  void operator()(const S& s, double) {
    if (count >= body_y.size()) return;
    body_y[count] = s.body_position().y();
    body_v[count] = s.body_velocity().y();
    tip_x[count] = s.tip_axis_distance();
    ++count;
  }
};

int validate() {
  presets::JellyfishbotParameters p;
  p.beam_elements = 20;
  p.fluid_fine_size = 0.1e-3;
  p.fluid_coarse_size = 0.5e-3;
  auto s = presets::jellyfishbot(p);
  std::cout << "validate: coarse jellyfishbot, " << p.beam_elements << " beam elements, " << s.fluid().num_dofs()
            << " fluid dofs, " << s.points().size() << " collocation points, dt = " << p.time_step * 1e3 << " ms\n";
  int failures = 0;
  const auto fail = [&](const std::string& what) {
    std::cout << "  FAIL: " << what << "\n";
    ++failures;
  };
  const double tolerance = p.coupling.tolerance;
  for (int n = 0; n < 4; ++n) {
    s.fluid().reset_solve_counters();
    const auto& d = s.step();
    const auto& c = s.fluid().factor().counters();
    std::cout << "  step " << d.step << " fluid passes: " << c.forward.count << " forward, " << c.partial.count
              << " restricted backward, " << c.sparse_forward.count << " sparse forward, " << c.backward.count
              << " backward, " << c.whole.count << " whole solves\n";
    // one split solve per step (one forward, one backward pass); whole solves only for new columns
    if (c.forward.count != 1 || c.backward.count != 1 || c.sparse_forward.count != 1 ||
        c.partial.count != static_cast<std::size_t>(d.iterations) + 1 || c.whole.count != d.new_columns)
      fail("fluid passes of the step: expected 1 forward, one restricted backward per Newton evaluation, 1 sparse "
           "forward, 1 backward and one whole solve per new column");
    std::cout << "  step " << d.step << ": " << d.iterations << " Newton iterations, " << d.fluid_solves
              << " fluid back-solves, " << d.new_columns << " new columns, relative constraint residual "
              << d.relative_constraint_residual << "\n";
    if (d.fluid_solves != 2 + static_cast<int>(d.new_columns))
      fail("fluid back-solves " + std::to_string(d.fluid_solves) + " != 2 + new columns " + std::to_string(d.new_columns));
    // the last fluid solve sees the converged multipliers: u(X) = V to the Newton tolerance
    if (!(d.relative_constraint_residual <= 10 * tolerance)) fail("constraint residual above 10 x Newton tolerance");
    const NaiveResult r = naive_monolithic(s);
    std::cout << "    naive monolithic (" << r.size << " unknowns): velocity at the points differs by "
              << r.velocity_error << " (relative), multipliers by " << r.multiplier_error << "\n";
    if (!(r.velocity_error <= 1e-8)) fail("naive and Schur velocities at the points differ by more than 1e-8");
    if (!(r.multiplier_error <= 1e-8)) fail("naive and Schur multipliers differ by more than 1e-8");
  }
  if (s.step_count() != 4) fail("step count");
  std::cout << (failures == 0 ? "validate: OK\n" : "validate: FAILED\n");
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

int run(long steps_requested, long cycles, long naive_steps, double fine_size) {
  presets::JellyfishbotParameters p;  // the reference: 100 beam elements, dt = 0.1 ms
  if (fine_size > 0) {  // another fluid grid, the coarse / fine ratio of the default kept
    p.fluid_coarse_size *= fine_size / p.fluid_fine_size;
    p.fluid_fine_size = fine_size;
  }
  const double c0 = cpu_seconds();
  const auto w0 = std::chrono::steady_clock::now();
  auto s = presets::jellyfishbot(p);
  const double construct = cpu_seconds() - c0;
  const auto& timings = s.fluid().setup_timings();
  const std::size_t per_cycle = s.steps_per_cycle();
  const std::size_t steps = cycles > 0 ? static_cast<std::size_t>(cycles) * per_cycle : static_cast<std::size_t>(steps_requested);
  const std::size_t reference_steps = 10 * per_cycle;
  std::cout << "bench_swimmer: reference jellyfishbot, half domain, " << p.beam_elements << " beam elements ("
            << p.beam_elements / 2 << " per lappet), dt = " << p.time_step * 1e3 << " ms, " << per_cycle
            << " steps per cycle\n"
            << "  fluid: " << s.fluid().num_dofs() << " dofs (" << s.fluid().grid().elements_x() << " x "
            << s.fluid().grid().elements_y() << " Q2Q1 elements), " << s.points().size()
            << " collocation points (" << s.points_per_lappet() << " per lappet)\n"
            << "set-up (processor time): fluid assembly " << timings.assembly << " s, factorisation "
            << timings.factorisation << " s (" << s.fluid().factor_nonzeros() << " factor nonzeros); whole preset "
            << construct << " s\n";

  // one fluid back-solve, measured on its own (warm: the factor in cache)
  Vector b = s.fluid().rhs(), x(s.fluid().num_dofs());
  const int reps = 10;
  double t0 = cpu_seconds();
  for (int k = 0; k < reps; ++k) s.fluid().solve(b, x);
  const double t_solve = (cpu_seconds() - t0) / reps;
  std::cout << "  one fluid back-solve, timed alone: " << t_solve * 1e3 << " ms\n";
  s.fluid().reset_solve_counters();

  Recorder rec(steps + 1);
  rec(s, s.time());
  double t_steps = 0, t_observer = 0, t_first = 0;
  long solves = 0, iterations = 0;
  std::size_t columns = 0, first_columns = 0, cache_bytes = 0;
  double worst_constraint = 0;
  for (std::size_t n = 0; n < steps; ++n) {
    t0 = cpu_seconds();
    const auto& d = s.step();
    const double t1 = cpu_seconds();
    rec(s, s.time());
    t_observer += cpu_seconds() - t1;
    const double dt_step = t1 - t0;
    t_steps += dt_step;
    if (n == 0) {
      t_first = dt_step;
      first_columns = d.new_columns;
    }
    solves += d.fluid_solves;
    iterations += d.iterations;
    columns += d.new_columns;
    cache_bytes = d.cache_bytes;
    worst_constraint = std::max(worst_constraint, d.relative_constraint_residual);
  }
  const double ns = static_cast<double>(steps);
  const double per_step = (t_steps + t_observer) / ns;
  // the fluid's passes, counted and timed (processor time) inside the loop by the factor
  const fluid::SolveCounters counters = s.fluid().factor().counters();
  const double memory = examples::read_bandwidth(std::size_t{1} << 30, 10);
  const double t_fluid = counters.forward.seconds + counters.partial.seconds + counters.sparse_forward.seconds +
                         counters.backward.seconds;
  const double t_whole = counters.whole.seconds;
  std::cout << std::fixed << std::setprecision(3);
  std::cout << "run: " << steps << " steps (t = " << s.time() * 1e3 << " ms), " << t_steps + t_observer
            << " s processor time; first step " << t_first << " s with " << first_columns << " influence columns\n"
            << "  per step (mean over the run, processor time; the fluid's passes timed inside the loop):\n"
            << "    total                 " << per_step * 1e3 << " ms\n";
  auto pass = [&](const char* what, const fluid::SolvePassCounter& c) {
    std::cout << "    " << what << std::setprecision(3) << c.seconds / ns * 1e3 << " ms, "
              << static_cast<double>(c.count) / ns << " per step";
    if (c.bytes > 0 && c.seconds > 0)
      std::cout << ", " << std::setprecision(1) << 1e-9 * c.bytes / c.seconds << " GB/s = " << std::setprecision(0)
                << 100.0 * c.bytes / c.seconds / memory << " % of the memory's read bandwidth";
    std::cout << std::setprecision(3) << "\n";
  };
  pass("  forward pass        ", counters.forward);
  pass("  restricted backward ", counters.partial);
  pass("  sparse forward      ", counters.sparse_forward);
  pass("  backward pass       ", counters.backward);
  std::cout << "    fluid split solve     " << t_fluid / ns * 1e3 << " ms (the four above)\n";
  pass("influence columns     ", counters.whole);
  std::cout << "                          (" << columns << " columns in all, " << static_cast<double>(columns) / ns
            << " per step; cache " << static_cast<double>(cache_bytes) / (1 << 20) << " MiB)\n"
            << "    coupled Newton/dense  " << std::max(0.0, t_steps - t_fluid - t_whole) / ns * 1e3
            << " ms (the rest of the step: beam, S, LDL^T, " << static_cast<double>(iterations) / ns
            << " iterations per step)\n"
            << "    observer/output       " << t_observer / ns * 1e3 << " ms\n"
            << "  memory read bandwidth of one core (1 GiB array sum): " << std::setprecision(1) << 1e-9 * memory
            << " GB/s; one full pass reads " << 1e-6 * static_cast<double>(s.fluid().factor().pass_bytes())
            << " MB of factor" << std::setprecision(3) << "\n"
            << "  fluid solves counted by the coupler: " << solves << " (2 per step + columns: "
            << 2 * static_cast<long>(steps) + static_cast<long>(columns) << "); worst relative constraint residual "
            << std::scientific << std::setprecision(2) << worst_constraint << std::fixed << std::setprecision(3)
            << "\n";
  const double rest = steps > 1 ? (t_steps + t_observer - t_first) / (ns - 1) : per_step;
  const double set_up = timings.assembly + timings.factorisation;
  double ten_cycles = 0;
  if (steps >= reference_steps) {
    ten_cycles = set_up + t_steps + t_observer;  // measured (beyond 10 cycles: the whole run)
    std::cout << "10-cycle reference: MEASURED " << ten_cycles << " s processor time (set-up + " << steps
              << " steps; wall " << std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count()
              << " s incl. the preset)\n";
  } else {
    ten_cycles = set_up + t_steps + t_observer + static_cast<double>(reference_steps - steps) * rest;
    std::cout << "10-cycle reference (" << reference_steps << " steps): PROJECTED " << ten_cycles
              << " s = set-up + this run + the remaining steps at " << rest * 1e3
              << " ms (mean after the first step), i.e. new influence columns keep coming at this run's rate (fewer once the cache covers the stroke)\n";
  }
  std::cout << "  target <= 120 s on one core: " << (ten_cycles <= 120.0 ? "MET" : "NOT MET") << "\n";

  if (naive_steps > 0) {
    double na = 0, nf = 0, nsv = 0, worst = 0;
    Eigen::Index size = 0, nnz = 0;
    for (long k = 0; k < naive_steps; ++k) {
      s.step();  // the Schur step (untimed) sets up the problem the naive solve repeats
      const NaiveResult r = naive_monolithic(s);
      na += r.assembly;
      nf += r.factorisation;
      nsv += r.solve;
      worst = std::max(worst, r.velocity_error);
      size = r.size;
      nnz = r.factor_nonzeros;
    }
    const double nn = static_cast<double>(naive_steps);
    const double naive = (na + nf + nsv) / nn;
    std::cout << "naive monolithic, " << naive_steps << " steps: [A -P^T; P 0] (" << size
              << " unknowns) assembled, SparseLU(COLAMD)-factorised (" << nnz
              << " factor nonzeros) and back-solved once per step, fluid part only (no beam block, one solve per "
                 "step instead of one per Newton iteration: a lower bound of the naive cost)\n"
              << "  per step: assembly " << na / nn * 1e3 << " ms, factorisation " << nf / nn * 1e3 << " ms, solve "
              << nsv / nn * 1e3 << " ms, total " << naive * 1e3 << " ms; worst relative velocity mismatch at the "
              << "points vs the Schur path " << std::scientific << std::setprecision(2) << worst << std::fixed
              << std::setprecision(3) << "\n"
              << "  ratio naive / ephyra per step: " << naive / per_step << " (against the run's mean incl. the "
              << "first step), " << naive / rest << " (against the steps after the first)\n"
              << "  target >= 20x: " << (naive / per_step >= 20.0 ? "MET" : "NOT MET") << "\n";
  }
  return EXIT_SUCCESS;
}

// ---- the accuracy-cost table: the preset's profiles, each run for whole cycles -----------------

struct ProfileRow {
  const char* name;
  presets::JellyfishbotParameters parameters;
};

struct ProfileResult {
  double speed = 0;  // c over the last cycle (m/s)
  long long unknowns = 0;
  std::size_t steps = 0;
  double full_solves_per_step = 0;  // full forward passes (one per split solve) + whole solves (columns)
  double cpu = 0, wall = 0;         // s: set-up included
};

template <class Integrator>
ProfileResult run_profile(const presets::JellyfishbotParameters& p, Integrator integrator, long cycles) {
  ProfileResult r;
  const double c0 = cpu_seconds();
  const auto w0 = std::chrono::steady_clock::now();
  auto s = presets::jellyfishbot(p, std::move(integrator));
  s.fluid().reset_solve_counters();
  const std::size_t per_cycle = s.steps_per_cycle();
  s.integrate(static_cast<std::size_t>(cycles - 1) * per_cycle);
  const double y0 = s.body_position().y();
  s.integrate(per_cycle);
  r.speed = (s.body_position().y() - y0) * p.actuation_frequency;
  r.cpu = cpu_seconds() - c0;
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  r.unknowns = static_cast<long long>(s.fluid().num_dofs());
  r.steps = s.step_count();
  const fluid::SolveCounters& c = s.fluid().factor().counters();
  r.full_solves_per_step = static_cast<double>(c.forward.count + c.whole.count) / static_cast<double>(r.steps);
  return r;
}

// Each profile of presets/jellyfishbot.hpp for `cycles` cycles (10 by default: 2 s simulated at
// 5 Hz, the targets' unit): c over the last cycle against `reference` (m/s; 0: the paper row's),
// full back-solves per step, processor and wall time.
int accuracy_table(long cycles, double reference) {
  presets::JellyfishbotParameters paper, fast, coarse;
  presets::make_paper(paper);
  presets::make_fast(fast);
  presets::make_coarse(coarse);
  const std::vector<ProfileRow> rows = {{"paper", paper}, {"fast", fast}, {"coarse", coarse}};
  std::vector<ProfileResult> results;
  std::cout << "accuracy-cost table: " << cycles << " cycles per profile (" << cycles / paper.actuation_frequency
            << " s simulated), c over the last cycle\n";
  for (const ProfileRow& row : rows) {
    std::cerr << "[profile " << row.name << "] " << row.parameters.beam_elements << " beam elements, dt = "
              << row.parameters.time_step * 1e3 << " ms, " << row.parameters.fluid_fine_size * 1e3 << " mm fluid elements, "
              << presets::integrator_name(row.parameters) << "\n";
    results.push_back(presets::with_integrator(row.parameters, [&](auto integrator) {
      return run_profile(row.parameters, std::move(integrator), cycles);
    }));
    std::cerr << "[profile " << row.name << "] c = " << results.back().speed * 1e3 << " mm/s, " << results.back().cpu
              << " s processor time\n";
  }
  const double c_ref = reference > 0 ? reference : results.front().speed;
  std::cout << "\n| profile | beam elements | dt (ms) | fluid element (mm) | fluid unknowns | integrator | c (mm/s) | error vs "
            << (reference > 0 ? "reference" : "paper") << " | full back-solves per step | processor s | wall s | "
            << "simulated / wall |\n|---|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ProfileRow& row = rows[i];
    const ProfileResult& r = results[i];
    std::cout << std::setprecision(4) << "| " << row.name << " | " << row.parameters.beam_elements << " | "
              << row.parameters.time_step * 1e3 << " | " << row.parameters.fluid_fine_size * 1e3 << " | " << r.unknowns
              << " | " << presets::integrator_name(row.parameters) << " | " << r.speed * 1e3 << " | " << std::showpos
              << std::fixed << std::setprecision(2) << 100 * (r.speed - c_ref) / c_ref << " %" << std::noshowpos
              << " | " << r.full_solves_per_step << " | " << std::setprecision(1) << r.cpu << " | " << r.wall << " | "
              << std::setprecision(4) << static_cast<double>(cycles) / paper.actuation_frequency / r.wall << " |\n"
              << std::defaultfloat;
  }
  if (reference > 0) std::cout << "reference c = " << reference * 1e3 << " mm/s (--reference-speed)\n";
  std::cout << "targets, 10 cycles on one core: paper <= 60 s, fast <= 10 s within 1 %, real time (simulated / wall >= 1)\n";
  return EXIT_SUCCESS;
}

void print_help() {
  std::cout << "bench_swimmer: cost of the reference jellyfishbot (100 beam elements, dt = 0.1 ms, half domain)\n"
               "  --steps N        coupled steps to time instead of whole cycles (the rest of 10 cycles is projected)\n"
               "  --cycles C       time C whole cycles (default 1 = 2000 steps; --cycles 10: the full reference, measured)\n"
               "  --naive-steps M  steps of the naive monolithic refactorisation to time (default 10; 0: skip)\n"
               "  --fine-size H    fluid element size at the swimmer in micrometres (default: the preset's)\n"
               "  --validate       coarse smoke run: solve counts, constraint residual, naive == Schur\n"
               "  --table          the accuracy-cost table of the preset's profiles (paper, fast, coarse), --cycles\n"
               "                   each (default 10 here)\n"
               "  --reference-speed C  the table's errors against c = C mm/s (e.g. an extrapolated value)\n"
               "  --help           this text\n";
}

long parse(const char* name, const char* value) {
  char* end = nullptr;
  const long v = value ? std::strtol(value, &end, 10) : -1;
  if (!value || *end != '\0' || v < 0) throw InvalidParameter(std::string("bench_swimmer ") + name + " = " +
                                                              (value ? value : "(missing)") + ": must be an integer >= 0");
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    long steps = 0, cycles = 1, naive = 10, fine_um = 0;
    bool table = false, cycles_given = false;
    double reference = 0;
    for (int i = 1; i < argc; ++i) {
      if (!std::strcmp(argv[i], "--help")) {
        print_help();
        return EXIT_SUCCESS;
      }
      if (!std::strcmp(argv[i], "--validate")) return validate();
      if (!std::strcmp(argv[i], "--steps")) {
        steps = parse("--steps", i + 1 < argc ? argv[++i] : nullptr);
        cycles = 0;
      } else if (!std::strcmp(argv[i], "--cycles")) {
        cycles = parse("--cycles", i + 1 < argc ? argv[++i] : nullptr);
        steps = 0;
        cycles_given = true;
      } else if (!std::strcmp(argv[i], "--table")) {
        table = true;
      } else if (!std::strcmp(argv[i], "--reference-speed")) {
        const char* v = i + 1 < argc ? argv[++i] : nullptr;
        char* end = nullptr;
        reference = v ? std::strtod(v, &end) * 1e-3 : -1;
        if (!v || *end != '\0' || !(reference > 0))
          throw InvalidParameter(std::string("bench_swimmer --reference-speed = ") + (v ? v : "(missing)") +
                                 ": must be a speed > 0 in mm/s");
      } else if (!std::strcmp(argv[i], "--fine-size")) {
        fine_um = parse("--fine-size", i + 1 < argc ? argv[++i] : nullptr);
        if (fine_um < 5 || fine_um > 500)
          throw InvalidParameter("bench_swimmer --fine-size = " + std::to_string(fine_um) + " um: must be in [5, 500]");
      } else if (!std::strcmp(argv[i], "--naive-steps")) {
        naive = parse("--naive-steps", i + 1 < argc ? argv[++i] : nullptr);
      } else {
        std::cerr << "bench_swimmer: unknown option " << argv[i] << "\n";
        print_help();
        return EXIT_FAILURE;
      }
    }
    if (table) {
      if (cycles < 1) throw InvalidParameter("bench_swimmer --table --cycles = 0: must be >= 1");
      return accuracy_table(cycles_given ? cycles : 10, reference);
    }
    if (steps < 1 && cycles < 1) throw InvalidParameter("bench_swimmer --steps / --cycles = 0: must be >= 1");
    return run(steps, cycles, naive, 1e-6 * static_cast<double>(fine_um));
  } catch (const std::exception& e) {
    std::cerr << "bench_swimmer: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
