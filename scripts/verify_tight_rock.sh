#!/usr/bin/env bash
# The monolithic fluid-driven step in a sealed and a tight rock (issue 19,
# point 3): the sealed crack at dx = 0.02 and 0.01 (the shipped scene), and
# the tight rock on a 1 m box to 1 s at k_r = 1e-20, 1e-14, 1e-12 and
# 1e-10 m^2; their summaries, and for the tight rock
# doc/figures/tight_rock_crack_volume.png (p_inj(t), V_crack against
# V_inj). About 2 minutes on 1 rank.
# Usage (after scripts/hfpd.sh builds hfpd): bash scripts/verify_tight_rock.sh
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/ensure_matplotlib.sh
out=hfpd-results/verify_tight_rock
mkdir -p "$out"
hfpd=${HFPD:-./build/hfpd}
quiet=(--set "Output/Write VTU = false" --set "Output/Screen = quiet")
"$hfpd" prm/sealed_crack.prm "${quiet[@]}" \
  --set "Scene/Output directory = $out/sealed_dx0.01" | tail -2
"$hfpd" prm/sealed_crack.prm "${quiet[@]}" \
  --set "Geometry/Grid spacing dx = 0.02" \
  --set "Geometry/Lower left corner = -0.31, -0.31" \
  --set "Geometry/Upper right corner = 0.31, 0.31" \
  --set "Scene/Output directory = $out/sealed_dx0.02" | tail -2
runs=()
for k in 1e-20 1e-14 1e-12 1e-10; do
  "$hfpd" prm/tight_rock.prm "${quiet[@]}" --set "Output/Sample times = " \
    --set "Geometry/Lower left corner = -0.51, -0.51" \
    --set "Geometry/Upper right corner = 0.51, 0.51" \
    --set "Material/Permeability k_r = $k" \
    --set "Scene/Output directory = $out/tight_k$k" | tail -3
  runs+=("tight rock, k_r = $k=$out/tight_k$k")
done
/usr/bin/python3 scripts/plot_crack_volume.py doc/figures/tight_rock_crack_volume.png \
  "${runs[@]}"
