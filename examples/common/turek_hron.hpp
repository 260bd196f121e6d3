// The channel-flow benchmark of Turek & Hron (2006), "Proposal for numerical benchmarking of
// fluid-structure interaction between an elastic object and laminar incompressible flow" (in
// Bungartz & Schaefer (eds.), Fluid-Structure Interaction, LNCSE 53, Springer, pp. 371-385), as the
// examples turek_hron_cfd1 (flag rigid) and turek_hron_fsi1 (flag elastic) build it: the domain,
// the fluid and its inflow, the grid refined toward the body, the body's outline as collocation
// points, and the test for the steady state reached by marching in time.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <deque>
#include <exception>
#include <filesystem>
#include <numbers>
#include <utility>
#include <vector>

#include "command_line.hpp"
#include "ephyra/errors.hpp"

#include "ephyra/fluid.hpp"
#include "ephyra/types.hpp"

namespace ephyra::examples::turek_hron {

// ---- the benchmark (Turek & Hron 2006: the domain and the fluid of the CFD and FSI tests) ----

constexpr double channel_length = 2.5;     // L (m)
constexpr double channel_height = 0.41;    // H (m)
inline const Vector2 cylinder_centre{0.2, 0.2};  // C (m)
constexpr double cylinder_radius = 0.05;   // r (m)
constexpr double flag_end = 0.6;           // x of the flag's free (right) end (m)
constexpr double flag_low = 0.19, flag_high = 0.21;  // the flag's lower and upper sides (m)
constexpr double fluid_density = 1000.0;   // rho (kg/m^3)
constexpr double kinematic_viscosity = 1e-3;  // nu (m^2/s)
constexpr double mean_inflow = 0.2;        // U (m/s): Re = U 2r / nu = 20
constexpr double ramp_time = 2.0;          // the inflow's smooth start (s)

// Parabolic inflow of mean U, u(0, y) = 1.5 U y (H - y) / (H/2)^2, ramped by (1 - cos(pi t / 2)) / 2
// for t < 2 s.
inline double ramp(double t) { return t < ramp_time ? 0.5 * (1.0 - std::cos(std::numbers::pi * t / ramp_time)) : 1.0; }
inline Vector2 inflow(double y, double t) {
  const double half = 0.5 * channel_height;
  return Vector2(ramp(t) * 1.5 * mean_inflow * y * (channel_height - y) / (half * half), 0.0);
}

// ---- the discrete model -------------------------------------------------------------------

// The time step: dt = h / (2 m/s), a Courant number U dt / h of about 0.2 at the fastest
// speed near the body (about 0.4 m/s). The explicit convection blows up at twice that
// (h = 0.01 m with dt = 0.01 s fails at t = 3.7 s); the steady state does not depend on dt.
inline double default_dt(double h) { return 0.5 * h; }

// A channel [0, length] x [0, channel_height] with a box [x0, x1] x [y0, y1] of uniform spacing
// around the body (the same cylinder in both benchmarks that use these programs: Turek & Hron's
// with its flag, and the DFG test of Schaefer & Turek 1996 without).
struct ChannelBox {
  double length, x0, x1, y0, y1;  // m
};

// Node lines: uniform spacing h in the box, growing by 1.15 per element outside it up to 8 h
// (at most 0.1 m). `shift` moves the box by shift h (the body's position against the grid lines).
inline fluid::RectilinearGrid channel_grid(const ChannelBox& box, double h, const Vector2& shift) {
  const double coarse = std::min(8 * h, 0.1), dx = shift.x() * h, dy = shift.y() * h;
  fluid::GradedLineParameters gx{0.0, box.length, box.x0 + dx, box.x1 + dx, h, coarse, 1.15};
  fluid::GradedLineParameters gy{0.0, channel_height, box.y0 + dy, box.y1 + dy, h, coarse, 1.15};
  return fluid::RectilinearGrid(fluid::graded_lines(gx), fluid::graded_lines(gy));
}

// Turek & Hron's grid: the box [0.1, 0.74] x [0.1, 0.3] m around cylinder and flag. For h = 0.02 / k
// it holds whole elements of exactly h, element lines pass through the cylinder's centre and
// the flag's free end, and velocity node lines through both sides of the flag.
inline fluid::RectilinearGrid benchmark_grid(double h, const Vector2& shift) {
  return channel_grid(ChannelBox{channel_length, 0.1, 0.74, 0.1, 0.3}, h, shift);
}

// A channel fluid on `grid`: no slip on the walls, `inflow` in, traction free out; density rho
// and kinematic viscosity 1e-3 m^2/s. Its convective guard stops a step that goes unstable with
// a message rather than letting it overflow. Not yet set up for a time step.
inline fluid::TaylorHoodFluid channel_fluid(fluid::RectilinearGrid grid, double density, fluid::VelocityFunction inflow) {
  fluid::BoundaryConditions bc;
  bc.bottom = bc.top = fluid::BoundaryCondition::no_slip();
  bc.left = fluid::BoundaryCondition::velocity(std::move(inflow));
  bc.right = fluid::BoundaryCondition::traction_free();
  fluid::TaylorHoodParameters par;
  par.density = density;
  par.viscosity = density * kinematic_viscosity;
  par.convective_limit = 1.0;  // stop loudly, with the step, rather than overflow
  return fluid::TaylorHoodFluid(std::move(grid), bc, par);
}

// Turek & Hron's fluid: the ramped parabola in, rho = 1000 kg/m^3, mu = 1 Pa s.
inline fluid::TaylorHoodFluid benchmark_fluid(double h, const Vector2& shift) {
  return channel_fluid(benchmark_grid(h, shift), fluid_density,
                       [](double, double y, double t, const Vector2&) { return inflow(y, t); });
}

// x where the flag's sides meet the circle.
inline double flag_root() {
  const double half = 0.5 * (flag_high - flag_low);
  return cylinder_centre.x() + std::sqrt(cylinder_radius * cylinder_radius - half * half);
}

// The body's outline as polylines of collocation points at spacing about `spacing`: the
// cylinder's circle without the arc the flag covers (one polyline, counter-clockwise from the
// flag's upper side), and the flag's lower side, upper side and free end (the root, on the circle,
// is left to the cylinder's points).
using Polyline = std::vector<Vector2>;
// n points on the cylinder's circle at the angles 2 pi (k + 1/2) / n, counter-clockwise.
inline Polyline circle_points(int n) {
  Polyline p;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * std::numbers::pi * (k + 0.5) / n;
    p.push_back(cylinder_centre + cylinder_radius * Vector2(std::cos(a), std::sin(a)));
  }
  return p;
}
// Points spaced about `spacing` on the circle: n = ceil(2 pi r / spacing) of them.
inline int circle_count(double spacing) { return static_cast<int>(std::ceil(2 * std::numbers::pi * cylinder_radius / spacing)); }
inline Polyline circle_outline(double spacing) { return circle_points(circle_count(spacing)); }
inline Polyline cylinder_outline(double spacing) {
  Polyline p;
  for (const Vector2& x : circle_outline(spacing)) {
    const bool under_flag = x.x() > cylinder_centre.x() && x.y() > flag_low && x.y() < flag_high;
    if (!under_flag) p.push_back(x);
  }
  return p;
}

// Elements along the flag for points spaced about `spacing` on its sides: the sides' points
// of flag_outline sit at x = flag_root() + (flag_end - flag_root()) k / n, k = 1 ... n.
inline int flag_intervals(double spacing) { return static_cast<int>(std::ceil((flag_end - flag_root()) / spacing)); }
// Intervals across the flag's free end for points spaced about `spacing` (at least one).
inline int end_intervals(double spacing) {
  return std::max(1, static_cast<int>(std::ceil((flag_high - flag_low) / spacing)));
}

inline std::vector<Polyline> flag_outline(double spacing) {
  const double x0 = flag_root();
  const int n = flag_intervals(spacing);
  Polyline low, high, end;
  for (int k = 1; k <= n; ++k) {
    const double x = x0 + (flag_end - x0) * k / n;
    low.emplace_back(x, flag_low);
    high.emplace_back(x, flag_high);
  }
  const int m = end_intervals(spacing);
  end.push_back(low.back());
  for (int k = 1; k < m; ++k) end.emplace_back(flag_end, flag_low + (flag_high - flag_low) * k / m);
  end.push_back(high.back());
  return {low, high, end};
}

// The largest |u| / U halfway between neighbouring points of the polylines (the slip of the
// fluid between the collocation points of a body at rest).
template <class Fluid>
double largest_slip(const Fluid& f, const std::vector<Polyline>& outline) {
  double worst = 0;
  for (const Polyline& line : outline)
    for (std::size_t k = 0; k + 1 < line.size(); ++k)
      worst = std::max(worst, f.interpolate_velocity(0.5 * (line[k] + line[k + 1])).norm() / mean_inflow);
  return worst;
}

// The steady state, reached by marching: the largest change, relative to its present value, of
// each monitored quantity (drag, lift, ...) over the last unit of time (1 s). 1 until a whole
// second has been seen.
class SteadyWatch {
 public:
  // Records the values at time t; returns the change over the last second.
  double add(double t, const std::vector<double>& values, double dt) {
    m_window.push_back({t, values});
    const double tol_t = 1e-9 * dt;
    while (m_window.size() > 1 && m_window[1].t <= t - 1.0 + tol_t) m_window.pop_front();
    if (m_window.front().t <= t - 1.0 + tol_t) {
      const std::vector<double>& old = m_window.front().values;
      double change = 0;
      for (std::size_t k = 0; k < values.size(); ++k)
        change = std::max(change, std::abs(values[k] - old[k]) / std::abs(values[k]));
      m_change = change;
    }
    return m_change;
  }
  [[nodiscard]] double change() const { return m_change; }

 private:
  struct Sample {
    double t;
    std::vector<double> values;
  };
  std::deque<Sample> m_window;
  double m_change = 1;
};

// DIR/h<h> for one grid of a study (empty when `dir` is).
inline std::filesystem::path grid_folder(const std::filesystem::path& dir, double h) {
  if (dir.empty()) return {};
  char name[32];
  std::snprintf(name, sizeof name, "h%g", h);
  return dir / name;
}

// The options both benchmark programs read (Options with validate, study, help, fine_size, dt,
// max_time, output and grid_shift): reads the current one into `o` if it is one of them, and says whether it was.
template <class Options>
bool read_common_option(OptionReader& in, Options& o) {
  if (in.argument() == "--validate") o.validate = true;
  else if (in.argument() == "--study") o.study = true;
  else if (in.argument() == "--help" || in.argument() == "-h") o.help = true;
  else if (in.name() == "--fine-size") o.fine_size = in.number();
  else if (in.name() == "--dt") o.dt = in.number();
  else if (in.name() == "--max-time") o.max_time = in.number();
  else if (in.name() == "--output") o.output = in.value();
  else if (in.name() == "--grid-shift") o.grid_shift.setConstant(in.number());
  else if (in.name() == "--grid-shift-x") o.grid_shift.x() = in.number();
  else if (in.name() == "--grid-shift-y") o.grid_shift.y() = in.number();
  else return false;
  return true;
}

// Their lines of --help.
inline void print_common_help() {
  std::printf(
      "  --fine-size H   element size near the body (m, default 0.01)\n"
      "  --dt S          time step (s, default H / (2 m/s))\n"
      "  --max-time S    stop if not steady by then (s, default 60)\n"
      "  --grid-shift F  move the refined box by F x H in x and y (default 0; 0.5 puts the flag's sides\n"
      "                  on element edges for H = 0.02 m and between them for H = 0.01, 0.005 m)\n"
      "  --grid-shift-x F, --grid-shift-y F   the same in one direction\n");
}

// The ranges of those options: h in [0.002, 0.04] m, dt (when given) in [1e-4, 0.05] s, the
// time limit in [3, 1000] s, the grid shift in [-1, 1] h; --validate and --study exclude each other.
template <class Options>
void check_common_options(const Options& o) {
  require_in_range("--fine-size", o.fine_size, 0.002, 0.04);
  if (o.dt != 0) require_in_range("--dt", o.dt, 1e-4, 0.05);
  require_in_range("--max-time", o.max_time, 3.0, 1000.0);
  require_in_range("--grid-shift-x", o.grid_shift.x(), -1.0, 1.0);
  require_in_range("--grid-shift-y", o.grid_shift.y(), -1.0, 1.0);
  if (o.validate && o.study) throw InvalidParameter("--validate and --study: choose one");
}

// The checks of --validate: each prints "pass" or "FAIL" and what it asked; exit_code() prints
// the verdict and returns 0 when all passed, else 1.
class Checks {
 public:
  void operator()(bool ok, const char* what) {
    std::printf("  %s: %s\n", ok ? "pass" : "FAIL", what);
    if (!ok) ++m_failures;
  }
  [[nodiscard]] int exit_code() const {
    std::printf("%s\n", m_failures == 0 ? "validate: all checks passed" : "validate: FAILED");
    return m_failures == 0 ? 0 : 1;
  }

 private:
  int m_failures = 0;
};

// The pieces of a benchmark program for program_main: its options (with fine_size, output,
// study, validate and help), one run on one grid, and how results are shown and written.
template <class Options, class Result>
struct ProgramParts {
  const char* name;
  Options (*parse)(int argc, char** argv);  // throws InvalidParameter
  void (*print_help)();
  int (*validate)(const Options&);          // the CTest check: its exit code
  Result (*run)(const Options&, const std::filesystem::path& output);
  bool (*steady)(const Result&);
  void (*print_result)(const Result&);
  void (*print_table)(const std::vector<Result>&);
  void (*write_summary)(const std::filesystem::path& dir, const std::vector<Result>& rows);
  std::vector<double> study_sizes;  // the element sizes h of --study (m), coarsest first
};

// main() of a benchmark program: --help, --validate, --study (the grids of study_sizes, each
// grid's output in DIR/h<h>) or one run. Exit code 0 when every run reached the
// steady state (or the checks passed), 1 when not or on an error, 2 for bad options.
template <class Options, class Result>
int program_main(const ProgramParts<Options, Result>& p, int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  Options o;
  try {
    o = p.parse(argc, argv);
  } catch (const InvalidParameter& e) {
    std::fprintf(stderr, "%s: %s\n", p.name, e.what());
    return 2;
  }
  if (o.help) {
    p.print_help();
    return 0;
  }
  try {
    if (o.validate) return p.validate(o);
    std::vector<Result> rows;
    if (o.study) {
      for (double h : p.study_sizes) {
        Options one = o;
        one.fine_size = h;
        rows.push_back(p.run(one, grid_folder(o.output, h)));
        p.print_result(rows.back());
      }
      p.print_table(rows);
    } else {
      rows.push_back(p.run(o, o.output));
      p.print_result(rows.back());
    }
    p.write_summary(o.output, rows);
    return std::all_of(rows.begin(), rows.end(), p.steady) ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", p.name, e.what());
    return 1;
  }
}

}  // namespace ephyra::examples::turek_hron
