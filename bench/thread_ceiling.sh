#!/usr/bin/env bash
# How close two threads come to what this machine gives two cores:
#   bench/thread_ceiling.sh [REPEATS] [PACKING.h5]
# Alternates five kernel benchmarks REPEATS times (default 7) on the same
# packing (PACKING.h5, or else the N = 10000 packing the benchmark
# prepares once and keeps, bench/bench_packing.h), on the first two cores: one simulation on one thread
# (BM_Step/N/1/0, on each core in turn, averaged); one on two threads
# with the shares of each pass following the threads' speed (BM_Step/N/2/0,
# the engine's default) and with even shares (BM_Step/N/2/1); two
# independent one-thread simulations side by side in one process
# (BM_TwoIndependentSteps, the ceiling: nothing shared but the machine); and
# the same two meeting at a barrier after every step (the ceiling for work
# in lockstep, as a two-thread step's phases are). Prints each one's best
# and median particle-steps/s and the ratios to one thread. Alternated with
# them, arithmetic alone on one core and on two (BM_ArithmeticOnCores):
# what the two vCPUs give work that never touches memory, so that a ceiling
# below it is the memory system's. Last, the time a cache line takes to
# move between the two cores, which sets what the step's shared lines
# cost. On a shared machine only alternate runs compare.
set -euo pipefail
repeats=${1:-7}
packing=${2:-${GRAINLOG_BENCH_PACKING:-}}
bench=${GRAINLOG_KERNEL_BENCH:-build/bench/grainlog_kernel_bench}
[[ -x $bench ]] || { echo "thread_ceiling.sh: $bench not built (cmake --build build)" >&2; exit 2; }
[[ -n $packing ]] && export GRAINLOG_BENCH_PACKING=$packing
rate() {  # benchmark name regex [CPUS] -> particle-steps/s, on cores CPUS (default: the first two)
  taskset -c "${2:-$pair}" "$bench" --benchmark_filter="^$1\$" --benchmark_min_time=0.5 --benchmark_format=csv \
    2>/dev/null | awk -F, 'NR == 2 { print $NF }'
}
# The two cores, and the one-thread contenders on each in turn: the vCPUs of
# a shared VM need not run at the same speed (on the project's VM one ran a
# fifth to a quarter slower than the other for hours), and an unpinned
# one-thread run lands on either. A round's one-thread figure is the mean
# over the two.
source "$(dirname "$0")/allowed_cores.sh"
read -r core_a core_b < <(allowed_cores | head -n 2 | paste -sd ' ')
[[ -n ${core_b:-} ]] || { echo "thread_ceiling.sh: needs two cores" >&2; exit 2; }
pair="$core_a,$core_b"
rate_on_each_core() {  # the mean of rate() on each core alone; both kept in $per_core
  local a b
  a=$(rate "$1" "$core_a"); b=$(rate "$1" "$core_b")
  echo "$1 $a $b" >> "$per_core"
  awk -v a="$a" -v b="$b" 'BEGIN { printf "%.6g\n", (a + b) / 2 }'
}
names=("BM_Step/10000/1/0" "BM_Step/10000/2/0" "BM_Step/10000/2/1"
       "BM_TwoIndependentSteps/10000/0" "BM_TwoIndependentSteps/10000/1")
arithmetic=("BM_ArithmeticOnCores/1/real_time" "BM_ArithmeticOnCores/2/real_time")
labels=("one thread" "two threads" "two threads, even shares" "two independent copies" "the same, in lockstep")
notes=("" "" "" "the ceiling" "a barrier after every step")
# What a cache line costs to move between the two cores (each round, before
# the benchmarks): the hand-overs of a two-thread step. On the project's VM
# the same build gave two threads 1.85x one thread with one placement of its
# vCPUs and 1.40-1.45x with another, hand-overs of 150-190 ns.
handover_ns() {
  taskset -c "$pair" "$bench" --benchmark_filter='^BM_CacheLineHandOver$' --benchmark_min_time=0.2 \
    --benchmark_format=csv 2>/dev/null |
    awk -F, 'NR == 1 { for (k = 1; k <= NF; ++k) if ($k == "items_per_second") col = k }
             NR == 2 { printf "%.0f\n", 1e9 / $col }'
}
results=$(mktemp); per_core=$(mktemp)
trap 'rm -f "$results" "$per_core"' EXIT
for _ in $(seq "$repeats"); do
  echo "h $(handover_ns)" >> "$results"
  echo "0 $(rate_on_each_core "${names[0]}")" >> "$results"
  for k in "${!names[@]}"; do
    (( k == 0 )) && continue
    echo "$k $(rate "${names[$k]}")" >> "$results"
  done
  echo "a0 $(rate_on_each_core "${arithmetic[0]}")" >> "$results"
  echo "a1 $(rate "${arithmetic[1]}")" >> "$results"
done
echo "N = 10000, particle-steps/s, best / median of $repeats alternate runs on cores $pair (one thread: the mean"
echo "of a run on each core)"
awk -v name="${names[0]}" '$1 == name { a[++n] = $2; b[n] = $3 } END {
  printf "one thread on core '"$core_a"' and on core '"$core_b"', by round:"
  for (k = 1; k <= n; ++k) printf " %.3g/%.3g", a[k], b[k]
  printf "\n" }' "$per_core"
for k in "${!names[@]}"; do
  awk -v k="$k" '$1 == k { print $2 }' "$results" | sort -g |
    awk '{ v[NR] = $1 } END { printf "%.6g %.6g\n", v[NR], v[int((NR + 1) / 2)] }'
done | awk -v labels="$(printf '%s\n' "${labels[@]}")" -v notes="$(printf '%s\n' "${notes[@]}")" '
  BEGIN { split(labels, label, "\n"); split(notes, note, "\n") }
  { best[NR] = $1; med[NR] = $2 }
  END {
    for (k = 1; k <= NR; ++k) {
      printf "%-26s %.3g / %.3g", label[k], best[k], med[k]
      if (k > 1) printf "   (%.2fx / %.2fx one thread%s)", best[k] / best[1], med[k] / med[1], note[k] == "" ? "" : ": " note[k]
      printf "\n"
    }
    printf "two threads reach %.0f%% / %.0f%% of the ceiling (even shares: %.0f%% / %.0f%%)\n",
           100 * best[2] / best[4], 100 * med[2] / med[4], 100 * best[3] / best[4], 100 * med[3] / med[4]
  }'
for k in 0 1; do
  awk -v k="a$k" '$1 == k { print $2 }' "$results" | sort -g |
    awk '{ v[NR] = $1 } END { printf "%.6g %.6g\n", v[NR], v[int((NR + 1) / 2)] }'
done | awk '{ best[NR] = $1; med[NR] = $2 } END {
  printf "arithmetic alone on two cores: %.2fx / %.2fx one core (a ceiling below this is the memory system'"'"'s)\n",
         best[2] / best[1], med[2] / med[1] }'
awk '$1 == "h" { v = v " " $2 } END { print "a cache line handed from one core to the other, ns by round:" v }' "$results"
