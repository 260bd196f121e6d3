// turek_hron_fsi1: the FSI1 test of the fluid-structure benchmark of Turek & Hron (2006),
// "Proposal for numerical benchmarking of fluid-structure interaction between an elastic object
// and laminar incompressible flow" (in Bungartz & Schaefer (eds.), Fluid-Structure Interaction,
// LNCSE 53, Springer, pp. 371-385): the channel, cylinder and flag of the CFD1 test
// (examples/turek_hron_cfd1), with the flag elastic. At Re = 20 the flag bends a little in the
// steady flow; measured are the displacement of its tip and the force of the fluid on
// cylinder + flag.
//
// Built from the library's parts only: the Taylor-Hood fluid on the CFD1 grid; the flag as a
// corotational beam (beam::BeamStructure<beam::CorotationalBeam>) clamped at its root on the
// cylinder, with the plane-strain modulus of a plate long out of plane (beam::PlaneState::strain);
// the body as ONE immersed point set of two groups: the cylinder's circle as prescribed points at
// rest, and the flag's outline (both faces and the free end) as solved points off the beam's
// centreline that turn with its cross-sections (ImmersedPointSet::add_beam_point with an offset).
// coupling::LagrangeMultiplierCoupling holds the fluid to all of them and returns the point
// forces to the beam; the steady state is reached by marching in time.
//
//   turek_hron_fsi1                     fine element size h = 0.01 m near the body
//   turek_hron_fsi1 --fine-size 0.005   another h (m)
//   turek_hron_fsi1 --study             the grids of the results page, h = 0.02, 0.01, 0.005 m
//   turek_hron_fsi1 --output DIR        history.csv (t, tip displacement, drag, lift) and summary.csv
//   turek_hron_fsi1 --validate          the coarse grid, checks, exit code (CTest)
//   turek_hron_fsi1 --help
//
// Results and the grid table: examples/turek_hron_fsi1/README.md.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "../common/command_line.hpp"
#include "../common/turek_hron.hpp"
#include "ephyra/errors.hpp"
#include "ephyra/fluid.hpp"
#include "ephyra/io.hpp"
#include "ephyra/time.hpp"

namespace {

using namespace ephyra;
using namespace examples::turek_hron;  // the domain, fluid, grid and outline of the benchmark

// The flag's material in FSI1 (Turek & Hron 2006): rho_s = 1000 kg/m^3, nu_s = 0.4,
// mu_s = 0.5e6 Pa, so E = 2 mu_s (1 + nu_s) = 1.4e6 Pa.
constexpr FlagMaterial solid{1000.0, 0.4, 0.5e6};

// Published FSI1 values: Turek & Hron (2006), table "Results for FSI1" (finite elements on grids
// fitted to the deforming body, the values of their finest level): the displacement of point A,
// the centre of the flag's free end (initially (0.6, 0.2) m), and the force on cylinder + flag.
constexpr double reference_ux = 0.0227e-3;   // m
constexpr double reference_uy = 0.8209e-3;   // m
constexpr double reference_drag = 14.295;    // N/m
constexpr double reference_lift = 0.7638;    // N/m

struct Options {
  double fine_size = 0.01;     // h: element size in the box around the body (m)
  double dt = 0;               // time step (s); 0: chosen from h
  double max_time = 60.0;      // give up if not steady by then (s)
  double tolerance = 1e-5;     // steady: drag, lift and u_y change less than this, relative, per unit time
  double stiffening = 1.0;     // the flag's Young's modulus times this (1: FSI1; large: CFD1's rigid flag)
  Vector2 grid_shift = Vector2::Zero();  // the refined box moved by this many h in x and in y
  std::filesystem::path output{};
  bool study = false;
  bool validate = false;
  bool help = false;
};

using State = FlagState;

struct Result : FlagRunStats {
  State state{};
  double change = 1;    // largest relative change of drag, lift or u_y over the last unit of time
  bool steady = false;
  double seconds = 0;   // wall time
  double slip = 0;      // largest |u| / U halfway between neighbouring cylinder points, at the end

  [[nodiscard]] double ux_error() const { return (state.tip.x() - reference_ux) / reference_ux; }
  [[nodiscard]] double uy_error() const { return (state.tip.y() - reference_uy) / reference_uy; }
  [[nodiscard]] double drag_error() const { return (state.total().x() - reference_drag) / reference_drag; }
  [[nodiscard]] double lift_error() const { return (state.total().y() - reference_lift) / reference_lift; }
};

Result run(const Options& o, const std::filesystem::path& output) {
  const auto wall0 = std::chrono::steady_clock::now();
  Result r;
  // Newmark with gamma = 1, beta = 1/2 (time::Newmark's default) for fluid and beam: dissipative,
  // first order. The steady state is the aim, and the damping of the beam's high modes (and of
  // the flag's first one, slowly) only shortens the way there.
  coupling::CouplingOptions copt;
  copt.max_cached_columns = 0;  // the points move by less than an element: the same columns throughout
  FlagRun<time::Newmark> sim("FSI1", o.fine_size, o.grid_shift, mean_inflow, 1.0, flag_section(solid, o.stiffening),
                             time::Newmark{}, o.dt > 0 ? o.dt : default_dt(o.fine_size), copt, output);
  SteadyWatch watch;  // drag, lift and u_y over the last unit of time
  double next_report = 1.0;
  const double dt = sim.stats().dt;
  for (;;) {
    const State s = sim.step();
    const Vector2 T = s.total();
    r.state = s;
    r.change = watch.add(s.t, {T.x(), T.y(), s.tip.y()}, dt);
    const double tol_t = 1e-9 * dt;
    if (s.t >= next_report - tol_t) {
      std::printf("  t = %5.1f s: u_x %.4e, u_y %.4e m, drag %.5f, lift %.5f N/m, change over the last second %.2e\n", s.t,
                  s.tip.x(), s.tip.y(), T.x(), T.y(), r.change);
      next_report += 1.0;
    }
    if (s.t > ramp_time + 1.0 && r.change < o.tolerance) {
      r.steady = true;
      break;
    }
    if (s.t >= o.max_time - tol_t) break;
  }
  static_cast<FlagRunStats&>(r) = sim.stats();
  r.slip = largest_slip(sim.fluid(), {sim.body().ring});
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

void print_result(const Result& r) {
  const Vector2 T = r.state.total();
  std::printf("h = %g m: %lld unknowns, %zu points, %zu steps to t = %.2f s (%s, change %.1e over the last second), %.1f s wall\n",
              r.h, static_cast<long long>(r.unknowns), r.points, r.steps, r.state.t, r.steady ? "steady" : "NOT steady",
              r.change, r.seconds);
  std::printf("  point A: u_x %.4e m (published %.4e, error %+.1f %%), u_y %.4e m (published %.4e, error %+.2f %%)\n",
              r.state.tip.x(), reference_ux, 100 * r.ux_error(), r.state.tip.y(), reference_uy, 100 * r.uy_error());
  std::printf("  drag %.4f N/m (published %.3f, error %+.2f %%), lift %.4f N/m (published %.4f, error %+.2f %%)\n", T.x(),
              reference_drag, 100 * r.drag_error(), T.y(), reference_lift, 100 * r.lift_error());
  std::printf("  cylinder (%.4f, %.4f), flag (%.4f, %.4f) N/m; largest Courant number %.2f, constraint residual %.1e, "
              "at most %d Newton iterations per step\n",
              r.state.cylinder.x(), r.state.cylinder.y(), r.state.flag.x(), r.state.flag.y(), r.courant, r.constraint,
              r.max_iterations);
  std::printf("  slip halfway between cylinder points up to %.3f U\n", r.slip);
}

void write_summary(const std::filesystem::path& dir, const std::vector<Result>& rows) {
  if (dir.empty()) return;
  std::filesystem::create_directories(dir);
  io::CsvWriter out(dir / "summary.csv",
                    {"h", "grid_shift_x", "grid_shift_y", "dt", "unknowns", "beam_elements", "points", "removed", "steps", "t_end", "steady", "u_x",
                     "u_x_error", "u_y", "u_y_error", "drag", "drag_error", "lift", "lift_error", "drag_cylinder",
                     "lift_cylinder", "drag_flag", "lift_flag", "constraint", "wall_seconds"});
  out.write_comment("Turek & Hron (2006) FSI1: published u_x 0.0227e-3 m, u_y 0.8209e-3 m, drag 14.295 N/m, "
                    "lift 0.7638 N/m; errors relative");
  for (const Result& r : rows) {
    const Vector2 T = r.state.total();
    out.write_row({r.h, r.shift.x(), r.shift.y(), r.dt, static_cast<double>(r.unknowns), static_cast<double>(r.beam_elements),
                   static_cast<double>(r.points), static_cast<double>(r.removed), static_cast<double>(r.steps), r.state.t,
                   r.steady ? 1.0 : 0.0, r.state.tip.x(), r.ux_error(), r.state.tip.y(), r.uy_error(), T.x(),
                   r.drag_error(), T.y(), r.lift_error(), r.state.cylinder.x(), r.state.cylinder.y(), r.state.flag.x(),
                   r.state.flag.y(), r.constraint, r.seconds});
  }
}

void print_table(const std::vector<Result>& rows) {
  std::printf("\n| h (m) | unknowns | points | u_x (1e-3 m) | error | u_y (1e-3 m) | error | drag (N/m) | error | "
              "lift (N/m) | error | steps | wall (s) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Result& r : rows)
    std::printf("| %g | %lld | %zu | %.4f | %+.1f %% | %.4f | %+.2f %% | %.4f | %+.2f %% | %.4f | %+.2f %% | %zu | %.0f |\n",
                r.h, static_cast<long long>(r.unknowns), r.points, 1e3 * r.state.tip.x(), 100 * r.ux_error(),
                1e3 * r.state.tip.y(), 100 * r.uy_error(), r.state.total().x(), 100 * r.drag_error(), r.state.total().y(),
                100 * r.lift_error(), r.steps, r.seconds);
}

// --validate: the coarse grid h = 0.02 m (about 12 s). It must reach the steady state (drag, lift
// and u_y change less than 1e-5 per second) before t = 30 s with the points held to 1e-9 of the
// velocity scale; the tip must move up (u_y > 0, as published) by within 30 % of 0.8209e-3 m, the
// drag lie within 10 % of 14.295 N/m and the lift be positive and below twice 0.7638 N/m. Then
// the same with the flag 1e4 times stiffer: its tip must move less than 1e-3 as far as the elastic
// flag's (1e-4 for a linear flag under the same load; the lift is not the same, see the results
// page), and the drag, which hardly depends on a deflection of 0.2 % of the flag's length, must
// stay within 1 % of the elastic flag's. The stiff flag's forces are CFD1's rigid flag on the same
// grid (the results page compares them).
int validate(const Options& base) {
  Checks check;
  Options o = base;
  o.fine_size = 0.02;
  o.max_time = 30.0;
  const Result r = run(o, grid_folder(base.output, o.fine_size));
  print_result(r);
  write_summary(base.output, {r});
  std::printf("checks:\n");
  check(r.steady, "steady (drag, lift and u_y change < 1e-5 per second) before t = 30 s");
  check(r.constraint < 1e-9, "constraint u(X_i) = V_i held to 1e-9 relative");
  check(r.state.tip.y() > 0 && std::abs(r.uy_error()) < 0.30, "u_y of point A upward and within 30 % of 0.8209e-3 m");
  check(std::abs(r.drag_error()) < 0.10, "drag within 10 % of 14.295 N/m");
  check(r.state.total().y() > 0 && r.state.total().y() < 2 * reference_lift, "lift positive and below twice 0.7638 N/m");
  o.stiffening = 1e4;
  const Result stiff = run(o, {});
  print_result(stiff);
  const double linearity = stiff.state.tip.y() * o.stiffening / r.state.tip.y() - 1.0;
  const Vector2 change = (stiff.state.total() - r.state.total()).cwiseQuotient(r.state.total());
  std::printf("  stiff / elastic: u_y x 1e4 / u_y - 1 = %+.3e; drag and lift change %+.3e, %+.3e\n", linearity,
              change.x(), change.y());
  check(stiff.steady && stiff.state.tip.norm() < 1e-3 * r.state.tip.norm(), "flag 1e4 times stiffer: steady, tip moves < 1e-3 as far");
  check(std::abs(change.x()) < 0.01, "flag 1e4 times stiffer: drag within 1 % of the elastic flag's");
  return check.exit_code();
}

void print_help() {
  std::printf("turek_hron_fsi1: Turek & Hron (2006) FSI1, Re = 20 past a rigid cylinder with an elastic flag\n");
  print_common_help();
  std::printf(
      "  --stiffen F     the flag's Young's modulus times F (default 1; 1e4 is nearly CFD1's rigid flag)\n"
      "  --study         the grids H = 0.02, 0.01, 0.005 m and their table\n"
      "  --output DIR    write history.csv (per grid in DIR/h<H> for --study and --validate) and summary.csv\n"
      "  --validate      H = 0.02 m, elastic and stiffened flag, with checks; exit code 0 when they pass\n");
}

Options parse(int argc, char** argv) {
  Options o;
  examples::OptionReader in(argc, argv);
  while (in.next()) {
    if (read_common_option(in, o)) continue;
    if (in.name() == "--stiffen") o.stiffening = in.number();
    else throw InvalidParameter(in.argument() + ": unknown option (see --help)");
  }
  check_common_options(o);
  require_in_range("--stiffen", o.stiffening, 1e-2, 1e8);
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  return ephyra::examples::turek_hron::program_main(
      ephyra::examples::turek_hron::ProgramParts<Options, Result>{
          "turek_hron_fsi1", parse, print_help, validate, run, [](const Result& r) { return r.steady; }, print_result, print_table,
          write_summary},
      argc, argv);
}
