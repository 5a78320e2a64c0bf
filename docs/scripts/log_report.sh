#!/usr/bin/env bash
# The measurements of docs/log.md, from finished runs: for each run log,
# what `grainlog-reanalyze inspect` reports (sizes, bytes per event, per
# grain per snapshot), the writer's share of the run time (the engine's
# summary, saved as LOG.log beside the log by the commands in docs/log.md),
# and what float32 snapshots would cost in a d eps1 = 1e-5 strain window.
#   docs/scripts/log_report.sh runs/paper_2500_s1 [more logs...]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
export PYTHONPATH="$root/python${PYTHONPATH:+:$PYTHONPATH}"  # the package, installed or not
for log in "$@"; do
  echo "== $log"
  "$root/build/bin/grainlog-reanalyze" inspect "$log" | sed -n '2,24p'
  if [ -f "$log.log" ]; then grep -E "particle-steps|run log" "$log.log"; fi
  /usr/bin/python3 "$root/docs/scripts/snapshot_precision.py" "$log" --pairs 6 | tail -n 1
done
