#!/usr/bin/env bash
# What the image-counter term does to the strain field, on the same logs
# (the comparisons in docs/reanalysis.md, docs/tradeoffs.md and
# docs/reproduction.md). Builds grainlog-reanalyze from a copy of the
# committed tree in which each periodic copy m is displaced by m (h_end -
# h_start) on top of the unwrapped positions, instead of (m - image_start)
# (h_end - h_start), then runs the same analyses with that build and with
# build/ and prints both.
#   docs/scripts/strain_image_term.sh [OUT=runs/strain_image_term]
# On runs/paper_10000 and runs/tradeoffs/dt_0.04: per Delta at d eps_p,
# l*_gamma, the finest boxes' <d gamma> per unit d eps1 and the normalised
# plateau (the whole cell's <d gamma> over the finest boxes'); on the
# finished N = 1000 and 2500 runs of runs/campaign_small: the strain
# collapse (raw and ratio) and the mean l*_gamma at Delta = 0.42 per size.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
out=${1:-$root/runs/strain_image_term}
tree="$out/worktree"
mkdir -p "$out"
if [ ! -x "$tree/build/bin/grainlog-reanalyze" ]; then
  rm -rf "$tree" && mkdir -p "$tree"
  git -C "$root" archive HEAD | tar -x -C "$tree"
  sed -i 's/static_cast<double>(copy\[0\]) - from.state().image_x\[grain\]/static_cast<double>(copy[0])/;
          s/static_cast<double>(copy\[1\]) - from.state().image_y\[grain\]/static_cast<double>(copy[1])/' \
    "$tree/reanalysis/fields/src/element_strain.cpp"
  grep -q 'static_cast<double>(copy\[0\]),' "$tree/reanalysis/fields/src/element_strain.cpp" ||
    { echo "strain_image_term: the displacement line was not found" >&2; exit 2; }
  cmake -S "$tree" -B "$tree/build" -DCMAKE_BUILD_TYPE=Release -DGRAINLOG_BUILD_BENCH=OFF > /dev/null
  cmake --build "$tree/build" --target grainlog-reanalyze -j "$(nproc)" > /dev/null
fi
image="$tree/build/bin/grainlog-reanalyze"
fixed="$root/build/bin/grainlog-reanalyze"

strain_rows() {  # program log
  "$1" multiscale "$2" --field strain --states delta:0.42,0.2,0.1,0.05,0.02,0.005 --windows 1p --q 1 \
    --out "$out/curve.csv" --crossover "$out/lstar.csv" 2> /dev/null
  awk -F, 'NR == FNR { if (FNR > 1 && $1 == "strain") l[$2] = $6; next }
           FNR > 1 && $1 == "strain" { if (!($2 in first)) { first[$2] = $14 / $7; delta[$2] = $3; order[++n] = $2 }
                                        last[$2] = $15 }
           END { for (k = 1; k <= n; ++k) { s = order[k]
                   printf "  Delta %.3f  l*_gamma %6.2f  <d gamma>/d eps1 %.3f  plateau %.3f\n", delta[s], l[s], first[s], last[s] } }' \
    "$out/lstar.csv" "$out/curve.csv"
}
for log in "$root/runs/paper_10000" "$root/runs/tradeoffs/dt_0.04"; do
  [ -d "$log" ] || continue
  echo "$log, corrected field:"; strain_rows "$fixed" "$log"
  echo "$log, image-counter term:"; strain_rows "$image" "$log"
done
logs=$(for g in n1000 n2500; do for d in "$root"/runs/campaign_small/$g/seed_*/; do
  if [ -f "$d/result.ini" ]; then echo "${d%/}"; fi; done; done | tr '\n' ' ')
[ -n "$logs" ] || exit 0
for measure in raw ratio; do
  "$image" collapse $logs --measure $measure --out "$out/collapse_$measure" > /dev/null 2>&1
  echo "strain collapse ($measure) with the image-counter term:"
  grep '^strain,' "$out/collapse_$measure/collapse_fit.csv"
done
echo "mean l*_gamma at Delta = 0.42 with the image-counter term, per N:"
awk -F, '$1 == "strain" && $5 == 0.42 { s[$3] += $6; n[$3]++ } END { for (g in s) printf "  N = %s: %.2f Dmax\n", g, s[g] / n[g] }' \
  "$out/collapse_raw/collapse_points.csv"
