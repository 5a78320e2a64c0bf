#!/usr/bin/env bash
# The multi-scale validation of docs/reanalysis.md: the paper's Figures 3-5
# for each log (grainlog-reanalyze figures), then the tables of l*, l*_null
# and the decay exponents (reanalysis_summary.py), and the sweep benchmark.
#   docs/scripts/reanalysis_validation.sh NAME=LOG [NAME=LOG ...]
# writes runs/reanalysis/NAME/ (tables and PNGs) and prints the tables.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
export PYTHONPATH="$root/python${PYTHONPATH:+:$PYTHONPATH}"  # the package, installed or not
summary=()
for arg in "$@"; do
  name=${arg%%=*}
  log=${arg#*=}
  out="$root/runs/reanalysis/$name"
  "$root/build/bin/grainlog-reanalyze" figures "$log" --out "$out" 2> "$out.skipped" || {
    cat "$out.skipped"
    exit 1
  }
  summary+=("$name=$out")
done
/usr/bin/python3 "$root/docs/scripts/reanalysis_summary.py" "${summary[@]}"
