#!/usr/bin/env bash
# The speed/accuracy trade of each knob, measured (docs/tradeoffs.md):
#   docs/scripts/tradeoffs.sh [N=400] [DSIGMA1=1e-5] [OUT=runs/tradeoffs]
# One prepared packing (N grains, seed 1); every variant is the biaxial test
# of that packing to dense flow with one knob changed from the paper's
# value: time.step_factor (at the same physical loading rate), neighbor.skin, cell.mass_ratio, the log profile,
# event precision, strain snapshot cadence and precision, and biaxial.dsigma1. For each run: particle-steps/s,
# log bytes, tau_c, I before tau_c, the macro curve's deviation from the
# finest run of its knob, l*_tau at Delta = 0.05 (window T), and the strain
# field at Delta = 0.05 over a window d eps_p: l*_gamma and the finest
# boxes' <d gamma> / d eps_p. Knobs of the equations of motion (step factor,
# skin) also get the energy error of an undamped frictionless gas with
# zeta = 0 over the same physical time (examples/long_run_drift.cpp).
# Then the tables (docs/scripts/tradeoffs_summary.py). Runs one at a time:
# cost figures are comparable only on an otherwise idle machine.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
export PYTHONPATH="$root/python${PYTHONPATH:+:$PYTHONPATH}"  # the package, installed or not
n=${1:-400}; dsigma1=${2:-1e-5}; out=${3:-runs/tradeoffs}
sim="$root/build/bin/grainlog-sim"; reanalyze="$root/build/bin/grainlog-reanalyze"
mkdir -p "$out"
if [ ! -f "$out/packing/prepared.h5" ]; then
  "$sim" --grains.count="$n" --run.protocol=prepare --output.dir="$out/packing" --overwrite > "$out/packing.log" 2>&1
fi

# name knob value [extra engine arguments]
variant() {
  local name=$1 knob=$2 value=$3; shift 3
  local dir="$out/$name"
  local rate_arg="--biaxial.dsigma1=$dsigma1"
  case " $* " in *" --biaxial.dsigma1="*) rate_arg="" ;; esac
  if [ ! -f "$dir/result.ini" ]; then
    "$sim" --run.protocol=biaxial --grains.from_file="$out/packing/prepared.h5" $rate_arg \
      --biaxial.stop_inertial_number=0.02 --output.macro_every=200 --output.dir="$dir" --overwrite "$@" \
      > "$dir.log" 2>&1 || true
  fi
  local rate bytes lstar strain lstar_gamma dgamma window stress bound bound_gamma
  rate=$(sed -nE 's/.*\(([0-9.e+]+) particle-steps\/s.*/\1/p' "$dir.log" | head -n 1)
  bytes=$(du -sb "$dir" 2> /dev/null | cut -f1 || true)
  stress=$("$reanalyze" multiscale "$dir" --field stress-rate --states delta:0.05 --windows 1T --q 1 \
             --out /dev/null --crossover - 2> /dev/null || true)
  lstar=$(awk -F, 'NR > 1 && $1 == "stress-rate" { print $6 }' <<< "$stress" | head -n 1)
  bound=$(awk -F, 'NR > 1 && $1 == "stress-rate" { print $8 }' <<< "$stress" | head -n 1)
  # The strain field over d eps_p: its crossover, and the finest boxes' mean
  # shear strain (the first curve row) per unit of the window's d eps1.
  strain=$("$reanalyze" multiscale "$dir" --field strain --states delta:0.05 --windows 1p --q 1 \
             --out "$dir.strain.csv" --crossover - 2> /dev/null || true)
  lstar_gamma=$(awk -F, 'NR > 1 && $1 == "strain" { print $6 }' <<< "$strain" | head -n 1)
  bound_gamma=$(awk -F, 'NR > 1 && $1 == "strain" { print $8 }' <<< "$strain" | head -n 1)
  dgamma=$(awk -F, 'NR == 2 && $1 == "strain" { printf "%.4g", $14 / $7 }' "$dir.strain.csv" 2> /dev/null || true)
  window=$(awk -F, 'NR == 2 && $1 == "strain" { printf "%.3g", $7 }' "$dir.strain.csv" 2> /dev/null || true)
  echo "$name,$knob,$value,${rate:-nan},$bytes,${lstar:-nan},${lstar_gamma:-nan},${dgamma:-nan},${window:-nan},$dir,${bound:-nan},${bound_gamma:-nan}" \
    >> "$out/runs.csv"
}

# knob value steps factor skin: the gas's energy error over 2e6 steps at factor 0.04's physical time.
energy() {
  local line
  line=$("$root/build/examples/grainlog_long_run_drift" "$3" "$4" "$5" | sed -nE 's/.*largest relative error ([0-9.e+-]+).*drift ([0-9.e+-]+)/\1,\2/p' || true)
  echo "$1,$2,${line:-nan,nan}" >> "$out/energy.csv"
}

# The energy errors are kept once measured (all 7 rows): a rerun of the
# script redoes only the reanalysis of the finished variants.
if [ "$(wc -l < "$out/energy.csv" 2> /dev/null || echo 0)" -ne 8 ]; then
  echo "knob,value,energy_error,energy_drift" > "$out/energy.csv"
  for f in 0.1 0.04 0.02 0.01; do
    energy time.step_factor "$f" "$(awk -v f="$f" 'BEGIN { printf "%d", 2e6 * 0.04 / f }')" "$f" 0.3
  done
  for s in 0.1 0.3 1.0; do energy neighbor.skin "$s" 2000000 0.04 "$s"; done
fi

echo "name,knob,value,particle_steps_per_s,log_bytes,l_star_delta_0.05,l_star_gamma_delta_0.05,dgamma_per_deps_p,strain_window_used,dir,l_star_bound,l_star_gamma_bound" \
  > "$out/runs.csv"
# dsigma1 is per step: a smaller step would load faster in physical time.
# The step-factor variants keep the paper's physical rate, dsigma1 f / 0.04.
for f in 0.1 0.04 0.02 0.01; do
  variant "dt_$f" time.step_factor "$f" --time.step_factor="$f" \
    --biaxial.dsigma1="$(awk -v r="$dsigma1" -v f="$f" 'BEGIN { printf "%.6g", r * f / 0.04 }')"
done
for s in 0.1 0.3 1.0; do variant "skin_$s" neighbor.skin "$s" --neighbor.skin="$s"; done
for m in 1e-3 1e-2 0.1 1; do variant "mass_$m" cell.mass_ratio "$m" --cell.mass_ratio="$m"; done
variant log_full output.profile full
variant log_minimal output.profile minimal --output.profile=minimal
variant bits_10 output.event_force_bits 10 --output.event_force_bits=10
variant bits_23 output.event_force_bits 23 --output.event_force_bits=23
# The strain cadence bounds the smallest strain window (1p asked: the
# snapshots that bracket it are used).
for e in 5e-6 1e-5 2e-5 4e-5; do variant "cadence_$e" output.snapshot_every_eps1 "$e" --output.snapshot_every_eps1="$e"; done
variant snap_float64 output.strain_snapshot_precision float64
variant snap_float32 output.strain_snapshot_precision float32 --output.strain_snapshot_precision=float32
for r in 1e-7 1e-6 3e-6 1e-5 3e-5 1e-4; do variant "rate_$r" biaxial.dsigma1 "$r" --biaxial.dsigma1="$r"; done
/usr/bin/python3 "$root/docs/scripts/tradeoffs_summary.py" "$out/runs.csv" "$out/energy.csv" | tee "$out/tables.md"
