#!/usr/bin/env bash
# Every number of docs/reproduction.md from a campaign's logs:
#   docs/scripts/reproduction.sh [CAMPAIGN_DIR=runs/campaign_small] [OUT=CAMPAIGN_DIR/reproduction]
# Expects the groups of examples/campaign_small.ini (n1000, n2500 at 1e-6,
# n1000_fast at 5e-6); uses the runs that are done. Runs collapse (l* and
# l*/l*_null), chi4 and compare, then prints the table (markdown) with
# docs/scripts/reproduction_summary.py, and copies the figures into
# docs/figures/reproduction/.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
campaign=${1:-runs/campaign_small}
out=${2:-$campaign/reproduction}
reanalyze="$root/build/reanalysis/grainlog-reanalyze"
mkdir -p "$out"

done_runs() { for d in "$campaign/$1"/seed_*/; do if [ -f "$d/result.ini" ]; then echo "${d%/}"; fi; done; }
slow=$( (done_runs n1000; done_runs n2500) | tr '\n' ' ')
[ -n "$slow" ] || { echo "reproduction: no finished run in $campaign/n1000 or n2500" >&2; exit 2; }

"$reanalyze" collapse $slow --out "$out/collapse" > "$out/collapse.txt" 2> "$out/collapse.log"
"$reanalyze" collapse $slow --measure ratio --out "$out/collapse_ratio" > "$out/collapse_ratio.txt" 2>> "$out/collapse.log"
# chi4 = <Nc> var Q over the samples of one size (pooling sizes would add
# their difference in Nc to the variance): the largest size done.
chi4_logs=$(done_runs n2500 | tr '\n' ' '); [ -n "$chi4_logs" ] || chi4_logs=$(done_runs n1000 | tr '\n' ' ')
"$reanalyze" chi4 $chi4_logs --out "$out/chi4" > "$out/chi4.txt" 2> "$out/chi4.log"
fast=$(done_runs n1000_fast | head -n 2 | tr '\n' ' ')
"$reanalyze" compare $(done_runs n1000 | head -n 2) $fast --no-multiscale --out "$out/compare" > "$out/compare.txt" 2>&1

/usr/bin/python3 "$root/docs/scripts/reproduction_summary.py" "$campaign" "$out" | tee "$out/table.md"
mkdir -p "$root/docs/figures/reproduction"
cp "$out/collapse/collapse.png" "$root/docs/figures/reproduction/collapse.png"
cp "$out/collapse_ratio/collapse.png" "$root/docs/figures/reproduction/collapse_ratio.png"
cp "$out/chi4/fig6_chi4.png" "$root/docs/figures/reproduction/fig6_chi4.png"
cp "$out/compare/compare.png" "$root/docs/figures/reproduction/compare_rates.png"
