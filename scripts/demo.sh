#!/usr/bin/env bash
# The quick demo: set up (packages, Release build), simulate a 400-grain
# packing through the transition to dense flow (writing its run log), look
# inside the log, export its last snapshots for ParaView, draw the paper's
# Figure 2 for it and print the macroscopic numbers beside the paper's, then
# rebuild the multi-scale fields from the log alone: Figures 3, 4 and 5.
#   scripts/demo.sh            the run log in runs/quick/, what is drawn from it in
#                              runs/quick-analysis/ (a run directory is the engine's)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
export PYTHONPATH="$root/python${PYTHONPATH:+:$PYTHONPATH}"  # the package, installed or not
scripts/setup.sh
build/bin/grainlog-sim examples/quick.ini --overwrite
build/bin/grainlog-reanalyze inspect runs/quick | sed -n '1,24p'
rm -rf runs/quick-analysis
mkdir -p runs/quick-analysis
last=$(ls runs/quick/snapshots | tail -n 1 | sed -E 's/step_0*([0-9]+)\.h5/\1/')
build/bin/grainlog-reanalyze export runs/quick --snapshots "$((last > 5000 ? last - 5000 : 0)):$last" \
  --format vtk --out runs/quick-analysis/vtk
/usr/bin/python3 -m grainlog.plots.plot_macro runs/quick --out runs/quick-analysis/figure2.png
/usr/bin/python3 -m grainlog.plots.macro_table runs/quick
build/bin/grainlog-reanalyze figures runs/quick --out runs/quick-analysis/figures
echo "demo: runs/quick-analysis/figure2.png, runs/quick-analysis/figures/fig3_tessellation.png, fig4_stress_rate.png, fig5_strain.png"
