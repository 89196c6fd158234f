#!/usr/bin/env bash
# Paper Ex. 1 verification: runs prm/consolidation_1d.prm (theta = 1, FE
# pore-pressure force) and two variants of it, theta = 0.5 (Crank-Nicolson)
# and the paper's PD pore-pressure force, on 1 rank and the first on 2
# ranks; then tabulates the errors against Eqs. 4.1-4.2 and draws the
# profiles (like the paper's Figs. 4_1 and 4_2) and the early pressure
# history. Writes doc/figures/consolidation_*.png and
# doc/consolidation_table.md.
# Usage (after scripts/hfpd.sh builds hfpd): bash scripts/verify_consolidation.sh
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/ensure_matplotlib.sh
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
results=hfpd-results
mkdir -p doc/figures "$results"
variant() { # name, sed expression
  sed -e "s|set Output directory = hfpd-results/consolidation_1d|set Output directory = $results/$1|" \
      -e 's/set Output interval = 20/set Output interval = 20\n  set Timing = true/' \
      -e "$2" prm/consolidation_1d.prm > "$results/$1.prm"
}
variant consolidation_1d 's/^$//'
variant consolidation_1d_crank_nicolson 's/set Theta     = 1/set Theta     = 0.5/'
variant consolidation_1d_pd_pore_force 's/set Pore pressure force = finite element/set Pore pressure force = peridynamic/'
variant consolidation_1d_2ranks 's/^$//'
for name in consolidation_1d consolidation_1d_crank_nicolson consolidation_1d_pd_pore_force; do
  ./build/hfpd "$results/$name.prm" > "$results/$name.log"
done
mpirun -np 2 ./build/hfpd "$results/consolidation_1d_2ranks.prm" > "$results/consolidation_1d_2ranks.log"
/usr/bin/python3 scripts/plot_consolidation.py "$results" doc/figures doc/consolidation_table.md
