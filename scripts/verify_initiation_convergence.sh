#!/usr/bin/env bash
# Paper Ex. 3's initiation as a convergence target (issue 16 point 4): the
# first-break load of the notch (l_c = 0.05 m in a 1 m plate, erratum E1's
# s_c) under the crack pressure and under a remote stress, at
#   series "m3":  m = 3, dx = 10, 5, 2.5, 1.25 mm (delta = 3 dx -> 0), and
#   series "d20": delta = 20 mm, dx = 10, 5, 4, 2.5 mm (m = 2, 4, 5, 8),
# each from one step to 30 MPa: before a bond breaks the solid is linear,
# so the first bond breaks at 30 MPa s_c/s_max (the Sneddon check prints
# it; the time-stepped runs agree to their step, doc/verification.md).
# scripts/initiation_convergence.py extrapolates the m = 3 series to
# dx = delta -> 0 and writes doc/initiation_convergence_table.md and
# doc/figures/initiation_convergence.png.
# About 6 minutes on 2 ranks; the largest run (dx = 2.5 mm, m = 8: 32 M
# bonds) needs about 10 GB.
# Usage (after scripts/hfpd.sh builds hfpd):
#   bash scripts/verify_initiation_convergence.sh [NAME ...]   (default: all)
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/ensure_matplotlib.sh
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
results=hfpd-results/initiation_convergence
mkdir -p "$results" doc/figures
hfpd=${HFPD:-./build/hfpd}
# name series dx m
runs="m3_d10 m3 0.01 3
m3_d5 m3 0.005 3
m3_d2.5 m3 0.0025 3
m3_d1.25 m3 0.00125 3
d20_d10 d20 0.01 2
d20_d5 d20 0.005 4
d20_d4 d20 0.004 5
d20_d2.5 d20 0.0025 8"
while read -r name series dx m; do
  for load in pressure remote; do
    run=${load}_$name
    if [ $# -gt 0 ] && [[ " $* " != *" $run "* ]]; then continue; fi
    scene=$([ $load = pressure ] && echo sneddon_small || echo griffith_tension_small)
    H=$(/usr/bin/python3 -c "print(0.5 + 0.5*$dx)")
    sets=(--set "Scene/Output directory = $results/$run"
      --set "Geometry/Lower left corner = -0.5, -$H"
      --set "Geometry/Upper right corner = 0.5, $H"
      --set "Geometry/Grid spacing dx = $dx"
      --set "Peridynamics/Horizon ratio m = $m"
      --set "Solid/Residual tolerance = 1e-8"
      --set "Output/Timing = true")
    [ $load = remote ] && sets+=(--set "Time/End time = 30")
    echo "== $run: $load, dx = $dx, m = $m"
    start=$(date +%s.%N)
    mpirun -np 2 "$hfpd" tests/scenes/$scene.prm "${sets[@]}" \
      > "$results/$run.log" < /dev/null
    echo "wall $(awk "BEGIN { print $(date +%s.%N) - $start }")" >> "$results/$run.log"
    grep -E "first bond breaks" "$results/$run.log" | sed 's/.*: with/  with/'
  done
done <<< "$runs"
/usr/bin/python3 scripts/initiation_convergence.py "$results" \
  doc/figures/initiation_convergence.png doc/initiation_convergence_table.md
