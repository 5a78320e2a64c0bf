// `multiscale`: the paper's multi-scale curves <x^q>(L) of the stress rate
// or the strain, for states x windows, each beside its null model, and
// their crossover scales.
#include <cstdio>

#include "arguments.h"
#include "grainlog/reanalysis/reductions/sweep.h"
#include "multiscale_setup.h"
#include "output_paths.h"

namespace grainlog::reanalysis::app {

namespace {

const char* const kUsage =
    "Usage: grainlog-reanalyze multiscale LOG --field stress-rate|strain --states SPEC --windows LIST\n"
    "                          [--q 1,2] [--out FILE.csv] [--crossover FILE.csv] [--fluctuations]\n"
    "  SPEC: delta:0.4,0.1,0.005 | eps1:0.01,0.02 | step:1500000\n"
    "  LIST: stress-rate windows as multiples of T = 100 sqrt(N) steps (1T,2T,16T) or steps (5000);\n"
    "        strain windows as d eps1 (1e-5,3.2e-4) or multiples of d eps_p = 1e-5 (1p,32p)\n"
    "  W, L and l_star are in units of Dmax; stress rates are per unit time (docs/reanalysis.md)";

}  // namespace

int multiscaleCommand(const Arguments& args) {
  po::options_description options("multiscale options");
  std::string dir, field, states, windows, out, crossover;
  MultiscaleOptions common;
  options.add_options()("log", po::value<std::string>(&dir)->required(), "the run log")(
      "field", po::value<std::string>(&field)->required(), "stress-rate or strain")(
      "states", po::value<std::string>(&states)->required(), "delta:LIST, eps1:LIST or step:LIST")(
      "windows", po::value<std::string>(&windows)->required(), "window sizes (see above)")(
      "out", po::value<std::string>(&out)->default_value("-"), "curves CSV (- for stdout)")(
      "crossover", po::value<std::string>(&crossover), "crossover scales CSV");
  addMultiscaleOptions(options, common);
  po::positional_options_description positional;
  positional.add("log", 1);
  po::variables_map vm;
  if (!parseArguments(args, kUsage, options, positional, vm)) return kExitOk;
  OutputPaths outputs;
  outputs.file(out);
  outputs.file(crossover, "--crossover");

  SweepRequest request = sweepRequest(common, parseField(field), states);
  Notes notes = notesOnStderr("multiscale");
  MultiscaleSession session(dir, common,
                            request.states.kind == StateList::Kind::kDelta ? MissingTauC::kRefused : MissingTauC::kNoted,
                            notes);
  request.windows = session.parseWindows(request.field, windows);
  const SweepResult result = runSweep(session.timeline(), session.cache(), request, session.tauC());
  for (const std::string& s : result.skipped)
    std::fprintf(stderr, "grainlog-reanalyze multiscale: skipped %s\n", s.c_str());
  if (result.curves.empty()) throw std::invalid_argument("no window of --windows " + windows + " fits in the log");
  writeTable(out, kCurveCsvHeader, result, writeCurveRows);
  if (!crossover.empty()) writeTable(crossover, kCrossoverCsvHeader, result, writeCrossoverRows);
  // A window that ends after the log is reported and skipped, not a failure
  // (figures does the same): exit 0 whenever some curve was written.
  return kExitOk;
}

}  // namespace grainlog::reanalysis::app
