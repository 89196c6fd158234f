#!/usr/bin/env bash
# Paper Ex. 3: how the first-break pressure and the opening at 30 MPa depend
# on the resolution, the horizon, the quadrature and the box. Each run is
# the 30 MPa step of the sealed notch from rest (tests/scenes/sneddon_small.prm
# with another dx, m, volume correction or box). Before any bond breaks the
# solid is linear and its load is proportional to the crack pressure, so
# the first bond breaks at 30 MPa s_c/s_max (printed by the Sneddon check);
# the time-stepped runs of prm/pressure_driven_mesh*.prm agree with it to
# their step (doc/verification.md). Writes doc/initiation_study_table.md and
# doc/figures/initiation_study.png.
# Usage (after scripts/hfpd.sh builds hfpd):
#   bash scripts/verify_initiation_study.sh [NAME ...]   (default: all runs)
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/ensure_matplotlib.sh
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
results=hfpd-results/initiation_study
mkdir -p "$results" doc/figures
hfpd=${HFPD:-./build/hfpd}
# name dx m volume-correction box-half-width
runs="d10_m3 0.01 3 none 0.5
d5_m3 0.005 3 none 0.5
d2.5_m3 0.0025 3 none 0.5
d10_m3_pv 0.01 3 partial 0.5
d5_m3_pv 0.005 3 partial 0.5
d2.5_m3_pv 0.0025 3 partial 0.5
d5_m6 0.005 6 none 0.5
d5_m4 0.005 4 none 0.5
d5_m3_box2 0.005 3 none 1.0"
while read -r name dx m correction W; do
  if [ $# -gt 0 ] && [[ " $* " != *" $name "* ]]; then continue; fi
  correction=$([ "$correction" = partial ] && echo "partial volume" || echo none)
  H=$(/usr/bin/python3 -c "print($W + 0.5*$dx)")
  { sed -e "s|set Output directory = hfpd-results|set Output directory = $results/$name|" \
        -e "s|set Lower left corner  = .*|set Lower left corner  = -$W, -$H|" \
        -e "s|set Upper right corner = .*|set Upper right corner = $W, $H|" \
        -e "s|set Grid spacing dx    = .*|set Grid spacing dx    = $dx|" \
        -e 's/set Screen    = quiet/set Screen    = progress/' \
        tests/scenes/sneddon_small.prm
    printf 'subsection Peridynamics\n  set Horizon ratio m = %s\n  set Volume correction = %s\nend\n' "$m" "$correction"
    printf 'subsection Solid\n  set Residual tolerance = 1e-8\nend\n'
  } > "$results/$name.prm"
  echo "== $name: dx = $dx, m = $m, $correction, box $W"
  mpirun -np 2 "$hfpd" "$results/$name.prm" > "$results/$name.log" < /dev/null
  grep -E "max \|u/u_S|first bond breaks|Wall time" "$results/$name.log"
done <<< "$runs"
/usr/bin/python3 scripts/plot_initiation_study.py "$results" doc/figures/initiation_study.png doc/initiation_study_table.md
