#!/usr/bin/env bash
# The paper's Ex. 4 (KGD), issue 15 points 4-5: prm/kgd.prm (64 m box,
# graded, hybrid solid, fixed stress, the permeable rock) and
# prm/kgd_impermeable.prm (the same with k_r = 1e-20 m^2 and the monolithic
# step, where the reference is exact) to 10 s at the time steps given
# (default 1e-2 s; the scenes' own is 1e-3 s), each with the 'kgd' check's
# table (half-length, CMOD and inlet pressure at 1, 2, 5, 10 s against the
# viscosity-dominated solution of an impermeable rock; growth exponents over
# 2-10 s; advance events), its wall time and the figure of l(t), CMOD(t)
# and p_inj(t) against that solution (doc/figures/kgd_history.png).
# At dt = 1e-2 s: kgd 9 min on 2 ranks of this machine alone (22 min on 1
# rank, shared), kgd_impermeable 35 min on 1 rank, shared.
# Usage (after scripts/hfpd.sh builds hfpd; NP=1 for one rank, SCENES to
# choose, e.g. SCENES=kgd_impermeable):
#   bash scripts/verify_kgd.sh [DT ...]
set -euo pipefail
cd "$(dirname "$0")/.."
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=hfpd-results/verify_kgd
mkdir -p "$out"
hfpd=${HFPD:-./build/hfpd}
np=${NP:-2} # ranks
steps=("$@")
[ ${#steps[@]} -gt 0 ] || steps=(1e-2)
runs=()
for scene in ${SCENES:-kgd kgd_impermeable}; do
  for dt in "${steps[@]}"; do
    dir=$out/${scene}_dt$dt
    start=$(date +%s)
    mpirun -np "$np" "$hfpd" "prm/$scene.prm" --set "Time/Time step = $dt" \
      --set "Output/Write VTU = false" \
      --set "Scene/Output directory = $dir" > "$dir.log" 2>&1
    echo "$scene, dt = $dt s: wall $(($(date +%s) - start)) s"
    sed -n '/^Verification: KGD/,/not in the crack/p' "$dir.log"
    runs+=("$dir")
  done
done
bash scripts/ensure_matplotlib.sh
/usr/bin/python3 scripts/plot_kgd.py doc/figures "${runs[@]}"
