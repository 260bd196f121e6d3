// The discretisation study of Pramanik, Verstappen & Onck, Phys. Rev. E 107, 014607 (2023),
// Sec. II G and Fig. 3: the jellyfishbot's steady swimming speed c against the number of beam
// elements, the time step and the fluid element size at the swimmer, one refined at a time.
//
// The story
// ---------
// The paper chose its discretisation (100 beam elements, dt = 0.1 ms) by refining each knob
// until the speed stopped changing. This program repeats that for the library's jellyfishbot
// (presets::jellyfishbot, half domain): every run is the reference case at the preset defaults
// (presets::JellyfishbotParameters{}) except the one parameter being refined. A run lasts
// --cycles stroke cycles; cycle 0 is the start-up transient and the swimmer is taken to be
// periodic from cycle 1 on, so c is the mean body speed over the LAST cycle (d / T). The column
// "last vs previous cycle" shows whether it is (with 3 or more cycles).
//
//   beam  beam elements on the whole swimmer (even), default 20 40 60 100 140
//   dt    time step (s), default 4e-4 2e-4 1e-4 5e-5
//   grid  fluid element size at the swimmer (mm), default 0.1 0.08 0.064 0.05 0.04 (ratio
//         1.25); the refinement box (whole elements from the swimmer's axis) refines, the far
//         field keeps the preset's largest element (0.25 mm) and growth ratio, so the default
//         grid is one member of the study (scaling the far field with the box instead changes
//         no c of the study in its fourth digit)
//
// For each study the program prints a markdown table, the chosen value (the coarsest from which
// every further refinement changes c by less than 1 %) and the observed order of convergence
// from the last three values (Richardson: c(h) = c* + K h^p; for a constant refinement ratio r,
// p = ln(|c1 - c2| / |c2 - c3|) / ln r, otherwise the order equation is solved by bisection),
// with the extrapolated c*. h is 1/N for the beam, dt, and the element size for the grid.
// Results go to DIR/convergence.csv, rewritten after every run so an abort keeps finished rows.
// The stroke's calibration status is that of presets/jellyfishbot.hpp; C = c / 2.07 mm/s.
//
// `--validate` (about a second): the order solver against a closed form, then the time-step
// order of the coupled swimmer itself, from its body displacement at dt = 0.2, 0.1, 0.05 ms on a
// coarse jellyfishbot at f_m = 20 Hz (a fraction of a cycle, asymptotic range):
//   * the study's Newmark (gamma = 1, beta = 1/2) and stroke: first order (any gamma != 1/2 is,
//     (Hughes, The Finite Element Method, 1987, Sec. 9.1); so is the explicit frame
//     velocity w = v_n of swimmer/swimmer.hpp): observed order in [0.8, 1.2];
//   * trapezoidal Newmark (gamma = 1/2, beta = 1/4) with the stroke shifted so B(0) = 0 and a
//     start from a_0 = 0, consistent with zero load at t = 0: order in [1.8, 2.2];
//   * the study's impulsive stroke (B(0) = -10 mT) with trapezoidal Newmark: a_0 = 0 loses an order
//     (in [0.7, 1.3]); the coupled a_0 of the swimmer (InitialAcceleration::coupled, the default for
//     an integrator that reads a_n) restores at least second order, for generalized-alpha too,
//     with an error at dt = 0.2 ms at least 5 times smaller.
// --integrator runs a study with trapezoidal Newmark or generalized-alpha instead of the paper's
// Newmark (their coupled a_0 included).
// Exit 1 if a check fails.

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "ephyra/analysis.hpp"
#include "ephyra/errors.hpp"
#include "ephyra/presets.hpp"
#include "ephyra/swimmer.hpp"
#include "ephyra/time.hpp"
#include "../common/command_line.hpp"
#include "../common/integrator_choice.hpp"

namespace {

using namespace ephyra;

enum class StudyKind { beam, dt, grid };

struct Study {
  StudyKind kind;
  const char* name;      // option value and CSV label
  const char* quantity;  // table header
  const char* unit;
  std::vector<double> values;  // coarse to fine
};

std::vector<Study> all_studies() {
  return {{StudyKind::beam, "beam", "beam elements", "", {20, 40, 60, 100, 140}},
          {StudyKind::dt, "dt", "dt (s)", "s", {4e-4, 2e-4, 1e-4, 5e-5}},
          {StudyKind::grid, "grid", "fluid element at swimmer (mm)", "mm", {0.1, 0.08, 0.064, 0.05, 0.04}}};
}

/// The mesh size h of a study value: refining means h decreases.
double mesh_size(StudyKind k, double v) { return k == StudyKind::beam ? 1.0 / v : v; }

/// The reference case at the preset defaults with one discretisation knob set to `v`.
presets::JellyfishbotParameters discretised(StudyKind k, double v, const presets::JellyfishbotParameters& base = {}) {
  presets::JellyfishbotParameters p = base;
  switch (k) {
    case StudyKind::beam: p.beam_elements = static_cast<int>(std::lround(v)); break;
    case StudyKind::dt: p.time_step = v; break;
    case StudyKind::grid:
      p.fluid_fine_size = v * 1e-3;
      p.fluid_coarse_size = std::max(p.fluid_coarse_size, p.fluid_fine_size);  // the far field as the preset's
      break;
  }
  p.validate();
  return p;
}

struct Options {
  std::vector<Study> studies = all_studies();
  presets::JellyfishbotParameters base{};  // what a study holds: the preset's defaults, --dt, --integrator
  int cycles = 3;
  std::filesystem::path output_directory = "convergence_output";
  bool validate_only = false;
  bool help = false;
};

void print_help() {
  const presets::JellyfishbotParameters p;
  std::printf(
      "convergence: steady speed c of the jellyfishbot (Pramanik et al. 2023, Sec. II G, Fig. 3) while\n"
      "refining one discretisation parameter, the others at the preset defaults (%d beam elements,\n"
      "dt = %g s, fluid elements %g mm at the swimmer, %g mm largest, growth %g).\n\n"
      "Usage: convergence [options]     (--name value or --name=value)\n\n"
      "  --study S        beam | dt | grid | all                               default all\n"
      "  --cycles N       stroke cycles per run, integer >= 1; c is from the last default 3\n"
      "  --values a,b,..  override the chosen study's sequence (needs one --study; sorted coarse\n"
      "                   to fine): beam elements (even), dt in s, grid element size in mm\n"
      "                   (the far field keeps the preset's largest element and growth)\n"
      "  --integrator I   newmark (the paper's gamma = 1, beta = 1/2) | trapezoidal (gamma = 1/2,\n"
      "                   beta = 1/4) | generalized-alpha                    default newmark\n"
      "  --rho-infinity R generalized-alpha's spectral radius at large steps, in [0, 1]  default 0.8\n"
      "  --dt S           the time step the beam and grid studies hold (s)     default the preset's\n"
      "  --output DIR     writes DIR/convergence.csv after every run            default ./convergence_output\n"
      "  --validate       fast checks: order solver, the swimmer's dt order (1 for gamma = 1, 2 for\n"
      "                   gamma = 1/2 from a zero field); exit 1 on failure\n"
      "  --help           this text\n\n"
      "A full study is expensive (about 10-20 ms per step at the defaults). Exit codes: 0 ok,\n"
      "1 failure, 2 bad command line. Default sequences:\n",
      p.beam_elements, p.time_step, p.fluid_fine_size * 1e3, p.fluid_coarse_size * 1e3, p.fluid_growth);
  for (const Study& s : all_studies()) {
    std::printf("  %-5s", s.name);
    for (double v : s.values) std::printf(" %g", v);
    std::printf(" %s\n", s.unit);
  }
}

using examples::parse_number;

Options parse_command_line(int argc, char** argv) {
  Options o;
  std::string study = "all", values;
  bool values_given = false;
  examples::OptionReader r(argc, argv);
  while (r.next()) {
    if (r.argument() == "--help" || r.argument() == "-h") {
      o.help = true;
      continue;
    }
    if (r.argument() == "--validate") {
      o.validate_only = true;
      continue;
    }
    const std::string& arg = r.name();
    if (arg == "--study") study = r.value();
    else if (arg == "--values") {
      values = r.value();
      values_given = true;
    } else if (arg == "--output") o.output_directory = r.value();
    else if (arg == "--cycles") o.cycles = r.integer(1, 1000);
    else if (arg == "--integrator") examples::apply_integrator_option(o.base, "--integrator", r.value());
    else if (arg == "--dt") {
      o.base.time_step = r.number();
      require_in_open_closed("--dt", o.base.time_step, 0.0, 0.1 / o.base.actuation_frequency, "s");
    } else if (arg == "--rho-infinity") {
      o.base.rho_infinity = r.number();
      require_in_range("--rho-infinity", o.base.rho_infinity, 0.0, 1.0);
    } else
      throw InvalidParameter("unknown option '" + arg + "' (see --help)");
  }
  if (o.output_directory.empty()) throw InvalidParameter("--output = '': must be a directory name");
  if (study != "all") {
    std::erase_if(o.studies, [&](const Study& s) { return study != s.name; });
    if (o.studies.empty()) throw InvalidParameter("--study = '" + study + "': must be beam, dt, grid or all");
  }
  if (values_given) {
    if (o.studies.size() != 1) throw InvalidParameter("--values = '" + values + "': needs one --study (beam, dt or grid)");
    Study& s = o.studies.front();
    s.values.clear();
    for (std::size_t a = 0; a <= values.size();) {
      const std::size_t b = std::min(values.find(',', a), values.size());
      const double v = parse_number("--values", values.substr(a, b - a));
      // ranges that catch a wrong unit (a grid size in m, a dt in ms) before a huge run starts
      if (s.kind == StudyKind::beam) {
        require_in_range("--values (beam elements)", v, 2, 10000);
        if (v != std::floor(v)) throw InvalidParameter("--values = '" + values + "': beam elements must be integers");
      } else if (s.kind == StudyKind::dt) {
        require_in_open_closed("--values (dt)", v, 0.0, 0.1 / presets::JellyfishbotParameters{}.actuation_frequency, "s");
      } else {
        require_in_range("--values (grid element size)", v, 0.005, 0.5, "mm");
      }
      s.values.push_back(v);
      a = b + 1;
    }
    std::sort(s.values.begin(), s.values.end(),
              [&](double x, double y) { return mesh_size(s.kind, x) > mesh_size(s.kind, y); });
    s.values.erase(std::unique(s.values.begin(), s.values.end()), s.values.end());
  }
  for (const Study& s : o.studies)
    for (double v : s.values) (void)discretised(s.kind, v, o.base);  // bad values fail now, by name
  return o;
}

// ---- the order of convergence ------------------------------------------------------------------

struct ObservedOrder {
  bool found = false;
  double order = 0;         // p
  double extrapolated = 0;  // c* = c3 + (c3 - c2) / (r23^p - 1)
  std::string note;         // how p was obtained, or why not
};

/// Richardson order from three values c_i at mesh sizes h1 > h2 > h3 (c(h) = c* + K h^p).
/// With r12 = h1/h2 and r23 = h2/h3, (c1 - c2) / (c2 - c3) = r23^p (r12^p - 1) / (r23^p - 1): the
/// right side increases monotonically in p (it is r^p for a constant ratio), solved by bisection.
ObservedOrder observed_order(double h1, double h2, double h3, double c1, double c2, double c3) {
  ObservedOrder o;
  const double r12 = h1 / h2, r23 = h2 / h3, ratio = (c1 - c2) / (c2 - c3);
  if (!(ratio > 0) || !std::isfinite(ratio)) {
    o.note = "differences change sign (or vanish): not in the monotone asymptotic range, no order";
    return o;
  }
  const auto rhs = [&](double p) { return std::pow(r23, p) * (std::pow(r12, p) - 1) / (std::pow(r23, p) - 1); };
  const bool constant = std::abs(r12 - r23) <= 1e-9 * r23;
  double lo = 0.01, hi = 12.0;
  if (constant) {
    o.order = std::log(ratio) / std::log(r23);
    o.note = "constant ratio r = " + std::to_string(r23).substr(0, 5) + ": p = ln(|c1-c2|/|c2-c3|)/ln r";
  } else {
    o.note = "ratios " + std::to_string(r12).substr(0, 5) + ", " + std::to_string(r23).substr(0, 5) +
             " not constant: order equation solved by bisection";
    if (ratio <= rhs(lo) || ratio >= rhs(hi)) {
      o.note += "; no root for p in [0.01, 12]";
      return o;
    }
    for (int k = 0; k < 200 && hi - lo > 1e-12; ++k) (rhs(0.5 * (lo + hi)) < ratio ? lo : hi) = 0.5 * (lo + hi);
    o.order = 0.5 * (lo + hi);
  }
  o.found = true;
  o.extrapolated = c3 + (c3 - c2) / (std::pow(r23, o.order) - 1);
  return o;
}

// ---- one run -------------------------------------------------------------------------------

/// Body y and tip (body frame) at every level, preallocated (no allocation in the time loop).
struct Trace {
  Vector t, y, tip_x, tip_y;
  explicit Trace(std::size_t levels) : t(levels), y(levels), tip_x(levels), tip_y(levels) {}
  template <class S>
  void operator()(const S& s, double time) {
    const auto i = static_cast<Eigen::Index>(s.step_count());
    const Vector2 tip = s.tip_in_body_frame();
    t(i) = time;
    y(i) = s.body_position().y();
    tip_x(i) = tip.x();
    tip_y(i) = tip.y();
  }
};

struct RunResult {
  double value = 0;
  long long unknowns = 0;
  std::size_t steps = 0;
  double speed = 0;           // c of the last cycle (m/s)
  double previous_speed = 0;  // c of the cycle before (NaN unless that is cycle 1 or later)
  double wall = 0;            // s, set-up included
};

std::size_t steps_of(const presets::JellyfishbotParameters& p, int cycles) {
  return static_cast<std::size_t>(std::ceil(cycles / (p.actuation_frequency * p.time_step) - 1e-9));
}

/// Grid cells of the run: with the steps, the work estimate behind the ETA.
double cells_of(const presets::JellyfishbotParameters& p) {
  const auto g = presets::jellyfishbot_grid(p, DomainMode::half);
  return static_cast<double>((g.x_lines().size() - 1) * (g.y_lines().size() - 1));
}

template <class Integrator>
RunResult run_with(const presets::JellyfishbotParameters& p, Integrator integrator, double value, int cycles) {
  const auto start = std::chrono::steady_clock::now();
  auto s = presets::jellyfishbot(p, std::move(integrator), DomainMode::half);
  RunResult r;
  r.value = value;
  r.unknowns = static_cast<long long>(s.fluid().num_dofs());
  r.steps = steps_of(p, cycles);
  Trace trace(r.steps + 1);
  ProgressObserver progress(r.steps, std::max<std::size_t>(1, r.steps / 40));
  s.integrate(r.steps, trace, progress);
  const analysis::StrokeCycle cycle{p.actuation_frequency, p.relaxation_fraction, p.contraction_fraction,
                                    p.glide_fraction, 0.0};
  const auto k = analysis::cycle_kinematics(trace.t, trace.y, trace.tip_x, trace.tip_y, cycle);
  if (k.size() != static_cast<std::size_t>(cycles))
    throw std::logic_error("convergence: the history holds " + std::to_string(k.size()) + " whole cycles, expected " +
                           std::to_string(cycles));
  r.speed = k.back().mean_speed;
  // periodicity: the last cycle against the one before, when that one is past the start-up (cycle >= 1)
  r.previous_speed = k.size() >= 3 ? k[k.size() - 2].mean_speed : std::nan("");
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

RunResult run_one(const Study& study, double value, const Options& o) {
  const presets::JellyfishbotParameters p = discretised(study.kind, value, o.base);
  return presets::with_integrator(p, [&](auto integrator) {
    return run_with(p, std::move(integrator), value, o.cycles);
  });
}

// ---- output ------------------------------------------------------------------------------

struct StudyResult {
  const Study* study;
  std::vector<RunResult> runs;
};

/// Relative change of run i against the next finer one (NaN for the finest).
double change_to_next(const std::vector<RunResult>& runs, std::size_t i) {
  return i + 1 < runs.size() ? (runs[i].speed - runs[i + 1].speed) / std::abs(runs[i + 1].speed) : std::nan("");
}

/// Rewrites the whole CSV (via a temporary and a rename): an abort leaves the finished rows.
void write_csv(const std::filesystem::path& path, const std::vector<StudyResult>& results) {
  const auto tmp = std::filesystem::path(path).concat(".tmp");
  {
    std::ofstream out(tmp);
    out << "study,value,unit,fluid_unknowns,steps,c_m_per_s,C,relative_change_to_next,wall_s\n";
    out.precision(10);
    for (const auto& sr : results)
      for (std::size_t i = 0; i < sr.runs.size(); ++i) {
        const RunResult& r = sr.runs[i];
        const double ch = change_to_next(sr.runs, i);
        out << sr.study->name << ',' << r.value << ',' << sr.study->unit << ',' << r.unknowns << ',' << r.steps << ','
            << r.speed << ',' << r.speed / presets::JellyfishbotParameters{}.reference_speed << ',';
        if (std::isfinite(ch)) out << ch;
        out << ',' << r.wall << '\n';
      }
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, path);
}

std::string format_value(StudyKind k, double v) {
  char b[32];
  std::snprintf(b, sizeof b, k == StudyKind::beam ? "%.0f" : "%g", v);
  return b;
}

void print_table(const StudyResult& sr, int cycles, const presets::JellyfishbotParameters& d) {
  const Study& st = *sr.study;
  const auto& runs = sr.runs;
  char held[160];
  if (st.kind == StudyKind::beam)
    std::snprintf(held, sizeof held, "dt = %g s, fluid elements %g mm at the swimmer", d.time_step, d.fluid_fine_size * 1e3);
  else if (st.kind == StudyKind::dt)
    std::snprintf(held, sizeof held, "%d beam elements, fluid elements %g mm at the swimmer", d.beam_elements,
                  d.fluid_fine_size * 1e3);
  else
    std::snprintf(held, sizeof held, "%d beam elements, dt = %g s", d.beam_elements, d.time_step);
  std::printf("\n## %s: %d cycle(s), c over the last; held: %s\n\n", st.quantity, cycles, held);
  std::printf("| %s | fluid unknowns | c (mm/s) | C = c/2.07 | change vs next finer | wall s | last vs previous cycle |\n",
              st.quantity);
  std::printf("|---:|---:|---:|---:|---:|---:|---:|\n");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunResult& r = runs[i];
    const double ch = change_to_next(runs, i);
    const double drift = (r.speed - r.previous_speed) / std::abs(r.speed);
    char chs[32] = "-", drs[32] = "-";
    if (std::isfinite(ch)) std::snprintf(chs, sizeof chs, "%+.2f %%", 100 * ch);
    if (std::isfinite(drift)) std::snprintf(drs, sizeof drs, "%+.2f %%", 100 * drift);
    std::printf("| %s | %lld | %.4f | %.4f | %s | %.1f | %s |\n", format_value(st.kind, r.value).c_str(), r.unknowns,
                r.speed * 1e3, r.speed / d.reference_speed, chs, r.wall, drs);
  }
  // chosen: the coarsest value from which every further refinement changes c by < 1 %
  std::size_t chosen = runs.size();
  for (std::size_t i = runs.size() - 1; i-- > 0;) {
    if (!(std::abs(change_to_next(runs, i)) < 0.01)) break;
    chosen = i;
  }
  std::printf("\nchange vs next finer = (c - c_next) / |c_next|; last vs previous cycle = (c_last - c_prev) / |c_last|\n"
              "(periodicity; '-' unless the previous cycle is past the start-up, i.e. with >= 3 cycles)\n");
  if (chosen < runs.size())
    std::printf("chosen %s = %s: the coarsest value from which every refinement changes c by < 1 %%\n", st.name,
                format_value(st.kind, runs[chosen].value).c_str());
  else
    std::printf("chosen %s: NONE -- %s\n", st.name,
                runs.size() < 2 ? "needs two runs" : "the finest pair still differs by >= 1 %");
  if (runs.size() >= 3) {
    const std::size_t n = runs.size();
    const RunResult &a = runs[n - 3], &b = runs[n - 2], &c = runs[n - 1];
    const ObservedOrder o = observed_order(mesh_size(st.kind, a.value), mesh_size(st.kind, b.value),
                                           mesh_size(st.kind, c.value), a.speed, b.speed, c.speed);
    std::printf("observed order from %s, %s, %s (%s): ", format_value(st.kind, a.value).c_str(),
                format_value(st.kind, b.value).c_str(), format_value(st.kind, c.value).c_str(), o.note.c_str());
    if (o.found && o.order >= 0.5)
      std::printf("p = %.2f, Richardson extrapolate c* = %.4f mm/s (finest differs by %+.2f %%)\n", o.order,
                  o.extrapolated * 1e3, 100 * (c.speed - o.extrapolated) / std::abs(o.extrapolated));
    else if (o.found)  // 1/(r^p - 1) would amplify the last difference more than 2.4-fold (r = 2)
      std::printf("p = %.2f: pre-asymptotic (p < 0.5), no extrapolation\n", o.order);
    else
      std::printf("none\n");
  } else {
    std::printf("observed order: needs three values\n");
  }
  std::fflush(stdout);
}

int run(const Options& o) {
  const presets::JellyfishbotParameters d;
  std::printf("# Convergence of the jellyfishbot's steady speed (Pramanik et al. 2023, Sec. II G, Fig. 3)\n\n");
  std::printf("reference case at the preset defaults: E = %g Pa, L = %g mm, h = %g mm, mu = %g Pa s, f_m = %g Hz, "
              "field range %g mT, half domain %g x %g mm, %s\n",
              d.youngs_modulus, d.swimmer_length * 1e3, d.thickness * 1e3, d.fluid_viscosity, d.actuation_frequency,
              d.field_range * 1e3, 0.5 * d.domain_width * 1e3, d.domain_height * 1e3, presets::integrator_name(o.base).c_str());
  if (std::any_of(o.studies.begin(), o.studies.end(), [](const Study& s) { return s.kind == StudyKind::grid; }))
    std::printf("grid study: the refinement box refines; far field kept (largest element %g mm, growth %g)\n",
                d.fluid_coarse_size * 1e3, d.fluid_growth);
  if (o.cycles < 2) std::printf("WARNING: --cycles 1 measures c over the start-up transient (cycle 0)\n");
  std::filesystem::create_directories(o.output_directory);
  const auto csv = o.output_directory / "convergence.csv";

  // work estimate (steps x grid cells) of every run, for the ETA
  std::vector<double> work;
  for (const Study& s : o.studies)
    for (double v : s.values) {
      const auto p = discretised(s.kind, v, o.base);
      work.push_back(static_cast<double>(steps_of(p, o.cycles)) * cells_of(p));
    }
  double work_done = 0, wall_done = 0;
  std::size_t index = 0;
  std::vector<StudyResult> results;
  for (const Study& s : o.studies) {
    results.push_back({&s, {}});
    for (double v : s.values) {
      double remaining = 0;
      for (std::size_t j = index; j < work.size(); ++j) remaining += work[j];
      std::fprintf(stderr, "[run %zu/%zu] %s = %s%s%s", index + 1, work.size(), s.name,
                   format_value(s.kind, v).c_str(), *s.unit ? " " : "", s.unit);
      if (work_done > 0) std::fprintf(stderr, "  (ETA of all remaining runs ~ %.0f s)", remaining * wall_done / work_done);
      std::fprintf(stderr, "\n");
      RunResult r;
      try {
        r = run_one(s, v, o);
      } catch (...) {  // keep what this study has so far on screen (the CSV has it already)
        if (!results.back().runs.empty()) print_table(results.back(), o.cycles, o.base);
        throw;
      }
      std::fprintf(stderr, "[run %zu/%zu] c = %.5g mm/s, %lld fluid unknowns, %zu steps, %.1f s\n", index + 1,
                   work.size(), r.speed * 1e3, r.unknowns, r.steps, r.wall);
      results.back().runs.push_back(r);
      write_csv(csv, results);
      work_done += work[index];
      wall_done += r.wall;
      ++index;
    }
    print_table(results.back(), o.cycles, o.base);
  }
  std::printf("\nwrote %s\n", csv.string().c_str());
  return 0;
}

// ---- --validate -----------------------------------------------------------------------------

int validate() {
  int failures = 0;
  const auto check = [&](bool ok, const std::string& what) {
    std::printf("  [%s] %s\n", ok ? "ok" : "FAIL", what.c_str());
    if (!ok) ++failures;
  };
  // (1) the order solver against a closed form c(h) = 2 + 0.5 h^1.5, constant and varying ratios
  {
    const auto c = [](double h) { return 2.0 + 0.5 * std::pow(h, 1.5); };
    const ObservedOrder a = observed_order(0.4, 0.2, 0.1, c(0.4), c(0.2), c(0.1));
    const ObservedOrder b = observed_order(1.0 / 60, 1.0 / 100, 1.0 / 140, c(1.0 / 60), c(1.0 / 100), c(1.0 / 140));
    std::printf("validate: order solver on c(h) = 2 + 0.5 h^1.5: p = %.9f (ratio 2), %.9f (ratios 5/3, 7/5)\n",
                a.order, b.order);
    check(a.found && std::abs(a.order - 1.5) < 1e-9 && std::abs(a.extrapolated - 2.0) < 1e-9,
          "constant ratio: p = 1.5 and c* = 2 (closed form)");
    check(b.found && std::abs(b.order - 1.5) < 1e-9 && std::abs(b.extrapolated - 2.0) < 1e-9,
          "non-constant ratios: order equation gives p = 1.5 and c* = 2");
    check(!observed_order(0.4, 0.2, 0.1, 1.0, 0.9, 0.95).found, "oscillating differences: no order reported");
  }
  // (2) the coupled swimmer's time-step order: body y(t) at three time steps halving, on a coarse
  // jellyfishbot at f_m = 20 Hz (the dt ladder is then in the asymptotic range at a few hundred steps)
  presets::JellyfishbotParameters p;
  p.beam_elements = 40;
  p.fluid_fine_size = 0.1e-3;
  p.fluid_coarse_size = 0.4e-3;
  p.fluid_growth = 1.3;
  p.actuation_frequency = 20.0;
  // the stroke shape is pinned (symmetric, a = 2, q = 6, no drift) so that a later calibration
  // of the preset's shape does not move these figures; the order is the integrator's, not the shape's
  p.stroke_offset = 0.0;
  p.relaxation_easing = 2.0;
  p.contraction_sharpness = 6.0;
  p.glide_drift = 0.0;
  p.coupling.tolerance = 1e-11;  // Newton error far below the dt differences (~1e-3 relative)
  p.coupling.stagnation_tolerance = 1e-10;
  const std::array<double, 3> dts{2e-4, 1e-4, 5e-5};
  // body y(t_end) at the three dt's with `integrator`, and its observed order checked in [lo, hi]
  const auto dt_order = [&](const presets::JellyfishbotParameters& q, const auto& integrator, const char* scheme,
                            double t_end, double lo, double hi, const std::string& what) {
    std::array<double, 3> y{};
    bool coupled = false;
    for (std::size_t k = 0; k < dts.size(); ++k) {
      presets::JellyfishbotParameters r = q;
      r.time_step = dts[k];
      auto s = presets::jellyfishbot(r, integrator, DomainMode::half);
      coupled = s.started_coupled();
      s.integrate_until(t_end);
      y[k] = s.body_position().y();
    }
    const ObservedOrder o = observed_order(dts[0], dts[1], dts[2], y[0], y[1], y[2]);
    std::printf("validate: %s, %s, B(0) = %g mT, a_0 %s; body y(t = %g T) at dt = %g, %g, %g s:\n"
                "  %.9g, %.9g, %.9g um; observed order p = %.3f\n",
                scheme, what.c_str(), magnetics::JellyfishStroke(q.stroke()).amplitude(0) * 1e3,
                coupled ? "of the coupled problem" : "= 0", t_end * q.actuation_frequency, dts[0], dts[1], dts[2],
                y[0] * 1e6, y[1] * 1e6, y[2] * 1e6, o.found ? o.order : std::nan(""));
    check(std::abs(y[2]) > 10 * std::abs(y[1] - y[2]), "the body moves (|y| > 10 x the change between the finest dt's)");
    char range[96];
    std::snprintf(range, sizeof range, "observed order in [%g, %g]", lo, hi);
    check(o.found && o.order >= lo && o.order <= hi, range);
    return std::abs(y[0] - y[2]);  // the largest dt's error against the finest
  };
  std::printf("validate: jellyfishbot with %d beam elements, fluid elements %g mm at the swimmer, f_m = %g Hz\n",
              p.beam_elements, p.fluid_fine_size * 1e3, p.actuation_frequency);
  const time::Newmark paper(time::NewmarkParameters{p.newmark_gamma, p.newmark_beta});
  const time::Newmark trapezoidal(time::NewmarkParameters{0.5, 0.25});
  const time::GeneralizedAlpha alpha(time::GeneralizedAlphaParameters{0.8});
  // (a) the study's integrator: gamma = 1 is first order (any gamma != 1/2: Hughes 1987, Sec. 9.1), and
  //     so is the frame velocity w = v_n (swimmer.hpp). The field starts at B(0) = -range/2, an
  //     impulsive start; a_0 enters no gamma = 1, beta = 1/2 step, so the start is a_0 = 0 either way.
  dt_order(p, paper, "Newmark gamma = 1, beta = 1/2", 0.2 / p.actuation_frequency, 0.8, 1.2, "impulsive start");
  // (b) trapezoidal Newmark gamma = 1/2, beta = 1/4 is second order. With the stroke shifted so that
  //     B(0) = 0 the load at t = 0 vanishes and a_0 = 0 is consistent.
  presets::JellyfishbotParameters q = p;
  q.stroke_offset = 0.5 * q.field_range;
  q.initial_acceleration = InitialAcceleration::zero;
  dt_order(q, trapezoidal, "trapezoidal Newmark", 0.1 / q.actuation_frequency, 1.8, 2.2,
           "stroke shifted up (B(0) = 0)");
  // (c) the impulsive start (B(0) != 0) with a_0 = 0 is inconsistent: one order is lost. The
  //     coupled a_0 (swimmer.hpp, InitialAcceleration::coupled, the default for an integrator that
  //     reads a_n) gives it back, for trapezoidal Newmark and generalized-alpha alike: over this
  //     ladder the error falls at least at second order, and at dt = 0.2 ms it is at least 5 times
  //     smaller than a_0 = 0's (against the finest run of each). Below dt ~ 25 us (the grid's
  //     viscous time h^2 / (4 nu)) the impulsive start's stiff viscous modes, which neither integrator
  //     resolves at these steps, take over and the observed order falls again (1.2 at 12.5 us); a
  //     start from B(0) = 0, as in (b), excites them too little to show.
  presets::JellyfishbotParameters z = p;
  z.initial_acceleration = InitialAcceleration::zero;
  const double inconsistent = dt_order(z, trapezoidal, "trapezoidal Newmark", 0.1 / p.actuation_frequency, 0.7, 1.3,
                                       "impulsive start");
  for (const double error : {dt_order(p, trapezoidal, "trapezoidal Newmark", 0.1 / p.actuation_frequency, 1.8, 5.0,
                                      "impulsive start"),
                             dt_order(p, alpha, "generalized-alpha rho_inf = 0.8", 0.1 / p.actuation_frequency, 1.8,
                                      5.0, "impulsive start")}) {
    std::printf("validate: error at dt = %g s, coupled a_0 / a_0 = 0: %.4f\n", dts[0], error / inconsistent);
    check(error * 5 <= inconsistent, "the coupled a_0's error at the largest dt is at least 5 times smaller");
  }
  std::printf("validate: %s\n", failures == 0 ? "all checks passed" : "FAILED");
  return failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  try {
    o = parse_command_line(argc, argv);
  } catch (const InvalidParameter& e) {
    std::fprintf(stderr, "convergence: %s\n", e.what());
    return 2;
  }
  if (o.help) {
    print_help();
    return 0;
  }
  try {
    return o.validate_only ? validate() : run(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\nconvergence: %s\n", e.what());
    return 1;
  }
}
