#!/usr/bin/env bash
# Paper Ex. 5 (cases 1-3) and Ex. 6 (case 1 at Q = 2e-3, 4e-3, 6e-3) on a
# coarser grid than the paper's: dx = 0.02 m (delta = 0.06 m, 10,404 nodes)
# and dt = 10 ms (the paper: 0.01 m, 1 ms), with the scenes' tolerances
# (fixed-stress coupling 1e-3, solid residual 1e-6), all to 2.4 s. The scenes
# are the prm/natural_cracks_case*.prm files with those entries changed by
# sed. Two runs at a time (one per core); then the figures and the table of
# checked features: doc/figures/fluid_driven_*.png, doc/fluid_driven_table.md.
# Usage (after scripts/hfpd.sh builds hfpd): bash scripts/verify_fluid_driven.sh
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/ensure_matplotlib.sh
results=hfpd-results/fluid_driven
hfpd=${HFPD:-./build/hfpd} # another build of hfpd, if given
mkdir -p doc/figures "$results"
coarse() { # scene, name, rate
  sed -e 's/-1.005, -1.005/-1.01, -1.01/' -e 's/1.005, 1.005/1.01, 1.01/' \
      -e 's/Grid spacing dx    = 0.01/Grid spacing dx    = 0.02/' \
      -e 's/Time step = 1e-3/Time step = 1e-2/' \
      -e "s|set Output directory = .*|set Output directory = $results/$2|" \
      -e "s/set Rates  = 1e-3/set Rates  = $3/" \
      -e 's/set Output interval = 100/set Output interval = 100000/' "$1"
}
coarse prm/natural_cracks_case1.prm case1 1e-3 > "$results/case1.prm"
coarse prm/natural_cracks_case2.prm case2 1e-3 > "$results/case2.prm"
coarse prm/natural_cracks_case3.prm case3 1e-3 > "$results/case3.prm"
for q in 2e-3 4e-3 6e-3; do
  coarse prm/natural_cracks_case1.prm "rate_$q" "$q" > "$results/rate_$q.prm"
done
run() { "$hfpd" "$results/$1.prm" > "$results/$1.log" 2>&1 || echo "$1 failed (see $results/$1.log)"; }
for pair in "case1 case2" "case3 rate_2e-3" "rate_4e-3 rate_6e-3"; do
  set -- $pair
  run "$1" & run "$2" & wait
done
/usr/bin/python3 scripts/plot_fluid_driven.py "$results" doc/figures doc/fluid_driven_table.md
