#!/usr/bin/env bash
# The race against LAMMPS on the same scene, side by side in one run:
#   bench/vs_lammps.sh [STEPS=10000] [REPEATS=3] [SIZES="2500 10000 45000"] [THREADS="1 2"]
#   (LAMMPS_DECKS="nph:off berendsen:off berendsen:on berendsen:on:granular berendsen:on:hooke:10":
#    barostat:newton[:pair[:every]] of each LAMMPS deck, biaxial.in's pair hooke and every 1 where left out)
# For each size: one packing for both codes (a prepared 2500-grain packing,
# tiled 1x1, 2x2 or 6x3 times; written as a grainlog state and as a LAMMPS
# data file with the same masses), the paper's contact law and parameters
# (kn = kt = 1000 sigma3, mu = 1, zeta = 0.98), the same time step
# dt = sqrt(m_min/kn)/25, the same skin (0.3 Dmin), the same number of steps,
# a stress-controlled cell (sigma_xx = 1, sigma_yy ramped by 1e-6 per step).
# grainlog-sim runs with its run log at the paper's cadence, as a user runs
# it (and its step loop alone, from the same run, is a row of its own); LAMMPS (bench/lammps/biaxial.in) with thermo output at the end only,
# in every deck of LAMMPS_DECKS (the barostat: fix nph/sphere, or fix
# nve/sphere with the cheaper fix press/berendsen; newton off or on; the
# law as pair_style gran/hooke/history or the same law in pair_style
# granular; the rebuild test every step or every 10, neigh_modify every). The
# LAMMPS column is, repeat by repeat, its fastest deck; each deck's own
# figures follow the table.
# Each of REPEATS repeats runs both codes on every count of THREADS threads
# (grainlog) or MPI ranks (LAMMPS), back to back, on the first max(THREADS)
# cores. One thread or rank runs once on each of those cores, pinned, both
# codes on the same core: the vCPUs of a shared VM need not run at the same
# speed (on the project's VM one ran a fifth to a quarter slower than the
# other for hours), and an unpinned run lands on either, while mpirun binds
# one rank to the first core. The one-thread figure of a repeat is the mean
# over the cores. Printed: the median and the best particle-steps/s of each,
# their ratios, and the ratios paired by repeat (grainlog against LAMMPS, and
# each code's T threads against its one-thread figure). Installs Debian's
# lammps package if lmp is missing (the project's setup and tests do not need
# it). Details: bench/lammps/README.md.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
steps=${1:-10000}; repeats=${2:-3}; sizes=${3:-"2500 10000 45000"}; thread_counts=${4:-"1 2"}
sim="$root/build/bin/grainlog-sim"
work="$root/runs/bench/vs_lammps"
mkdir -p "$work"

if ! command -v lmp > /dev/null; then
  echo "vs_lammps: installing Debian's lammps package"
  sudo_cmd=(); [ "$(id -u)" -ne 0 ] && sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends lammps openmpi-bin
fi
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_btl_vader_single_copy_mechanism=none

# The base packing: 2500 grains prepared once (frictionless isotropic compression to sigma3).
base="$work/prepared_2500"
if [ ! -f "$base/prepared.h5" ]; then
  echo "vs_lammps: preparing the 2500-grain base packing (once) in $base ..."
  "$sim" --grains.count=2500 --run.protocol=prepare --output.dir="$base" --overwrite > "$base.log"
fi
"$sim" --convert "$base/prepared.h5" "$work/base.csv" > /dev/null

# tile NX NY OUT.csv: the base packing repeated NX x NY times (a valid periodic packing),
# its ids in the engine's strip order over the whole tiling (strips about two
# mean diameters high, each by x: engine/packings/src/packing_generation.cpp), as a
# packing the engine generated at that size would have them.
tile() {
  awk -F, -v nx="$1" -v ny="$2" '
    /^# cell/ { split($0, c, " "); hx = c[4]; hy = c[5]; next }
    /^#/ { printf "-3\t0\t%s\n", $0; next }
    /^id,/ { header = $0; next }
    { rows[n++] = $0; split($0, f, ","); diameters += 2 * f[4] }
    END {
      printf "-2\t0\t# cell = %.17g %.17g\n-1\t0\t%s\n", nx * hx, ny * hy, header
      strips = int(ny * hy / (2 * diameters / n)); if (strips < 1) strips = 1
      for (a = 0; a < nx; ++a) for (b = 0; b < ny; ++b) for (k = 0; k < n; ++k) {
        split(rows[k], f, ",")
        x = f[2] + a * hx; y = f[3] + b * hy
        strip = int(y / (ny * hy) * strips); if (strip >= strips) strip = strips - 1; if (strip < 0) strip = 0
        printf "%d\t%.17g\t%.17g,%.17g", strip, x, x, y
        for (m = 4; m <= length(f); ++m) printf ",%s", f[m]
        printf "\n"
      }
    }' "$work/base.csv" | sort -s -t "$(printf '\t')" -k1,1n -k2,2g |
    awk -F '\t' '$1 < 0 { print $3; next } { printf "%d,%s\n", id++, $3 }' > "$3"
}

median() { sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }
words() { printf '%s\n' "$@"; }
# paired_ratios "A1 A2 ..." "B1 B2 ...": A_r / B_r, one per line.
paired_ratios() {
  paste <(words $1) <(words $2) | awk '{ printf "%.2f\n", $1 / $2 }'
}

# The cores the runs use: the first max(THREADS) that this process may use.
source "$root/bench/allowed_cores.sh"
most=$(words $thread_counts | sort -g | tail -n 1)
cores=$(allowed_cores | head -n "$most" | paste -sd ' ')
if [ "$(words $cores | wc -l)" -lt "$most" ]; then
  echo "vs_lammps: $most threads need $most cores; this process may use: $(allowed_cores | paste -sd ' ')" >&2
  exit 2
fi
# first_cores T: the first T of them, comma-separated.
first_cores() { words $cores | head -n "$1" | paste -sd ,; }

# run_ours N T CPUS: particle-steps/s of grainlog-sim's whole run (its summary line) on cores CPUS,
# then of its step loop alone (the whole run's rate over the phases' share of the run, from the same line).
run_ours() {
  local out whole share
  out=$(taskset -c "$3" "$sim" --run.protocol=biaxial --grains.from_file="$work/packing_$1.h5" \
    --run.max_steps="$steps" --run.threads="$2" --output.dir="$work/run_$1" --overwrite 2>&1)
  whole=$(grep "particle-steps/s" <<< "$out" | head -n 1 | sed -E 's/.*\(([0-9.e+]+) particle-steps\/s.*/\1/')
  share=$(grep -o "the phases are [0-9.]*% of the run" <<< "$out" | grep -o "[0-9.]*%" | tr -d %)
  awk -v w="$whole" -v s="$share" 'BEGIN { printf "%s %.6g\n", w, w / (s / 100) }'
}

decks=${LAMMPS_DECKS:-"nph:off berendsen:off berendsen:on berendsen:on:granular berendsen:on:hooke:10"}

# run_deck N T CPUS DT SKIN GAMMAN DECK: particle-steps/s of LAMMPS's timed loop; one rank on
# CPUS, or T ranks bound one per core as mpirun does by default (on cores 0..T-1).
run_deck() {
  local where=(); [ "$2" -eq 1 ] && where=(--cpu-set "$3")
  local barostat newton pair every
  IFS=: read -r barostat newton pair every <<< "$7"
  local chosen=()  # pair and every where the deck names them; biaxial.in holds their defaults
  [ -n "$pair" ] && chosen+=(-var pair "$pair")
  [ -n "$every" ] && chosen+=(-var every "$every")
  (cd "$work" && mpirun -np "$2" "${where[@]}" lmp -in "$root/bench/lammps/biaxial.in" -var data "packing_$1.data" \
    -var steps "$steps" -var dt "$4" -var skin "$5" -var gamman "$6" -var barostat "$barostat" \
    -var newton "$newton" "${chosen[@]}" -log "lammps_$1.log" -screen none > /dev/null)
  grep -m1 "^Loop time" "$work/lammps_$1.log" |
    awk -v s="$steps" -v n="$1" '{ printf "%.6g\n", s * n / $4 }'
}

# run_lammps N T CPUS DT SKIN GAMMAN: every deck once, back to back; prints the fastest deck's
# particle-steps/s and appends each deck's to $work/decks_N_T.
run_lammps() {
  local deck rate best=0
  for deck in $decks; do
    rate=$(run_deck "$@" "$deck")
    echo "$deck $rate" >> "$work/decks_$1_$2"
    best=$(awk -v a="$best" -v b="$rate" 'BEGIN { print (b > a ? b : a) }')
  done
  echo "$best"
}

# mean_by_repeat KEY: the mean over the cores of ours, loops or theirs["1@CORE"] (KEY: the array's name), one per repeat.
mean_by_repeat() {
  local -n rates=$1
  local c columns=()
  for c in $cores; do words ${rates[1@$c]} > "$work/rates_$c"; columns+=("$work/rates_$c"); done
  paste "${columns[@]}" | awk '{ s = 0; for (i = 1; i <= NF; ++i) s += $i; printf "%.6g\n", s / NF }' | paste -sd ' '
}

# row N LABEL "OURS..." "THEIRS...": one line of the table.
row() {
  local a b a_best b_best paired
  a=$(words $3 | median); b=$(words $4 | median)
  a_best=$(words $3 | sort -g | tail -n 1); b_best=$(words $4 | sort -g | tail -n 1)
  paired=$(paired_ratios "$3" "$4" | median)
  awk -v n="$1" -v t="$2" -v a="$a" -v b="$b" -v ab="$a_best" -v bb="$b_best" -v p="$paired" 'BEGIN {
    printf "%-6s %-14s %-20s %-20s %-14s %-14.2f %.1f\n", n, t, sprintf("%.3g/%.3g", a, ab),
      sprintf("%.3g/%.3g", b, bb), sprintf("%.2f/%.2f", a / b, ab / bb), p, 1e9 / ab }'
}

printf '%-6s %-14s %-20s %-20s %-14s %-14s %s\n' N threads "grainlog med/best" "LAMMPS med/best" "ratio med/best" \
  "paired ratio" "grainlog ns/particle-step (best)"
for n in $sizes; do
  case $n in
    2500) nx=1; ny=1 ;; 10000) nx=2; ny=2 ;; 45000) nx=6; ny=3 ;;
    *) echo "vs_lammps: size $n is not one of 2500 10000 45000" >&2; exit 2 ;;
  esac
  tile $nx $ny "$work/packing_$n.csv"
  "$sim" --convert "$work/packing_$n.csv" "$work/packing_$n.h5" > /dev/null
  "$sim" --convert "$work/packing_$n.csv" "$work/packing_$n.data" > /dev/null
  # dt, skin and LAMMPS's damping constant from the packing (columns radius 4, mass 5).
  read -r dt skin gamman < <(awk -F, '!/^#/ && !/^id/ {
      if (min_m == "" || $5 < min_m) min_m = $5; if (min_r == "" || $4 < min_r) min_r = $4; sum_m += $5; k++ }
    END { printf "%.17g %.17g %.17g\n", 0.04 * sqrt(min_m / 1000), 0.3 * 2 * min_r, 2 * 0.98 * sqrt(1000 / (sum_m / k / 2)) }' \
    "$work/packing_$n.csv")
  # Each repeat runs every thread count, ours and LAMMPS's, back to back, so
  # that a repeat's figures come from one window of the host: the ratios
  # below pair them by repeat (the host's load moves from minute to minute).
  declare -A ours=() loops=() theirs=()
  rm -f "$work"/decks_"$n"_*
  for r in $(seq "$repeats"); do
    for t in $thread_counts; do
      if [ "$t" -eq 1 ]; then
        for c in $cores; do
          read -r whole loop < <(run_ours "$n" 1 "$c")
          ours[1@$c]+="$whole "; loops[1@$c]+="$loop "
          theirs[1@$c]+="$(run_lammps "$n" 1 "$c" "$dt" "$skin" "$gamman") "
        done
      else
        read -r whole loop < <(run_ours "$n" "$t" "$(first_cores "$t")")
        ours[$t]+="$whole "; loops[$t]+="$loop "
        theirs[$t]+="$(run_lammps "$n" "$t" "$(first_cores "$t")" "$dt" "$skin" "$gamman") "
      fi
    done
  done
  for t in $thread_counts; do
    if [ "$t" -eq 1 ]; then
      for c in $cores; do row "$n" "1 on core $c" "${ours[1@$c]}" "${theirs[1@$c]}"; done
      ours[1]=$(mean_by_repeat ours); loops[1]=$(mean_by_repeat loops); theirs[1]=$(mean_by_repeat theirs)
      row "$n" "1, core mean" "${ours[1]}" "${theirs[1]}"
    else
      row "$n" "$t" "${ours[$t]}" "${theirs[$t]}"
    fi
  done
  for t in $thread_counts; do
    row "$n" "$t, step loop" "${loops[$t]}" "${theirs[$t]}"
  done
  for t in $thread_counts; do
    for deck in $decks; do
      rates=$(awk -v d="$deck" '$1 == d { print $2 }' "$work/decks_${n}_$t")
      printf '%-6s LAMMPS deck %-24s %s ranks: median %.3g, best %.3g particle-steps/s\n' "$n" "$deck" "$t" \
        "$(median <<< "$rates")" "$(sort -g <<< "$rates" | tail -n 1)"
    done
  done
  [ -n "${ours[1]:-}" ] || continue
  for t in $thread_counts; do
    [ "$t" -eq 1 ] && continue
    ours_scaling=$(paired_ratios "${ours[$t]}" "${ours[1]}" | sort -g)
    theirs_scaling=$(paired_ratios "${theirs[$t]}" "${theirs[1]}" | sort -g)
    printf '%-6s %s against 1 (core mean), paired by repeat, median (all, ascending): %s\n' "$n" "$t" \
      "grainlog $(median <<< "$ours_scaling") ($(paste -sd ' ' <<< "$ours_scaling")), LAMMPS \
$(median <<< "$theirs_scaling") ($(paste -sd ' ' <<< "$theirs_scaling"))"
  done
done
echo "(particle-steps/s: median and best of $repeats repeats of $steps steps on cores $cores; each repeat runs every"
echo " thread count of both codes back to back, one thread on each core in turn; core mean: the mean over the cores"
echo " within a repeat; step loop: grainlog's steps alone, its log and start excluded; paired ratio: the median over repeats of grainlog / LAMMPS within a repeat; on a shared"
echo " machine the best is the least disturbed; LAMMPS: the fastest of the decks $decks in each repeat;"
echo " LAMMPS log of the last run in $work)"
