// One run log reduced to what the ensemble analyses (grainlog-reanalyze
// collapse, chi4 and compare) need from it: a few hundred kilobytes where
// the log is gigabytes, so that an ensemble is reduced where each log was
// written and aggregated elsewhere. One HDF5 file, written atomically;
// layout in log_format/FORMAT.md ("Run summary"). The numbers are the
// reanalysis's; this file only keeps them.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "grainlog/log_format/records.h"

namespace grainlog::log {

inline constexpr int kSummaryFormatMajor = 1;
inline constexpr int kSummaryFormatMinor = 2;  // 1.1: /overlaps/slid_to_end; 1.2: run_id

// The three l* studies of the collapse.
enum class CrossoverStudy : int32_t { kStressRate = 0, kStrain = 1, kStrainWindow = 2 };

// One point of an l* curve, beside its null model's.
struct CrossoverSample {
  CrossoverStudy study = CrossoverStudy::kStressRate;
  double state = 0.0;  // the Delta requested
  double delta = 0.0;  // the Delta of the snapshot that served it
  double xi = 0.0;     // strain window: (d eps1 - d eps_p) / d eps_p; else 0
  double size = 0.0;   // L of the whole cell, Dmax
  double l_star = 0.0, l_star_null = 0.0, decay_exponent = 0.0;
  int32_t bound = 0, bound_null = 0;  // reanalysis::CrossoverBound of each
};

// The decay exponent of <tau-dot^q>(L) on one stress-rate curve (window T);
// valid fits only.
struct DecaySample {
  double state = 0.0;  // the Delta requested
  double delta = 0.0;  // the Delta of the snapshot that served it
  double q = 0.0;
  double exponent = 0.0;
};

// The contact networks of chi4, in this order: all, major, minor.
inline constexpr int kOverlapNetworks = 3;

// chi4's raw counts at one initial snapshot: per network, its stuck
// contacts and how many of them slid within each window, up to tau_c and
// up to the end of the run, so that pooling summaries is as exact as
// pooling logs.
struct OverlapSample {
  int64_t step = 0;
  std::array<int64_t, kOverlapNetworks> contacts{};
  std::vector<int64_t> slid;                              // [network * windows + window]
  std::array<int64_t, kOverlapNetworks> slid_by_tau_c{};  // up to tau_c (or the end, with count-to = end)
  // Up to the run's last step; summaries of format 1.0 lack it.
  std::optional<std::array<int64_t, kOverlapNetworks>> slid_to_end;
};

struct RunSummary {
  std::array<int32_t, 2> format_version{kSummaryFormatMajor, kSummaryFormatMinor};  // as read
  std::string program_version;                                                      // of the program that summarized
  std::string log_program_version;                                                  // of the engine that wrote the log
  std::string source;                                                               // the log's directory, as given
  std::string run_id;      // the log's (run_id.h); empty for a log or summary from before run ids
  std::string config_ini;  // the run's config, every key
  std::string result_ini;  // the run's outcome (result.ini; empty if it has none)
  std::string options;     // the analysis settings, "key = value" lines
  int64_t grains = 0;
  // The critical point: tau_c, or NaN with the reason in critical_point.
  double tau_c = std::numeric_limits<double>::quiet_NaN();
  std::string critical_point = "yes";
  double median_inertial_number_before_tau_c = std::numeric_limits<double>::quiet_NaN();
  std::vector<MacroRow> macro;    // the log's macro series of the biaxial test
  std::vector<int64_t> slip_events;  // per macro row: slip onsets after the previous row, up to this one
  bool crossovers_done = false;      // false: the collapse could not use the log (see crossovers_skipped)
  std::string crossovers_skipped;
  std::vector<CrossoverSample> crossovers;
  std::vector<DecaySample> decays;
  double overlap_tau_c = std::numeric_limits<double>::quiet_NaN();  // the tau_c that chi4 counted to
  std::string overlaps_skipped;  // why chi4 found no initial snapshot (empty when it found some)
  std::vector<OverlapSample> overlaps;
};

void writeRunSummary(const std::string& path, const RunSummary& summary);
// Throws FormatError naming the file and what is wrong.
RunSummary readRunSummary(const std::string& path);
// A regular file that begins like HDF5 (a log is a directory).
bool looksLikeRunSummary(const std::string& path);

}  // namespace grainlog::log
