#!/usr/bin/env bash
# The paired runs of docs/reproduction.md's "Why tau_c differs": on packings
# LAMMPS prepared (tests/lammps_reference/prepare.in, N = 2500, one seed
# each), LAMMPS's Berendsen biaxial deck (tests/lammps_reference/berendsen.in)
# and grainlog-sim with examples/lammps_biaxial.ini, both at dsigma1 = 1e-6
# per step into dense flow. Resumable: a seed whose outputs exist is skipped.
#   docs/scripts/why_tau_c.sh WORK SEED... [BUILD_DIR=build via $BUILD]
# With PACKINGS=CAMPAIGN_GROUP_DIR the packings are grainlog's own instead:
# CAMPAIGN_GROUP_DIR/seed_NNNN/prepared.h5 (a campaign's run of
# examples/paper_2500.ini), converted to LAMMPS data; that run itself, with
# grainlog's defaults, is linked as WORK/seed_S/defaults.
# Writes WORK/seed_S/{packing.data, dt.txt, lammps.thermo (step, pxx, pyy,
# lx, ly, ke every 1000 steps), grainlog/ (the run log, minimal profile, a
# macro sample every 1000 steps)}; docs/scripts/why_tau_c_table.py WORK
# prints the table. With NPH=1, LAMMPS's inertial barostat (fix nph/sphere)
# too, as WORK/seed_S/lammps_nph.thermo; with NPH_CELL=1 that barostat as
# grainlog's cell (its mass, mass ratio 1e-3, and no thermostat chain on it),
# as lammps_nph_cell.thermo. Needs Debian's lammps (lmp).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${BUILD:-$root/build}
work=${1:?usage: why_tau_c.sh WORK SEED...}
shift
mkdir -p "$work"
work=$(cd "$work" && pwd)
steps=2600000  # tau up to 2.6: past every tau_c measured so far
# LAMMPS's biaxial deck with the barostat BAROSTAT on ./packing.data: its
# log NAME.log and thermo rows NAME.thermo. Deep in dense flow LAMMPS may
# stop on its own (lost atoms): the rows up to there are the run.
lammps_biaxial() {  # NAME BAROSTAT [CELL_MASS_RATIO]
  lmp -in "$root/tests/lammps_reference/berendsen.in" -var packing packing.data -var steps "$steps" \
    -var gamman 132.7 -var newton on -var every 1000 -var barostat "$2" -var cell_mass_ratio "${3:-0}" \
    -log "$1.log" > /dev/null || true
  awk '/^ *Step +c_loading_press/ { header = 1; next } header && /^ *[0-9]+ / && !seen[$1]++ { print } /^Loop time/ { header = 0 }' \
    "$1.log" > "$1.thermo.tmp"
  mv "$1.thermo.tmp" "$1.thermo"
}

for seed in "$@"; do
  dir="$work/seed_$seed"
  mkdir -p "$dir"
  cd "$dir"
  if [ -n "${PACKINGS:-}" ] && [ ! -s packing.data ]; then
    run=$(printf '%s/seed_%04d' "$PACKINGS" "$seed")
    "$build/bin/grainlog-sim" --convert "$run/prepared.h5" packing.tmp.data > /dev/null
    mv packing.tmp.data packing.data
    ln -sfn "$run" defaults
  fi
  if [ ! -s packing.data ]; then
    lmp -in "$root/tests/lammps_reference/prepare.in" -var n 2500 -var seed "$seed" -var out packing.tmp \
      -log prepare.log > /dev/null
    mv packing.tmp packing.data
  fi
  [ -s lammps.thermo ] || lammps_biaxial lammps berendsen
  [ -z "${NPH:-}" ] || [ -s lammps_nph.thermo ] || lammps_biaxial lammps_nph nph
  [ -z "${NPH_CELL:-}" ] || [ -s lammps_nph_cell.thermo ] || lammps_biaxial lammps_nph_cell nph 0.001
  if [ ! -s grainlog/result.ini ]; then
    # Pdamp = 1000 dt of this packing, with the 15 digits LAMMPS passes.
    pdamp=$(python3 -c "print('%.15g' % (1000 * float(open('dt.txt').read())))")
    "$build/bin/grainlog-sim" "$root/examples/lammps_biaxial.ini" --grains.from_file="$dir/packing.data" \
      --cell.berendsen_time="$pdamp" --output.macro_every=1000 --output.profile=minimal \
      --output.dir="$dir/grainlog" --overwrite > grainlog.out 2>&1
  fi
done
