#include "cli.h"

#include <boost/program_options.hpp>
#include <fstream>
#include <set>
#include <sstream>

#include "grainlog/log_format/format_error.h"
#include "grainlog/log_format/run_id.h"
#include "grainlog/log_format/run_log.h"
#include "grainlog/vocabulary/config_keys.h"
#include "grainlog/vocabulary/input_error.h"

namespace po = boost::program_options;

namespace grainlog::app {
namespace {

// Registers one key bound to a config field, with its default shown as the
// shortest exact text.
template <typename T>
void key(po::options_description& d, const char* name, T& field, const std::string& help) {
  std::string shown;
  if constexpr (std::is_floating_point_v<T>)
    shown = formatNumber(field);
  else if constexpr (std::is_integral_v<T>)
    shown = std::to_string(field);
  else
    shown = field.empty() ? "\"\"" : field;
  d.add_options()(name, po::value<T>(&field)->default_value(field, shown), help.c_str());
}

// The config keys whose values are words: read as text, then parsed into
// their enums (wordsFrom, applyWords).
struct WordKeys {
  std::string protocol, profile, strain_snapshot_precision, lever_arm, tangential_spring, damping_form, normal_force,
      cell_motion, cell_control, axial_control, lateral_control, precision, pair_kernel;
};

WordKeys wordsFrom(const EngineConfig& c) {
  return {nameOf(kProtocolWords, c.run.protocol),
          nameOf(kLogProfileWords, c.output.profile),
          nameOf(kSnapshotPrecisionWords, c.output.strain_snapshot_precision),
          nameOf(kLeverArmWords, c.contact.lever_arm),
          nameOf(kTangentialSpringWords, c.contact.tangential_spring),
          nameOf(kDampingFormWords, c.contact.damping_form),
          nameOf(kNormalForceWords, c.contact.normal_force),
          nameOf(kCellMotionWords, c.contact.cell_motion),
          nameOf(kCellControlWords, c.cell.control),
          nameOf(kAxisControlWords, c.biaxial.control),
          nameOf(kAxisControlWords, c.biaxial.lateral_control),
          nameOf(kPrecisionWords, c.numerics.precision),
          nameOf(kPairKernelWords, c.numerics.pair_kernel)};
}

// The config keys. Every field of EngineConfig appears exactly once here.
po::options_description configOptions(EngineConfig& c, WordKeys& words) {
  po::options_description d("Config keys (INI: [section] then key = value; or --section.key=value)");
  key(d, "grains.count", c.grains.count, "number of disks N");
  key(d, "grains.size_ratio", c.grains.size_ratio, "Dmax/Dmin; disk areas uniform in [Amin, ratio^2 Amin]");
  key(d, "grains.seed", c.grains.seed, "seed of the size draw and of the random gas");
  key(d, "grains.from_file", c.grains.from_file,
      "start from this packing: a grainlog .h5 state, a LAMMPS data file (atom_style sphere) or a .csv table");
  key(d, "grains.from_run", c.grains.from_run,
      "continue the preparation of the run in this folder with a biaxial test (run.protocol = biaxial): from its "
      "prepared.h5, bit for bit as that run's own test starts; every key the preparation reads must be that run's");
  key(d, "contact.kappa", c.contact.kappa, "kn/sigma3, normal stiffness level (dimensionless)");
  key(d, "contact.stiffness_ratio", c.contact.stiffness_ratio, "kt/kn");
  key(d, "contact.mu", c.contact.mu, "Coulomb friction coefficient of the biaxial test (preparation uses 0)");
  key(d, "contact.damping_ratio", c.contact.damping_ratio, "zeta, normal viscous damping / critical damping");
  d.add_options()("contact.lever_arm", po::value<std::string>(&words.lever_arm)->default_value(words.lever_arm),
                  "lever arms of the spin terms (sliding velocity, torque): contact_point (R - delta/2, "
                  "mid-overlap: angular momentum conserved exactly) or radius (R: Cundall-Strack's and LAMMPS's)");
  d.add_options()("contact.tangential_spring",
                  po::value<std::string>(&words.tangential_spring)->default_value(words.tangential_spring),
                  "how the tangential spring follows a turning contact: rotate (kept whole along the new tangent) or "
                  "project (its projection on the new tangent, LAMMPS's gran/hooke/history)");
  d.add_options()("contact.damping_form",
                  po::value<std::string>(&words.damping_form)->default_value(words.damping_form),
                  "normal damping of a pair: ratio (gamma_n = 2 zeta sqrt(kn m_ij), zeta = contact.damping_ratio) or "
                  "per_mass (gamma_n = m_ij contact.damping_per_mass, LAMMPS's gran/hooke/history)");
  key(d, "contact.damping_per_mass", c.contact.damping_per_mass,
      "LAMMPS's gamma_n, a rate (1/time), used by contact.damping_form = per_mass");
  d.add_options()("contact.normal_force",
                  po::value<std::string>(&words.normal_force)->default_value(words.normal_force),
                  "clamped (the damped normal force is never negative; LAMMPS's limit_damping) or signed (the "
                  "dashpot may pull while overlapping disks separate, friction capped at mu |f_n|: LAMMPS's default)");
  d.add_options()("contact.cell_motion", po::value<std::string>(&words.cell_motion)->default_value(words.cell_motion),
                  "whether a contact's relative velocity in the biaxial test holds the cell's homogeneous motion "
                  "hdot h^-1 l: included (the contact points' true relative velocity) or excluded (the grains' own "
                  "velocities only, as LAMMPS's fix nph sees them: no contact damps the cell's motion)");
  key(d, "time.step_factor", c.time.step_factor,
      "dt = factor * sqrt(m_min/kn), m_min the lightest grain of the packing, generated or read (paper: 1/25)");
  key(d, "cell.mass_ratio", c.cell.mass_ratio, "cell mass per axis / total grain mass");
  key(d, "cell.damping", c.cell.damping, "cell viscous damping as a ratio: c_h = 2 damping sqrt(M kn)");
  d.add_options()("cell.control", po::value<std::string>(&words.cell_control)->default_value(words.cell_control),
                  "the biaxial test's stress-controlled sides: inertial (the cell's equation of motion) or "
                  "berendsen (rescaled at each step's end, LAMMPS's fix press/berendsen with dilate all; stress "
                  "control on both sides only)");
  key(d, "cell.berendsen_time", c.cell.berendsen_time,
      "Berendsen's coupling time tau_p (LAMMPS's Pdamp, time units), for cell.control = berendsen");
  key(d, "cell.bulk_modulus", c.cell.bulk_modulus,
      "Berendsen's bulk modulus K (LAMMPS's modulus, units of sigma3), for cell.control = berendsen");
  key(d, "neighbor.skin", c.neighbor.skin, "Verlet-list skin, in units of Dmin");
  key(d, "prepare.phi_initial", c.prepare.phi_initial, "packing fraction of the initial random gas");
  key(d, "prepare.inertial_number", c.prepare.inertial_number,
      "cap on the compression rate, as I = |hdot/h| sqrt(mbar/sigma3)");
  key(d, "prepare.fire_alpha", c.prepare.fire_alpha,
      "FIRE's steering of the loaded packing toward its enthalpy minimum, alpha (0: off, the contacts' damping "
      "alone, the paper's; 0.1: FIRE's usual)");
  key(d, "prepare.stress_tolerance", c.prepare.stress_tolerance, "equilibrium: |sigma_aa - sigma3|/sigma3 below this");
  key(d, "prepare.velocity_tolerance", c.prepare.velocity_tolerance,
      "equilibrium: rms velocity / sqrt(sigma3/rho), and the cell's I, below this");
  key(d, "prepare.force_tolerance", c.prepare.force_tolerance,
      "equilibrium: mean |net force| / mean normal force below this");
  key(d, "prepare.check_every", c.prepare.check_every, "steps between equilibrium checks");
  key(d, "prepare.max_steps", c.prepare.max_steps, "error if not in equilibrium after this many steps");
  d.add_options()("biaxial.control", po::value<std::string>(&words.axial_control)->default_value(words.axial_control),
                  "axial side (y): stress (sigma1 raised by dsigma1 every step, the paper's) or strain "
                  "(compressed at biaxial.strain_rate)");
  key(d, "biaxial.strain_rate", c.biaxial.strain_rate,
      "d eps1/dt under biaxial.control = strain, compression positive, per unit time (0: side held fixed)");
  d.add_options()("biaxial.lateral_control",
                  po::value<std::string>(&words.lateral_control)->default_value(words.lateral_control),
                  "lateral side (x): stress (sigma3 held) or strain (moved at biaxial.lateral_strain_rate)");
  key(d, "biaxial.lateral_strain_rate", c.biaxial.lateral_strain_rate,
      "hdot_x/h_x under biaxial.lateral_control = strain, extension positive (0: side held fixed)");
  key(d, "biaxial.dsigma1", c.biaxial.dsigma1, "sigma1 increment per time step, units of sigma3 (paper: 1e-6)");
  key(d, "biaxial.early_dsigma1", c.biaxial.early_dsigma1,
      "a faster start: sigma1 raised by this per step until the imposed tau/sigma3 reaches biaxial.early_until_tau, "
      "by biaxial.dsigma1 after (0: dsigma1 throughout, the paper's)");
  key(d, "biaxial.early_until_tau", c.biaxial.early_until_tau,
      "the imposed tau/sigma3 where biaxial.early_dsigma1 gives way to biaxial.dsigma1");
  key(d, "biaxial.stop_tau", c.biaxial.stop_tau, "stop when tau/sigma3 = (sigma1 - sigma3)/sigma3 reaches this");
  key(d, "biaxial.stop_eps1", c.biaxial.stop_eps1, "stop when the axial strain eps1 reaches this");
  key(d, "biaxial.stop_inertial_number", c.biaxial.stop_inertial_number,
      "stop when I (over one macro interval) reaches this");
  d.add_options()("run.protocol", po::value<std::string>(&words.protocol)->default_value(words.protocol),
                  "prepare, biaxial (needs grains.from_file or grains.from_run) or prepare+biaxial");
  key(d, "run.max_steps", c.run.max_steps, "hard cap on the run's global step count");
  key(d, "run.threads", c.run.threads, "threads of the step (results are identical for any value)");
  key(d, "output.dir", c.output.dir, "directory for everything the run writes (created)");
  key(d, "output.macro_every", c.output.macro_every, "steps between macro samples (rows of macro.csv and of the log)");
  key(d, "output.snapshot_every_steps", c.output.snapshot_every_steps,
      "steps between snapshots; 0: 100 sqrt(N), the paper's window T");
  key(d, "output.snapshot_every_eps1", c.output.snapshot_every_eps1,
      "axial strain between snapshots in the biaxial test (0: off)");
  key(d, "output.snapshot_max_inertial_number", c.output.snapshot_max_inertial_number,
      "the strain cadence pauses while the last sample's I is at or above this (dense flow)");
  key(d, "output.event_force_bits", c.output.event_force_bits,
      "mantissa bits kept of slip events' fn, ft (23: float32 exact; 10: relative error < 2^-11)");
  d.add_options()("output.profile", po::value<std::string>(&words.profile)->default_value(words.profile),
                  "full: snapshots every T and d eps_p (multi-scale analysis); minimal: slip onsets, macro series "
                  "and a snapshot every 100 T (resume, chi4), no strain snapshots");
  d.add_options()(
      "output.strain_snapshot_precision",
      po::value<std::string>(&words.strain_snapshot_precision)->default_value(words.strain_snapshot_precision),
      "float64, or float32: the strain snapshots keep positions, velocities and forces as float32 "
      "(a third to a half less log); step snapshots, the resume points, stay float64");
  key(d, "numerics.max_overlap", c.numerics.max_overlap,
      "stop with an error if an overlap exceeds this fraction of the smaller radius");
  d.add_options()("numerics.precision", po::value<std::string>(&words.precision)->default_value(words.precision),
                  "the pair kernel's arithmetic: double, or mixed (each contact's geometry and force in float; "
                  "positions, springs, torques and sums in double; its price in docs/tradeoffs.md)");
  d.add_options()("numerics.pair_kernel", po::value<std::string>(&words.pair_kernel)->default_value(words.pair_kernel),
                  "vector: the pair pass evaluates a vector register's width of pairs at a time; scalar: one "
                  "at a time. The same bits (mixed precision and frictionless scenes always run scalar)");
  return d;
}

po::options_description programOptions() {
  po::options_description d("Options");
  d.add_options()("help,h", "print this help and exit")("version", "print the version and exit")(
      "check", "check the config (and read grains.from_file), then exit without writing anything")(
      "overwrite", "replace the outputs of an earlier run in output.dir")(
      "convert", po::value<std::vector<std::string>>()->multitoken(),
      "IN OUT: convert a packing between formats (.h5, .data/.lmp, .csv) and exit")(
      "config", po::value<std::string>(), "INI config file (also the first positional argument)")(
      "resume", po::value<std::string>(),
      "LOG: continue the run logged in LOG from its last snapshot (config from the log; only run.max_steps "
      "and run.threads may be given)");
  return d;
}

// The value of a word key, or an InputError naming the key and its words.
template <typename Enum, size_t N>
Enum parseWord(const char* key, const std::string& text, const Words<Enum, N>& words) {
  if (const std::optional<Enum> value = valueOf(words, text)) return *value;
  throw InputError(invalidValue(key, text, "must be " + wordList(words)));
}

void applyWords(const WordKeys& words, EngineConfig& c) {
  c.run.protocol = parseWord("run.protocol", words.protocol, kProtocolWords);
  c.output.profile = parseWord("output.profile", words.profile, kLogProfileWords);
  c.output.strain_snapshot_precision =
      parseWord("output.strain_snapshot_precision", words.strain_snapshot_precision, kSnapshotPrecisionWords);
  c.contact.lever_arm = parseWord("contact.lever_arm", words.lever_arm, kLeverArmWords);
  c.contact.tangential_spring = parseWord("contact.tangential_spring", words.tangential_spring, kTangentialSpringWords);
  c.contact.damping_form = parseWord("contact.damping_form", words.damping_form, kDampingFormWords);
  c.contact.normal_force = parseWord("contact.normal_force", words.normal_force, kNormalForceWords);
  c.contact.cell_motion = parseWord("contact.cell_motion", words.cell_motion, kCellMotionWords);
  c.cell.control = parseWord("cell.control", words.cell_control, kCellControlWords);
  c.biaxial.control = parseWord("biaxial.control", words.axial_control, kAxisControlWords);
  c.biaxial.lateral_control = parseWord("biaxial.lateral_control", words.lateral_control, kAxisControlWords);
  c.numerics.precision = parseWord("numerics.precision", words.precision, kPrecisionWords);
  c.numerics.pair_kernel = parseWord("numerics.pair_kernel", words.pair_kernel, kPairKernelWords);
}

std::string anyText(const boost::any& v) {
  if (auto* d = boost::any_cast<double>(&v)) return formatNumber(*d);
  if (auto* i = boost::any_cast<int64_t>(&v)) return std::to_string(*i);
  if (auto* u = boost::any_cast<uint64_t>(&v)) return std::to_string(*u);
  if (auto* n = boost::any_cast<int>(&v)) return std::to_string(*n);
  if (auto* s = boost::any_cast<std::string>(&v)) return *s;
  return "?";
}

// A resumed run is the logged run: only its length and thread count may change.
void requireResumableOverrides(const po::parsed_options& given, bool has_config_file) {
  if (has_config_file) throw InputError("--resume takes the config from the log; give no config file");
  for (const po::option& o : given.options) {
    if (o.string_key == "resume" || o.string_key == "run.max_steps" || o.string_key == "run.threads") continue;
    if (o.string_key.find('.') == std::string::npos) continue;  // program options
    throw InputError(invalidValue(o.string_key, o.value.empty() ? std::string() : o.value.front(),
                                  "cannot change when resuming; only run.max_steps and run.threads can"));
  }
}

// The config a run log's header holds; `what` names the log in the error
// (the option that named it).
std::string loggedConfig(const std::string& dir, const std::string& what) {
  try {
    return log::readRunHeader(dir + "/header.h5").config_ini;
  } catch (const log::FormatError& e) {
    throw InputError(what + ": not a readable run log: " + e.what());
  }
}

// Keys the preparation does not read (the biaxial test's, the run's and
// the output's): a run continuing another run's preparation may set them
// as it likes. numerics.pair_kernel gives the same bits with any kernel.
bool preparationIgnores(const std::string& key) {
  for (const char* section : {"biaxial.", "run.", "output."})
    if (key.rfind(section, 0) == 0) return true;
  static const std::set<std::string> keys{"grains.from_run",     "contact.mu",        "contact.cell_motion",
                                          "cell.control",        "cell.bulk_modulus", "cell.berendsen_time",
                                          "numerics.pair_kernel"};
  return keys.count(key) > 0;
}

// grains.from_run: every key the preparation reads must be the one the run
// in that folder was prepared with (its log's config), or the test would
// not start from the packing this config describes.
void requireTheSamePreparation(const po::variables_map& vm, const po::options_description& keys,
                               const std::string& dir) {
  const std::string logged = loggedConfig(dir, "grains.from_run = " + dir);
  EngineConfig source_config;
  WordKeys source_words = wordsFrom(source_config);
  const po::options_description source_keys = configOptions(source_config, source_words);
  po::variables_map source;
  std::istringstream in(logged);
  try {
    po::store(po::parse_config_file(in, source_keys, false), source);
  } catch (const po::error& e) {
    throw InputError("grains.from_run = " + dir + ": its log's config does not read back: " + e.what());
  }
  std::string differing;
  for (const auto& option : keys.options()) {
    const std::string& name = option->long_name();
    if (preparationIgnores(name)) continue;
    const std::string mine = anyText(vm[name].value()), theirs = anyText(source[name].value());
    if (mine != theirs) differing += (differing.empty() ? "" : ", ") + name + " = " + mine + " (" + theirs + " there)";
  }
  if (!differing.empty())
    throw InputError("grains.from_run = " + dir + ": the run there was prepared with other keys: " + differing +
                     "; a run continuing a preparation keeps every key it reads (all but biaxial.*, run.*, "
                     "output.*, contact.mu, contact.cell_motion and the Berendsen cell's keys)");
}

// Every config key in effect, grouped by section, as an INI file (a key
// of log::keysWrittenOnlyAwayFromDefault only away from its default).
std::string resolvedIni(const po::variables_map& vm, const po::options_description& keys) {
  std::ostringstream out;
  std::string section;
  std::map<std::string, std::string> sorted;
  for (const auto& option : keys.options()) {
    const std::string text = anyText(vm[option->long_name()].value());
    const auto quiet = log::keysWrittenOnlyAwayFromDefault().find(option->long_name());
    if (quiet == log::keysWrittenOnlyAwayFromDefault().end() || text != quiet->second)
      sorted[option->long_name()] = text;
  }
  for (const auto& [name, value] : sorted) {
    const std::string sec = name.substr(0, name.find('.'));
    if (sec != section) {
      out << (section.empty() ? "" : "\n") << "[" << sec << "]\n";
      section = sec;
    }
    out << name.substr(name.find('.') + 1) << " = " << value << "\n";
  }
  return out.str();
}

}  // namespace

std::string helpText() {
  EngineConfig defaults;
  WordKeys words = wordsFrom(defaults);
  std::ostringstream out;
  out << "Usage: grainlog-sim [CONFIG.ini] [--section.key=value ...] [--overwrite]\n"
         "       grainlog-sim --resume LOG [--run.max_steps=S] [--run.threads=T]\n"
         "       grainlog-sim --convert IN OUT\n\n"
         "Runs a 2D frictional-disk DEM simulation in a stress-controlled periodic cell\n"
         "(preparation and/or biaxial test) and writes its run log (header.h5, stream.glog,\n"
         "snapshots/), macro.csv and packings into output.dir.\n"
         "Units: sigma3 = 1, Dmax = 1, 2D mass density = 1. A packing read from grains.from_file keeps its\n"
         "own lengths and masses (nothing is rescaled; the files' units attribute gives its Dmax).\n"
         "Defaults are the paper's values.\n\n"
      << programOptions() << "\n"
      << configOptions(defaults, words);
  return out.str();
}

CommandLine parseCommandLine(int argc, const char* const* argv) {
  CommandLine cl;
  WordKeys words = wordsFrom(cl.config);
  po::options_description keys = configOptions(cl.config, words);
  po::options_description all;
  all.add(programOptions()).add(keys);
  po::positional_options_description positional;
  positional.add("config", 1);
  po::variables_map vm;
  try {
    const po::parsed_options given = po::command_line_parser(argc, argv).options(all).positional(positional).run();
    po::store(given, vm);
    if (vm.count("resume")) {
      cl.resume_dir = vm["resume"].as<std::string>();
      requireResumableOverrides(given, vm.count("config") > 0);
      // Values given on the command line were stored first and win.
      std::istringstream logged(loggedConfig(cl.resume_dir, "--resume " + cl.resume_dir));
      po::store(po::parse_config_file(logged, keys, false), vm);
    } else if (vm.count("config")) {
      cl.config_file = vm["config"].as<std::string>();
      std::ifstream in(cl.config_file);
      if (!in) throw InputError("config file " + cl.config_file + ": cannot open it");
      // Values given on the command line were stored first and win.
      po::store(po::parse_config_file(in, keys, false), vm);
    }
    po::notify(vm);
  } catch (const po::error& e) {
    throw InputError(std::string(cl.config_file.empty() ? "" : cl.config_file + ": ") + e.what());
  }
  cl.help = vm.count("help") > 0;
  cl.version = vm.count("version") > 0;
  cl.overwrite = vm.count("overwrite") > 0;
  cl.check = vm.count("check") > 0;
  if (vm.count("convert")) {
    const auto files = vm["convert"].as<std::vector<std::string>>();
    if (files.size() != 2) throw InputError("--convert needs two files: IN OUT");
    cl.convert_from = files[0];
    cl.convert_to = files[1];
  }
  applyWords(words, cl.config);
  if (!cl.resume_dir.empty()) cl.config.output.dir = cl.resume_dir;  // the log may have moved
  cl.resolved_ini = resolvedIni(vm, keys);
  if (cl.resume_dir.empty()) {
    ConfigValues in_effect;
    for (const auto& option : keys.options())
      in_effect[option->long_name()] = anyText(vm[option->long_name()].value());
    for (const auto& option : keys.options())
      if (!vm[option->long_name()].defaulted() && runIgnoresKey(option->long_name(), in_effect))
        cl.ignored_keys.push_back(option->long_name());
  }
  if (cl.resume_dir.empty() && !cl.help && !cl.version && !cl.config.grains.from_run.empty())
    requireTheSamePreparation(vm, keys, cl.config.grains.from_run);
  return cl;
}

}  // namespace grainlog::app
