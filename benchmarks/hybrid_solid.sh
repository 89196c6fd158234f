#!/usr/bin/env bash
# The hybrid solid against all-PD (issue 15 point 7): each pair is the same
# scene with PD nodes everywhere and with a PD zone that grows with the
# crack (prm/*_hybrid.prm), run one after the other on RANKS ranks (default
# 2), so that the ratios compare. Prints, per run, the PD nodes at the end,
# the vertices, the wall time, the peak memory (sum over ranks, from
# Output/Timing) and the scene's own measures:
#   ex3:  Ex. 3 mesh 1, one step to 30 MPa (centre half opening) and on to
#         the first break (the largest-stretch estimate);
#   ex5:  Ex. 5 case 1 at the paper's resolution, the first STEPS steps
#         (default 200, 0.2 s): p_inj and CMOD at the end and the largest
#         relative difference of the p_inj history from the all-PD run;
#   ex5g: the same on the 2.08 m box of prm/natural_cracks_case1_graded.prm,
#         all-PD (uniform) against that scene (hybrid, growing zone, graded
#         far field), also the largest difference of the crack's extent
#         (crack_x_max) in dx; STEPS = 2400 runs the paper's 2.4 s.
# PAIRS (default "ex3 ex5 ex5g") chooses the pairs.
# Usage (after scripts/hfpd.sh builds hfpd):
#   [PAIRS="ex5g"] bash benchmarks/hybrid_solid.sh [STEPS [RANKS]]
set -euo pipefail
cd "$(dirname "$0")/.."
steps=${1:-200}
ranks=${2:-2}
hfpd=${HFPD:-$PWD/build/hfpd}
out=hfpd-results/benchmark_hybrid_solid
mkdir -p "$out"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(nproc) cores; load $(cut -d' ' -f1-3 /proc/loadavg); $(date -u)"
run() { # name, prm, overrides...
  local name=$1 prm=$2
  shift 2
  local sets=(--set "Scene/Output directory = $out/$name"
    --set "Output/Write VTU = false" --set "Output/Timing = true")
  for s in "$@"; do sets+=(--set "$s"); done
  local start
  start=$(date +%s.%N)
  mpirun -np "$ranks" "$hfpd" "$prm" "${sets[@]}" > "$out/$name.log" 2>&1 ||
    echo "$name failed (see $out/$name.log)"
  echo "$name $(awk "BEGIN { print $(date +%s.%N) - $start }")" >> "$out/wall.txt"
}
pairs=${PAIRS:-ex3 ex5 ex5g}
rm -f "$out/wall.txt"
names=()
has() { [[ " $pairs " == *" $1 "* ]]; }
ex3_time=(
  "Time/End time = 1090.909090909091" "Time/Time step = 1090.909090909091"
  "Time/Refine after = 1e9" "Output/Sample times = 1090.909090909091")
if has ex3; then
  run ex3_all_pd prm/pressure_driven_mesh1.prm "${ex3_time[@]}"
  run ex3_hybrid prm/pressure_driven_mesh1_hybrid.prm "${ex3_time[@]}"
  names+=(ex3_all_pd ex3_hybrid)
fi
end=$(awk "BEGIN { print $steps * 1e-3 }")
ex5_time=("Time/End time = $end" "Output/Sample times = $end"
  "Output/Output interval = 100000")
if has ex5; then
  run ex5_all_pd prm/natural_cracks_case1.prm "${ex5_time[@]}"
  run ex5_hybrid prm/natural_cracks_case1_hybrid.prm "${ex5_time[@]}"
  names+=(ex5_all_pd ex5_hybrid)
fi
if has ex5g; then
  run ex5g_all_pd prm/natural_cracks_case1.prm "${ex5_time[@]}" \
    "Geometry/Lower left corner = -1.045, -1.045" \
    "Geometry/Upper right corner = 1.035, 1.035"
  run ex5g_hybrid prm/natural_cracks_case1_graded.prm "${ex5_time[@]}"
  names+=(ex5g_all_pd ex5g_hybrid)
fi
/usr/bin/python3 - "$out" "${names[@]}" <<'PY'
import csv, re, sys
from pathlib import Path
out = Path(sys.argv[1])
wall = dict(l.split() for l in (out / "wall.txt").read_text().splitlines())
def grab(log, pattern, default="-"):
    m = re.search(pattern, log)
    return m.group(1) if m else default
def history(name, column="injection_pressure"):
    rows = list(csv.DictReader(open(out / name / "statistics.csv")))
    return {r["time"]: float(r[column]) for r in rows}
print("| run | PD nodes (end) | vertices | wall [s] | peak memory [MiB] | measures |")
print("|---|---|---|---|---|---|")
for name in sys.argv[2:]:
    log = (out / f"{name}.log").read_text()
    vertices = grab(log, r"(\d+) pressure DoFs")
    pd = grab(log, r"(\d+) PD nodes at the end", grab(log, r"(\d+) PD nodes"))
    memory = grab(log, r"Peak memory \(sum over ranks\): ([\d.]+) MiB")
    if name.startswith("ex3"):
        measures = "opening " + grab(log, r"centre half opening ([\d.e+-]+) m") + \
            " m, first break " + grab(log, r"first bond breaks at ([\d.]+) MPa") + " MPa"
    else:
        measures = "p_inj " + grab(log, r"last step: .*?p_inj = ([\d.]+) MPa") + \
            " MPa, CMOD " + grab(log, r"last step: .*?CMOD = ([\d.e+-]+) m") + " m"
        if name.endswith("_hybrid"):
            ref = name.replace("_hybrid", "_all_pd")
            a, b = history(ref), history(name)
            worst = max(abs(b[t] / a[t] - 1) for t in a if t in b and a[t] != 0)
            measures += f", max |p_inj/p_inj(all PD) - 1| = {100 * worst:.2f} %"
            a, b = history(ref, "crack_x_max"), history(name, "crack_x_max")
            dx = 0.01
            worst = max(abs(b[t] - a[t]) for t in a if t in b)
            measures += f", max crack_x_max difference {worst / dx:.1f} dx"
            measures += f", all-PD wall / hybrid wall = {float(wall[ref]) / float(wall[name]):.2f}"
    print(f"| {name} | {pd} | {vertices} | {float(wall[name]):.1f} | {memory} | {measures} |")
# The Ex. 5 pairs at every 0.5 s they reached: p_inj and the crack's tip.
for name in sys.argv[2:]:
    if not (name.startswith("ex5") and name.endswith("_hybrid")):
        continue
    ref = name.replace("_hybrid", "_all_pd")
    a, b = history(ref), history(name)
    ax, bx = history(ref, "crack_x_max"), history(name, "crack_x_max")
    print(f"\n{name} against {ref}:\n")
    print("| t [s] | p_inj all PD [MPa] | p_inj hybrid [MPa] | difference | crack tip x all PD / hybrid [m] |")
    print("|---|---|---|---|---|")
    for t in ["0.1", "0.5", "1", "1.5", "2", "2.4"]:
        if t in a and t in b:
            print(f"| {t} | {a[t] / 1e6:.4f} | {b[t] / 1e6:.4f} | {100 * (b[t] / a[t] - 1):+.2f} % | {ax[t]:.3f} / {bx[t]:.3f} |")
PY
