#!/usr/bin/env bash
# Makes the LAMMPS reference of tests/test_lammps_trajectory.cpp (the suite
# itself never runs LAMMPS): a 300-disk frictionless packing prepared by
# grainlog-sim, exported as a LAMMPS data file, given random velocities and
# spins and stepped 3000 times by LAMMPS (trajectory.in), twice: with
# newton off, and again with newton on from the same start, which changes
# only the order of the force sums. The second run's distance from the first
# is how far round-off alone carries a trajectory of this scene.
# Writes, in this folder:
#   initial.data              the state both codes start from
#   dt.txt                    the time step LAMMPS used
#   step1.dump                after one step (newton off)
#   trajectory.dump           steps 0, 1000, 2000, 3000 (newton off)
#   trajectory_newton_on.dump the same, newton on
#   thermo.txt                step, virial xx yy xy, total xx yy xy, ke at steps 1, 1000, 2000, 3000
# and the damped law from the same start (gamman = 100, zeta about 0.7 for
# a pair of mean grains), LAMMPS's signed normal force and its
# limit_damping, each in damped_signed/ and damped_clamped/:
#   step1.dump, trajectory.dump (steps 0, 3000), trajectory_newton_on.dump
# and LAMMPS's Berendsen biaxial deck (berendsen.in: 5000 steps of loading
# at dsigma1 = 1e-6, gamman = 132.7 as in examples/lammps_biaxial.ini) on
# packings LAMMPS prepared (prepare.in):
#   berendsen_400/   packing.data (400 disks, seed 7), dt.txt, step1.dump,
#                    trajectory.dump and trajectory_newton_on.dump (steps 0,
#                    2500, 5000), thermo.txt and thermo_newton_on.txt
#   berendsen_2500/  packing.data (2500 disks, seed 11), dt.txt, thermo.txt
#                    and thermo_newton_on.txt (every 500 steps)
# where a thermo row is: step, the barostat's pxx pyy, lx, ly, ke per disk.
#   tests/lammps_reference/make_reference.sh [BUILD_DIR=build]
# Needs Debian's lammps package (lmp) and a built grainlog-sim.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
sim="${1:-$root/build}/bin/grainlog-sim"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$sim" --grains.count=300 --grains.seed=3 --run.protocol=prepare --output.dir="$work/packing" > /dev/null
"$sim" --convert "$work/packing/prepared.h5" "$work/prepared.data" > /dev/null
mkdir -p "$work/off" "$work/on"
(cd "$work/off" && lmp -in "$here/trajectory.in" -var packing ../prepared.data -var newton off -var start make \
   -log lammps.log > /dev/null)
(cd "$work/on" && lmp -in "$here/trajectory.in" -var packing ../off/initial.data -var newton on -var start read \
   -log lammps.log > /dev/null)
# The thermo rows of the two runs after the first header line of stresses.
awk '/^ *Step +c_virial/ { header = 1; next } header && /^ *[0-9]+ / && $1 > 0 && !seen[$1]++ { print } /^Loop time/ { header = 0 }' \
  "$work/off/lammps.log" > "$here/thermo.txt"
sed "1s/.*/LAMMPS data file (write_data): the start of tests\/lammps_reference\/trajectory.in/" \
  "$work/off/initial.data" > "$here/initial.data"
cp "$work/off/dt.txt" "$work/off/step1.dump" "$work/off/trajectory.dump" "$here/"
cp "$work/on/trajectory.dump" "$here/trajectory_newton_on.dump"

# The damped law, signed and clamped, from the same start.
for form in signed clamped; do
  out="$here/damped_$form"
  mkdir -p "$out" "$work/$form/off" "$work/$form/on"
  for newton in off on; do
    (cd "$work/$form/$newton" && lmp -in "$here/trajectory.in" -var packing "$here/initial.data" -var newton $newton \
       -var start read -var gamman 100.0 -var damping $form -var dump_every 3000 -log lammps.log > /dev/null)
  done
  cp "$work/$form/off/step1.dump" "$work/$form/off/trajectory.dump" "$out/"
  cp "$work/$form/on/trajectory.dump" "$out/trajectory_newton_on.dump"
done

# The thermo rows of a Berendsen run, one per step.
berendsen_rows() {
  awk '/^ *Step +c_loading_press/ { header = 1; next } header && /^ *[0-9]+ / && !seen[$1]++ { print } /^Loop time/ { header = 0 }' "$1"
}

# LAMMPS's Berendsen deck on a packing of LAMMPS's own: berendsen_case N SEED DUMP_EVERY
berendsen_case() {
  local n=$1 seed=$2 dump_every=$3
  local out="$here/berendsen_$n" case="$work/berendsen_$n"
  mkdir -p "$out" "$case/off" "$case/on"
  (cd "$case" && lmp -in "$here/prepare.in" -var n "$n" -var seed "$seed" -var out packing.data -log prepare.log > /dev/null)
  sed "1s/.*/LAMMPS data file (write_data): tests\/lammps_reference\/prepare.in, n = $n, seed = $seed/" \
    "$case/packing.data" > "$out/packing.data"
  for newton in off on; do
    (cd "$case/$newton" && lmp -in "$here/berendsen.in" -var packing "$out/packing.data" -var steps 5000 \
       -var gamman 132.7 -var newton $newton -var dump_every "$dump_every" -log lammps.log > /dev/null)
  done
  cp "$case/off/dt.txt" "$out/"
  berendsen_rows "$case/off/lammps.log" > "$out/thermo.txt"
  berendsen_rows "$case/on/lammps.log" > "$out/thermo_newton_on.txt"
  if [ "$dump_every" -gt 0 ]; then
    cp "$case/off/step1.dump" "$case/off/trajectory.dump" "$out/"
    cp "$case/on/trajectory.dump" "$out/trajectory_newton_on.dump"
  fi
}
berendsen_case 400 7 2500
berendsen_case 2500 11 0
echo "LAMMPS reference written to $here"
