#!/usr/bin/env bash
# Paper Ex. 5 (cases 1-3) at the paper's resolution: the scenes
# prm/natural_cracks_case*.prm as shipped (dx = 0.01 m, 40,804 nodes,
# dt = 1 ms, 2,400 steps), each on RANKS ranks (default 2), one after the
# other, with Output/Timing; then the figures and the table of checked
# features: doc/figures/fluid_driven_paper_*.png,
# doc/fluid_driven_paper_table.md. Ex. 6's runs (case 1 at another
# injection rate) are named rate_Q, e.g. "rate_2e-3 rate_4e-3 rate_6e-3".
# See doc/benchmarks.md section 5 for the wall time per run on the 2-core
# AMD EPYC VM.
# END=T stops every run at t = T s instead of the scenes' 2.4 s (Ex. 6's
# initiation pressures need only the first few hundred steps).
# Usage (after scripts/hfpd.sh builds hfpd):
#   bash scripts/verify_fluid_driven_paper.sh [CASES [RANKS]]   e.g. "1 2 3" 2
#   END=0.3 bash scripts/verify_fluid_driven_paper.sh "rate_2e-3 rate_4e-3 rate_6e-3" 2
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/ensure_matplotlib.sh
cases=${1:-1 2 3}
ranks=${2:-2}
results=hfpd-results/fluid_driven_paper
hfpd=${HFPD:-$PWD/build/hfpd}
mkdir -p doc/figures "$results"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
for c in $cases; do
  case $c in
    rate_*) # Ex. 6: case 1 at another injection rate, e.g. rate_2e-3
      name=$c
      sed -e "s|set Output directory = .*|set Output directory = $results/$name|" \
        -e "s/set Rates  = 1e-3/set Rates  = ${c#rate_}/" \
        prm/natural_cracks_case1.prm > "$results/$name.prm" ;;
    *)
      name=case$c
      sed -e "s|set Output directory = .*|set Output directory = $results/$name|" \
        "prm/natural_cracks_case$c.prm" > "$results/$name.prm" ;;
  esac
  # Overrides rather than appended subsections: an entry the scene sets
  # already may not be set twice in one file.
  sets=(--set "Output/Timing = true")
  if [ -n "${END:-}" ]; then
    sets+=(--set "Time/End time = $END" --set "Output/Sample times = 0.1, $END")
  fi
  mpirun -np "$ranks" "$hfpd" "$results/$name.prm" "${sets[@]}" > "$results/$name.log" 2>&1 ||
    echo "$name failed (see $results/$name.log)"
done
/usr/bin/python3 scripts/plot_fluid_driven.py "$results" doc/figures doc/fluid_driven_paper_table.md \
  0.01 1.005 fluid_driven_paper \
  "The paper's resolution: dx = 0.01 m, delta = 0.03 m, dt = 1 ms, the scenes as shipped (scripts/verify_fluid_driven_paper.sh)."
