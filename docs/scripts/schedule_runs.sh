#!/usr/bin/env bash
# The loading schedule's paired runs (docs/tradeoffs.md, "The loading
# schedule"): each prepared run of a group of examples/campaign_fast_prepare.ini
# loaded again from its own packing (grains.from_run) with a faster start,
# biaxial.early_dsigma1 = 1e-5 up to tau = 1.1 (Delta ~ 0.5), then the
# paper's 1e-6; each summarized beside the group's own summaries.
#   docs/scripts/schedule_runs.sh GROUP SEED...     e.g.  n2500 1 2 3 4 5 6 7 8
set -euo pipefail
group=$1; shift
sim=${GRAINLOG_SIM:-build/bin/grainlog-sim}
reanalyze=${GRAINLOG_REANALYZE:-build/bin/grainlog-reanalyze}
runs=runs/campaign_fast_prepare
out=results/fast_prepare/${group}_schedule
mkdir -p "$runs/${group}_schedule" "$out"
for seed in "$@"; do
  name=$(printf 'seed_%04d' "$seed")
  source_run=$runs/$group/$name
  run=$runs/${group}_schedule/$name
  [[ -f $out/$name.h5 ]] && continue
  "$sim" "$source_run/run.ini" --run.protocol=biaxial --grains.from_run="$source_run" \
    --biaxial.early_dsigma1=1e-5 --biaxial.early_until_tau=1.1 --output.dir="$run" --overwrite > "$run.out" 2>&1
  "$reanalyze" summarize "$run" --out "$out/$name.h5" >> "$run.out" 2>&1
  rm -rf "$run/snapshots"
done
