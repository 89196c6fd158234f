#!/usr/bin/env bash
# The penny-shaped crack under injection (issue 18 point 4): the scene of
# prm/penny_injection.prm (a disc of radius a0 = 0.1 m, a/dx = 5, water
# injected at its centre in a tight, elastic rock) on 2 ranks, against the
# toughness-dominated K-vertex solution (Savitski and Detournay 2002). Writes
# doc/penny_injection_table.md and doc/figures/penny_injection.png.
# Usage (after scripts/hfpd.sh builds hfpd):
#   bash scripts/verify_penny_injection.sh          (the run; about 20 min)
#   bash scripts/verify_penny_injection.sh --table  (the table from an earlier run)
set -euo pipefail
cd "$(dirname "$0")/.."
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
results=hfpd-results/penny_injection
hfpd=${HFPD:-./build/hfpd}
if [ "${1:-}" != --table ]; then
  mkdir -p "$results"
  mpirun -np 2 "$hfpd" prm/penny_injection.prm \
    --set "Scene/Output directory = $results" > "$results/summary.txt"
fi
bash scripts/ensure_matplotlib.sh
/usr/bin/python3 scripts/plot_penny_injection.py "$results" \
  doc/penny_injection_table.md doc/figures/penny_injection.png
