#!/usr/bin/env bash
# The first validation against the paper (docs/validation.md): runs the
# paper's scene for several samples in parallel, then redraws Figure 2 and
# prints the macroscopic numbers beside the paper's.
#   examples/validate_macro.sh [N=2500] [SAMPLES=2] [JOBS=2]
# Each N = 2500 sample takes about 6 minutes on one core; N = 10000 about
# an hour.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
n=${1:-2500}; samples=${2:-2}; jobs=${3:-2}
runs=()
for s in $(seq "$samples"); do runs+=("runs/paper_${n}_s$s"); done
printf '%s\n' $(seq "$samples") | xargs -P "$jobs" -I{} \
  build/bin/grainlog-sim "examples/paper_$n.ini" --grains.seed={} --output.dir="runs/paper_${n}_s{}" --overwrite
mkdir -p docs/figures
PYTHONPATH=python /usr/bin/python3 -m grainlog.plots.plot_macro "${runs[@]}" --out "docs/figures/figure2_N$n.png"
PYTHONPATH=python /usr/bin/python3 -m grainlog.plots.macro_table "${runs[@]}" --markdown
