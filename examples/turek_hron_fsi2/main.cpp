// turek_hron_fsi2: the FSI2 test of the fluid-structure benchmark of Turek & Hron (2006),
// "Proposal for numerical benchmarking of fluid-structure interaction between an elastic object
// and laminar incompressible flow" (in Bungartz & Schaefer (eds.), Fluid-Structure Interaction,
// LNCSE 53, Springer, pp. 371-385): FSI1's channel, cylinder and elastic flag
// (examples/turek_hron_fsi1) with a flag ten times as dense and a flow five times as fast
// (Re = 100). The flag starts to flutter by itself and settles into a periodic swing of large
// amplitude (about 0.08 m at the tip, a quarter of its length); measured are the mean, the
// amplitude and the frequency of point A's displacement and of the force on cylinder + flag.
//
// The same parts as FSI1 (examples/common/turek_hron.hpp): the Taylor-Hood fluid on the CFD1
// grid, the flag as a clamped corotational beam in plane strain held to the fluid by the points
// of its outline (faces and free end, off the centreline), the cylinder's points at rest, one
// coupling::LagrangeMultiplierCoupling for all of them. Here the time integrator is second order
// (time::GeneralizedAlpha) and the run goes on until the swing repeats itself.
//
//   turek_hron_fsi2                     fine element size h = 0.01 m near the body
//   turek_hron_fsi2 --fine-size 0.02    another h (m)
//   turek_hron_fsi2 --start-from 0.02   the coarser grid's periodic state first, then continue on h from there
//   turek_hron_fsi2 --output DIR        history.csv (t, tip displacement, drag, lift, as it goes) and summary.csv
//   turek_hron_fsi2 --validate          the coarse grid, the flutter's onset and frequency (CTest)
//   turek_hron_fsi2 --help
//
// Results and the grid table: examples/turek_hron_fsi2/README.md.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "../common/command_line.hpp"
#include "../common/turek_hron.hpp"
#include "ephyra/errors.hpp"
#include "ephyra/io.hpp"
#include "ephyra/time.hpp"

namespace {

using namespace ephyra;
using namespace examples::turek_hron;  // the domain, fluid, grid, flag and outline of the benchmark

// FSI2 (Turek & Hron 2006, the table of the FSI tests' parameters): the flag's density ten times
// FSI1's, rho_s = 1e4 kg/m^3, nu_s = 0.4, mu_s = 0.5e6 Pa (E = 1.4e6 Pa); the fluid as before,
// rho_f = 1e3 kg/m^3, nu_f = 1e-3 m^2/s; the mean inflow U = 1 m/s (Re = 100), ramped over 2 s.
constexpr FlagMaterial solid{1.0e4, 0.4, 0.5e6};
constexpr double fsi2_inflow = 1.0;  // m/s

// Published FSI2 values: Turek & Hron (2006), table "Results for FSI2" (finite elements on grids
// fitted to the deforming body, their finest level), as mean +- amplitude [frequency] over the
// periodic state, the amplitude (max - min) / 2: point A's displacement (m) and the force on
// cylinder + flag (N/m).
enum Quantity { ux = 0, uy, drag, lift, quantities };
constexpr const char* quantity_name[quantities] = {"u_x", "u_y", "drag", "lift"};
constexpr double reference_mean[quantities] = {-1.4580e-2, 1.2300e-3, 2.0883e2, 8.80e-1};
constexpr double reference_amplitude[quantities] = {1.2440e-2, 8.0600e-2, 7.3750e1, 2.3420e2};
constexpr double reference_frequency[quantities] = {3.8, 2.0, 3.8, 2.0};

// The time step: dt = h / (20 m/s), a Courant number U dt / h_min of 0.1 at the fastest fluid
// near the body (about 2.1 m/s at U = 1 m/s). Measured: dt = 1e-3 s runs on h = 0.02 m, while a
// Courant number of 0.2 (FSI1's, at Re = 20) blows up at Re = 100 on h = 0.02 m (dt = 2e-3 s, at
// t = 2.0 s) and on h = 0.01 m (dt = 1e-3 s, at t = 3.2 s). The other bound of explicit
// convection, dt U^2 / (2 nu) <= 1 (fluid::TaylorHoodParameters::convective_limit), does not
// decide it: at 2.2 the first runs and the last does not.
double fsi2_dt(double h) { return 0.05 * h; }
// The guard stops a step past 4 on either number: above the 2.2 that dt U^2 / (2 nu) reaches on
// h = 0.02 m, and crossed by both blow-ups above before anything overflowed.
constexpr double fsi2_convective_limit = 4.0;

struct Options {
  double fine_size = 0.01;     // h: element size in the box around the body (m)
  double dt = 0;               // time step (s); 0: fsi2_dt(h)
  double max_time = 40.0;      // give up if not periodic by then (s)
  double tolerance = 2e-3;     // periodic: period and u_y amplitude of the last cycles agree to this, relative
  int window = 3;              // cycles over which the results are taken
  double rho_infinity = 0.8;   // of time::GeneralizedAlpha
  double newmark_gamma = 0;    // > 0: Newmark with this gamma and beta = gamma / 2 instead
  double convective_limit = fsi2_convective_limit;  // the fluid's convective guard (0: off)
  double start_from = 0;       // > 0: run this coarser grid (h, m; its own dt) to its periodic state first and continue from there
  Vector2 grid_shift = Vector2::Zero();  // the refined box moved by this many h in x and in y
  Vector2 start_shift = Vector2::Zero();  // the same for the grid of --start-from
  std::filesystem::path output{};
  bool study = false;
  bool validate = false;
  bool help = false;
};

struct Result : FlagRunStats {
  std::string integrator;
  double started_from = 0;          // > 0: continued from this grid's periodic state (h, m)
  double start_time = 0;            // from this time (s)
  FlagState state{};                // at the end
  std::vector<PeriodicWatch::Cycle> cycles;
  PeriodicWatch::Window window{};   // over the last cycles: u_x, u_y, drag, lift
  bool periodic = false;
  double seconds = 0;               // wall time

  [[nodiscard]] bool measured() const { return window.cycles > 0; }
  // The mean's error relative to the published mean for u_x and drag; for u_y and lift, whose
  // published means are nearly zero (1.5 % and 0.4 % of their amplitudes), relative to the
  // published amplitude.
  [[nodiscard]] double mean_error(int q) const {
    const double scale = (q == uy || q == lift) ? reference_amplitude[q] : std::abs(reference_mean[q]);
    return (window.mean[static_cast<std::size_t>(q)] - reference_mean[q]) / scale;
  }
  [[nodiscard]] double amplitude_error(int q) const {
    return (window.amplitude[static_cast<std::size_t>(q)] - reference_amplitude[q]) / reference_amplitude[q];
  }
  [[nodiscard]] double frequency_error(int q) const {
    return (window.frequency[static_cast<std::size_t>(q)] - reference_frequency[q]) / reference_frequency[q];
  }
};

// Marches `sim` until the swing of u_y repeats itself (PeriodicWatch::settled) or the time limit;
// fills r's results.
template <class Run>
void march(const Options& o, Run& sim, Result& r, const std::chrono::steady_clock::time_point& wall0) {
  // Cycles of u_y from maximum to maximum, swings of 1e-5 m and more (1e-4 of the published
  // amplitude; the flutter is visible from about 1e-4 m on).
  PeriodicWatch watch(1e-5);
  const double dt = sim.stats().dt, tol_t = 1e-9 * dt;
  double next_report = std::floor(sim.time() + tol_t) + 1.0;
  for (;;) {
    const FlagState s = sim.step();
    const Vector2 T = s.total();
    r.state = s;
    if (watch.add(s.t, {s.tip.y(), s.tip.x(), T.x(), T.y()})) {
      const PeriodicWatch::Cycle& c = watch.cycles().back();
      std::printf("  cycle %zu from t = %.4f s: period %.5f s (%.4f Hz), u_y amplitude %.5e m\n", watch.cycles().size(),
                  c.start, c.period, 1 / c.period, c.amplitude);
      if (watch.settled(o.window, o.tolerance)) {
        r.periodic = true;
        break;
      }
    }
    if (s.t >= next_report - tol_t) {
      std::printf("  t = %5.1f s: u_x %+.4e, u_y %+.4e m, drag %9.3f, lift %+9.3f N/m; so far at most %d Newton iterations, "
                  "Courant number %.3f, %.0f s wall\n",
                  s.t, s.tip.x(), s.tip.y(), T.x(), T.y(), sim.stats().max_iterations, sim.stats().courant,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count());
      next_report += 1.0;
    }
    if (s.t >= o.max_time - tol_t) break;
  }
  static_cast<FlagRunStats&>(r) = sim.stats();
  r.cycles = watch.cycles();
  // the watch's order is u_y first; the result's u_x, u_y, drag, lift
  r.window = watch.window(o.window);
  if (r.window.cycles > 0)
    for (auto* v : {&r.window.mean, &r.window.amplitude, &r.window.frequency}) std::swap((*v)[0], (*v)[1]);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
}

void print_result(const Result& r);

template <class Integrator>
Result run_with(const Options& o, const Integrator& integrator, const std::string& name, const std::filesystem::path& output) {
  const auto wall0 = std::chrono::steady_clock::now();
  // The points sweep a region some 16 elements high at h = 0.01 m: the influence columns of the
  // elements they visit are kept (a few thousand; no limit) and reused every cycle.
  coupling::CouplingOptions copt;
  copt.max_cached_columns = 0;
  const auto make = [&](double h, const Vector2& shift, double dt, const std::filesystem::path& out) {
    return std::make_unique<FlagRun<Integrator>>("FSI2", h, shift, fsi2_inflow, o.convective_limit, flag_section(solid),
                                                 integrator, dt, copt, out);
  };
  std::unique_ptr<FlagRun<Integrator>> start;
  Result first;
  if (o.start_from > 0) {  // the periodic state of the coarser grid first
    first.integrator = name;
    std::printf("from rest on h = %g m:\n", o.start_from);
    start = make(o.start_from, o.start_shift, fsi2_dt(o.start_from), grid_folder(output, o.start_from));
    march(o, *start, first, wall0);
    print_result(first);
    if (!first.periodic) throw SolverFailure("--start-from: no periodic state on the coarser grid by --max-time", first.state.t, first.steps, 0.0);
  }
  Result r;
  r.integrator = name;
  r.started_from = o.start_from;
  const auto sim = make(o.fine_size, o.grid_shift, o.dt > 0 ? o.dt : fsi2_dt(o.fine_size), output);
  if (start) {
    sim->continue_from(*start);
    start.reset();
    std::printf("continued on h = %g m from t = %.4f s\n", o.fine_size, sim->time());
  }
  std::printf("  integrator %s\n", name.c_str());
  march(o, *sim, r, wall0);
  r.start_time = first.state.t;
  return r;
}

Result run(const Options& o, const std::filesystem::path& output) {
  if (o.newmark_gamma > 0) {
    const double g = o.newmark_gamma;
    char name[64];
    std::snprintf(name, sizeof name, "Newmark(gamma %g, beta %g)", g, 0.5 * g);
    return run_with(o, time::Newmark(time::NewmarkParameters{g, 0.5 * g}), name, output);
  }
  char name[64];
  std::snprintf(name, sizeof name, "GeneralizedAlpha(rho_inf %g)", o.rho_infinity);
  return run_with(o, time::GeneralizedAlpha(time::GeneralizedAlphaParameters{o.rho_infinity}), name, output);
}

void print_result(const Result& r) {
  std::printf("h = %g m, dt = %g s, %s: %lld unknowns, %zu points, %zu steps to t = %.3f s (%s, %zu cycles), %.0f s wall\n",
              r.h, r.dt, r.integrator.c_str(), static_cast<long long>(r.unknowns), r.points, r.steps, r.state.t,
              r.periodic ? "periodic" : "NOT periodic", r.cycles.size(), r.seconds);
  std::printf("  largest Courant number %.3f, constraint residual %.1e, at most %d Newton iterations per step\n", r.courant,
              r.constraint, r.max_iterations);
  if (!r.measured()) {
    std::printf("  no complete cycle of u_y\n");
    return;
  }
  std::printf("  over the %d cycles from t = %.4f to %.4f s (u_y at %.4f Hz); mean +- amplitude [frequency]:\n", r.window.cycles,
              r.window.start, r.window.end, r.window.fundamental);
  for (int q = 0; q < quantities; ++q) {
    const auto k = static_cast<std::size_t>(q);
    std::printf("  %-4s %+.4e +- %.4e [%.3f Hz]  published %+.4e +- %.4e [%.1f]  errors %+.2f %% (mean%s), %+.2f %%, %+.2f %%\n",
                quantity_name[q], r.window.mean[k], r.window.amplitude[k], r.window.frequency[k], reference_mean[q],
                reference_amplitude[q], reference_frequency[q], 100 * r.mean_error(q),
                (q == uy || q == lift) ? " / amplitude" : "", 100 * r.amplitude_error(q), 100 * r.frequency_error(q));
  }
}

void write_summary(const std::filesystem::path& dir, const std::vector<Result>& rows) {
  if (dir.empty()) return;
  std::filesystem::create_directories(dir);
  std::vector<std::string> header{"h", "grid_shift_x", "grid_shift_y", "dt", "unknowns", "beam_elements", "points", "steps",
                                  "t_end", "periodic", "cycles", "window_start", "window_end"};
  for (const char* q : quantity_name)
    for (const char* what : {"_mean", "_mean_error", "_amplitude", "_amplitude_error", "_frequency", "_frequency_error"})
      header.push_back(std::string(q) + what);
  header.insert(header.end(), {"constraint", "courant", "wall_seconds"});
  io::CsvWriter out(dir / "summary.csv", header);
  out.write_comment("Turek & Hron (2006) FSI2: published u_x -1.4580e-2 +- 1.2440e-2 m [3.8 Hz], u_y 1.2300e-3 +- 8.0600e-2 m "
                    "[2.0], drag 2.0883e2 +- 7.3750e1 N/m [3.8], lift 8.80e-1 +- 2.3420e2 N/m [2.0]; errors relative "
                    "(the means of u_y and lift to the published amplitude); empty: no complete cycle");
  for (const Result& r : rows) {
    std::vector<double> row{r.h, r.shift.x(), r.shift.y(), r.dt, static_cast<double>(r.unknowns),
                            static_cast<double>(r.beam_elements), static_cast<double>(r.points), static_cast<double>(r.steps),
                            r.state.t, r.periodic ? 1.0 : 0.0, static_cast<double>(r.cycles.size()), r.window.start,
                            r.window.end};
    for (int q = 0; q < quantities; ++q) {
      const auto k = static_cast<std::size_t>(q);
      if (r.measured())
        row.insert(row.end(), {r.window.mean[k], r.mean_error(q), r.window.amplitude[k], r.amplitude_error(q),
                               r.window.frequency[k], r.frequency_error(q)});
      else
        row.insert(row.end(), 6, std::nan(""));
    }
    row.insert(row.end(), {r.constraint, r.courant, r.seconds});
    out.write_row(row);
  }
}

void print_table(const std::vector<Result>& rows) {
  std::printf("\n| h (m) | unknowns | dt (s) | u_x mean / ampl. / freq. | u_y mean* / ampl. / freq. | drag mean / ampl. / freq. | "
              "lift mean* / ampl. / freq. | t_end (s) | wall (s) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|\n");
  for (const Result& r : rows) {
    std::printf("| %g | %lld | %g |", r.h, static_cast<long long>(r.unknowns), r.dt);
    for (int q = 0; q < quantities; ++q) {
      if (r.measured())
        std::printf(" %+.1f / %+.1f / %+.1f %% |", 100 * r.mean_error(q), 100 * r.amplitude_error(q), 100 * r.frequency_error(q));
      else
        std::printf(" - |");
    }
    std::printf(" %.2f%s | %.0f |\n", r.state.t, r.periodic ? "" : " (not periodic)", r.seconds);
  }
}

// --validate: the coarse grid h = 0.02 m from rest to t = 5 s (5000 steps, 25-30 s), the
// onset of the flutter. After the ramp the flag sits bent by about 2e-3 m and begins to swing
// about that; the checks ask that the swing be the FSI2 flutter, not a response to the start:
// - at least four cycles of u_y after the ramp (t > 2 s), each of amplitude larger than the one
//   before: it grows by itself from a swing of about 1e-4 m (negative damping); the flag's own
//   damping and the viscous fluid make a response to the ramp decay instead;
// - the frequency of the last two cycles within 10 % of the published 2.0 Hz: the flag's second
//   bending mode. Clamped-free in plane strain, rho_s A = 200 kg/m, EI = 1.11 N m^2, L = 0.351 m,
//   the flag's modes in vacuum are at 0.34, 2.12 and 5.9 Hz (the fluid's added mass and the
//   drag's tension along the flag shift them); 10 % around 2.0 Hz takes in the second and none
//   of its neighbours, which lie a factor of 3 and more away. A rigid flag's wake sets no
//   frequency: at Re = 100 it is steady (Turek & Hron's CFD2);
// - the constraint u(X_i) = V_i held to 1e-9 of the velocity scale throughout.
int validate(const Options& base) {
  Checks check;
  Options o = base;
  o.fine_size = 0.02;
  o.max_time = 5.0;
  const Result r = run(o, grid_folder(base.output, o.fine_size));
  print_result(r);
  write_summary(base.output, {r});
  std::vector<PeriodicWatch::Cycle> after;  // the cycles that begin after the ramp
  for (const auto& c : r.cycles)
    if (c.start > ramp_time) after.push_back(c);
  bool growing = after.size() >= 4;
  for (std::size_t k = 1; k < after.size(); ++k) growing = growing && after[k].amplitude > after[k - 1].amplitude;
  std::printf("cycles after the ramp (start s, period s, u_y amplitude m):");
  for (const auto& c : after) std::printf(" (%.3f, %.4f, %.3e)", c.start, c.period, c.amplitude);
  double frequency = 0;
  if (after.size() >= 2) frequency = 2 / (after.back().start + after.back().period - after[after.size() - 2].start);
  std::printf("\n  frequency of the last two cycles %.4f Hz\nchecks:\n", frequency);
  check(growing, "at least four cycles of u_y after the ramp, each larger than the one before (self-excited)");
  check(std::abs(frequency - reference_frequency[uy]) < 0.1 * reference_frequency[uy],
        "frequency of u_y within 10 % of 2.0 Hz (the flag's second bending mode)");
  check(r.constraint < 1e-9, "constraint u(X_i) = V_i held to 1e-9 relative");
  return check.exit_code();
}

void print_help() {
  std::printf("turek_hron_fsi2: Turek & Hron (2006) FSI2, Re = 100 past a rigid cylinder with a heavy elastic flag that flutters\n");
  print_common_help();
  std::printf(
      "                  (FSI2: --dt defaults to H / (20 m/s), --max-time to 40 s)\n"
      "  --tolerance F   periodic when period and u_y amplitude of the last cycles agree to F (default 2e-3)\n"
      "  --window N      cycles the results are taken over (default 3)\n"
      "  --rho-infinity R  generalized-alpha's high-frequency spectral radius (default 0.8)\n"
      "  --newmark-gamma G  Newmark with gamma G, beta G / 2 instead (G = 1: FSI1's integrator; 0.5: the trapezoidal rule)\n"
      "  --convective-limit C  the fluid's convective guard (default 4; 0: off)\n"
      "  --start-from H0 run the coarser grid H0 from rest to its periodic state first, then continue on H from\n"
      "                  there (the fluid and the flag interpolated onto the finer grid): a shorter way in;\n"
      "                  H0 takes its own step, --dt is H's\n"
      "  --start-grid-shift F  the grid shift of H0 (default 0; --grid-shift is H's)\n"
      "  --study         the grids H = 0.02, 0.01, 0.005 m and their table\n"
      "  --output DIR    write history.csv (per grid in DIR/h<H> for --study and --validate) and summary.csv\n"
      "  --validate      H = 0.02 m to t = 5 s, the flutter's onset, with checks; exit code 0 when they pass\n");
}

Options parse(int argc, char** argv) {
  Options o;
  examples::OptionReader in(argc, argv);
  while (in.next()) {
    if (read_common_option(in, o)) continue;
    if (in.name() == "--tolerance") o.tolerance = in.number();
    else if (in.name() == "--window") o.window = in.integer(1, 20);
    else if (in.name() == "--rho-infinity") o.rho_infinity = in.number();
    else if (in.name() == "--newmark-gamma") o.newmark_gamma = in.number();
    else if (in.name() == "--convective-limit") o.convective_limit = in.number();
    else if (in.name() == "--start-from") o.start_from = in.number();
    else if (in.name() == "--start-grid-shift") o.start_shift.setConstant(in.number());
    else throw InvalidParameter(in.argument() + ": unknown option (see --help)");
  }
  check_common_options(o);
  require_in_range("--tolerance", o.tolerance, 1e-6, 0.1);
  require_in_range("--rho-infinity", o.rho_infinity, 0.0, 1.0);
  if (o.newmark_gamma != 0) require_in_range("--newmark-gamma", o.newmark_gamma, 0.5, 1.0);
  require_in_range("--convective-limit", o.convective_limit, 0.0, 100.0);
  if (o.start_from != 0) {
    require_in_range("--start-from", o.start_from, o.fine_size, 0.04);
    require_in_range("--start-grid-shift", o.start_shift.x(), -1.0, 1.0);
    if (o.validate || o.study) throw InvalidParameter("--start-from goes with one run, not --validate or --study");
  }
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  return ephyra::examples::turek_hron::program_main(
      ephyra::examples::turek_hron::ProgramParts<Options, Result>{
          "turek_hron_fsi2", parse, print_help, validate, run, [](const Result& r) { return r.periodic; }, print_result, print_table,
          write_summary, {0.02, 0.01, 0.005}},
      argc, argv);
}
