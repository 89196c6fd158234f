#!/usr/bin/env bash
# Issue 16 point 4: the paper's own critical stretch, s_c = sqrt(5 Gc/(12 E
# delta)) without erratum E1's pi, next to the corrected one (the scenes'
# default, sqrt(pi) = 1.77 times larger), on
#   Ex. 3: prm/pressure_driven_mesh1.prm, the whole ramp to 99 MPa in steps
#          of 2 s (0.055 MPa) from t = 1500 s (41 MPa) on, both s_c;
#   Ex. 5 cases 1-3 and Ex. 6 at dx = 0.02 m: scripts/verify_fluid_driven.sh
#          with and without CRITICAL_STRETCH=paper (12 runs, two at a time).
# Then scripts/compare_critical_stretch.py puts the two side by side:
# doc/paper_critical_stretch_table.md. About 8 minutes on 2 cores (2026-12-22).
# Usage (after scripts/hfpd.sh builds hfpd):
#   bash scripts/verify_paper_critical_stretch.sh
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/ensure_matplotlib.sh
results=hfpd-results/paper_critical_stretch
hfpd=${HFPD:-./build/hfpd}
mkdir -p "$results"
# Ex. 3 mesh 1: E = 210e9 Pa, Gc = 2700 N/m, delta = 0.03 m.
sc=$(/usr/bin/python3 -c "print('%.6g' % (5*2700/(12*210e9*0.03))**0.5)")
for variant in corrected paper; do
  sets=(--set "Scene/Output directory = $results/ex3_$variant"
    --set "Time/Refine after = 1500" --set "Output/Write VTU = false")
  [ $variant = paper ] && sets+=(--set "Solid/Critical stretch s_c = $sc")
  "$hfpd" prm/pressure_driven_mesh1.prm "${sets[@]}" > "$results/ex3_$variant.log" 2>&1 &
done
wait
bash scripts/verify_fluid_driven.sh
CRITICAL_STRETCH=paper bash scripts/verify_fluid_driven.sh
/usr/bin/python3 scripts/compare_critical_stretch.py "$results" \
  doc/fluid_driven_table.md doc/fluid_driven_paper_sc_table.md \
  doc/paper_critical_stretch_table.md
