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
// forces to the beam; the steady state is found by Newton's method on fluid, flag and multipliers
// together (coupling::solve_steady_fsi), or (--march) reached by marching in time.
//
//   turek_hron_fsi1                     fine element size h = 0.01 m near the body
//   turek_hron_fsi1 --fine-size 0.005   another h (m)
//   turek_hron_fsi1 --study             the grids of the results page, h = 0.02, 0.01, 0.005 m
//   turek_hron_fsi1 --march             the steady state by marching in time (with any of these)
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
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "../common/command_line.hpp"
#include "../common/turek_hron.hpp"
#include "ephyra/beam.hpp"
#include "ephyra/coupling.hpp"
#include "ephyra/errors.hpp"
#include "ephyra/fluid.hpp"
#include "ephyra/io.hpp"
#include "ephyra/time.hpp"

namespace {

using namespace ephyra;
using namespace examples::turek_hron;  // the domain, fluid, grid and outline of the benchmark
using Structure = beam::BeamStructure<beam::CorotationalBeam>;

// The flag's material in FSI1 (Turek & Hron 2006): rho_s = 1000 kg/m^3, nu_s = 0.4,
// mu_s = 0.5e6 Pa, so E = 2 mu_s (1 + nu_s) = 1.4e6 Pa.
constexpr double solid_density = 1000.0;
constexpr double solid_poisson = 0.4;
constexpr double solid_shear_modulus = 0.5e6;
constexpr double solid_youngs_modulus = 2 * solid_shear_modulus * (1 + solid_poisson);

// Published FSI1 values: Turek & Hron (2006), table "Results for FSI1" (finite elements on grids
// fitted to the deforming body, the values of their finest level): the displacement of point A,
// the centre of the flag's free end (initially (0.6, 0.2) m), and the force on cylinder + flag.
constexpr double reference_ux = 0.0227e-3;   // m
constexpr double reference_uy = 0.8209e-3;   // m
constexpr double reference_drag = 14.295;    // N/m
constexpr double reference_lift = 0.7638;    // N/m
const Vector2 point_a_reference{flag_end, cylinder_centre.y()};

beam::BeamSection flag_section(double stiffening) {
  beam::BeamSection s;
  s.thickness = flag_high - flag_low;
  s.depth = 1.0;  // per metre of depth, like the fluid's forces
  s.density = solid_density;
  s.youngs_modulus = stiffening * solid_youngs_modulus;
  s.plane = beam::PlaneState::strain;  // the flag is a plate long out of plane (beam_section.hpp)
  s.poissons_ratio = solid_poisson;
  return s;
}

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
  bool newton = true;          // the steady state by coupling::solve_steady_fsi; --march: by marching in time
};

struct State {
  double t = 0;
  Vector2 tip = Vector2::Zero();  // displacement of point A (m)
  Vector2 cylinder = Vector2::Zero();
  Vector2 flag = Vector2::Zero();
  [[nodiscard]] Vector2 total() const { return cylinder + flag; }
};

struct Result {
  double h = 0, dt = 0;
  Vector2 shift = Vector2::Zero();
  index_type unknowns = 0;
  int elements_x = 0, elements_y = 0;
  int beam_elements = 0;
  std::size_t points = 0, cylinder_points = 0, flag_points = 0, removed = 0;
  State state{};
  double change = 1;    // largest relative change of drag, lift or u_y over the last unit of time
  bool steady = false;
  double seconds = 0;   // wall time
  std::size_t steps = 0;
  int max_iterations = 0;   // most Newton iterations of a coupled step
  double courant = 0;       // largest U dt / h_min seen
  double constraint = 0;    // largest relative |u(X_i) - V_i| of the steps
  double slip = 0;          // largest |u| / U halfway between neighbouring cylinder points, at the end
  bool newton = false;      // found by the steady Newton (coupling::solve_steady_fsi), not by marching
  // The march: how far u_x, u_y, drag and lift may still be from their end values, were their
  // approach geometric: Delta rho / (1 - rho), Delta the change over the last second and rho its
  // ratio to the change over the second before (infinite when that ratio is not below 1).
  Eigen::Vector4d tail = Eigen::Vector4d::Constant(std::numeric_limits<double>::infinity());
  int newton_iterations = 0;
  double lu_seconds = 0;    // of the wall time, in the Newton's LU factorisations

  [[nodiscard]] double ux_error() const { return (state.tip.x() - reference_ux) / reference_ux; }
  [[nodiscard]] double uy_error() const { return (state.tip.y() - reference_uy) / reference_uy; }
  [[nodiscard]] double drag_error() const { return (state.total().x() - reference_drag) / reference_drag; }
  [[nodiscard]] double lift_error() const { return (state.total().y() - reference_lift) / reference_lift; }
};

// The flag's outline as solved points on the beam (nodes 0 ... n along y = 0.2): a point on each
// face, at offset (0, -+t/2), at nodes 1 ... n, and the free end's points at node n between them;
// in the reference configuration these are CFD1's flag points (flag_outline). The root, on the
// circle, is left to the cylinder's points. Returns the reference positions, in the order added.
std::vector<Vector2> add_flag_outline(coupling::ImmersedPointSet& pts, std::size_t group, const Structure& b,
                                      double spacing) {
  const Eigen::Index n = b.node_count() - 1;
  const double c = cylinder_centre.y();
  std::vector<Vector2> where;
  const auto add = [&](Eigen::Index node, double y) {
    const Vector2 offset(0.0, y - c);
    pts.add_beam_point(group, node, node, 0.0, offset);
    where.push_back(b.reference_position(node) + offset);
  };
  for (const double side : {flag_low, flag_high})
    for (Eigen::Index k = 1; k <= n; ++k) add(k, side);
  const int m = end_intervals(spacing);
  for (int k = 1; k < m; ++k) add(n, flag_low + (flag_high - flag_low) * k / m);
  return where;
}

// The benchmark on one grid: the fluid (not yet set up for a time step), the flag clamped at its
// root and the body's points, with their counts in `r`.
struct Model {
  fluid::TaylorHoodFluid f;
  Structure b;
  coupling::ImmersedPointSet pts;
  std::size_t cylinder = 0, flag = 0;
  Polyline ring;
  Eigen::Index tip = 0;
};

Model build_model(const Options& o, Result& r) {
  r.h = o.fine_size;
  r.shift = o.grid_shift;
  // Two points per element width (coupling/point_coupling.hpp), one beam node per point pair.
  const double spacing = 0.5 * o.fine_size;
  r.beam_elements = flag_intervals(spacing);
  Model m{benchmark_fluid(o.fine_size, o.grid_shift),
          Structure::straight(Vector2(flag_root(), cylinder_centre.y()), point_a_reference, r.beam_elements,
                              flag_section(o.stiffening)),
          {}, 0, 0, cylinder_outline(spacing), 0};
  r.unknowns = m.f.num_dofs();
  r.elements_x = m.f.grid().elements_x();
  r.elements_y = m.f.grid().elements_y();
  m.b.set_support(0, beam::Support::clamped);
  m.tip = m.b.node_count() - 1;
  m.cylinder = m.pts.add_prescribed(m.ring, coupling::at_rest());
  m.flag = m.pts.new_beam_group();
  std::vector<Vector2> where = m.ring;
  const std::vector<Vector2> outline = add_flag_outline(m.pts, m.flag, m.b, spacing);
  where.insert(where.end(), outline.begin(), outline.end());
  // flag points within h/4 of a cylinder point (near the root) would impose one velocity twice
  const auto removed = m.pts.remove_close_points(where, 0.25 * o.fine_size, &std::cerr);
  r.removed = removed[m.flag];
  r.points = m.pts.size();
  r.cylinder_points = m.pts.group_size(m.cylinder);
  r.flag_points = m.pts.group_size(m.flag);
  return m;
}

void print_model(const Result& r) {
  char how[40];
  if (r.newton) std::snprintf(how, sizeof how, "steady Newton");
  else std::snprintf(how, sizeof how, "dt = %g s", r.dt);
  std::printf("h = %g m, %s, grid shift (%g, %g) h: %lld unknowns (%d x %d elements), beam of %d elements, "
              "%zu points (%zu cylinder, %zu flag, %zu removed)\n",
              r.h, how, r.shift.x(), r.shift.y(), static_cast<long long>(r.unknowns), r.elements_x, r.elements_y,
              r.beam_elements, r.points, r.cylinder_points, r.flag_points, r.removed);
}

// --steady: fluid, flag and multipliers by one Newton on the coupled steady system, from the
// fluid at rest with the inflow at its full value (t = ramp_time) and the flag straight.
Result run_steady(const Options& o, const std::filesystem::path& output) {
  const auto wall0 = std::chrono::steady_clock::now();
  Result r;
  r.newton = true;
  Model m = build_model(o, r);
  print_model(r);
  m.f.set_initial_state(ramp_time, Vector::Zero(m.f.num_velocity_dofs()), Vector::Zero(m.f.num_velocity_dofs()));
  const coupling::SteadyFsiResult s = coupling::solve_steady_fsi(m.f, m.b, m.pts);
  r.steady = true;
  r.newton_iterations = s.iterations;
  r.lu_seconds = s.factorisation_seconds;
  r.constraint = s.residual.constraint;
  r.change = s.residual.relative();
  r.state.t = m.f.time();
  r.state.tip = m.b.node_position(m.tip) - point_a_reference;
  r.state.cylinder = s.force_on_body(m.pts, m.cylinder);
  r.state.flag = s.force_on_body(m.pts, m.flag);
  r.slip = largest_slip(m.f, {m.ring});
  std::printf("  Newton residuals:");
  for (const double x : s.history) std::printf(" %.1e", x);
  std::printf("\n");
  if (!output.empty()) {
    std::filesystem::create_directories(output);
    io::CsvWriter newton(output / "newton.csv", {"iteration", "relative_residual"});
    newton.write_comment("Turek & Hron (2006) FSI1, coupling::solve_steady_fsi, h = " + std::to_string(r.h) + " m");
    for (std::size_t k = 0; k < s.history.size(); ++k) newton.write_row({static_cast<double>(k), s.history[k]});
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

// Delta rho / (1 - rho) per quantity of the samples taken `per_second` apart (Result::tail).
Eigen::Vector4d geometric_tail(const std::vector<Eigen::Vector4d>& samples, std::size_t per_second) {
  Eigen::Vector4d tail = Eigen::Vector4d::Constant(std::numeric_limits<double>::infinity());
  if (per_second == 0 || samples.size() <= 2 * per_second) return tail;
  const Eigen::Vector4d& now = samples.back();
  const Eigen::Vector4d& one = samples[samples.size() - 1 - per_second];
  const Eigen::Vector4d& two = samples[samples.size() - 1 - 2 * per_second];
  for (int i = 0; i < 4; ++i) {
    const double d1 = std::abs(now[i] - one[i]), d0 = std::abs(one[i] - two[i]);
    const double rho = d1 / d0;
    if (rho < 1.0) tail[i] = d1 * rho / (1.0 - rho);
  }
  return tail;
}

Result run(const Options& o, const std::filesystem::path& output) {
  if (o.newton) return run_steady(o, output);
  const auto wall0 = std::chrono::steady_clock::now();
  Result r;
  r.dt = o.dt > 0 ? o.dt : default_dt(o.fine_size);
  // Newmark with gamma = 1, beta = 1/2 (time::Newmark's default) for fluid and beam: dissipative,
  // first order. The steady state is the aim, and the damping of the beam's high modes (and of
  // the flag's first one, slowly) only shortens the way there.
  const time::Newmark integrator;
  Model m = build_model(o, r);
  fluid::TaylorHoodFluid& f = m.f;
  Structure& b = m.b;
  coupling::ImmersedPointSet& pts = m.pts;
  const auto cylinder = m.cylinder, flag = m.flag;
  const Eigen::Index tip = m.tip;
  f.setup(integrator, r.dt);
  f.set_initial_state(0.0, Vector::Zero(f.num_velocity_dofs()), Vector::Zero(f.num_velocity_dofs()));
  coupling::CouplingOptions copt;
  copt.max_cached_columns = 0;  // the points move by less than an element: the same columns throughout
  coupling::LagrangeMultiplierCoupling lm(copt);
  print_model(r);

  std::unique_ptr<io::CsvWriter> history;
  if (!output.empty()) {
    std::filesystem::create_directories(output);
    history = std::make_unique<io::CsvWriter>(
        output / "history.csv", std::vector<std::string>{"t", "u_x", "u_y", "drag", "lift", "drag_cylinder",
                                                         "lift_cylinder", "drag_flag", "lift_flag"});
    history->write_comment("Turek & Hron (2006) FSI1: displacement of point A (m), forces of the fluid on the body (N/m), h = " +
                           std::to_string(r.h) + " m, dt = " + std::to_string(r.dt) + " s");
  }
  SteadyWatch watch;  // drag, lift and u_y over the last unit of time
  std::vector<Eigen::Vector4d> samples;  // u_x, u_y, drag, lift after every step
  double next_report = 1.0;
  for (std::size_t n = 0;; ++n) {
    const double t_n = static_cast<double>(n) * r.dt;
    const auto& d = lm.step(f, b, integrator, pts, t_n, r.dt);
    r.constraint = std::max(r.constraint, d.relative_constraint_residual);
    r.max_iterations = std::max(r.max_iterations, d.iterations);
    State s;
    s.t = t_n + r.dt;
    s.tip = b.node_position(tip) - point_a_reference;
    s.cylinder = lm.force_on_body(pts, cylinder);
    s.flag = lm.force_on_body(pts, flag);
    const Vector2 T = s.total();
    r.state = s;
    r.steps = n + 1;
    r.courant = std::max(r.courant, f.convective_numbers().courant);
    if (history)
      history->write_row({s.t, s.tip.x(), s.tip.y(), T.x(), T.y(), s.cylinder.x(), s.cylinder.y(), s.flag.x(), s.flag.y()});
    r.change = watch.add(s.t, {T.x(), T.y(), s.tip.y()}, r.dt);
    samples.emplace_back(s.tip.x(), s.tip.y(), T.x(), T.y());
    const double tol_t = 1e-9 * r.dt;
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
  r.slip = largest_slip(f, {m.ring});
  r.tail = geometric_tail(samples, static_cast<std::size_t>(std::lround(1.0 / r.dt)));
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

void print_result(const Result& r) {
  const Vector2 T = r.state.total();
  if (r.newton)
    std::printf("h = %g m: %lld unknowns, %zu points, steady Newton: %d iterations to residual %.1e, %.1f s wall (%.1f s in LU)\n",
                r.h, static_cast<long long>(r.unknowns), r.points, r.newton_iterations, r.change, r.seconds, r.lu_seconds);
  else
    std::printf("h = %g m: %lld unknowns, %zu points, %zu steps to t = %.2f s (%s, change %.1e over the last second), %.1f s wall\n",
                r.h, static_cast<long long>(r.unknowns), r.points, r.steps, r.state.t, r.steady ? "steady" : "NOT steady",
                r.change, r.seconds);
  std::printf("  point A: u_x %.4e m (published %.4e, error %+.1f %%), u_y %.4e m (published %.4e, error %+.2f %%)\n",
              r.state.tip.x(), reference_ux, 100 * r.ux_error(), r.state.tip.y(), reference_uy, 100 * r.uy_error());
  std::printf("  drag %.4f N/m (published %.3f, error %+.2f %%), lift %.4f N/m (published %.4f, error %+.2f %%)\n", T.x(),
              reference_drag, 100 * r.drag_error(), T.y(), reference_lift, 100 * r.lift_error());
  if (r.newton)
    std::printf("  cylinder (%.4f, %.4f), flag (%.4f, %.4f) N/m; constraint residual %.1e\n", r.state.cylinder.x(),
                r.state.cylinder.y(), r.state.flag.x(), r.state.flag.y(), r.constraint);
  else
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
                     "lift_cylinder", "drag_flag", "lift_flag", "constraint", "wall_seconds", "newton_iterations"});
  out.write_comment("Turek & Hron (2006) FSI1: published u_x 0.0227e-3 m, u_y 0.8209e-3 m, drag 14.295 N/m, "
                    "lift 0.7638 N/m; errors relative; newton_iterations > 0: the steady Newton (steps 0), else the march");
  for (const Result& r : rows) {
    const Vector2 T = r.state.total();
    out.write_row({r.h, r.shift.x(), r.shift.y(), r.dt, static_cast<double>(r.unknowns), static_cast<double>(r.beam_elements),
                   static_cast<double>(r.points), static_cast<double>(r.removed), static_cast<double>(r.steps), r.state.t,
                   r.steady ? 1.0 : 0.0, r.state.tip.x(), r.ux_error(), r.state.tip.y(), r.uy_error(), T.x(),
                   r.drag_error(), T.y(), r.lift_error(), r.state.cylinder.x(), r.state.cylinder.y(), r.state.flag.x(),
                   r.state.flag.y(), r.constraint, r.seconds, static_cast<double>(r.newton_iterations)});
  }
}

void print_table(const std::vector<Result>& rows) {
  std::printf("\n| h (m) | unknowns | points | u_x (1e-3 m) | error | u_y (1e-3 m) | error | drag (N/m) | error | "
              "lift (N/m) | error | steps (march) or Newton iterations | wall (s) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Result& r : rows)
    std::printf("| %g | %lld | %zu | %.4f | %+.1f %% | %.4f | %+.2f %% | %.4f | %+.2f %% | %.4f | %+.2f %% | %zu | %.0f |\n",
                r.h, static_cast<long long>(r.unknowns), r.points, 1e3 * r.state.tip.x(), 100 * r.ux_error(),
                1e3 * r.state.tip.y(), 100 * r.uy_error(), r.state.total().x(), 100 * r.drag_error(), r.state.total().y(),
                100 * r.lift_error(), r.newton ? static_cast<std::size_t>(r.newton_iterations) : r.steps, r.seconds);
}

// --validate: the coarse grid h = 0.02 m (about 12 s). It must reach the steady state (drag, lift
// and u_y change less than 1e-5 per second) before t = 30 s with the points held to 1e-9 of the
// velocity scale; the tip must move up (u_y > 0, as published) by within 30 % of 0.8209e-3 m, the
// drag lie within 10 % of 14.295 N/m and the lift be positive and below twice 0.7638 N/m. Then
// the same with the flag 1e4 times stiffer: its tip must move less than 1e-3 as far as the elastic
// flag's (1e-4 for a linear flag under the same load; the lift is not the same, see the results
// page), and the drag, which hardly depends on a deflection of 0.2 % of the flag's length, must
// stay within 1 % of the elastic flag's. The stiff flag's forces are CFD1's rigid flag on the same
// grid (the results page compares them). Between the two, the steady Newton (--steady) on the
// same grid: converged in at most 10 iterations, its u_x, u_y, drag and lift within twice the
// distance the march may still have to go (Result::tail: its change over the last second, carried
// on geometrically at the ratio of the last two seconds' changes).
int validate(const Options& base) {
  Checks check;
  Options o = base;
  o.newton = false;  // the march, then the steady Newton beside it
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
  {
    Options n = o;
    n.newton = true;
    const Result s = run(n, {});
    print_result(s);
    const Eigen::Vector4d march(r.state.tip.x(), r.state.tip.y(), r.state.total().x(), r.state.total().y());
    const Eigen::Vector4d newton(s.state.tip.x(), s.state.tip.y(), s.state.total().x(), s.state.total().y());
    const char* names[4] = {"u_x", "u_y", "drag", "lift"};
    bool within = true;
    for (int i = 0; i < 4; ++i) {
      const double off = std::abs(newton[i] - march[i]);
      std::printf("  %s: steady Newton %.9e, march %.9e: differ by %.1e relative, the march's tail %.1e\n", names[i], newton[i],
                  march[i], off / std::abs(march[i]), r.tail[i] / std::abs(march[i]));
      within = within && off <= 2.0 * r.tail[i];
    }
    check(s.steady && s.newton_iterations <= 10, "steady Newton converged in at most 10 iterations");
    check(within, "steady Newton: u_x, u_y, drag and lift within twice the march's remaining tail of its end values");
  }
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
      "  --steady        the steady state by Newton on fluid, flag and multipliers together\n"
      "                  (coupling::solve_steady_fsi; the default)\n"
      "  --march         the steady state by marching in time (--dt, --max-time apply to it)\n"
      "  --study         the grids H = 0.02, 0.01, 0.005 m and their table\n"
      "  --output DIR    write newton.csv, or history.csv with --march (per grid in DIR/h<H> for --study and\n"
      "                  --validate), and summary.csv\n"
      "  --validate      H = 0.02 m: the elastic flag marched and by the Newton, the stiffened flag marched,\n"
      "                  with checks; exit code 0 when they pass\n");
}

Options parse(int argc, char** argv) {
  Options o;
  examples::OptionReader in(argc, argv);
  while (in.next()) {
    if (read_common_option(in, o)) continue;
    if (in.name() == "--stiffen") o.stiffening = in.number();
    else if (in.argument() == "--steady") o.newton = true;
    else if (in.argument() == "--march") o.newton = false;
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
          write_summary, {0.02, 0.01, 0.005}},
      argc, argv);
}
