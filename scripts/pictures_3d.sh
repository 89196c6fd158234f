#!/usr/bin/env bash
# One picture of each verified 3D scene (issue 18 point 7) from its own VTU
# output, without ParaView (scripts/plot_3d_scene.py): the scenes of
# doc/verification_3d.md run on 2 ranks into hfpd-results/pictures_3d/,
# their figures into doc/figures/scene_3d_*.png. About 3 minutes.
# Usage (after scripts/hfpd.sh builds hfpd):
#   bash scripts/pictures_3d.sh [SCENE ...]   (default: all of them)
# The fluid-driven penny (prm/penny_injection.prm, 20 min and more) is
# drawn from the results of scripts/verify_penny_injection.sh instead:
#   bash scripts/pictures_3d.sh penny_injection
# PLOT_ONLY=1 draws the figures from the runs of an earlier call.
set -euo pipefail
cd "$(dirname "$0")/.."
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
source scripts/ensure_matplotlib.sh
hfpd=${HFPD:-./build/hfpd}
results=hfpd-results/pictures_3d
run() { # SCENE: its run with VTU output, into $results/SCENE
  [ -z "${PLOT_ONLY:-}" ] || return 0
  mkdir -p "$results/$1"
  mpirun -np 2 "$hfpd" "prm/$1.prm" --set "Scene/Output directory = $results/$1" \
    --set "Output/Write VTU = true" --set "Output/Screen = quiet" \
    > "$results/$1/summary.txt"
}
plot() { # SCENE DIRECTORY TITLE PANEL...
  local scene=$1 directory=$2 title=$3
  shift 3
  /usr/bin/python3 scripts/plot_3d_scene.py "$directory" \
    "doc/figures/scene_3d_$scene.png" "$title" "$@"
}
scenes=("$@")
[ ${#scenes[@]} -gt 0 ] || scenes=(penny_crack sphere_cavity_lame cylinder_lame consolidation_3d)
for scene in "${scenes[@]}"; do
  case $scene in
    penny_crack)
      run "$scene"
      plot "$scene" "$results/$scene" \
        "prm/penny_crack.prm: a disc crack of radius 0.1 m under 1 MPa (a/dx = 5)" \
        "pd:displacement:2@y=0:1e6:um" "pd:damage@z=0.01" \
        "mesh:pressure@y=0:1e-6:MPa" ;;
    sphere_cavity_lame)
      run "$scene"
      plot "$scene" "$results/$scene" \
        "prm/sphere_cavity_lame.prm: a pressurised spherical cavity, outer side fixed (a/dx = 4)" \
        "pd:displacement:0@z=0:1e6:um" "pd:damage@z=0" \
        "mesh:pressure@z=0:1e-6:MPa" ;;
    cylinder_lame)
      run "$scene"
      plot "$scene" "$results/$scene" \
        "prm/cylinder_lame.prm: a pressurised cylinder through a slab, outer side fixed (a/dx = 5)" \
        "pd:displacement:0@z=0:1e6:um" "pd:displacement:1@z=0:1e6:um" \
        "mesh:pressure@z=0:1e-6:MPa" ;;
    consolidation_3d)
      run "$scene"
      plot "$scene" "$results/$scene" \
        "prm/consolidation_3d.prm: Ex. 1 in 3D, the column at t = 100 s" \
        "mesh:pressure@y=0:1e-3:kPa" "mesh:u_x@y=0:1e6:um" \
        "pd:displacement:0@y=0:1e6:um" ;;
    penny_injection)
      plot "$scene" hfpd-results/penny_injection \
        "prm/penny_injection.prm: the fluid-driven penny at its last output" \
        "pd:damage@z=0.01" "mesh:pressure@y=0:1e-6:MPa" \
        "mesh:element_aperture@y=0:1e6:um" ;;
    *)
      echo "unknown scene '$scene'" >&2
      exit 1 ;;
  esac
done
