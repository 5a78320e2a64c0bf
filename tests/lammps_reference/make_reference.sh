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
#   tests/lammps_reference/make_reference.sh [BUILD_DIR=build]
# Needs Debian's lammps package (lmp) and a built grainlog-sim.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
sim="${1:-$root/build}/engine/grainlog-sim"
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
echo "LAMMPS reference written to $here"
