#!/usr/bin/env bash
# A/B of two builds' kernel benchmarks, run alternately on core 0:
#   bench/ab_kernels.sh BENCH_A BENCH_B FILTER [ROUNDS] [PACKING.h5]
# BENCH_A/B: grainlog_kernel_bench programs; each round runs A, then B,
# 5 repetitions of every benchmark FILTER selects. Prints, per benchmark,
# each build's best and median over all its repetitions (microseconds)
# and B/A. On a shared machine only alternate runs are comparable, and the
# best is the least disturbed.
set -euo pipefail
a=$1; b=$2; filter=$3; rounds=${4:-4}; packing=${5:-runs/bench/vs_lammps/packing_10000.h5}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run() {  # BENCH LABEL
  GRAINLOG_BENCH_PACKING="$packing" taskset -c 0 "$1" --benchmark_filter="$filter" --benchmark_repetitions=5 \
    --benchmark_format=csv 2>/dev/null | awk -F, -v label="$2" '$1 ~ /^"BM_/ && $1 !~ /_(mean|median|stddev|cv)"$/ {
      gsub(/"/, "", $1); print label, $1, $4 }' >> "$work/times"
}
for _ in $(seq "$rounds"); do run "$a" A; run "$b" B; done
sort -k2,2 -k1,1 -k3,3g "$work/times" | awk '
  { key = $2; t[$1, key, ++n[$1, key]] = $3; keys[key] = 1 }
  END {
    for (k in keys) {
      for (s = 0; s < 2; ++s) {
        side = s ? "B" : "A"; m = n[side, k]
        best[side] = t[side, k, 1]; median[side] = t[side, k, int((m + 1) / 2)]
      }
      printf "%-34s A best %6.0f median %6.0f | B best %6.0f median %6.0f | B/A best %.2f median %.2f\n",
        k, best["A"], median["A"], best["B"], median["B"], best["B"] / best["A"], median["B"] / median["A"]
    }
  }' | sort
