// The jellyfishbot of Pramanik, Verstappen & Onck (Phys. Rev. E 107, 014607, 2023) swimming in
// its reference fluid: the whole library at work (presets::jellyfishbot = corotational beam +
// Taylor-Hood Navier-Stokes fluid + Lagrange-multiplier coupling + Newmark), per-cycle kinematics.
//
// The story
// ---------
// A 2 mm strip of hard-magnetic elastomer, its two lappets magnetized along their length by
// the paper's Eq. 8-9, sits in a 5 x 4 mm channel of viscous fluid (mu = 0.1 Pa s). A uniform
// vertical field B0(t) rises slowly (relaxation: the lappets bend up), falls sharply
// (contraction: they sweep down and push fluid down) and holds (glide: the swimmer coasts).
// The swimmer moves up, body first, away from the channel's no-slip bottom 1.5 mm below its
// start (the preset's lab-fixed channel, `--domain` for the co-moving readings), and by default
// only the right half is simulated, with a symmetry line through the body.
//
// What the program does: prints the parameters and the paper's nondimensional numbers
// (analysis::nondimensional_numbers), runs the requested cycles while recording the history
// (CSV) and, optionally, VTK frames for ParaView, then prints the per-cycle kinematics table
// (analysis::analyse_swimming: displacement d, speed c, C = c / 2.07 mm/s, phase
// displacements, glide ratio, NAS) and writes two SVG plots: the tip loop in the body frame
// and the body displacement against time.
//
// No run is lost. Options come from the command line and from a parameter file (`--config
// run.ini`: `name = value`, the option names without "--"); all are gathered before any is
// applied, so their order does not matter, and options that contradict each other are refused.
// The bounds of every option, and the steps and output size of the run, are checked before any
// work. Before the first step the program writes `run.ini` into the output directory: the
// resolved value of every option, the version and the command line; `--config DIR/run.ini`
// repeats the run. Every cycle it writes a checkpoint (atomically), and `--restart DIR`
// continues a killed run from its last one, bit for bit as if it had not stopped. On SIGINT or
// SIGTERM it finishes the step, writes the history, the plots and the summary of the completed
// cycles and exits with 128 + the signal's number.
//
// The default run is the paper's reference case at the library's default discretisation (100
// beam elements, dt = 0.1 ms, the fluid grid chosen by examples/convergence), 10 cycles as in the
// paper's Fig. 6. `--coarse` is a quick look (40 elements, dt = 0.25 ms, 0.1 mm fluid elements).
// The stroke's free shape parameters are the preset's calibration (examples/calibrate): under
// the paper's description of the three phases the closest the waveform family comes to the
// paper's 2.07 mm/s is about 1.1 mm/s, and the program says so next to the speed it measures.
//
// `--validate` runs fast checks against independent references: the half-domain swimmer and the
// mirrored full-domain swimmer agree to solver precision, the full solution is mirror symmetric,
// the fluid velocity at the collocation points equals the beam's, a zero field moves nothing,
// and Table II's blood and water (rows 15 and 16) complete a coarse cycle each.

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "ephyra/analysis.hpp"
#include "ephyra/errors.hpp"
#include "ephyra/io.hpp"
#include "ephyra/presets.hpp"
#include "ephyra/swimmer.hpp"
#include "ephyra/sweep/stable_step.hpp"
#include "ephyra/version.hpp"
#include "../common/command_line.hpp"
#include "../common/integrator_choice.hpp"
#include "../common/nondimensional.hpp"
#include "../common/run_control.hpp"

namespace {

using namespace ephyra;
using Parameters = presets::JellyfishbotParameters;

// ---- the options --------------------------------------------------------------------------

// An option that sets one number of the parameters; `fields` are the names the library's own
// checks use for it, so that their messages can name the option the user typed.
struct NumberOption {
  const char* name;
  double Parameters::*member;
  const char* unit;
  std::vector<std::string> fields;
};

const std::vector<NumberOption>& number_options() {
  static const std::vector<NumberOption> options = {
      {"frequency", &Parameters::actuation_frequency, "Hz", {"jellyfishbot.actuation_frequency", "jellyfish_stroke.frequency"}},
      {"field-range", &Parameters::field_range, "T", {"jellyfishbot.field_range", "jellyfish_stroke.field_range"}},
      {"field-prefactor", &Parameters::field_prefactor, "", {"jellyfishbot.field_prefactor", "jellyfish_stroke.amplitude_prefactor"}},
      {"relaxation-fraction", &Parameters::relaxation_fraction, "", {"jellyfish_stroke.relaxation_fraction"}},
      {"contraction-fraction", &Parameters::contraction_fraction, "", {"jellyfish_stroke.contraction_fraction"}},
      {"glide-fraction", &Parameters::glide_fraction, "", {"jellyfish_stroke.glide_fraction"}},
      {"stroke-offset", &Parameters::stroke_offset, "T", {"jellyfish_stroke.offset"}},
      {"relaxation-easing", &Parameters::relaxation_easing, "", {"jellyfish_stroke.relaxation_easing"}},
      {"contraction-sharpness", &Parameters::contraction_sharpness, "", {"jellyfish_stroke.contraction_sharpness"}},
      {"glide-drift", &Parameters::glide_drift, "", {"jellyfish_stroke.glide_drift"}},
      {"contraction-delay", &Parameters::contraction_delay, "", {"jellyfish_stroke.contraction_delay"}},
      {"viscosity", &Parameters::fluid_viscosity, "Pa s", {"jellyfishbot.fluid_viscosity"}},
      {"fluid-density", &Parameters::fluid_density, "kg/m^3", {"jellyfishbot.fluid_density"}},
      {"youngs-modulus", &Parameters::youngs_modulus, "Pa", {"beam_section.youngs_modulus"}},
      {"dt", &Parameters::time_step, "s", {"jellyfishbot.time_step"}},
      {"rho-infinity", &Parameters::rho_infinity, "", {"jellyfishbot.rho_infinity", "generalized_alpha.rho_infinity"}},
      {"fine-size", &Parameters::fluid_fine_size, "m", {"jellyfishbot.fluid_fine_size"}},
      {"coarse-size", &Parameters::fluid_coarse_size, "m", {"jellyfishbot.fluid_coarse_size"}},
      {"growth", &Parameters::fluid_growth, "", {"jellyfishbot.fluid_growth"}},
      {"channel-travel", &Parameters::channel_travel, "m", {"jellyfishbot.channel_travel"}},
      {"vertical-proximity", &Parameters::vertical_proximity, "m", {"jellyfishbot.vertical_proximity"}},
      {"lateral-proximity", &Parameters::lateral_proximity, "m", {"jellyfishbot.lateral_proximity", "jellyfishbot.domain_width"}},
  };
  return options;
}

// The other options a run record holds, and those only the command line takes.
const std::vector<std::string> record_options = {"cycles",  "elements",     "mode",  "domain", "contact",
                                                 "integrator", "vtk-interval", "output"};
const std::vector<std::string> profile_options = {"fast", "coarse", "table2", "variant"};
const std::vector<std::string> command_line_only = {"config", "restart", "validate", "help", "test-kill-at-step",
                                                    "test-signal-at-step"};

// The caps checked before any work: a run beyond them is a typing error far more often than
// an intention (ten million steps of the default discretisation take about a day).
constexpr double max_steps = 1.0e7;
constexpr int max_beam_elements = 20000;
constexpr double max_output_bytes = 20.0e9;

struct Options {
  Parameters swimmer{};
  DomainMode mode = DomainMode::half;
  double cycles = 10.0;
  int vtk_interval = 0;  // 0: no VTK output
  std::filesystem::path output_directory = "jellyfishbot_output";
  bool validate_only = false;
  bool help = false;
  std::optional<std::filesystem::path> restart;
  std::size_t kill_at_step = 0, signal_at_step = 0;  // test hooks: SIGKILL / SIGINT to itself after that step
  examples::Settings settings;  // as given (the run record writes the resolved values instead)
  std::vector<std::string> profiles;  // the profiles applied, for the record's comment
};

void print_help() {
  const Options o;
  std::printf(
      "jellyfishbot: the magnetic jellyfish-inspired swimmer of Pramanik et al. (2023) in a viscous\n"
      "fluid; per-cycle kinematics, history CSV, SVG plots, optional VTK frames.\n\n"
      "Usage: jellyfishbot [options]     (--name value or --name=value, in any order)\n\n"
      "  --cycles N         actuation cycles, in (0, 100]                       default %g\n"
      "  --frequency F      f_m (Hz), > 0                                        default %g Hz\n"
      "  --field-range B    max - min of B0 over a cycle (T), >= 0               default %g T\n"
      "  --field-prefactor K  k of Table II, >= 0                                 default %g\n"
      "  --dt DT            time step (s), > 0                                   default %g s\n"
      "  --elements N       beam elements on the whole swimmer, even, in [2, %d] default %d\n"
      "  --fine-size H      fluid element size at the swimmer (m), > 0           default %g m\n"
      "  --coarse-size H, --growth G\n"
      "                     largest fluid element (m) and size ratio of neighbours  default %g m, %g\n"
      "  --integrator I     newmark (the paper's gamma = 1, beta = 1/2) | trapezoidal (gamma = 1/2, beta = 1/4)\n"
      "                     | generalized-alpha (second order; --rho-infinity R in [0, 1], default 0.8)  default newmark\n"
      "  --fast             the fast profile (presets::make_fast): generalized-alpha, dt = 0.2 ms, 0.05 mm fluid\n"
      "                     elements; c within 1 %% of the converged value at about a third of the defaults' work\n"
      "                     (the defaults are the paper's discretisation, presets::make_paper)\n"
      "  --coarse           quick look: 40 elements, dt = 0.25 ms, 0.1 mm / 0.4 mm fluid elements, growth 1.3\n"
      "  --stroke-offset B, --relaxation-easing A, --contraction-sharpness Q, --glide-drift D,\n"
      "  --contraction-delay E\n"
      "                     the stroke's free shape (jellyfish_stroke.hpp)     default %g T, %g, %g, %g, %g\n"
      "  --relaxation-fraction R, --contraction-fraction C, --glide-fraction G\n"
      "                     the stroke's phase split (sums to 1)              default %g, %g, %g\n"
      "  --variant S        Table I stroke split S1..S9 (sets the three fractions)\n"
      "  --viscosity MU, --fluid-density RHO, --youngs-modulus E\n"
      "                     fluid and lappet (Pa s, kg/m^3, Pa)                default %g, %g, %g\n"
      "  --table2 N         Table II row 1..17: its mu, f_m, k and EI (E = 12 EI / h^3)\n"
      "  --mode M           half (symmetry line) or full                         default half\n"
      "  --domain D         comoving-quiescent, comoving-open or lab-channel     default lab-channel\n"
      "                     (how the paper's domain is read: presets::DomainTreatment)\n"
      "  --channel-travel X lab-channel: how far the swimmer may swim (m)          default %g m\n"
      "  --vertical-proximity G, --lateral-proximity G\n"
      "                     gap from the undeformed swimmer to the bottom / the tip to the side wall (m)\n"
      "  --contact on|off   lappet closure and wall contact                     default on\n"
      "  --vtk-interval K   write fluid and beam VTK frames every K steps (0 = none)  default 0\n"
      "  --output DIR       output directory (created if missing)                default ./%s\n"
      "  --config FILE      read options from FILE (name = value, the names without --; '#' comments);\n"
      "                     options on the command line override it. DIR/run.ini repeats a run.\n"
      "  --restart DIR      continue the run in DIR from its last checkpoint (written every cycle);\n"
      "                     only --cycles may be given with it (to extend the run)\n"
      "  --validate         fast checks against independent references; exit 1 on failure\n"
      "  --help             this text\n"
      "  --test-kill-at-step N, --test-signal-at-step N\n"
      "                     for the tests: SIGKILL / SIGINT to itself after step N\n\n"
      "--fast, --coarse, --table2 and --variant set several values at once; an explicit option overrides\n"
      "the values --fast or --coarse set, and one that --table2 or --variant also sets is refused as a\n"
      "conflict; --fast and --coarse exclude each other.\n"
      "Before any work the run must have at least one step and at most %g, and its history and VTK\n"
      "frames at most %g GB. Output: run.ini, history.csv, cycles.csv, tip_loop.svg, displacement.svg,\n"
      "checkpoint.bin and vtk/ in DIR. The stroke's shape is calibrated on the reference case under the\n"
      "paper's description of its phases (examples/calibrate); the paper's 2.07 mm/s is out of its reach\n"
      "(about 1.1 mm/s at best).\n"
      "Exit codes: 0 ok, 1 failure, 2 bad command line, 128 + N stopped by signal N (130 SIGINT, 143 SIGTERM).\n",
      o.cycles, o.swimmer.actuation_frequency, o.swimmer.field_range, o.swimmer.field_prefactor, o.swimmer.time_step,
      max_beam_elements, o.swimmer.beam_elements, o.swimmer.fluid_fine_size, o.swimmer.fluid_coarse_size,
      o.swimmer.fluid_growth, o.swimmer.stroke_offset, o.swimmer.relaxation_easing, o.swimmer.contraction_sharpness,
      o.swimmer.glide_drift, o.swimmer.contraction_delay, o.swimmer.relaxation_fraction,
      o.swimmer.contraction_fraction, o.swimmer.glide_fraction, o.swimmer.fluid_viscosity, o.swimmer.fluid_density,
      o.swimmer.youngs_modulus, o.swimmer.channel_travel, o.output_directory.string().c_str(), max_steps,
      max_output_bytes * 1e-9);
}

bool contains(const std::vector<std::string>& list, const std::string& name) {
  return std::find(list.begin(), list.end(), name) != list.end();
}

bool known_option(const std::string& name) {
  for (const auto& n : number_options())
    if (name == n.name) return true;
  return contains(record_options, name) || contains(profile_options, name) || contains(command_line_only, name);
}

bool is_flag(const std::string& name) {
  return name == "fast" || name == "coarse" || name == "validate" || name == "help";
}

// "--dt (from run.ini:12)" or "--dt"
std::string where(const examples::Settings& s, const std::string& name) {
  const auto& source = s.at(name).source;
  return "--" + name + (source.rfind("--", 0) == 0 ? std::string() : " (" + source + ")");
}

// The library's message with its internal name (jellyfishbot.time_step) replaced by the option
// that sets it (--dt).
std::string in_option_terms(std::string message) {
  for (const auto& option : number_options())
    for (const auto& field : option.fields) {
      const auto at = message.find(field + " ");
      if (at != std::string::npos) return message.replace(at, field.size(), "--" + std::string(option.name) + " (" + field + ")");
    }
  const std::pair<const char*, const char*> others[] = {{"jellyfishbot.beam_elements", "--elements"}};
  for (const auto& [field, option] : others)
    if (const auto at = message.find(std::string(field) + " "); at != std::string::npos)
      return message.replace(at, std::string(field).size(), std::string(option) + " (" + field + ")");
  return message;
}

bool parse_switch(const std::string& option, const std::string& value) {
  if (value == "on" || value == "true" || value == "1") return true;
  if (value == "off" || value == "false" || value == "0") return false;
  throw InvalidParameter(option + " = '" + value + "': must be on or off");
}

// Applies the settings in a fixed order, whatever order they were given in: the profiles
// (--coarse, then --table2, then --variant), then every explicit value. Then checks the caps.
void resolve(Options& o) {
  const examples::Settings& s = o.settings;
  for (const auto& [name, entry] : s.entries())
    if (!known_option(name)) throw InvalidParameter("unknown option '--" + name + "' (" + entry.source + "; see --help)");
  auto& p = o.swimmer;
  const auto text = [&](const std::string& name) -> const std::string& { return s.at(name).value; };
  const bool fast = s.has("fast") && parse_switch(where(s, "fast"), text("fast"));
  if (fast) {
    if (s.has("coarse") && parse_switch(where(s, "coarse"), text("coarse")))
      throw InvalidParameter(where(s, "fast") + " conflicts with " + where(s, "coarse") +
                             ": both set the discretisation; give one or the other");
    presets::make_fast(p);
    o.profiles.push_back("fast");
  }
  if (s.has("coarse") && parse_switch(where(s, "coarse"), text("coarse"))) {
    presets::make_coarse(p);
    o.profiles.push_back("coarse");
  }
  if (s.has("table2")) {
    const int row = examples::parse_integer(where(s, "table2"), text("table2"), 1, 17);
    for (const char* set : {"frequency", "viscosity", "youngs-modulus", "field-prefactor"})
      if (s.has(set))
        throw InvalidParameter(where(s, set) + " conflicts with " + where(s, "table2") + " = " + text("table2") +
                               ", which sets f_m, mu, k and EI together (its k belongs to its f_m): give one or the other");
    p.apply(presets::table_two_row(row));
    o.profiles.push_back("table2 = " + text("table2"));
  }
  if (s.has("variant")) {
    const std::string& v = text("variant");
    if (v.size() != 2 || v[0] != 'S' || v[1] < '1' || v[1] > '9')
      throw InvalidParameter(where(s, "variant") + " = '" + v + "': must be one of S1 .. S9 (Table I)");
    for (const char* set : {"relaxation-fraction", "contraction-fraction", "glide-fraction"})
      if (s.has(set))
        throw InvalidParameter(where(s, set) + " conflicts with " + where(s, "variant") + " = " + v +
                               ", which sets the three phase fractions: give one or the other");
    p.apply(static_cast<presets::StrokeVariant>(v[1] - '1'));
    o.profiles.push_back("variant = " + v);
  }
  for (const auto& option : number_options())
    if (s.has(option.name)) p.*option.member = examples::parse_number(where(s, option.name), text(option.name));
  if (s.has("lateral-proximity")) p.domain_width = p.swimmer_length + 2.0 * p.lateral_proximity;
  if (s.has("elements")) p.beam_elements = examples::parse_integer(where(s, "elements"), text("elements"), 2, max_beam_elements);
  if (s.has("cycles")) o.cycles = examples::parse_number(where(s, "cycles"), text("cycles"));
  if (s.has("vtk-interval")) o.vtk_interval = examples::parse_integer(where(s, "vtk-interval"), text("vtk-interval"), 0, 10000000);
  if (s.has("output")) {
    o.output_directory = text("output");
    if (o.output_directory.empty()) throw InvalidParameter(where(s, "output") + " = '': must be a directory name");
  }
  if (s.has("mode")) {
    const std::string& m = text("mode");
    if (m == "half") o.mode = DomainMode::half;
    else if (m == "full") o.mode = DomainMode::full;
    else throw InvalidParameter(where(s, "mode") + " = '" + m + "': must be half or full");
  }
  if (s.has("domain")) {
    const std::string& m = text("domain");
    if (m == "comoving-quiescent") p.domain = presets::DomainTreatment::comoving_quiescent;
    else if (m == "comoving-open") p.domain = presets::DomainTreatment::comoving_open;
    else if (m == "lab-channel") p.domain = presets::DomainTreatment::lab_channel;
    else throw InvalidParameter(where(s, "domain") + " = '" + m + "': must be comoving-quiescent, comoving-open or lab-channel");
  }
  if (s.has("contact")) p.contact.enabled = parse_switch(where(s, "contact"), text("contact"));
  if (s.has("integrator")) examples::apply_integrator_option(p, where(s, "integrator"), text("integrator"));
  if (s.has("test-kill-at-step"))
    o.kill_at_step = static_cast<std::size_t>(examples::parse_integer(where(s, "test-kill-at-step"), text("test-kill-at-step"), 1));
  if (s.has("test-signal-at-step"))
    o.signal_at_step =
        static_cast<std::size_t>(examples::parse_integer(where(s, "test-signal-at-step"), text("test-signal-at-step"), 1));

  require_in_open_closed(s.has("cycles") ? where(s, "cycles") : "--cycles", o.cycles, 0.0, 100.0);
  try {
    p.validate();
  } catch (const InvalidParameter& e) {
    throw InvalidParameter(in_option_terms(e.what()));
  }
  // the caps, before anything is built: steps, then the output they would write
  const double steps = o.cycles / (p.actuation_frequency * p.time_step);
  const auto quoted = [&](const char* name, double value, const char* unit) {
    std::ostringstream os;
    os << "--" << name << " " << value << (unit[0] != '\0' ? " " : "") << unit;
    return os.str();
  };
  const std::string run = quoted("cycles", o.cycles, "") + " at " + quoted("frequency", p.actuation_frequency, "Hz") +
                          " and " + quoted("dt", p.time_step, "s");
  if (!(steps >= 0.5)) {
    std::ostringstream os;
    os << run << " is " << steps << " steps (cycles / (f_m dt)): the run must have at least one";
    throw InvalidParameter(os.str());
  }
  if (!(steps <= max_steps)) {
    std::ostringstream os;
    os << run << " is " << steps << " steps (cycles / (f_m dt)), more than the cap of " << max_steps
       << " (about a day of the default discretisation): lengthen --dt or shorten --cycles";
    throw InvalidParameter(os.str());
  }
  const auto grid = presets::jellyfishbot_grid(p, o.mode);
  const double nodes = double(2 * grid.elements_x() + 1) * double(2 * grid.elements_y() + 1);
  const double history_bytes = (steps + 1.0) * 240.0;  // 11 columns of up to 22 characters
  const double frame_bytes = 110.0 * nodes + 150.0 * double(grid.elements_x()) * grid.elements_y();  // base64 doubles
  const double vtk_bytes = o.vtk_interval > 0 ? std::floor(steps / o.vtk_interval + 1.0) * frame_bytes : 0.0;
  if (!(history_bytes + vtk_bytes <= max_output_bytes)) {
    std::ostringstream os;
    os << run << (o.vtk_interval > 0 ? " with --vtk-interval " + std::to_string(o.vtk_interval) : std::string())
       << " would write about " << (history_bytes + vtk_bytes) * 1e-9 << " GB (history " << history_bytes * 1e-9
       << " GB, VTK frames " << vtk_bytes * 1e-9 << " GB), more than the cap of " << max_output_bytes * 1e-9 << " GB"
       << (vtk_bytes > history_bytes ? ": raise --vtk-interval" : ": lengthen --dt or shorten --cycles");
    throw InvalidParameter(os.str());
  }
}

Options parse_command_line(int argc, char** argv) {
  Options o;
  examples::Settings line;
  std::vector<std::string> configs;
  examples::OptionReader r(argc, argv);
  while (r.next()) {
    const std::string& arg = r.argument();
    if (arg == "-h") {
      o.help = true;
      continue;
    }
    if (arg.rfind("--", 0) != 0) throw InvalidParameter("'" + arg + "': not an option (options start with --; see --help)");
    const std::string name = r.name().substr(2);
    if (!known_option(name)) throw InvalidParameter("unknown option '" + r.name() + "' (see --help)");
    if (is_flag(name) && arg == r.name()) {
      if (name == "help") o.help = true;
      else if (name == "validate") o.validate_only = true;
      else line.set(name, "on", r.name());
      continue;
    }
    if (line.has(name))
      throw InvalidParameter(r.name() + " given twice (" + line.at(name).value + " and " + r.value() + ")");
    if (name == "config") configs.push_back(r.value());
    else if (name == "restart") o.restart = r.value();
    else line.set(name, r.value(), r.name());
  }
  if (o.help || o.validate_only) return o;
  if (o.restart) {
    for (const auto& [name, entry] : line.entries())
      if (name != "cycles" && name.rfind("test-", 0) != 0)
        throw InvalidParameter("--" + name + " with --restart: a restart continues the run recorded in " +
                               (*o.restart / "run.ini").string() + "; only --cycles may be given with it");
    if (!configs.empty()) throw InvalidParameter("--config with --restart: the restart reads the run's own run.ini");
    examples::read_parameter_file(*o.restart / "run.ini", o.settings);
    o.settings.set("output", o.restart->string(), "--restart");
  }
  for (const auto& c : configs) examples::read_parameter_file(c, o.settings);
  for (const auto& [name, entry] : o.settings.entries())
    if (contains(command_line_only, name))
      throw InvalidParameter(entry.source + ": '" + name + "' can only be given on the command line");
  for (const auto& [name, entry] : line.entries()) o.settings.set(name, entry.value, entry.source);
  resolve(o);
  return o;
}

// The run record: every option's resolved value (no profile: the values it set are written
// out), readable with --config.
void write_run_record(const Options& o, const std::string& command, const std::string& note) {
  const Parameters& p = o.swimmer;
  io::write_file_atomically(o.output_directory / "run.ini", [&](std::ostream& os) {
    os << "# jellyfishbot run record (ephyra " << ephyra::version << "), written " << examples::utc_now() << "\n"
       << "# command: " << command << "\n";
    if (!o.profiles.empty()) {
      os << "# profiles applied:";
      for (const auto& pr : o.profiles) os << " " << pr << ";";
      os << " their values are written out below\n";
    }
    if (!note.empty()) os << "# " << note << "\n";
    os << "# repeat with: jellyfishbot --config run.ini (options on the command line override it)\n";
    char number[40];
    const auto put = [&](const char* name, double v) {  // the shortest text that reads back to v
      const auto end = std::to_chars(number, number + sizeof number, v).ptr;
      os << name << " = " << std::string_view(number, static_cast<std::size_t>(end - number)) << "\n";
    };
    put("cycles", o.cycles);
    for (const auto& option : number_options()) put(option.name, p.*option.member);
    os << "elements = " << p.beam_elements << "\n"
       << "mode = " << (o.mode == DomainMode::half ? "half" : "full") << "\n"
       << "domain = " << (p.domain == presets::DomainTreatment::lab_channel         ? "lab-channel"
                          : p.domain == presets::DomainTreatment::comoving_open     ? "comoving-open"
                                                                                    : "comoving-quiescent")
       << "\n"
       << "contact = " << (p.contact.enabled ? "on" : "off") << "\n"
       << "integrator = " << examples::integrator_option(p) << "\n"
       << "vtk-interval = " << o.vtk_interval << "\n"
       << "output = " << o.output_directory.string() << "\n";
  });
}

void print_parameters(const Options& o) {
  const auto& p = o.swimmer;
  std::printf("jellyfishbot (Pramanik, Verstappen & Onck 2023), %s domain\n", o.mode == DomainMode::half ? "half" : "full");
  std::printf("  E = %g Pa, L = %g mm (lappets %g mm), h = %g mm, rho = %g kg/m^3\n", p.youngs_modulus,
              p.swimmer_length * 1e3, 0.5 * p.swimmer_length * 1e3, p.thickness * 1e3, p.density);
  std::printf("  fluid mu = %g Pa s, rho_f = %g kg/m^3; domain %g x %g mm, %s, vertical proximity %g mm; Re = %.3g\n",
              p.fluid_viscosity, p.fluid_density, p.domain_width * 1e3, p.domain_height * 1e3,
              std::string(presets::domain_name(p.domain)).c_str(), p.vertical_proximity * 1e3, p.reynolds_number());
  std::printf("  stroke f_m = %g Hz, range %g mT x k = %g, split %.4g / %.4g / %.4g; shape: offset %g mT, a = %g,"
              " q = %g, drift %g, delay %g\n",
              p.actuation_frequency, p.field_range * 1e3, p.field_prefactor, p.relaxation_fraction,
              p.contraction_fraction, p.glide_fraction, p.stroke_offset * 1e3, p.relaxation_easing,
              p.contraction_sharpness, p.glide_drift, p.contraction_delay);
  std::printf("  beam %d elements, dt = %g s, %s; fluid elements %g mm at the swimmer\n", p.beam_elements, p.time_step,
              presets::integrator_name(p).c_str(), p.fluid_fine_size * 1e3);
  const analysis::NondimensionalParameters nd = examples::nondimensional_parameters(p, p.magnetization.tangential.m0);
  const auto n = analysis::nondimensional_numbers(nd);
  std::printf("  nondimensional: F_n = %.4g, I_n = %.4g, M_n = %.4g, R_n = %.4g, D_n = %.4g\n", n.fluid_number,
              n.inertia_number, n.magnetic_number, n.flapping_reynolds, n.diffusion_reynolds);
}

// The kinematics of the completed cycles, from the history on disk (the numbers a user's own
// script would read): the table on stdout, cycles.csv and the two plots.
void report(const Options& o, const std::filesystem::path& history_path) {
  const auto& p = o.swimmer;
  const io::CsvTable h = io::read_csv(history_path);
  const Vector t = h.column("t_s"), y = h.column("body_y_m"), tx = h.column("tip_x_body_m"), ty = h.column("tip_y_body_m");
  analysis::StrokeCycle cycle{p.actuation_frequency, p.relaxation_fraction, p.contraction_fraction, p.glide_fraction, 0.0};
  const auto k = analysis::analyse_swimming(t, y, tx, ty, h.column("tip_axis_distance_m"), cycle);
  io::CsvWriter table(o.output_directory / "cycles.csv",
                      {"cycle", "displacement_m", "mean_speed_m_s", "C", "relaxation_displacement_m",
                       "contraction_displacement_m", "glide_displacement_m", "glide_ratio", "NAS"},
                      false);
  std::printf("\n  cycle   d (mm)    c (mm/s)   C      r (mm)    k (mm)    g (mm)    GR      NAS\n");
  for (const auto& c : k.cycles) {
    std::printf("  %5d  %8.4f  %9.4f  %5.3f  %8.4f  %8.4f  %8.4f  %6.3f  %6.3f\n", c.cycle, c.displacement * 1e3,
                c.mean_speed * 1e3, c.normalised_speed, c.relaxation_displacement * 1e3,
                c.contraction_displacement * 1e3, c.glide_displacement * 1e3, c.glide_ratio, c.normalised_area_swept);
    table.write_row({double(c.cycle), c.displacement, c.mean_speed, c.normalised_speed, c.relaxation_displacement,
                     c.contraction_displacement, c.glide_displacement, c.glide_ratio, c.normalised_area_swept});
  }
  table.flush();
  if (k.steady.found)
    std::printf("  steady from cycle %d: c = %.4g mm/s (C = %.3f; the paper reports 2.07 mm/s, which no stroke shape\n"
                "  of the family reaches under the paper's phase constraints: examples/calibrate/README.md)\n",
                k.steady.first_cycle, k.steady_speed * 1e3, k.steady_normalised_speed);
  else
    std::printf("  no steady state within %zu cycle(s) (needs >= 3 with a settled displacement)\n", k.cycles.size());
  std::printf("  self-locking (tip within h/2 of the axis): %s, closest %.4g mm\n", k.self_locking.locked ? "yes" : "no",
              k.self_locking.min_distance * 1e3);

  io::SvgPlot loop;
  loop.set_title("tip trajectory in the body frame").set_xlabel("x_tip - x_body (mm)").set_ylabel("y_tip - y_body (mm)");
  loop.set_equal_aspect(true).add_series("right tip", Vector(tx * 1e3), Vector(ty * 1e3));
  loop.write(o.output_directory / "tip_loop.svg");
  io::SvgPlot disp;
  disp.set_title("body displacement").set_xlabel("t (s)").set_ylabel("y_body (mm)");
  disp.add_series("body", t, Vector(y * 1e3));
  disp.write(o.output_directory / "displacement.svg");
  std::printf("  wrote run.ini, %s, cycles.csv, tip_loop.svg, displacement.svg%s in %s\n",
              history_path.filename().string().c_str(), o.vtk_interval > 0 ? ", vtk/*.pvd" : "",
              o.output_directory.string().c_str());
}

// The tests' stand-in for a kill (SIGKILL: no cleanup at all) and for Ctrl-C (SIGINT, caught).
struct SignalAtStep {
  std::size_t kill = 0, interrupt = 0;
  template <class S>
  void operator()(const S& s, double) const {
    if (kill != 0 && s.step_count() == kill) std::raise(SIGKILL);
    if (interrupt != 0 && s.step_count() == interrupt) std::raise(SIGINT);
  }
};

template <class Swimmer>
int run_swimmer(const Options& o, const std::string& command, Swimmer& s) {
  const auto& p = o.swimmer;
  const auto steps = static_cast<std::size_t>(std::llround(o.cycles / (p.actuation_frequency * p.time_step)));
  const std::size_t per_cycle = std::max<std::size_t>(1, s.steps_per_cycle());
  const auto checkpoint_path = o.output_directory / "checkpoint.bin";
  const auto history_path = o.output_directory / "history.csv";
  std::size_t first = 0;
  if (o.restart) {
    std::ifstream is(checkpoint_path, std::ios::binary);
    if (!is)
      throw InvalidParameter("--restart " + o.restart->string() + ": no checkpoint.bin in it (the run stopped before its "
                             "first cycle ended): start it again with --config " + (*o.restart / "run.ini").string());
    s.read_checkpoint(is);
    first = s.step_count();
    write_run_record(o, command, "restarted from the checkpoint at step " + std::to_string(first) + ", " + examples::utc_now());
  } else {
    write_run_record(o, command, "");
  }
  std::printf("  %lld fluid unknowns, %zu collocation points (%lld per lappet), %zu steps%s\n",
              static_cast<long long>(s.fluid().num_dofs()), s.points().size(),
              static_cast<long long>(s.points_per_lappet()), steps,
              first > 0 ? (", continuing after step " + std::to_string(first)).c_str() : "");
  HistoryRecorder history = first > 0 ? HistoryRecorder::resume(history_path, first + 1, per_cycle)
                                      : HistoryRecorder(history_path, per_cycle);
  CheckpointObserver checkpoint(checkpoint_path, per_cycle, [&](std::size_t) { history.flush(); });
  const std::size_t remaining = steps > first ? steps - first : 0;
  ProgressObserver progress(remaining, std::max<std::size_t>(1, remaining / 50));
  const SignalAtStep test_signal{o.kill_at_step, o.signal_at_step};
  examples::catch_stop_signals();
  const examples::StopOnSignal stop;
  const auto t0 = std::chrono::steady_clock::now();
  int status = 0;
  try {
    if (o.vtk_interval > 0) {
      const auto interval = static_cast<std::size_t>(o.vtk_interval);
      VtkObserver vtk = first > 0 ? VtkObserver::resume(o.output_directory / "vtk", interval, first, s.options().start_time,
                                                        s.time_step())
                                  : VtkObserver(o.output_directory / "vtk", interval);
      s.integrate(remaining, history, checkpoint, progress, vtk, test_signal, stop);
    } else {
      s.integrate(remaining, history, checkpoint, progress, test_signal, stop);
    }
  } catch (const examples::Interrupted& e) {
    std::fprintf(stderr, "\njellyfishbot: %s; the last checkpoint is at step %zu (continue with --restart %s)\n", e.what(),
                 std::max(checkpoint.last_step(), first), o.output_directory.string().c_str());
    status = e.exit_code();
  } catch (const std::exception&) {
    try {  // what was computed is kept: the cycles completed before the failure
      report(o, history_path);
    } catch (const std::exception&) {
    }
    throw;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::size_t taken = s.step_count() - first;
  std::printf("  %zu steps in %.1f s wall: %.2f ms per step\n", taken, wall, taken > 0 ? 1e3 * wall / double(taken) : 0.0);
  report(o, history_path);
  return status;
}

int run(const Options& o, const std::string& command) {
  print_parameters(o);
  std::filesystem::create_directories(o.output_directory);
  return presets::with_integrator(o.swimmer, [&](auto integrator) {
    auto s = presets::jellyfishbot(o.swimmer, std::move(integrator), o.mode);
    return run_swimmer(o, command, s);
  });
}

// ---- --validate -----------------------------------------------------------------------------
int validate() {
  int failures = 0;
  const auto check = [&](bool ok, const char* what) {
    std::printf("  [%s] %s\n", ok ? "ok" : "FAIL", what);
    if (!ok) ++failures;
  };
  presets::JellyfishbotParameters p;
  presets::make_coarse(p);
  p.actuation_frequency = 20.0;
  p.time_step = 2.5e-4;
  p.coupling.tolerance = 1e-11;
  p.coupling.stagnation_tolerance = 1e-10;
  std::printf("validate: 30 steps of %g s at f_m = %g Hz, half and full domain\n", p.time_step, p.actuation_frequency);
  auto half = presets::jellyfishbot(p, DomainMode::half);
  auto full = presets::jellyfishbot(p, DomainMode::full);
  double diff = 0, mirror = 0, excursion = 0, constraint = 0;
  for (int n = 0; n < 30; ++n) {
    half.step();
    full.step();
    excursion = std::max(excursion, (half.tip_in_body_frame() - Vector2(0.5 * p.swimmer_length, 0)).norm());
    diff = std::max({diff, (half.body_position() - full.body_position()).norm(),
                     (half.tip_in_body_frame() - full.tip_in_body_frame()).norm()});
    const Vector2 c = full.body_position(), r = full.tip_position() - c, l = full.left_tip_position() - c;
    mirror = std::max({mirror, std::abs(c.x()), std::abs(r.x() + l.x()), std::abs(r.y() - l.y())});
    double worst = 0, scale = 0;
    for (std::size_t i = 0; i < half.points().size(); ++i) {
      const Vector2 v = half.point_velocity(i);
      worst = std::max(worst, (half.fluid().interpolate_velocity(half.point_position(i)) - v).norm());
      scale = std::max(scale, v.norm());
    }
    if (scale > 0) constraint = std::max(constraint, worst / scale);
  }
  std::printf("  tip excursion %.4g m; |half - full| %.3g m; mirror defect %.3g m; |u(X) - V|/|V| %.3g\n", excursion,
              diff, mirror, constraint);
  check(excursion > 0.02 * p.swimmer_length, "the field bends the lappets (tip excursion > 2 % of L)");
  check(diff < 1e-6 * excursion, "half domain = full domain (symmetric restriction), within 1e-6 of the excursion");
  check(mirror < 1e-6 * excursion, "full-domain solution mirror symmetric about the body axis");
  check(constraint < 1e-9, "fluid velocity at the collocation points = beam velocity (relative 1e-9)");
  p.field_range = 0.0;
  p.stroke_offset = 0.0;  // no mid level either: B0 = 0 throughout
  auto still = presets::jellyfishbot(p, DomainMode::half);
  still.integrate(30);
  check((still.body_position()).norm() < 1e-12 && (still.tip_position() - Vector2(0.5 * p.swimmer_length, 0)).norm() < 1e-12,
        "zero field: the swimmer stays at rest (|displacement| < 1e-12 m)");
  // Table II's thinnest fluids, which stopped inside the first cycle before the convective guard
  // and the lappet contact (a lappet leaving the grid, a Newton failure): one coarse cycle each
  // from rest, at the step the guard names when the coarse step is too long for them.
  for (const int row : {15, 16}) {
    presets::JellyfishbotParameters q;
    presets::make_coarse(q);
    q.channel_travel = 1.0e-3;
    q.apply(presets::table_two_row(row));
    sweep::StopRule one;
    one.max_cycles = 1;
    const auto r = sweep::run_case_at_stable_step(q, one, {8, 0.5});  // water: the guard's step shrinks as the lappets speed up
    std::printf("  Table II row %d (%s, mu = %g Pa s): %s after %d cycle(s), dt = %.4g s (%d run(s)), d = %.4g mm, "
                "closures %lld%s%s\n",
                row, std::string(presets::table_two_row(row).fluid).c_str(), q.fluid_viscosity,
                sweep::to_string(r.result.status).c_str(), r.result.cycles, r.time_step, r.attempts,
                r.result.displacements.empty() ? 0.0 : r.result.displacements.back() * 1e3, r.result.lappet_closures,
                r.result.message.empty() ? "" : ": ", r.result.message.c_str());
    const std::string what = "Table II row " + std::to_string(row) + " (" + std::string(presets::table_two_row(row).fluid) +
                             ") completes one coarse cycle without a SolverFailure";
    check(r.result.cycles == 1 && r.result.status != sweep::CaseStatus::diverged &&
              r.result.status != sweep::CaseStatus::failed,
          what.c_str());
  }
  std::printf("validate: %s\n", failures == 0 ? "all checks passed" : "FAILED");
  return failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // a log redirected to a file keeps every line written before a kill
  Options o;
  try {
    o = parse_command_line(argc, argv);
  } catch (const InvalidParameter& e) {
    std::fprintf(stderr, "jellyfishbot: %s\n", e.what());
    return 2;
  }
  if (o.help) {
    print_help();
    return 0;
  }
  try {
    return o.validate_only ? validate() : run(o, examples::command_line(argc, argv));
  } catch (const InvalidParameter& e) {
    std::fprintf(stderr, "\njellyfishbot: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\njellyfishbot: %s\n", e.what());
    return 1;
  }
}
