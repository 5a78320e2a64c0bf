#!/usr/bin/env bash
# The quick demo: set up (packages, Release build), simulate a 400-grain
# packing through the transition to dense flow, then draw the paper's
# Figure 2 for it and print the macroscopic numbers beside the paper's.
#   scripts/demo.sh            outputs in runs/quick/
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
scripts/setup.sh
build/engine/grainlog-sim examples/quick.ini --overwrite
/usr/bin/python3 reanalysis/plots/plot_macro.py runs/quick --out runs/quick/figure2.png
/usr/bin/python3 reanalysis/plots/macro_table.py runs/quick
