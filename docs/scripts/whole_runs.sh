#!/usr/bin/env bash
# Whole paper runs for results/run_costs.csv (docs/performance.md, "A
# sample's cost"): seed 1 at each size given, prepared the fast way
# (prepare.fire_alpha = 0.001) and loaded at the paper's constant rate with
# the default log, one run at a time on THREADS threads, each uninterrupted
# from its first step to dense flow; then their rows (campaign
# whole_runs_tTHREADS). Run it on an otherwise idle machine.
#   docs/scripts/whole_runs.sh THREADS SIZE...        e.g.  1 2500 10000 45000
set -euo pipefail
threads=$1; shift
sim=${GRAINLOG_SIM:-build/bin/grainlog-sim}
out=runs/whole_runs_t$threads
for n in "$@"; do
  run=$out/n$n/seed_0001
  [[ -f $run/result.ini ]] && continue
  mkdir -p "$out/n$n"
  "$sim" examples/paper_2500.ini --grains.count="$n" --prepare.fire_alpha=0.001 --run.threads="$threads" \
    --output.dir="$run" --overwrite > "$run.out" 2>&1
done
/usr/bin/python3 docs/scripts/run_costs.py results/run_costs.csv "$out"
