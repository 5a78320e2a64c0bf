#include "grainlog/reanalysis/reductions/multiscale_session.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "grainlog/log_format/run_log.h"
#include "grainlog/log_format/writer_lock.h"
#include "grainlog/reanalysis/common/text_values.h"
#include "grainlog/vocabulary/assertions.h"
#include "grainlog/vocabulary/rattlers.h"

namespace grainlog::reanalysis {

namespace {

constexpr double kLargestMoment = 10.0;

std::vector<double> parseExponents(const std::string& text) {
  const std::string what = "--q '" + text + "'";
  std::vector<double> q;
  for (const std::string& item : splitList(text, "--q")) {
    q.push_back(parseNumber(item, what));
    // Beyond a few tens, x^q of a rate over or underflows double.
    if (!(q.back() > 0.0 && q.back() <= kLargestMoment))
      throw std::invalid_argument(what + ": '" + item + "' must be in (0, " + showNumber(kLargestMoment) + "]");
  }
  return q;
}

}  // namespace

void requireFinishedRun(const std::string& dir, bool allow_unfinished, Notes& notes) {
  if (!log::isRunLog(dir)) return;  // not a log at all: the reader says so, naming what is missing
  const long writer = log::runWriter(dir);
  const bool finished = !writer && std::filesystem::exists(std::filesystem::path(dir) / "result.ini");
  if (finished) return;
  const std::string what = writer ? "the run is still being written (pid " + std::to_string(writer) + ")"
                                  : "the run has no outcome (no result.ini): it was killed or failed";
  if (!allow_unfinished)
    throw std::invalid_argument(
        dir + ": " + what + ", so its log holds part of its test; " +
        (writer ? "analyse it when it has ended" : "resume it (grainlog-sim --resume " + dir + ")") +
        ", or give --allow-unfinished to analyse what it holds");
  notes.add(dir + ": " + what + "; analysing what it holds (--allow-unfinished)");
}

SweepRequest sweepRequest(const MultiscaleOptions& options, FieldKind field, const std::string& states) {
  SweepRequest r;
  r.field = field;
  r.states = parseStates(states);
  r.q = parseExponents(options.q);
  r.null_seed = options.null_seed;
  r.fluctuations = options.fluctuations;
  // The options' ranges are the command line's (reanalysis/app/option_ranges.h).
  GRAINLOG_ASSERT(options.ladder.smallest_box >= 0.25 && std::isfinite(options.ladder.smallest_box),
                  "a box ladder from a checked --smallest-box");
  GRAINLOG_ASSERT(options.ladder.ratio > 1.0 && std::isfinite(options.ladder.ratio), "a checked --box-ratio");
  GRAINLOG_ASSERT(!options.tau_c || (*options.tau_c > 0.0 && std::isfinite(*options.tau_c)), "a checked --tau-c");
  GRAINLOG_ASSERT(options.quasi_static_inertial_number > 0.0 && options.quasi_static_inertial_number < 1.0,
                  "a checked --quasi-static-I");
  r.ladder = options.ladder;
  return r;
}

MultiscaleSession::MultiscaleSession(const std::string& dir, const MultiscaleOptions& options, MissingTauC missing,
                                     Notes& notes, const RunTimeline::BlockVisitor& visit)
    : reader_((requireFinishedRun(dir, options.allow_unfinished, notes), dir)),  // refused before any read
      timeline_(reader_, visit),
      cache_(reader_, rattlerMinContacts(reader_.header().mu > 0.0)) {
  if (options.tau_c) {
    tau_c_ = *options.tau_c;
    requireCriticalTauInTest(*tau_c_, timeline_.macro(), dir);
    return;
  }
  try {
    tau_c_ = detectCriticalTau(timeline_.macro(), options.quasi_static_inertial_number);
  } catch (const std::runtime_error& e) {
    if (missing == MissingTauC::kRefused) throw std::invalid_argument(e.what());
    missing_tau_c_ = e.what();
    if (missing == MissingTauC::kNoted) notes.add(missing_tau_c_ + "; the delta column is nan");
  }
}

std::vector<WindowRequest> MultiscaleSession::parseWindows(FieldKind field, const std::string& text) const {
  if (field == FieldKind::kStrain) return parseStrainWindows(text);
  return parseStressRateWindows(text, stepsPerElasticTime(reader_.header().radius.size()));
}

}  // namespace grainlog::reanalysis
