#!/usr/bin/env bash
# Paper Ex. 5 (cases 1-3) and Ex. 6 (case 1 at Q = 2e-3, 4e-3, 6e-3) on a
# coarser grid than the paper's: dx = 0.02 m (delta = 0.06 m, 10,404 nodes)
# and dt = 10 ms (the paper: 0.01 m, 1 ms), with the scenes' tolerances
# (fixed-stress coupling 1e-3, solid residual 1e-6), all to 2.4 s. The scenes
# are the prm/natural_cracks_case*.prm files with those entries changed by
# sed. Two runs at a time (one per core); then the figures and the table of
# checked features: doc/figures/fluid_driven_*.png, doc/fluid_driven_table.md.
# CRITICAL_STRETCH=paper runs them all with the paper's own critical
# stretch, s_c = sqrt(5 Gc/(12 E delta)) without erratum E1's pi (issue 16
# point 4: which of the paper's features come from the erratum), into
# hfpd-results/fluid_driven_paper_sc, doc/figures/fluid_driven_paper_sc_*.png
# and doc/fluid_driven_paper_sc_table.md.
# Usage (after scripts/hfpd.sh builds hfpd):
#   [CRITICAL_STRETCH=paper] bash scripts/verify_fluid_driven.sh
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/ensure_matplotlib.sh
hfpd=${HFPD:-./build/hfpd} # another build of hfpd, if given
results=hfpd-results/fluid_driven
prefix=fluid_driven
sets=()
description="dx = 0.02 m, delta = 0.06 m, dt = 10 ms, fixed stress at tolerance 1e-3 (scripts/verify_fluid_driven.sh)."
case ${CRITICAL_STRETCH:-} in
  "") ;;
  paper) # E = 1e8 Pa, Gc = 100 N/m, delta = 0.06 m in every run
    sc=$(/usr/bin/python3 -c "print('%.6g' % (5*100/(12*1e8*0.06))**0.5)")
    sets=(--set "Solid/Critical stretch s_c = $sc")
    results=hfpd-results/fluid_driven_paper_sc
    prefix=fluid_driven_paper_sc
    description="${description%.} with the paper's critical stretch s_c = $sc (no pi; erratum E1's: 4.671e-3)." ;;
  *) echo "CRITICAL_STRETCH is '' or 'paper', not '$CRITICAL_STRETCH'" >&2; exit 1 ;;
esac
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
run() { "$hfpd" "$results/$1.prm" "${sets[@]}" > "$results/$1.log" 2>&1 || echo "$1 failed (see $results/$1.log)"; }
for pair in "case1 case2" "case3 rate_2e-3" "rate_4e-3 rate_6e-3"; do
  set -- $pair
  run "$1" & run "$2" & wait
done
/usr/bin/python3 scripts/plot_fluid_driven.py "$results" doc/figures \
  "doc/${prefix}_table.md" 0.02 1.01 "$prefix" "$description"
