#include "grainlog/log_format/run_summary.h"
#include "grainlog/log_format/hdf5_lock.h"
#include "grainlog/vocabulary/macro_row.h"
#include "grainlog/log_format/summary_datasets.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "grainlog/log_format/format_error.h"
#include "grainlog/log_format/state_file.h"
#include "hdf5_io.h"

namespace grainlog::log {
namespace {

constexpr const char* kFormatName = "grainlog-summary";

// --- macro rows as an N x 15 float64 table and a phase index per row ----
std::vector<double> macroTable(const std::vector<MacroRow>& macro) {
  std::vector<double> t;
  t.reserve(macro.size() * kMacroColumns.size());
  for (const MacroRow& m : macro)
    for (const MacroColumn& c : kMacroColumns) t.push_back(c.valueOf(m));
  return t;
}

MacroRow macroRow(const double* r) {
  MacroRow m;
  for (size_t k = 0; k < kMacroColumns.size(); ++k) {
    const MacroColumn& c = kMacroColumns[k];
    if (c.real)
      m.*c.real = r[k];
    else
      m.*c.integer = static_cast<int64_t>(r[k]);
  }
  return m;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ",") + n;
  return out;
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) out.push_back(item);
  return out;
}

void writeMacro(hid_t root, const std::vector<MacroRow>& macro, const std::vector<int64_t>& slip_events) {
  h5::Handle g = h5::createGroup(root, "macro");
  std::vector<std::string> phases;
  std::vector<int32_t> phase;
  for (const MacroRow& m : macro) {
    const std::string word = nameOf(kPhaseWords, m.phase);
    auto at = std::find(phases.begin(), phases.end(), word);
    if (at == phases.end()) at = phases.insert(phases.end(), word);
    phase.push_back(static_cast<int32_t>(at - phases.begin()));
  }
  std::string columns;
  for (const MacroColumn& c : kMacroColumns) columns += (columns.empty() ? "" : ",") + std::string(c.name);
  h5::writeStringAttribute(g.id(), "columns", columns);
  h5::writeStringAttribute(g.id(), "phases", joined(phases));
  h5::writeArray(g.id(), "values", macroTable(macro).data(), macro.size(), kMacroColumns.size());
  h5::writeArray(g.id(), "phase", phase);
  if (slip_events.size() != macro.size()) throw FormatError("run summary: slip event counts and macro rows differ");
  h5::writeArray(g.id(), "slip_events", slip_events);
}

std::vector<MacroRow> readMacro(hid_t root, const std::string& path, std::vector<int64_t>& slip_events) {
  h5::Handle g = h5::openGroup(root, "macro", path);
  const std::vector<std::string> phases = split(h5::readStringAttribute(g.id(), "phases", path));
  const std::vector<double> values = h5::readArray<double>(g.id(), "values", path, -1, kMacroColumns.size());
  const size_t rows = values.size() / kMacroColumns.size();
  const std::vector<int32_t> phase = h5::readArray<int32_t>(g.id(), "phase", path, static_cast<long>(rows));
  std::vector<MacroRow> macro;
  for (size_t k = 0; k < rows; ++k) {
    if (phase[k] < 0 || static_cast<size_t>(phase[k]) >= phases.size())
      throw FormatError(path + ": /macro/phase row " + std::to_string(k) + " names no phase");
    macro.push_back(macroRow(&values[k * kMacroColumns.size()]));
    macro.back().phase = phaseNamed(phases[phase[k]], path + ": /macro/phase row " + std::to_string(k));
  }
  slip_events = h5::readArray<int64_t>(g.id(), "slip_events", path, static_cast<long>(rows));
  return macro;
}

void writeCrossovers(hid_t root, const RunSummary& s) {
  h5::Handle g = h5::createGroup(root, "crossovers");
  h5::writeAttribute(g.id(), "done", static_cast<int32_t>(s.crossovers_done));
  h5::writeStringAttribute(g.id(), "skipped", s.crossovers_skipped);
  h5::writeStringAttribute(g.id(), "columns", kCrossoverColumnNames);
  std::vector<int32_t> study, bounds;
  std::vector<double> values;
  static_assert(kCrossoverColumns == 7, "a crossover row is the seven values below");
  for (const CrossoverSample& c : s.crossovers) {
    study.push_back(static_cast<int32_t>(c.study));
    bounds.insert(bounds.end(), {c.bound, c.bound_null});
    values.insert(values.end(), {c.state, c.delta, c.xi, c.size, c.l_star, c.l_star_null, c.decay_exponent});
  }
  h5::writeArray(g.id(), "study", study);
  h5::writeArray(g.id(), "values", values.data(), s.crossovers.size(), kCrossoverColumns);
  h5::writeArray(g.id(), "bound", bounds.data(), s.crossovers.size(), 2);
  std::vector<double> decays;
  for (const DecaySample& d : s.decays) decays.insert(decays.end(), {d.state, d.delta, d.q, d.exponent});
  h5::writeStringAttribute(g.id(), "decay_columns", kDecayColumnNames);
  h5::writeArray(g.id(), "decay", decays.data(), s.decays.size(), kDecayColumns);
}

void readCrossovers(hid_t root, const std::string& path, RunSummary& s) {
  h5::Handle g = h5::openGroup(root, "crossovers", path);
  s.crossovers_done = h5::readAttribute<int32_t>(g.id(), "done", path) != 0;
  s.crossovers_skipped = h5::readStringAttribute(g.id(), "skipped", path);
  const std::vector<int32_t> study = h5::readArray<int32_t>(g.id(), "study", path, -1);
  const long n = static_cast<long>(study.size());
  const std::vector<double> values = h5::readArray<double>(g.id(), "values", path, n, kCrossoverColumns);
  const std::vector<int32_t> bounds = h5::readArray<int32_t>(g.id(), "bound", path, n, 2);
  for (long k = 0; k < n; ++k) {
    if (study[k] < 0 || study[k] > 2)
      throw FormatError(path + ": /crossovers/study row " + std::to_string(k) + " is " + std::to_string(study[k]));
    const double* v = &values[kCrossoverColumns * k];
    s.crossovers.push_back({static_cast<CrossoverStudy>(study[k]), v[0], v[1], v[2], v[3], v[4], v[5], v[6],
                            bounds[2 * k], bounds[2 * k + 1]});
  }
  const std::vector<double> d = h5::readArray<double>(g.id(), "decay", path, -1, kDecayColumns);
  static_assert(kDecayColumns == 4, "a decay row is state, delta, q, exponent");
  for (size_t k = 0; k + 3 < d.size(); k += 4) s.decays.push_back({d[k], d[k + 1], d[k + 2], d[k + 3]});
}

void writeOverlaps(hid_t root, const RunSummary& s) {
  h5::Handle g = h5::createGroup(root, "overlaps");
  h5::writeAttribute(g.id(), "tau_c", s.overlap_tau_c);
  h5::writeStringAttribute(g.id(), "skipped", s.overlaps_skipped);
  const size_t n = s.overlaps.size();
  const size_t slid_cols = n == 0 ? 0 : s.overlaps.front().slid.size();
  std::vector<int64_t> step, contacts, slid, slid_by_tau_c, slid_to_end;
  for (const OverlapSample& o : s.overlaps) {
    if (o.slid.size() != slid_cols) throw FormatError("run summary: overlap samples of different window counts");
    if (!o.slid_to_end) throw FormatError("run summary: an overlap sample without its count to the run's end");
    slid_to_end.insert(slid_to_end.end(), o.slid_to_end->begin(), o.slid_to_end->end());
    step.push_back(o.step);
    contacts.insert(contacts.end(), o.contacts.begin(), o.contacts.end());
    slid.insert(slid.end(), o.slid.begin(), o.slid.end());
    slid_by_tau_c.insert(slid_by_tau_c.end(), o.slid_by_tau_c.begin(), o.slid_by_tau_c.end());
  }
  h5::writeAttribute(g.id(), "slid_columns", static_cast<int64_t>(slid_cols));
  h5::writeArray(g.id(), "step", step);
  h5::writeArray(g.id(), "contacts", contacts.data(), n, kOverlapNetworks);
  h5::writeArray(g.id(), "slid", slid.data(), n, slid_cols);
  h5::writeArray(g.id(), "slid_by_tau_c", slid_by_tau_c.data(), n, kOverlapNetworks);
  h5::writeArray(g.id(), "slid_to_end", slid_to_end.data(), n, kOverlapNetworks);
}

void readOverlaps(hid_t root, const std::string& path, RunSummary& s) {
  h5::Handle g = h5::openGroup(root, "overlaps", path);
  s.overlap_tau_c = h5::readAttribute<double>(g.id(), "tau_c", path);
  s.overlaps_skipped = h5::readStringAttribute(g.id(), "skipped", path);
  const int64_t slid_cols = h5::readAttribute<int64_t>(g.id(), "slid_columns", path);
  if (slid_cols < 0 || slid_cols > (1 << 20))
    throw FormatError(path + ": /overlaps slid_columns is " + std::to_string(slid_cols));
  const std::vector<int64_t> step = h5::readArray<int64_t>(g.id(), "step", path, -1);
  const long n = static_cast<long>(step.size());
  const auto contacts = h5::readArray<int64_t>(g.id(), "contacts", path, n, kOverlapNetworks);
  const auto slid = h5::readArray<int64_t>(g.id(), "slid", path, n, static_cast<size_t>(slid_cols));
  const auto by_tau_c = h5::readArray<int64_t>(g.id(), "slid_by_tau_c", path, n, kOverlapNetworks);
  const bool has_end = s.format_version[1] >= 1;  // format 1.0 counted to tau_c only
  const auto to_end =
      has_end ? h5::readArray<int64_t>(g.id(), "slid_to_end", path, n, kOverlapNetworks) : std::vector<int64_t>{};
  for (long k = 0; k < n; ++k) {
    OverlapSample o;
    o.step = step[k];
    std::copy_n(&contacts[kOverlapNetworks * k], kOverlapNetworks, o.contacts.begin());
    std::copy_n(&by_tau_c[kOverlapNetworks * k], kOverlapNetworks, o.slid_by_tau_c.begin());
    if (has_end) {
      o.slid_to_end.emplace();
      std::copy_n(&to_end[kOverlapNetworks * k], kOverlapNetworks, o.slid_to_end->begin());
    }
    o.slid.assign(slid.begin() + slid_cols * k, slid.begin() + slid_cols * (k + 1));
    s.overlaps.push_back(std::move(o));
  }
}

}  // namespace

void writeRunSummary(const std::string& path, const RunSummary& s) {
  const auto hdf5 = lockHdf5();
  h5::writeFileAtomically(path, [&](hid_t root) {
    h5::writeStringAttribute(root, "format", kFormatName);
    h5::writeAttribute(root, "format_version", std::array<int32_t, 2>{kSummaryFormatMajor, kSummaryFormatMinor});
    h5::writeStringAttribute(root, "program_version", s.program_version);
    h5::writeStringAttribute(root, "log_program_version", s.log_program_version);
    h5::writeStringAttribute(root, "source", s.source);
    if (!s.run_id.empty()) h5::writeStringAttribute(root, "run_id", s.run_id);
    h5::writeStringAttribute(root, "config", s.config_ini);
    h5::writeStringAttribute(root, "result", s.result_ini);
    h5::writeStringAttribute(root, "options", s.options);
    h5::writeAttribute(root, "grains", s.grains);
    h5::writeAttribute(root, "tau_c", s.tau_c);
    h5::writeStringAttribute(root, "critical_point", s.critical_point);
    h5::writeAttribute(root, "median_inertial_number_before_tau_c", s.median_inertial_number_before_tau_c);
    writeMacro(root, s.macro, s.slip_events);
    writeCrossovers(root, s);
    writeOverlaps(root, s);
  });
}

RunSummary readRunSummary(const std::string& path) {
  const auto hdf5 = lockHdf5();
  const h5::OurFormat kind{kFormatName, "a grainlog run summary", "not an HDF5 file (is this a run summary?)",
                           "summary format", kSummaryFormatMajor};
  RunSummary s;
  h5::Handle file = h5::openOurFile(path, kind, &s.format_version);
  const hid_t root = file.id();
  s.program_version = h5::readStringAttribute(root, "program_version", path);
  s.log_program_version = h5::readStringAttribute(root, "log_program_version", path);
  s.source = h5::readStringAttribute(root, "source", path);
  if (h5::hasAttribute(root, "run_id")) s.run_id = h5::readStringAttribute(root, "run_id", path);  // 1.2
  s.config_ini = h5::readStringAttribute(root, "config", path);
  s.result_ini = h5::readStringAttribute(root, "result", path);
  s.options = h5::readStringAttribute(root, "options", path);
  s.grains = h5::readAttribute<int64_t>(root, "grains", path);
  s.tau_c = h5::readAttribute<double>(root, "tau_c", path);
  s.critical_point = h5::readStringAttribute(root, "critical_point", path);
  s.median_inertial_number_before_tau_c = h5::readAttribute<double>(root, "median_inertial_number_before_tau_c", path);
  s.macro = readMacro(root, path, s.slip_events);
  readCrossovers(root, path, s);
  readOverlaps(root, path, s);
  return s;
}

bool looksLikeRunSummary(const std::string& path) {
  const auto hdf5 = lockHdf5();
  return std::filesystem::is_regular_file(path) && looksLikeHdf5(path);
}

}  // namespace grainlog::log
