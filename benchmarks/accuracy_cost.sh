#!/usr/bin/env bash
# Accuracy against cost, made by scripts/study.py: one study per example,
# its CSV and table into doc/accuracy_cost_EXAMPLE.csv and .md and its plot
# into doc/figures/accuracy_cost_EXAMPLE.png (doc/accuracy_cost.md shows
# them).
# Finished runs are kept under study-results/ and reused on a re-run.
# Usage (after scripts/hfpd.sh): bash benchmarks/accuracy_cost.sh ex1|ex2|ex3 [JOBS]
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/ensure_matplotlib.sh
example=${1:?"which study: ex1, ex2, ex3"}
jobs=${2:-1}
# study NAME SCENE ARGS...: one study into study-results/NAME, its table
# and plot into doc/.
study() {
  local name=$1
  shift
  /usr/bin/python3 scripts/study.py "$@" --jobs "$jobs" \
    --out "study-results/$name"
  cp "study-results/$name/study.csv" "doc/accuracy_cost_$name.csv"
  cp "study-results/$name/study.md" "doc/accuracy_cost_$name.md"
  cp "study-results/$name/study.png" "doc/figures/accuracy_cost_$name.png"
}
case "$example" in
  ex2)
    # Paper Ex. 2 (flow only, exact solution): dx, the time step as T_d
    # per step (dt = T_d L^2/D, D = 165 m^2/s) and theta. The crack stays
    # half a cell above a grid line at every dx (as in the shipped coarse
    # and fine scenes), so that both its node rows see it alike.
    crack_y='{(floor(0.25/dx + 1e-9) + 0.5)*dx}'
    ex2=(prm/single_crack_diffusion_coarse.prm
      --set "Cracks/Initial cracks = 0, $crack_y : 1, $crack_y"
      --set "Output/Probe points = 0.5, $crack_y"
      --set "Output/Sample lines = "
      --set "Output/Sample times = "
      --set "Output/Write VTU = false"
      --set "Output/Screen = quiet")
    study ex2 "${ex2[@]}" \
      --knob dx "Geometry/Grid spacing dx" 0.02 0.01 0.005 \
      --knob dt "Time/Time step" 1.515e-6 6.06e-6 2.424e-5 9.697e-5 \
      --knob theta "Time/Theta" 0.5 1 \
      --baseline "dx=0.005,dt=1.515e-6,theta=0.5" \
      --title "Ex. 2 (single crack diffusion): worst |P - P_exact|/P0"
    # The horizon ratio m at two grids, the step T_d = 1e-3 and theta = 1.
    study ex2_m "${ex2[@]}" \
      --knob dx "Geometry/Grid spacing dx" 0.01 0.005 \
      --knob m "Peridynamics/Horizon ratio m" 2 3 4 6 \
      --set "Time/Time step = 6.06e-6" --set "Time/Theta = 1" \
      --title "Ex. 2: the horizon ratio m (dt = T_d 1e-3, theta = 1)"
    ;;
  ex1)
    # Paper Ex. 1 (consolidation, exact solution): dx (m = 3), dt, theta and
    # the pore-pressure force, against Terzaghi's p/P0 and settlement at
    # t = 20 ... 100 s (the scene's verdict leaves out the undrained step,
    # and so does this study). Every step is one direct u-p solve, so
    # there is no solver tolerance to trade.
    ex1=(prm/consolidation_1d.prm
      --set "Verification/Check times = 20, 40, 60, 80, 100"
      --set "Output/Probe points = "
      --set "Output/Sample lines = "
      --set "Output/Sample times = "
      --set "Output/Write VTU = false"
      --set "Output/Screen = quiet")
    study ex1 "${ex1[@]}" \
      --knob dx "Geometry/Grid spacing dx" 0.1 0.05 0.025 \
      --knob dt "Time/Time step" 4 2 1 0.5 \
      --knob theta "Time/Theta" 0.5 1 \
      --knob force "Solid/Pore pressure force" "finite element" \
        "peridynamic" "peridynamic dilatation" \
      --baseline "dx=0.05,dt=1,theta=1,force=finite element" \
      --title "Ex. 1 (consolidation): worst |p - p_exact|/P0, settlement"
    ;;
  ex3)
    # Paper Ex. 3 (the sealed notch, Sneddon's opening): the half opening
    # at 30 MPa in one step from rest (before any bond breaks), against dx
    # at fixed m = 3, m at fixed dx and the quadrature, on the paper's 1 m
    # box (the mesh-1 scene's box). The first-break and propagation
    # pressures need the whole ramp and are in doc/verification.md.
    ex3=(prm/pressure_driven_mesh1.prm
      --set "Pressure driven/Crack pressure = 30e6*t"
      --set "Time/End time = 1" --set "Time/Time step = 1"
      --set "Time/Refined time step = 0" --set "Time/Refine after = 0"
      --set "Verification/Check times = 1"
      --set "Output/Write VTU = false" --set "Output/Screen = quiet")
    # The paper's 1 m box with the crack half a cell from the node rows at
    # every dx, as Sneddon's check needs.
    study ex3 "${ex3[@]}" \
      --set "Geometry/Lower left corner = -0.5, {-0.5 - dx/2}" \
      --set "Geometry/Upper right corner = 0.5, {0.5 - dx/2}" \
      --knob dx "Geometry/Grid spacing dx" 0.01 0.005 0.0025 \
      --knob m "Peridynamics/Horizon ratio m" 3 4 6 \
      --knob quadrature "Peridynamics/Volume correction" "none" \
        "partial volume" \
      --measure half_opening/sneddon --baseline "dx=0.01,m=3,quadrature=none" \
      --title "Ex. 3 (Sneddon's opening at 30 MPa): max |u/u_S - 1|, |x| <= 0.8 l_c"
    # The box: Sneddon's plate is infinite. Square boxes of 1.28 and
    # 2.56 m (which nest 4 coarsening levels at every dx here), all-PD on
    # a uniform mesh against the PD zone around the notch on a graded mesh
    # (4 levels, 2 cells per level); the crack half a cell from the node
    # rows at every dx, as Sneddon's check needs.
    for box in 1.28 2.56; do
      half=$(/usr/bin/python3 -c "print($box/2)")
      for solid in all_pd graded; do
        extra=()
        if [ $solid = graded ]; then
          extra=(--set "Peridynamics/PD zone = -0.1, -0.05 : 0.1, 0.05"
            --set "Geometry/Far-field coarsening levels = 4")
        fi
        study "ex3_box${box}_${solid}" "${ex3[@]}" \
          --set "Geometry/Lower left corner = -$half, {-$half - dx/2}" \
          --set "Geometry/Upper right corner = $half, {$half - dx/2}" \
          "${extra[@]}" \
          --knob dx "Geometry/Grid spacing dx" 0.01 0.005 0.0025 \
          --measure half_opening/sneddon \
          --title "Ex. 3: the ${box} m box, $solid"
      done
    done
    ;;
  *)
    echo "unknown study '$example' (ex1, ex2, ex3)" >&2
    exit 1
    ;;
esac
