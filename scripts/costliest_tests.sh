#!/usr/bin/env bash
# The costliest tests of a ctest run, from ctest's own log of it
# (BUILD_DIR/Testing/Temporary/LastTest.log): name and seconds, the
# costliest first, so that a slow test shows when it is added.
#   scripts/costliest_tests.sh BUILD_DIR [COUNT]   (COUNT: 10)
set -euo pipefail
log=${1:?usage: costliest_tests.sh BUILD_DIR [COUNT]}/Testing/Temporary/LastTest.log
count=${2:-10}
[ -f "$log" ] || { echo "costliest_tests.sh: no ctest log at $log" >&2; exit 1; }
awk '/^[0-9]+\/[0-9]+ Testing: / { name = $3 }
     /^Test time = / && name != "" { printf "%9.2f s  %s\n", $4, name; name = "" }' "$log" |
  sort -rn | awk -v count="$count" 'NR <= count'  # reads to the end: no SIGPIPE for sort
