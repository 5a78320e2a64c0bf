#!/usr/bin/env bash
# What reanalysis saves: the time grainlog-reanalyze takes for one
# multi-scale curve and for a sweep of 6 states x 5 windows x 2 fields on a
# log, next to the time the engine would take to re-simulate those windows
# (measured here, on the same machine, from the first state's snapshot).
#   bench/reanalysis_sweep.sh [LOG=runs/paper_10000] [THREADS=1]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
log=${1:-$root/runs/paper_10000}
threads=${2:-1}
reanalyze="$root/build/bin/grainlog-reanalyze"
sim="$root/build/bin/grainlog-sim"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
states="delta:0.42,0.2,0.1,0.05,0.02,0.005"

seconds() {  # wall seconds of a command
  local start end
  start=$(date +%s.%N)
  "$@" > /dev/null 2>> "$work/skipped.txt" || true  # exit 1: some windows do not fit (listed below)
  end=$(date +%s.%N)
  echo "$end - $start" | bc -l
}

one=$(seconds "$reanalyze" multiscale "$log" --field stress-rate --states delta:0.1 --windows 1T --out "$work/one.csv")
stress=$(seconds "$reanalyze" multiscale "$log" --field stress-rate --states "$states" --windows 1T,2T,4T,8T,16T \
  --out "$work/stress.csv")
strain=$(seconds "$reanalyze" multiscale "$log" --field strain --states "$states" --windows 1p,2p,4p,8p,16p \
  --out "$work/strain.csv")
sweep=$(echo "$stress + $strain" | bc -l)

# Steps the sweep's windows span (each curve once: data rows, q = 1, first scale).
window_steps=$(awk -F, 'NR > 1 && $1 !~ /null/ && $13 == 1 && !seen[$1 FS $2 FS $6]++ { s += $9 - $8 } END { print s }' \
  "$work/stress.csv" "$work/strain.csv")
grains=$("$reanalyze" inspect "$log" | awk '/^grains/ { print $2 }')
first_state=$(awk -F, 'NR == 2 { print $8 }' "$work/stress.csv")
snapshot=$(printf '%s/snapshots/step_%012d.h5' "$log" "$first_state")
probe=5000
rate=$("$sim" --run.protocol=biaxial --grains.from_file="$snapshot" --run.max_steps=$probe --run.threads="$threads" \
  --output.dir="$work/resim" 2>&1 | sed -nE 's/.* in ([0-9.]+) s \(.*/\1/p' | head -n 1)
resim=$(echo "$rate * $window_steps / $probe" | bc -l)

printf 'log %s (%s grains)\n' "$log" "$grains"
printf 'one curve (stress rate, Delta 0.1, T):          %8.2f s\n' "$one"
printf 'sweep 6 states x 5 windows x 2 fields:         %8.2f s  (stress rate %.2f s, strain %.2f s)\n' \
  "$sweep" "$stress" "$strain"
printf 're-simulating those windows (%d steps, %s thread(s), measured on %d steps): %8.0f s\n' \
  "$window_steps" "$threads" "$probe" "$resim"
printf 'ratio re-simulation / reanalysis: %.0f\n' "$(echo "$resim / $sweep" | bc -l)"
if [ -s "$work/skipped.txt" ]; then echo "windows past the end of the log (not counted):"; sed "s/^/  /" "$work/skipped.txt"; fi
