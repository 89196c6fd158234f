#!/usr/bin/env bash
# Mandel's problem (prm/mandel.prm) with the three 'Solid/Pore pressure
# force' forms at dx = 0.025 and 0.0125 (2 ranks), and Ex. 1
# (prm/consolidation_1d.prm) with the consistent 'peridynamic dilatation'
# at dx = 0.05, 0.025 and 0.0125; each run's verdict, and
# doc/figures/mandel_pressure.png (p/p_0 on y = b/2 at t = 0.2, 1 and 5 s
# for the three forms at dx = 0.025 against the exact series). About 4
# minutes on 2 cores.
# Usage (after scripts/hfpd.sh builds hfpd): bash scripts/verify_mandel.sh
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/ensure_matplotlib.sh
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=hfpd-results/verify_mandel
mkdir -p "$out"
hfpd=${HFPD:-./build/hfpd}
quiet=(--set "Output/Write VTU = false")
verdict() { grep -E "^  worst|^Wall time"; }
runs=()
for force in "finite element" "peridynamic dilatation" "peridynamic"; do
  tag=${force// /_}
  for dx in 0.025 0.0125; do
    dt=$([ "$dx" = 0.025 ] && echo 0.02 || echo 0.01)
    echo "== Mandel, $force, dx = $dx"
    mpirun -np 2 "$hfpd" prm/mandel.prm "${quiet[@]}" \
      --set "Solid/Pore pressure force = $force" \
      --set "Geometry/Grid spacing dx = $dx" --set "Time/Time step = $dt" \
      --set "Scene/Output directory = $out/mandel_${tag}_dx$dx" | verdict
  done
  runs+=("$force=$out/mandel_${tag}_dx0.025")
done
for dx in 0.05 0.025 0.0125; do
  echo "== Ex. 1, peridynamic dilatation, dx = $dx"
  mpirun -np 2 "$hfpd" prm/consolidation_1d.prm "${quiet[@]}" \
    --set "Solid/Pore pressure force = peridynamic dilatation" \
    --set "Geometry/Grid spacing dx = $dx" \
    --set "Scene/Output directory = $out/ex1_dilatation_dx$dx" | verdict
done
/usr/bin/python3 scripts/plot_mandel.py prm/mandel.prm \
  doc/figures/mandel_pressure.png "${runs[@]}"
