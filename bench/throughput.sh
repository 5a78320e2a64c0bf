#!/usr/bin/env bash
# Whole-run throughput of grainlog-sim on a prepared packing, in
# particle-steps per second: the biaxial test (mu = 1, the paper's loading)
# for a fixed number of steps, repeated, median printed.
#   bench/throughput.sh [N=10000] [STEPS=20000] [THREADS=1] [REPEATS=3]
# The packing is prepared once (frictionless isotropic compression) and
# cached in runs/bench/prepared_N/, unless GRAINLOG_BENCH_PACKING names one
# (e.g. runs/paper_10000/prepared.h5).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
n=${1:-10000}; steps=${2:-20000}; threads=${3:-1}; repeats=${4:-3}
sim="$root/build/bin/grainlog-sim"
prepared="$root/runs/bench/prepared_$n"
mkdir -p "$root/runs/bench"
packing=${GRAINLOG_BENCH_PACKING:-$prepared/prepared.h5}
if [ ! -f "$packing" ]; then
  echo "preparing a packing of $n grains (once) in $prepared ..."
  "$sim" --grains.count="$n" --run.protocol=prepare --output.dir="$prepared" --overwrite > "$prepared.log"
fi
rates=()
for r in $(seq "$repeats"); do
  line=$("$sim" --run.protocol=biaxial --grains.from_file="$packing" --run.max_steps="$steps" \
    --run.threads="$threads" --output.macro_every=1000 --output.dir="$root/runs/bench/throughput_$n" --overwrite | head -n 1)
  rate=$(echo "$line" | sed -E 's/.*\(([0-9.e+]+) particle-steps\/s.*/\1/')
  rates+=("$rate")
  echo "run $r: $line"
done
median=$(printf '%s\n' "${rates[@]}" | sort -g | sed -n "$(( (repeats + 1) / 2 ))p")
echo "throughput N=$n threads=$threads: median $median particle-steps/s over $repeats runs of $steps steps"
