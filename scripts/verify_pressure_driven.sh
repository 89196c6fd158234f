#!/usr/bin/env bash
# Paper Ex. 3 verification: runs mesh 1 and mesh 2 (sealed rock), mesh 1
# with the paper's k_r (seepage) and the 30 MPa step of mesh 1 with the ADR
# solver next to Newton-AMG, then tabulates the opening against Sneddon and
# the initiation pressure and draws the figures. Mesh 1 once more with
# two-way coupling (doc/verification.md, "Paper Ex. 3 again"). Writes
# doc/figures/pressure_driven_*.png and doc/pressure_driven_table.md.
# Usage (after scripts/hfpd.sh builds hfpd): bash scripts/verify_pressure_driven.sh
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/ensure_matplotlib.sh
results=hfpd-results
mkdir -p doc/figures "$results"
# The 30 MPa step alone (the test scene), once with each solver.
for solver in "newton amg" adr; do
  name=pressure_driven_mesh1_$( [ "$solver" = adr ] && echo adr || echo newton )
  { sed -e "s|set Output directory = hfpd-results|set Output directory = $results/$name|" \
        -e 's/set Screen    = quiet/set Screen    = progress\n  set Timing    = true/' \
        tests/scenes/sneddon_small.prm
    printf 'subsection Solid\n  set Solver = %s\n  set Residual tolerance = 1e-8\nend\n' "$solver"
  } > "$results/$name.prm"
done
{ sed -e "s|set Output directory = .*|set Output directory = $results/pressure_driven_mesh1_two_way|" \
      prm/pressure_driven_mesh1.prm
  printf 'subsection Pressure driven\n  set Two-way coupling = true\nend\n'
} > "$results/pressure_driven_mesh1_two_way.prm"
for scene in prm/pressure_driven_mesh1.prm prm/pressure_driven_mesh2.prm \
             prm/pressure_driven_mesh1_seepage.prm "$results/pressure_driven_mesh1_two_way.prm" \
             "$results/pressure_driven_mesh1_newton.prm" "$results/pressure_driven_mesh1_adr.prm"; do
  name=$(basename "$scene" .prm)
  ./build/hfpd "$scene" > "$results/$name.log"
done
/usr/bin/python3 scripts/plot_pressure_driven.py "$results" doc/figures doc/pressure_driven_table.md
for name in pressure_driven_mesh1_newton pressure_driven_mesh1_adr; do
  echo "$name:"; grep -E "solid:|centre half opening|Wall time" "$results/$name.log" | grep -v "^|" || true
  grep -E "solid: (CG|force evaluation|AMG|tangent)" "$results/$name.log" || true
done
echo "pressure_driven_mesh1_two_way:"; grep -v "^[|+]" "$results/pressure_driven_mesh1_two_way.log" | tail -15
