#!/usr/bin/env bash
# The never-slid fractions of docs/reproduction.md under other readings of
# the paper's count, measured on logs (the variants need their snapshots):
#   docs/scripts/never_slid_variants.sh OUT LOG...
# Prints, per network, the fraction never slid from eps1_init to tau_c and
# in the largest window (20 d eps_p), with a contact that opens without
# sliding kept as not slid (the definition) and counted as slid.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
out=$1; shift
reanalyze="${GRAINLOG_BUILD:-$root/build}/reanalysis/grainlog-reanalyze"
for opened in not-slid slid; do
  "$reanalyze" chi4 "$@" --opened "$opened" --out "$out/opened_$opened" > /dev/null 2> "$out/opened_$opened.log"
  awk -F, -v o="$opened" 'NR > 1 && ($1 == "major" || $1 == "minor") {
      printf "| opened contacts %s | %s | %s | %s |\n", (o == "slid" ? "counted as slid" : "kept as not slid"), $1, $6, $5 }' \
    "$out/opened_$opened/chi4_summary.csv"
done
