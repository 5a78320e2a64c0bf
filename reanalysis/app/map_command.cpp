// `map`: one field at one state and window, coarse-grained at one box side
// W, drawn like the paper's side panels (arbitrary colour scale).
#include <sstream>

#include "arguments.h"
#include "multiscale_setup.h"
#include "option_ranges.h"
#include "output_paths.h"
#include "plot_script.h"

namespace grainlog::reanalysis::app {

namespace {

// A map of more boxes than this a side is finer than any grain.
constexpr double kMostBoxesAcross = 1e5;

const char* const kUsage =
    "Usage: grainlog-reanalyze map LOG --field stress-rate|strain --state SPEC --window W --W SIDE --out FILE.png\n"
    "  SPEC: one state (delta:0.1, eps1:0.02, step:1500000); W: one window (as for multiscale);\n"
    "  SIDE: box side in Dmax. Writes FILE.png and its table FILE.png.csv (box, position, value).";

}  // namespace

int mapCommand(const Arguments& args) {
  po::options_description options("map options");
  std::string dir, field_text, state, window, out;
  double side = 0.0;
  bool null_model = false;
  MultiscaleOptions common;
  options.add_options()("log", po::value<std::string>(&dir)->required(), "the run log")(
      "field", po::value<std::string>(&field_text)->required(), "stress-rate or strain")(
      "state", po::value<std::string>(&state)->required(), "one state")(
      "window", po::value<std::string>(&window)->required(), "one window")("W", rangedValue("W", &side)->required(),
                                                                           "box side, in Dmax")(
      "out", po::value<std::string>(&out)->required(), "PNG to write")("null", po::bool_switch(&null_model),
                                                                       "draw the null model (values permuted) instead");
  addMultiscaleOptions(options, common);
  po::positional_options_description positional;
  positional.add("log", 1);
  po::variables_map vm;
  if (!parseArguments(args, kUsage, options, positional, vm)) return kExitOk;
  OutputPaths outputs;
  outputs.file(out);
  const std::string csv = outputs.file(out + ".csv", "--out's table");

  SweepRequest request = sweepRequest(common, parseField(field_text), state);
  if (request.states.values.size() != 1) throw std::invalid_argument("--state '" + state + "': give one state");
  Notes notes = notesOnStderr("map");
  MultiscaleSession session(dir, common,
                            request.states.kind == StateList::Kind::kDelta ? MissingTauC::kRefused : MissingTauC::kNoted,
                            notes);
  const std::vector<WindowRequest> windows = session.parseWindows(request.field, window);
  if (windows.size() != 1) throw std::invalid_argument("--window '" + window + "': give one window");

  const RunTimeline& timeline = session.timeline();
  const size_t start =
      stateSnapshot(timeline, request.states.kind, request.states.values[0], session.tauC().value_or(0));
  const std::optional<size_t> end = windowEndSnapshot(timeline, start, windows[0]);
  if (!end) throw std::invalid_argument("--window " + window + ": the log ends before it does");
  SnapshotAnalysis& from = session.cache().at(timeline.snapshots()[start]);
  SnapshotAnalysis& to = session.cache().at(timeline.snapshots()[*end]);
  const ItemField field = sweepField(request, from, to);
  const std::vector<uint32_t> permutation =
      null_model ? nullPermutation(request, field, from.step()) : std::vector<uint32_t>{};
  BoxTiling tiling;
  const double dmax = from.largestDiameter();
  const double across = std::max(field.cell[0], field.cell[1]) / (side * dmax);
  if (!(across <= kMostBoxesAcross))
    throw std::invalid_argument("--W " + showNumber(side) + ": " + showNumber(std::round(across)) +
                                " boxes across the cell (at most " + showNumber(kMostBoxesAcross) + ")");
  tiling.nx = std::max(1, static_cast<int>(std::lround(field.cell[0] / (side * dmax))));
  tiling.width = field.cell[0] / tiling.nx;
  tiling.ny = std::max(1, static_cast<int>(std::lround(field.cell[1] / tiling.width)));
  const std::vector<double> x = boxInvariants(field, tiling, null_model ? &permutation : nullptr);

  std::ostringstream table;
  table << "# " << fieldName(request.field) << (request.fluctuations ? "-fluctuation" : "")
        << (null_model ? "-null" : "") << " steps " << from.step() << ".." << to.step()
        << ", W = " << tiling.width / dmax << " Dmax\n";
  table << "ix,iy,x0,y0,width,height,value\n";
  const double height = field.cell[1] / tiling.ny;
  for (int iy = 0; iy < tiling.ny; ++iy)
    for (int ix = 0; ix < tiling.nx; ++ix)
      table << ix << ',' << iy << ',' << ix * tiling.width / dmax << ',' << iy * height / dmax << ','
            << tiling.width / dmax << ',' << height / dmax << ',' << x[static_cast<size_t>(iy) * tiling.nx + ix]
            << '\n';
  writeOutputFile(csv, table.str());
  runPlotScript("field_map", {csv, out});
  return kExitOk;
}

}  // namespace grainlog::reanalysis::app
