// `figures`: the paper's Figures 3, 4 and 5 redrawn from one log: the
// tables (curves, crossovers, tessellation excerpt) into DIR, then
// plots/multiscale_figures.py draws them. One process, one snapshot cache:
// each tessellation is computed once for every curve that needs it.
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "arguments.h"
#include "multiscale_setup.h"
#include "option_ranges.h"
#include "output_paths.h"
#include "plot_script.h"

namespace grainlog::reanalysis::app {

namespace {

const char* const kUsage =
    "Usage: grainlog-reanalyze figures LOG --out DIR [--deltas LIST] [--stress-windows LIST] [--strain-windows LIST]\n"
    "  Writes DIR/fig4_*.csv (stress rate), DIR/fig5_*.csv (strain), DIR/fig3_*.csv (tessellations) and\n"
    "  draws fig3_tessellation.png, fig4_stress_rate.png, fig5_strain.png, crossover.png.";

struct FigureTables {
  std::string dir;
  std::vector<std::string> skipped;
};

void writeSweep(FigureTables& out, const std::string& name, MultiscaleSession& session, const SweepRequest& request) {
  const SweepResult result = runSweep(session.timeline(), session.cache(), request, session.tauC());
  out.skipped.insert(out.skipped.end(), result.skipped.begin(), result.skipped.end());
  writeTable(out.dir + "/" + name + ".csv", kCurveCsvHeader, result, writeCurveRows);
  writeTable(out.dir + "/" + name + "_crossover.csv", kCrossoverCsvHeader, result, writeCrossoverRows);
}

// Figure 3: disks, their radical Voronoi cells and the backbone's Delaunay
// triangles in a corner of the cell `region` Dmax wide.
void writeTessellationExcerpt(const std::string& dir, SnapshotAnalysis& snapshot, double region) {
  const double dmax = snapshot.largestDiameter(), side = region * dmax;
  const std::vector<Vec2>& p = snapshot.positions();
  const auto inside = [&](const Vec2& x) { return x[0] < side && x[1] < side; };
  std::ostringstream disks, cells, mesh;
  disks << "grain,x,y,radius,rattler\n";
  cells << "grain,vertex,x,y\n";
  mesh << "x1,y1,x2,y2,x3,y3\n";
  const PowerDiagram diagram = radicalVoronoi(p, snapshot.state().radius, snapshot.view().cellSize(), true);
  const std::vector<uint8_t>& backbone = snapshot.backbone();
  for (size_t g = 0; g < p.size(); ++g) {
    if (!inside(p[g])) continue;
    disks << g << ',' << p[g][0] / dmax << ',' << p[g][1] / dmax << ',' << snapshot.state().radius[g] / dmax << ','
          << (backbone[g] ? 0 : 1) << '\n';
    for (size_t v = 0; v < diagram.polygon[g].size(); ++v)
      cells << g << ',' << v << ',' << diagram.polygon[g][v][0] / dmax << ',' << diagram.polygon[g][v][1] / dmax
            << '\n';
  }
  const Vec2 h = snapshot.view().cellSize();
  for (const MeshTriangle& t : snapshot.mesh()) {
    if (!inside(p[t.grain[0]])) continue;
    for (int v = 0; v < 3; ++v)
      mesh << (v ? "," : "") << (p[t.grain[v]][0] + t.image[v][0] * h[0]) / dmax << ','
           << (p[t.grain[v]][1] + t.image[v][1] * h[1]) / dmax;
    mesh << '\n';
  }
  writeOutputFile(dir + "/fig3_disks.csv", disks.str());
  writeOutputFile(dir + "/fig3_voronoi.csv", cells.str());
  writeOutputFile(dir + "/fig3_delaunay.csv", mesh.str());
}

}  // namespace

int figuresCommand(const Arguments& args) {
  po::options_description options("figures options");
  std::string dir, out, deltas = "0.42,0.2,0.1,0.05,0.02,0.005", stress_windows = "1T,2T,4T,8T,16T",
                        strain_windows = "1p,2p,4p,8p,16p,32p";
  double region = 15.0;
  MultiscaleOptions common;
  options.add_options()("log", po::value<std::string>(&dir)->required(), "the run log")(
      "out", po::value<std::string>(&out)->required(), "directory for the tables and PNGs")(
      "deltas", po::value<std::string>(&deltas)->default_value(deltas), "states, as Delta values")(
      "stress-windows", po::value<std::string>(&stress_windows)->default_value(stress_windows),
      "windows of the stress-rate window sweep (at the last Delta)")(
      "strain-windows", po::value<std::string>(&strain_windows)->default_value(strain_windows),
      "windows of the strain window sweep (at the last Delta)")(
      "region", rangedValue("region", &region)->default_value(region), "side of Figure 3's excerpt, in Dmax");
  addMultiscaleOptions(options, common);
  po::positional_options_description positional;
  positional.add("log", 1);
  po::variables_map vm;
  if (!parseArguments(args, kUsage, options, positional, vm)) return kExitOk;
  OutputPaths outputs;
  outputs.folder(out);

  Notes notes = notesOnStderr("figures");
  MultiscaleSession session(dir, common, MissingTauC::kRefused, notes);
  std::filesystem::create_directories(out);
  FigureTables tables{out, {}};
  const std::string states = "delta:" + deltas;
  const std::string last_state = "delta:" + deltas.substr(deltas.rfind(',') + 1);
  for (FieldKind field : {FieldKind::kStressRate, FieldKind::kStrain}) {
    const bool stress = field == FieldKind::kStressRate;
    const std::string prefix = stress ? "fig4_stress_rate" : "fig5_strain";
    SweepRequest by_state = sweepRequest(common, field, states);
    by_state.windows = session.parseWindows(field, stress ? "1T" : "1p");
    writeSweep(tables, prefix + "_states", session, by_state);
    by_state.fluctuations = true;
    writeSweep(tables, prefix + "_fluctuation_states", session, by_state);
    SweepRequest by_window = sweepRequest(common, field, last_state);
    by_window.windows = session.parseWindows(field, stress ? stress_windows : strain_windows);
    writeSweep(tables, prefix + "_windows", session, by_window);
  }
  const StateList last = parseStates(last_state);
  const size_t state = stateSnapshot(session.timeline(), last.kind, last.values[0], session.tauC().value_or(0));
  writeTessellationExcerpt(out, session.cache().at(session.timeline().snapshots()[state]), region);
  for (const std::string& s : tables.skipped)
    std::fprintf(stderr, "grainlog-reanalyze figures: skipped %s\n", s.c_str());
  runPlotScript("multiscale_figures", {out});
  return kExitOk;
}

}  // namespace grainlog::reanalysis::app
