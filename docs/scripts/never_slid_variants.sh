#!/usr/bin/env bash
# The never-slid fractions of docs/reproduction.md under other readings of
# the paper's count, measured on logs (the variants need their snapshots):
#   docs/scripts/never_slid_variants.sh OUT LOG...
# (GRAINLOG_BUILD: the build folder, default build/)
# Prints the table of docs/reproduction.md: per network, the fraction never
# slid from eps1_init to tau_c as defined (a contact that opens without
# sliding kept as not slid), with opened contacts counted as slid, with the
# count carried to the end of the run, with the networks split by |f|
# instead of fn, and in the largest window only (20 d eps_p).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
out=$1; shift
reanalyze="${GRAINLOG_BUILD:-$root/build}/bin/grainlog-reanalyze"
mkdir -p "$out"
variants=("definition:" "opened_slid:--opened slid" "to_end:--count-to end" "by_force_size:--networks force")
for v in "${variants[@]}"; do
  name=${v%%:*}; args=${v#*:}
  # shellcheck disable=SC2086
  "$reanalyze" chi4 "$@" $args --out "$out/$name" > /dev/null 2> "$out/$name.log"
done
# column $6 never_slid_by_tau_c, $5 never_slid_in_largest_window; rows major, minor.
fraction() { awk -F, -v n="$2" -v c="$3" '$1 == n { print $c }' "$out/$1/chi4_summary.csv"; }
row() { printf '| %s | %.4g | %.4g |\n' "$1" "$(fraction "$2" major "$3")" "$(fraction "$2" minor "$3")"; }
echo "| reading of the count | major | minor |"
echo "|---|---|---|"
row "from eps1_init to tau_c, opened contacts kept as not slid (the definition)" definition 6
row "the same, opened contacts counted as slid" opened_slid 6
row "from eps1_init to the end of the run" to_end 6
row "from eps1_init to tau_c, the networks split by the force's size sqrt(fn^2 + ft^2) instead of fn" by_force_size 6
row "in the largest window only (20 d eps_p)" definition 5
