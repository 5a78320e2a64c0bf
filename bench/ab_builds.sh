#!/usr/bin/env bash
# A/B of two builds of grainlog-sim on the same packing, run alternately:
#   bench/ab_builds.sh SIM_A SIM_B PACKING.h5 STEPS REPEATS "THREADS..."
# Prints each build's best and median particle-steps/s and B/A. On a shared
# machine only alternate runs of the two are comparable.
set -euo pipefail
a=$1; b=$2; packing=$3; steps=${4:-3000}; repeats=${5:-5}; thread_counts=${6:-"1 2"}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
rate() {
  "$1" --run.protocol=biaxial --grains.from_file="$packing" --run.max_steps="$steps" --run.threads="$2" \
    --output.dir="$work/run" --overwrite 2>&1 | sed -nE 's/.*\(([0-9.e+]+) particle-steps\/s.*/\1/p' | head -n 1
}
stats() { sort -g | awk '{ v[NR] = $1 } END { printf "%.3g %.3g\n", v[NR], v[int((NR + 1) / 2)] }'; }
for t in $thread_counts; do
  ra=(); rb=()
  for _ in $(seq "$repeats"); do ra+=("$(rate "$a" "$t")"); rb+=("$(rate "$b" "$t")"); done
  read -r a_best a_med < <(printf '%s\n' "${ra[@]}" | stats)
  read -r b_best b_med < <(printf '%s\n' "${rb[@]}" | stats)
  awk -v t="$t" -v ab="$a_best" -v am="$a_med" -v bb="$b_best" -v bm="$b_med" 'BEGIN {
    printf "threads %s: A best %s median %s | B best %s median %s | B/A best %.2f median %.2f\n",
      t, ab, am, bb, bm, bb / ab, bm / am }'
done
