#!/usr/bin/env bash
# How close two threads come to what this machine gives two cores:
#   bench/thread_ceiling.sh [REPEATS] [PACKING.h5]
# Alternates four kernel benchmarks REPEATS times (default 7) on the same
# packing: one simulation on one thread (BM_Step/N/1), one on two threads
# (BM_Step/N/2), and two independent one-thread simulations side by side in
# one process (BM_TwoIndependentSteps, the ceiling: nothing shared but the
# machine), and the same two meeting at a barrier after every step (the
# ceiling for work in lockstep, as a two-thread step's phases are). Prints
# each one's best and median particle-steps/s and the ratios to one
# thread. On a shared machine only alternate runs compare.
set -euo pipefail
repeats=${1:-7}
packing=${2:-${GRAINLOG_BENCH_PACKING:-}}
bench=${GRAINLOG_KERNEL_BENCH:-build/bench/grainlog_kernel_bench}
[[ -x $bench ]] || { echo "thread_ceiling.sh: $bench not built (cmake --build build)" >&2; exit 2; }
[[ -n $packing ]] && export GRAINLOG_BENCH_PACKING=$packing
rate() {  # benchmark name regex -> particle-steps/s
  "$bench" --benchmark_filter="^$1\$" --benchmark_min_time=0.5 --benchmark_format=csv 2>/dev/null |
    awk -F, 'NR == 2 { print $NF }'
}
stats() { sort -g | awk '{ v[NR] = $1 } END { printf "%.3g %.3g\n", v[NR], v[int((NR + 1) / 2)] }'; }
one=(); two=(); copies=(); lockstep=()
for _ in $(seq "$repeats"); do
  one+=("$(rate 'BM_Step/10000/1')")
  two+=("$(rate 'BM_Step/10000/2')")
  copies+=("$(rate 'BM_TwoIndependentSteps/10000/0')")
  lockstep+=("$(rate 'BM_TwoIndependentSteps/10000/1')")
done
read -r one_best one_med < <(printf '%s\n' "${one[@]}" | stats)
read -r two_best two_med < <(printf '%s\n' "${two[@]}" | stats)
read -r cop_best cop_med < <(printf '%s\n' "${copies[@]}" | stats)
read -r lock_best lock_med < <(printf '%s\n' "${lockstep[@]}" | stats)
awk -v ob="$one_best" -v om="$one_med" -v tb="$two_best" -v tm="$two_med" -v cb="$cop_best" -v cm="$cop_med" \
    -v lb="$lock_best" -v lm="$lock_med" 'BEGIN {
  printf "N = 10000, particle-steps/s, best / median of alternate runs\n"
  printf "one thread              %.3g / %.3g\n", ob, om
  printf "two threads             %.3g / %.3g   (%.2fx / %.2fx one thread)\n", tb, tm, tb / ob, tm / om
  printf "two independent copies  %.3g / %.3g   (%.2fx / %.2fx one thread: the ceiling)\n", cb, cm, cb / ob, cm / om
  printf "the same, in lockstep    %.3g / %.3g   (%.2fx / %.2fx one thread: a barrier after every step)\n", lb, lm, lb / ob, lm / om
  printf "two threads reach %.0f%% / %.0f%% of the ceiling\n", 100 * tb / cb, 100 * tm / cm }'
