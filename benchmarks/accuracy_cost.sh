#!/usr/bin/env bash
# Accuracy against cost, made by scripts/study.py: one study per example,
# its CSV and table into doc/accuracy_cost_EXAMPLE.csv and .md and its plot
# into doc/figures/accuracy_cost_EXAMPLE.png (doc/accuracy_cost.md shows
# them; the adaptive_* ones doc/accuracy_cost_adaptive.md).
# Finished runs are kept under study-results/ and reused on a re-run.
# Usage (after scripts/hfpd.sh):
#   bash benchmarks/accuracy_cost.sh ex1|ex2|ex3|ex3_ramp|ex5_paper|ex5|kgd|kgd_remesh|adaptive_ex1|adaptive_ex2|adaptive_ex5|adaptive_kgd [JOBS]
# (ex5 compares with ex5_paper's reference run, kgd_remesh with kgd's: run
# ex5_paper and kgd first.)
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/ensure_matplotlib.sh
example=${1:?"which study: ex1, ex2, ex3, ex3_ramp, ex5_paper, ex5, kgd, kgd_remesh, adaptive_ex1, adaptive_ex2, adaptive_ex5, adaptive_kgd"}
jobs=${2:-1}
hfpd=${HFPD:-build/hfpd} # another build of hfpd, if given
# study NAME SCENE ARGS...: one study into study-results/NAME (or into
# study-results/$RUNS, reusing another study's runs for a table of another
# measure), its table and plot into doc/.
study() {
  local name=$1
  shift
  /usr/bin/python3 scripts/study.py "$@" --jobs "$jobs" --hfpd "$hfpd" \
    --out "study-results/${RUNS:-$name}"
  local out=study-results/${RUNS:-$name}
  cp "$out/study.csv" "doc/accuracy_cost_$name.csv"
  cp "$out/study.md" "doc/accuracy_cost_$name.md"
  cp "$out/study.png" "doc/figures/accuracy_cost_$name.png"
}
# Paper Ex. 5 case 1 (the fluid-driven crack) without pictures. Its box at
# a grid spacing DX: (1 + DX/2) m on each side of the origin, so that the
# crack line y = 0 runs half a cell off the node rows, as in the shipped
# scene.
ex5=(prm/natural_cracks_case1.prm
  --set "Output/Sample times = "
  --set "Output/Output interval = 1000000"
  --set "Output/Write VTU = false"
  --set "Output/Screen = quiet")
ex5_box() {
  echo "Geometry/Lower left corner = {-1 - $1/2}, {-1 - $1/2}"
  echo "Geometry/Upper right corner = {1 + $1/2}, {1 + $1/2}"
}
# Adaptive steps (issue 20 point 1) against fixed ones: the knob tol is
# 'Time/Step tolerance' of an adaptive run, 0 for a fixed-step run; dt is
# the fixed step, or the adaptive run's first step.
adaptive=(--knob tol - 0 1e-2 1e-3 1e-4
  --set "Time/Step control = {'adaptive' if tol > 0 else 'fixed'}"
  --set "Time/Step tolerance = {tol if tol > 0 else 1e-3}")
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
    ex3_grid=("${ex3[@]}"
      --set "Geometry/Lower left corner = -0.5, {-0.5 - dx/2}"
      --set "Geometry/Upper right corner = 0.5, {0.5 - dx/2}"
      --knob dx "Geometry/Grid spacing dx" 0.01 0.005 0.0025
      --knob m "Peridynamics/Horizon ratio m" 3 4 6
      --knob quadrature "Peridynamics/Volume correction" "none"
        "partial volume"
      --baseline "dx=0.01,m=3,quadrature=none")
    study ex3 "${ex3_grid[@]}" --measure half_opening/sneddon \
      --title "Ex. 3 (Sneddon's opening at 30 MPa): max |u/u_S - 1|, |x| <= 0.8 l_c"
    # The same runs' first-break estimate (30 MPa s_c/s_max: the solid is
    # linear until a bond breaks) against Griffith's 62.98 MPa.
    RUNS=ex3 study ex3_first_break "${ex3_grid[@]}" \
      --measure first_break_estimate \
      --title "Ex. 3: the first-break pressure against Griffith's"
    # The solid's solver and its tolerance on the mesh-1 scene.
    study ex3_solver "${ex3[@]}" \
      --knob solver "Solid/Solver" "newton amg" adr \
      --knob solid_tol "Solid/Residual tolerance" 1e-8 1e-6 1e-4 \
      --measure half_opening/sneddon --baseline "solver=newton amg,solid_tol=1e-8" \
      --title "Ex. 3 at dx = 0.01 m: Newton-AMG against ADR and the tolerance"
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
  ex3_ramp)
    # Paper Ex. 3's whole ramp to 99 MPa: the pressure at which the
    # fracture zone leaves the notch (propagation_pressure) against
    # Griffith's, one knob at a time from mesh 1, in steps of 2 s
    # (0.055 MPa) from 55 MPa on; the box the scene's at dx = 0.01 m.
    study ex3_ramp prm/pressure_driven_mesh1.prm --mode one-at-a-time \
      --set "Geometry/Lower left corner = -0.5, {-0.5 - dx/2}" \
      --set "Geometry/Upper right corner = 0.5, {0.5 + dx/2}" \
      --set "Time/Refine after = 2000" \
      --set "Output/Write VTU = false" --set "Output/Screen = quiet" \
      --knob dx "Geometry/Grid spacing dx" 0.01 0.005 \
      --knob m "Peridynamics/Horizon ratio m" 3 4 6 \
      --knob quadrature "Peridynamics/Volume correction" "none" \
        "partial volume" \
      --measure propagation_pressure --baseline "dx=0.01,m=3,quadrature=none" \
      --title "Ex. 3: the pressure at which the crack leaves the notch"
    ;;
  ex5_paper)
    # Paper Ex. 5 case 1 at the paper's resolution (dx = 0.01 m, the scene
    # as shipped) on 2 ranks: dt = 1 ms (the paper's, the reference of the
    # ex5 study) and 5 ms.
    study ex5_paper "${ex5[@]}" --ranks 2 \
      --knob dt "Time/Time step" 1e-3 5e-3 \
      --reference "dt=1e-3" --baseline "dt=1e-3" --norm l2 \
      --title "Ex. 5 case 1 at dx = 0.01 m: the time step (l2 over time)"
    ;;
  ex5)
    # Paper Ex. 5 case 1 against the paper-resolution run (ex5_paper's
    # dt = 1 ms run): one knob at a time from the coarse grid of
    # scripts/verify_fluid_driven.sh (dx = 0.02 m, dt = 10 ms), on one rank
    # each. The l2 norm over time: the bursts of growth come a step or two
    # earlier or later, which the largest difference would count as a
    # whole burst.
    reference=study-results/ex5_paper/runs/dt=1e-3/results
    [ -f $reference/statistics.csv ] ||
      { echo "run 'benchmarks/accuracy_cost.sh ex5_paper' first" >&2; exit 1; }
    mapfile -t box < <(ex5_box dx)
    study ex5 "${ex5[@]}" --mode one-at-a-time \
      --set "${box[0]}" --set "${box[1]}" \
      --knob dx "Geometry/Grid spacing dx" 0.02 0.04 0.01 \
      --knob dt "Time/Time step" 1e-2 2e-2 5e-3 \
      --knob m "Peridynamics/Horizon ratio m" 3 2 4 \
      --knob tol "Fluid driven/Coupling tolerance" 1e-3 1e-2 1e-4 \
      --knob inner "Fluid driven/Inner solid reduction" 0.3 0.1 0.6 \
      --knob solid_tol "Solid/Residual tolerance" 1e-6 1e-5 1e-8 \
      --knob amg "Solid/Multigrid aggregation" smoothed plain \
      --reference $reference --norm l2 \
      --title "Ex. 5 case 1 against dx = 0.01 m, dt = 1 ms (l2 over time)"
    # The paper's grid at larger steps and a looser solid (the knobs that
    # cost least above), one at a time from dx = 0.01 m, dt = 10 ms.
    mapfile -t box < <(ex5_box 0.01)
    study ex5_fine "${ex5[@]}" --mode one-at-a-time \
      --set "${box[0]}" --set "${box[1]}" \
      --set "Geometry/Grid spacing dx = 0.01" \
      --knob dt "Time/Time step" 1e-2 2e-2 \
      --knob solid_tol "Solid/Residual tolerance" 1e-6 1e-5 \
      --reference $reference --norm l2 \
      --title "Ex. 5 case 1 at dx = 0.01 m against dt = 1 ms (l2 over time)"
    # The coupling scheme: the monolithic step needs the crack pressure of
    # the more damaged end, which both runs take here.
    mapfile -t box < <(ex5_box 0.02)
    study ex5_scheme "${ex5[@]}" --set "${box[0]}" --set "${box[1]}" \
      --set "Solid/Broken bond pressure = more damaged end" \
      --set "Geometry/Grid spacing dx = 0.02" --set "Time/Time step = 1e-2" \
      --knob scheme "Fluid driven/Coupling scheme" "fixed stress" monolithic \
      --reference $reference --norm l2 \
      --title "Ex. 5 case 1: fixed stress against monolithic (dx = 0.02 m)"
    ;;
  kgd)
    # Paper Ex. 4 (KGD, prm/kgd.prm) to 5 s on 2 ranks, one knob at a time
    # from the scene at dt = 1e-2 s (doc/verification_hybrid.md: within
    # 0.7 % of dt = 5e-3 s): the grid spacing along the crack, the time
    # step, the PD zone's half height (zone, m) and the far field's coarsening levels
    # (cells of dx 2^L at the box's edge). The base run is the reference:
    # the kgd check's M-vertex solution is that of an impermeable rock, not
    # this scene's answer. The box (32 m + dx/2 below and left of the
    # origin) keeps the crack half a cell off the node rows at every dx.
    study kgd prm/kgd.prm --mode one-at-a-time --ranks 2 \
      --set "Geometry/Lower left corner = {-32 - dx/2}, {-32 - dx/2}" \
      --set "Geometry/Upper right corner = {32 - dx/2}, {32 - dx/2}" \
      --set "Time/End time = 5" --set "Output/Sample times = " \
      --set "Verification/Check times = 1, 2, 5" \
      --set "Output/Write VTU = false" --set "Output/Screen = quiet" \
      --knob dx "Geometry/Grid spacing dx" 0.05 0.1 \
      --knob dt "Time/Time step" 1e-2 2e-2 \
      --set "Peridynamics/PD zone = -4.5, {-zone} : 4.5, {zone}" \
      --knob zone - 1 0.5 \
      --knob levels "Geometry/Far-field coarsening levels" 6 7 5 \
      --reference "dx=0.05,dt=1e-2,zone=1,levels=6" \
      --norm l2 \
      --title "KGD to 5 s against dx = 0.05 m, dt = 1e-2 s (l2 over time)"
    ;;
  kgd_remesh)
    # prm/kgd_remesh.prm to 5 s on 2 ranks: the PD zone starts around the
    # starter crack and grows, the mesh refined ahead of it, against the kgd
    # study's base run (prm/kgd.prm, its fixed PD strip): run kgd first.
    reference=study-results/kgd/runs/dx=0.05_dt=1e-2_zone=1_levels=6/results
    [ -f $reference/statistics.csv ] ||
      { echo "run 'benchmarks/accuracy_cost.sh kgd' first" >&2; exit 1; }
    study kgd_remesh prm/kgd_remesh.prm --ranks 2 \
      --set "Time/End time = 5" --set "Output/Sample times = " \
      --set "Verification/Check times = 1, 2, 5" \
      --set "Output/Write VTU = false" --set "Output/Screen = quiet" \
      --knob dt "Time/Time step" 1e-2 \
      --reference $reference --norm l2 \
      --title "KGD to 5 s, the zone grown and the mesh refined ahead of it"
    ;;
  adaptive_ex1)
    # Paper Ex. 1 at the shipped dx = 0.05 m and theta = 1 against
    # Terzaghi, fixed steps against adaptive ones from the same first step.
    study adaptive_ex1 prm/consolidation_1d.prm "${adaptive[@]}" \
      --set "Verification/Check times = 20, 40, 60, 80, 100" \
      --set "Output/Probe points = " --set "Output/Sample lines = " \
      --set "Output/Sample times = " --set "Output/Write VTU = false" \
      --set "Output/Screen = quiet" \
      --knob dt "Time/Time step" 4 1 0.25 \
      --baseline "dt=1,tol=0" \
      --title "Ex. 1: fixed (tol = 0) against adaptive steps, worst |p - p_exact|/P0, settlement"
    ;;
  adaptive_ex2)
    # Paper Ex. 2 (flow only) at dx = 0.01 m against the exact solution,
    # implicit Euler (the estimate's own scheme) and Crank-Nicolson (the
    # shipped scene's), fixed steps of T_d 1e-4 to 1.6e-3 against adaptive
    # ones from the same first step.
    study adaptive_ex2 prm/single_crack_diffusion_coarse.prm "${adaptive[@]}" \
      --set "Output/Sample lines = " --set "Output/Sample times = " \
      --set "Output/Write VTU = false" --set "Output/Screen = quiet" \
      --knob dt "Time/Time step" 1.515e-6 6.06e-6 2.424e-5 \
      --knob theta "Time/Theta" 1 0.5 \
      --baseline "tol=0,dt=1.515e-6,theta=0.5" \
      --title "Ex. 2: fixed (tol = 0) against adaptive steps, worst |P - P_exact|/P0"
    ;;
  adaptive_ex5)
    # Paper Ex. 5 case 1 on the coarse grid (dx = 0.02 m, one rank per
    # run) against its own run at the paper's dt = 1 ms, so that the
    # error is the time step's: fixed steps of 1, 2, 5 and 10 ms against
    # adaptive ones from 1 ms (BONDS=10 adds runs with a limit on the bonds
    # broken per step, which resolves the bursts of growth). The smallest step
    # is 0.1 ms: the start's pressure transient asks for steps of 1e-6 s,
    # at which the fixed-stress iteration does not converge (every
    # adaptive run stopped there with the default 1e-6 s).
    mapfile -t box < <(ex5_box 0.02)
    study adaptive_ex5 "${ex5[@]}" --set "${box[0]}" --set "${box[1]}" \
      --set "Geometry/Grid spacing dx = 0.02" \
      --set "Time/Minimum time step = 1e-4" \
      --knob tol - 0 1e-2 1e-3 1e-4 \
      --set "Time/Step control = {'adaptive' if tol > 0 else 'fixed'}" \
      --set "Time/Step tolerance = {tol if tol > 0 else 1e-3}" \
      --knob dt "Time/Time step" 1e-3 2e-3 5e-3 1e-2 \
      --knob bonds "Time/Maximum bonds broken per step" 0 ${BONDS:-} \
      --skip "tol > 0 and dt > 1e-3" --skip "tol == 0 and bonds > 0" \
      --reference "tol=0,dt=1e-3,bonds=0" --norm l2 \
      --title "Ex. 5 case 1 at dx = 0.02 m against dt = 1 ms: fixed against adaptive steps (l2 over time)"
    ;;
  adaptive_kgd)
    # KGD (prm/kgd.prm) to 5 s on 2 ranks against its run at dt = 5e-3 s:
    # fixed steps of 5e-3 to 2e-2 s against adaptive ones from 1e-2 s.
    study adaptive_kgd prm/kgd.prm --ranks 2 \
      --set "Time/End time = 5" --set "Output/Sample times = " \
      --set "Verification/Check times = 1, 2, 5" \
      --set "Output/Write VTU = false" --set "Output/Screen = quiet" \
      --knob tol - 0 1e-2 1e-3 1e-4 \
      --set "Time/Step control = {'adaptive' if tol > 0 else 'fixed'}" \
      --set "Time/Step tolerance = {tol if tol > 0 else 1e-3}" \
      --knob dt "Time/Time step" 5e-3 1e-2 2e-2 \
      --skip "tol > 0 and dt != 1e-2" \
      --reference "tol=0,dt=5e-3" --norm l2 \
      --title "KGD to 5 s against dt = 5e-3 s: fixed against adaptive steps (l2 over time)"
    ;;
  *)
    echo "unknown study '$example' (ex1, ex2, ex3, ex3_ramp, ex5_paper, ex5, kgd, kgd_remesh, adaptive_ex1, adaptive_ex2, adaptive_ex5, adaptive_kgd)" >&2
    exit 1
    ;;
esac
