#!/usr/bin/env bash
# The one-factor groups of docs/reproduction.md's "Why tau_c differs": on the
# LAMMPS-prepared packings of docs/scripts/why_tau_c.sh (run that first),
# grainlog-sim with examples/lammps_biaxial.ini and one part of the scene
# switched to grainlog's default (the inertial cell also with the contacts
# blind to its motion, inertial_excluded), or with all of them switched
# (defaults; defaults_excluded with the contacts blind to the cell, and
# defaults_excluded_damped with that cell critically damped) and
# then the damping's level or the cell's mass or damping changed (a light
# cell also critically damped: damped_cell_mass_M); or LAMMPS's
# scene sampled every N steps (scene_macroN) for the I rule's interval; or
# either law under strain control (strength_scene, strength_defaults).
# Resumable: a run with a result.ini is skipped.
#   docs/scripts/why_tau_c_groups.sh WORK GROUP[,GROUP...] SEED...   [BUILD_DIR=build via $BUILD]
# Writes WORK/seed_S/GROUP/ (the run log, minimal profile, a macro sample
# every 1000 steps); docs/scripts/why_tau_c_table.py WORK prints the table.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${BUILD:-$root/build}
work=$(cd "${1:?usage: why_tau_c_groups.sh WORK GROUP[,GROUP...] SEED...}" && pwd)
groups=${2:?usage: why_tau_c_groups.sh WORK GROUP[,GROUP...] SEED...}
shift 2

# grainlog's defaults with the cell's control and the damping's level given.
defaults_with() {  # CELL_CONTROL ZETA
  echo "--cell.control=$1 --contact.damping_form=ratio --contact.damping_ratio=$2
  --contact.normal_force=clamped --contact.lever_arm=contact_point --contact.tangential_spring=rotate"
}
defaults=$(defaults_with inertial 0.98)

strain_control="--biaxial.control=strain --biaxial.strain_rate=5e-6 --biaxial.stop_eps1=0.01"

# The overrides of each group, on top of examples/lammps_biaxial.ini.
overrides() {
  case "$1" in
    inertial) echo "--cell.control=inertial" ;;
    # The inertial cell as LAMMPS's fix nph has it: no contact sees its motion.
    inertial_excluded) echo "--cell.control=inertial --contact.cell_motion=excluded" ;;
    ratio) echo "--contact.damping_form=ratio --contact.damping_ratio=0.98" ;;
    clamped) echo "--contact.normal_force=clamped" ;;
    lever_spring) echo "--contact.lever_arm=contact_point --contact.tangential_spring=rotate" ;;
    defaults) echo "$defaults" ;;
    defaults_berendsen) defaults_with berendsen 0.98 ;;
    defaults_excluded) echo "$defaults --contact.cell_motion=excluded" ;;
    defaults_excluded_damped) echo "$defaults --contact.cell_motion=excluded --cell.damping=1" ;;
    zeta_*) defaults_with inertial "${1#zeta_}" ;;
    # A cell too light to settle undamped, critically damped (c_h = 2 sqrt(M k_n)).
    damped_cell_mass_*) echo "$defaults --cell.mass_ratio=${1#damped_cell_mass_} --cell.damping=1" ;;
    cell_mass_*) echo "$defaults --cell.mass_ratio=${1#cell_mass_}" ;;
    cell_damping_*) echo "$defaults --cell.damping=${1#cell_damping_}" ;;
    scene_macro*) echo "" ;;  # LAMMPS's scene, sampled more often (the macro interval of the I rule)
    # The packing's strength under each law: strain control at the
    # stress-controlled runs' quasi-static eps1 rate, sigma3 held on the
    # lateral side by the cell's equation of motion (Berendsen's rescaling
    # drives stress-controlled sides only).
    strength_scene) echo "--cell.control=inertial $strain_control" ;;
    strength_defaults) echo "$defaults $strain_control" ;;
    *) echo "why_tau_c_groups.sh: unknown group '$1'" >&2; return 1 ;;
  esac
}

for seed in "$@"; do
  dir="$work/seed_$seed"
  if [ ! -s "$dir/dt.txt" ]; then
    echo "why_tau_c_groups.sh: $dir has no prepared packing yet (run why_tau_c.sh $seed)" >&2
    continue
  fi
  pdamp=$(python3 -c "print('%.15g' % (1000 * float(open('$dir/dt.txt').read())))")
  for group in ${groups//,/ }; do
    flags=$(overrides "$group")
    [ -s "$dir/$group/result.ini" ] && continue
    every=1000
    [[ $group == scene_macro* ]] && every=${group#scene_macro}
    # The deck's keys that a switched part no longer reads go back to their
    # defaults (the engine refuses a key set where nothing reads it).
    unread=""
    [[ $flags == *"--cell.control=inertial"* ]] && unread+=" --cell.berendsen_time=1" || unread+=" --cell.berendsen_time=$pdamp"
    [[ $flags == *"--contact.damping_form=ratio"* ]] && unread+=" --contact.damping_per_mass=0"
    # shellcheck disable=SC2086  # the overrides are words
    "$build/bin/grainlog-sim" "$root/examples/lammps_biaxial.ini" --grains.from_file="$dir/packing.data" \
      $unread $flags --output.macro_every="$every" --output.profile=minimal \
      --output.dir="$dir/$group" --overwrite > "$dir/$group.out" 2>&1 ||
      { echo "why_tau_c_groups.sh: $group on $dir failed: $(tail -n 1 "$dir/$group.out")" >&2; exit 1; }
  done
done
