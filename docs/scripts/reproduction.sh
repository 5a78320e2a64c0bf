#!/usr/bin/env bash
# Every number of docs/reproduction.md from the run summaries in results/:
#   docs/scripts/reproduction.sh [RESULTS=results] [OUT=runs/reproduction]
# (GRAINLOG_BUILD: the build folder, default build/)
# Reads RESULTS/small (examples/campaign_small.ini: n1000, n2500 and
# n1000_fast), RESULTS/n10000 (examples/campaign_n10000.ini) and
# RESULTS/n45000 (examples/campaign_n45000.ini), whatever runs they hold;
# no log is needed. Runs the collapse (l* and l*/l*_null) over the paper's
# sizes (2500, 10000, 45000), over those and N = 1000, and over the 5e-6
# ensemble; chi4 per size; compare at both rates; prints the tables
# (markdown) with docs/scripts/reproduction_summary.py (and the rate table
# of N = 10000 with docs/scripts/rate_table.py) and copies the figures into
# docs/figures/reproduction/.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
export PYTHONPATH="$root/python${PYTHONPATH:+:$PYTHONPATH}"  # the package, installed or not
results=${1:-results}
out=${2:-runs/reproduction}
reanalyze="${GRAINLOG_BUILD:-$root/build}/reanalysis/grainlog-reanalyze"
mkdir -p "$out"

summaries() { for g in "$@"; do ls "$results"/$g/seed_*.h5 2> /dev/null || true; done | tr '\n' ' '; }
paper_sizes=$(summaries small/n2500 n10000/n10000 n45000/n45000)
slow=$(summaries small/n1000 small/n2500 n10000/n10000 n45000/n45000)
fast=$(summaries small/n1000_fast n10000/n10000_fast n45000/n45000_fast)
[ -n "$slow" ] || { echo "reproduction: no summary in $results/small, $results/n10000 or $results/n45000" >&2; exit 2; }

collapse() {  # NAME SUMMARIES... : both measures
  local name=$1; shift
  "$reanalyze" collapse "$@" --out "$out/$name" > "$out/$name.txt" 2>> "$out/collapse.log"
  "$reanalyze" collapse "$@" --measure ratio --out "$out/${name}_ratio" > "$out/${name}_ratio.txt" 2>> "$out/collapse.log"
}
: > "$out/collapse.log"
collapse collapse $paper_sizes
collapse collapse_all $slow
[ -z "$fast" ] || collapse collapse_fast $fast
# chi4 = <Nc> var Q over the samples of one size: each size apart (grains_N).
"$reanalyze" chi4 $slow --out "$out/chi4" > "$out/chi4.txt" 2> "$out/chi4.log"
"$reanalyze" compare $(summaries small/n1000 | cut -d' ' -f1-2) $(summaries small/n1000_fast | cut -d' ' -f1-2) \
  --no-multiscale --out "$out/compare" > "$out/compare.txt" 2>&1
for n in 10000 45000; do
  group_fast=$(summaries n$n/n${n}_fast)
  [ -z "$group_fast" ] || "$reanalyze" compare $(summaries n$n/n$n) $group_fast --no-multiscale \
    --out "$out/compare_$n" > "$out/compare_$n.txt" 2>&1
done

/usr/bin/python3 "$root/docs/scripts/reproduction_summary.py" "$results" "$out" | tee "$out/table.md"
if [ -n "$(summaries n10000/n10000_fast)" ]; then
  echo; echo "Loading rate, N = 10000:"; echo
  /usr/bin/python3 "$root/docs/scripts/rate_table.py" "$results/n10000/n10000" "$results/n10000/n10000_fast" |
    tee "$out/rate_table.md"
fi
mkdir -p "$root/docs/figures/reproduction"
cp "$out/collapse/collapse.png" "$root/docs/figures/reproduction/collapse.png"
cp "$out/collapse_ratio/collapse.png" "$root/docs/figures/reproduction/collapse_ratio.png"
largest=$(ls -d "$out"/chi4/grains_* 2> /dev/null | sort -t_ -k2 -n | tail -1)
cp "${largest:-$out/chi4}/fig6_chi4.png" "$root/docs/figures/reproduction/fig6_chi4.png"
cp "$out/compare/compare.png" "$root/docs/figures/reproduction/compare_rates.png"
[ ! -f "$out/compare_10000/compare.png" ] || cp "$out/compare_10000/compare.png" "$root/docs/figures/reproduction/compare_rates_10000.png"
