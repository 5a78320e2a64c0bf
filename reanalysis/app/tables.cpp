// `macro` and `events`: the log's stream as CSV on stdout.
#include <cstdio>
#include <limits>

#include "arguments.h"
#include "grainlog/log_format/macro_csv.h"
#include "grainlog/log_format/run_log.h"
#include "option_ranges.h"
#include "stream_report.h"

namespace grainlog::reanalysis::app {

int macroCommand(const Arguments& args) {
  po::options_description options("macro options");
  std::string dir;
  options.add_options()("log", po::value<std::string>(&dir)->required(), "the run log (the run's output.dir)");
  po::positional_options_description positional;
  positional.add("log", 1);
  po::variables_map vm;
  if (!parseArguments(args, "Usage: grainlog-reanalyze macro LOG", options, positional, vm)) return kExitOk;
  const log::RunLogReader reader(dir);
  std::fputs(log::macroCsvHeader().c_str(), stdout);
  std::fputc('\n', stdout);
  int64_t last_step = -1;
  const log::StreamEnd end = reader.scan([&](const log::BlockInfo& info, const log::IntervalRecord& block) {
    for (const MacroRow& m : block.macro) std::fputs(log::macroCsvRow(m).c_str(), stdout);
    last_step = info.last_step;
  });
  return reportStreamEnd(reader, end, last_step, "macro");
}

int eventsCommand(const Arguments& args) {
  po::options_description options("events options");
  std::string dir;
  int64_t from = std::numeric_limits<int64_t>::min(), to = std::numeric_limits<int64_t>::max();
  options.add_options()("log", po::value<std::string>(&dir)->required(), "the run log")(
      "from-step", rangedValue("from-step", &from), "first step (inclusive)")("to-step", rangedValue("to-step", &to),
                                                                        "last step (inclusive)");
  po::positional_options_description positional;
  positional.add("log", 1);
  po::variables_map vm;
  if (!parseArguments(args, "Usage: grainlog-reanalyze events LOG [--from-step A] [--to-step B]", options, positional,
                      vm))
    return kExitOk;
  if (from > to)
    throw std::invalid_argument("--from-step " + std::to_string(from) + " is after --to-step " + std::to_string(to));
  const log::RunLogReader reader(dir);
  for (size_t k = 0; k < log::kSlipEventFields.size(); ++k)
    std::printf("%s%c", log::kSlipEventFields[k], k + 1 < log::kSlipEventFields.size() ? ',' : '\n');
  int64_t last_step = -1;
  // A block that reaches `to` completes the range (a block after it that
  // repeats its last step holds a phase's first sample, no onset): what
  // follows, damage too, is not read.
  const log::StreamEnd end = reader.scan([&](const log::BlockInfo& info, const log::IntervalRecord& block) {
    last_step = info.last_step;
    if (info.last_step >= from)
      for (const log::SlipEvent& e : block.events)
        if (e.step >= from && e.step <= to)
          std::printf("%lld,%u,%u,%.9g,%.9g\n", static_cast<long long>(e.step), e.i, e.j, e.fn, e.ft);
    return info.last_step < to;
  });
  return reportStreamEnd(reader, end, last_step, "events");
}

}  // namespace grainlog::reanalysis::app
