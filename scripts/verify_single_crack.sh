#!/usr/bin/env bash
# Paper Ex. 2 verification: runs the fine and coarse scenes and the fine
# scene with theta = 1 and with a lumped storage matrix, then tabulates the errors and plots the profiles.
# Writes doc/figures/single_crack_diffusion.png and
# doc/single_crack_diffusion_table.md. Usage (after scripts/hfpd.sh):
#   bash scripts/verify_single_crack.sh
set -euo pipefail
cd "$(dirname "$0")/.."
# The plots need Debian's matplotlib for the system python3.
source scripts/ensure_matplotlib.sh
results=hfpd-results
mkdir -p doc/figures "$results"
sed -e 's/set Theta     = 0.5/set Theta     = 1/' \
    -e 's|single_crack_diffusion_fine$|single_crack_diffusion_fine_theta1|' \
    prm/single_crack_diffusion_fine.prm > "$results/single_crack_diffusion_fine_theta1.prm"
sed -e 's/set Theta     = 0.5/set Theta     = 0.5\n  set Storage matrix = lumped/' \
    -e 's|single_crack_diffusion_fine$|single_crack_diffusion_fine_lumped|' \
    prm/single_crack_diffusion_fine.prm > "$results/single_crack_diffusion_fine_lumped.prm"
timing=""
for scene in prm/single_crack_diffusion_coarse.prm prm/single_crack_diffusion_fine.prm \
             "$results/single_crack_diffusion_fine_theta1.prm" \
             "$results/single_crack_diffusion_fine_lumped.prm"; do
  name=$(basename "$scene" .prm)
  start=$(date +%s.%N)
  ./build/hfpd "$scene" > "$results/$name.log"
  end=$(date +%s.%N)
  timing="$timing$name $(python3 -c "print(f'{$end-$start:.1f}')")\n"
done
printf "$timing" > "$results/single_crack_wall_times.txt"
/usr/bin/python3 scripts/plot_single_crack.py "$results" \
  doc/figures/single_crack_diffusion.png doc/single_crack_diffusion_table.md
