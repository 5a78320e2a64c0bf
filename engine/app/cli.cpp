#include "cli.h"

#include <boost/program_options.hpp>
#include <fstream>
#include <map>
#include <sstream>
#include <type_traits>
#include <vector>

#include "grainlog/log_format/format_error.h"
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

// The text of each word key while the options are read, parsed into its
// enum after (applyWords); the map's nodes stay where the options point.
using WordTexts = std::map<std::string, std::string>;

// Registers one key of the table bound to its member: a number or a text
// as itself, a word key as its text.
template <typename T>
void addKey(po::options_description& d, const char* name, T& field, WordTexts& words) {
  const std::string help = helpOf(*findConfigKey(name));
  if constexpr (std::is_enum_v<T>) {
    std::string& text = words[name];
    text = nameOf(wordsOf(field), field);
    d.add_options()(name, po::value<std::string>(&text)->default_value(text), help.c_str());
  } else {
    key(d, name, field, help);
  }
}

// The config keys, from the key table: every member of EngineConfig, once.
po::options_description configOptions(EngineConfig& c, WordTexts& words) {
  po::options_description d("Config keys (INI: [section] then key = value; or --section.key=value)");
#define GRAINLOG_CONFIG_SECTION(section, Struct)
#define GRAINLOG_CONFIG_SECTION_END(section)
#define GRAINLOG_CONFIG_KEY(section, name, ...) addKey(d, #section "." #name, c.section.name, words);
#include "grainlog/vocabulary/config_keys.def"
#undef GRAINLOG_CONFIG_KEY
#undef GRAINLOG_CONFIG_SECTION_END
#undef GRAINLOG_CONFIG_SECTION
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

template <typename T>
void applyWord(const char* name, T& field, const WordTexts& words) {
  if constexpr (std::is_enum_v<T>) field = parseWord(name, words.at(name), wordsOf(field));
}

void applyWords(const WordTexts& words, EngineConfig& c) {
#define GRAINLOG_CONFIG_SECTION(section, Struct)
#define GRAINLOG_CONFIG_SECTION_END(section)
#define GRAINLOG_CONFIG_KEY(section, name, ...) applyWord(#section "." #name, c.section.name, words);
#include "grainlog/vocabulary/config_keys.def"
#undef GRAINLOG_CONFIG_KEY
#undef GRAINLOG_CONFIG_SECTION_END
#undef GRAINLOG_CONFIG_SECTION
}

// "biaxial.*, run.*, contact.mu": the keys without `role`, a section whose
// keys all lack it as section.*.
std::string keysWithout(KeyRole role) {
  std::map<std::string, std::vector<std::string>> lacking;
  std::map<std::string, size_t> in_section;
  std::vector<std::string> sections;
  for (const ConfigKey& k : configKeys()) {
    const std::string section = k.name.substr(0, k.name.find('.'));
    if (in_section[section]++ == 0) sections.push_back(section);
    if (!k.has(role)) lacking[section].push_back(k.name);
  }
  std::string whole, single;
  for (const std::string& section : sections) {
    const std::vector<std::string>& keys = lacking[section];
    if (keys.empty()) continue;
    if (keys.size() == in_section[section]) {
      whole += (whole.empty() ? "" : ", ") + section + ".*";
      continue;
    }
    for (const std::string& k : keys) single += (single.empty() ? "" : ", ") + k;
  }
  return whole + (whole.empty() || single.empty() ? "" : ", ") + single;
}

// "run.max_steps and run.threads": the keys with `role`.
std::string keysWith(KeyRole role) {
  std::vector<std::string> names;
  for (const ConfigKey& k : configKeys())
    if (k.has(role)) names.push_back(k.name);
  std::string text;
  for (size_t i = 0; i < names.size(); ++i)
    text += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
  return text;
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
    const ConfigKey* key = findConfigKey(o.string_key);
    if (!key || key->has(kResumable)) continue;  // program options, and what a resumed run may change
    throw InputError(invalidValue(o.string_key, o.value.empty() ? std::string() : o.value.front(),
                                  "cannot change when resuming; only " + keysWith(kResumable) + " can"));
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

// grains.from_run: every key the preparation reads must be the one the run
// in that folder was prepared with (its log's config), or the test would
// not start from the packing this config describes.
void requireTheSamePreparation(const po::variables_map& vm, const po::options_description& keys,
                               const std::string& dir) {
  const std::string logged = loggedConfig(dir, "grains.from_run = " + dir);
  EngineConfig source_config;
  WordTexts source_words;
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
    if (!findConfigKey(name)->has(kPreparing)) continue;
    const std::string mine = anyText(vm[name].value()), theirs = anyText(source[name].value());
    if (mine != theirs) differing += (differing.empty() ? "" : ", ") + name + " = " + mine + " (" + theirs + " there)";
  }
  if (!differing.empty())
    throw InputError("grains.from_run = " + dir + ": the run there was prepared with other keys: " + differing +
                     "; a run continuing a preparation keeps every key it reads (all but " + keysWithout(kPreparing) + ")");
}

// Every config key in effect, grouped by section, as an INI file (a
// kQuietAtDefault key only away from its default).
std::string resolvedIni(const po::variables_map& vm, const po::options_description& keys) {
  std::ostringstream out;
  std::string section;
  std::map<std::string, std::string> sorted;
  const ConfigValues quiet_defaults = quietKeyDefaults();
  for (const auto& option : keys.options()) {
    const std::string text = anyText(vm[option->long_name()].value());
    const auto quiet = quiet_defaults.find(option->long_name());
    if (quiet == quiet_defaults.end() || text != quiet->second)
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
  WordTexts words;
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
  WordTexts words;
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
