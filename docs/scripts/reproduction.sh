#!/usr/bin/env bash
# Every number of docs/reproduction.md from the run summaries in results/:
#   docs/scripts/reproduction.sh [RESULTS=results] [OUT=runs/reproduction]
# (GRAINLOG_BUILD: the build folder, default build/)
# Reads RESULTS/small (examples/campaign_small.ini: n1000, n2500 and
# n1000_fast) and RESULTS/n10000 (examples/campaign_n10000.ini: n10000 and
# n10000_fast), whatever runs they hold; no log is needed. Runs collapse
# over the three sizes (l* and l*/l*_null), chi4 per size and compare at
# both rates, prints the tables (markdown) with
# docs/scripts/reproduction_summary.py (and the rate table of N = 10000 with
# docs/scripts/rate_table.py) and copies the figures into
# docs/figures/reproduction/.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
results=${1:-results}
out=${2:-runs/reproduction}
reanalyze="${GRAINLOG_BUILD:-$root/build}/reanalysis/grainlog-reanalyze"
mkdir -p "$out"

summaries() { for g in "$@"; do ls "$results"/$g/seed_*.h5 2> /dev/null || true; done | tr '\n' ' '; }
slow=$(summaries small/n1000 small/n2500 n10000/n10000)
[ -n "$slow" ] || { echo "reproduction: no summary in $results/small or $results/n10000" >&2; exit 2; }

"$reanalyze" collapse $slow --out "$out/collapse" > "$out/collapse.txt" 2> "$out/collapse.log"
"$reanalyze" collapse $slow --measure ratio --out "$out/collapse_ratio" > "$out/collapse_ratio.txt" 2>> "$out/collapse.log"
# chi4 = <Nc> var Q over the samples of one size: each size apart (grains_N).
"$reanalyze" chi4 $slow --out "$out/chi4" > "$out/chi4.txt" 2> "$out/chi4.log"
"$reanalyze" compare $(summaries small/n1000 | cut -d' ' -f1-2) $(summaries small/n1000_fast | cut -d' ' -f1-2) \
  --no-multiscale --out "$out/compare" > "$out/compare.txt" 2>&1
large_fast=$(summaries n10000/n10000_fast)
if [ -n "$large_fast" ]; then
  "$reanalyze" compare $(summaries n10000/n10000) $large_fast --no-multiscale --out "$out/compare_10000" \
    > "$out/compare_10000.txt" 2>&1
fi

/usr/bin/python3 "$root/docs/scripts/reproduction_summary.py" "$results" "$out" | tee "$out/table.md"
if [ -n "$large_fast" ]; then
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
[ -z "$large_fast" ] || cp "$out/compare_10000/compare.png" "$root/docs/figures/reproduction/compare_rates_10000.png"
