# Sourced by the bench scripts: allowed_cores prints the cores this shell
# may run on, one per line, in order (taskset's list, e.g. "0-3,8", expanded).
allowed_cores() {
  taskset -pc $$ | sed 's/.*: //' | awk -F, '{
    for (i = 1; i <= NF; ++i) {
      n = split($i, range, "-")
      if (n == 2) for (c = range[1]; c <= range[2]; ++c) print c; else print range[1]
    } }'
}
