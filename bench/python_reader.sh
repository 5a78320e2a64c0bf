#!/usr/bin/env bash
# How fast python/grainlog reads a log's slip events, against
# grainlog-reanalyze events on the same log (both end to end, best of 3):
#   bench/python_reader.sh LOG
# prints events per second for each and their ratio.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
log=${1:?usage: bench/python_reader.sh LOG}
best() {  # command...: the best wall time of 3, in seconds
  local b=1e9
  for _ in 1 2 3; do
    local t0 t1
    t0=$(date +%s.%N); "$@" > /dev/null; t1=$(date +%s.%N)
    b=$(awk -v a="$b" -v t="$(awk -v x="$t0" -v y="$t1" 'BEGIN { print y - x }')" 'BEGIN { print (t < a) ? t : a }')
  done
  echo "$b"
}
events=$(PYTHONPATH="$root/python" /usr/bin/python3 -c \
  "import grainlog, sys; print(len(grainlog.open_log(sys.argv[1]).events()['step']))" "$log")
py=$(best env PYTHONPATH="$root/python" /usr/bin/python3 -c \
  "import grainlog, sys; grainlog.open_log(sys.argv[1]).events()" "$log")
cpp=$(best "$root/build/bin/grainlog-reanalyze" events "$log")
awk -v n="$events" -v p="$py" -v c="$cpp" 'BEGIN {
  printf "%d events: python/grainlog %.3g events/s (%.2f s), grainlog-reanalyze events %.3g events/s (%.2f s), ratio %.2f\n",
         n, n / p, p, n / c, c, c / p }'
