#!/usr/bin/env bash
# Issue 15 point 5, the hybrid solid against the all-PD one on paper Ex. 3
# (prm/pressure_driven_mesh1.prm and _mesh2.prm, 2 ranks each): the notch's
# opening at 30 MPa, the pressure at which the first bond breaks and (mesh 1)
# the pressure at which the fracture zone leaves the notch, with PD nodes
# everywhere and with PD nodes only in 'Peridynamics/PD zone' = ZONE
# (finite element vertices elsewhere). The mesh is uniform (the graded far
# field of issue 15 point 2 is not done), so the hybrid run saves only the
# finite element rows' bond loops. Both run to 3450 s (94.9 MPa), past the
# all-PD runs' propagation pressures (94.5 and 93.9 MPa).
# With the argument 'paper', only Ex. 5 case 1, at the paper's resolution
# (the scene as shipped: dx = 0.01 m, dt = 1 ms; about 16 min per run).
# Usage (after scripts/hfpd.sh builds hfpd): bash scripts/verify_hybrid.sh [paper]
set -euo pipefail
cd "$(dirname "$0")/.."
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=hfpd-results/verify_hybrid
mkdir -p "$out"
hfpd=${HFPD:-./build/hfpd}
zone="-0.3, -0.1 : 0.3, 0.1"
resolution=${1:-coarse}
names=()
for mesh in 1 2; do
  [ "$resolution" = paper ] && break
  end=3450
  for variant in pd hybrid; do
    name=mesh${mesh}_$variant
    z=$([ $variant = hybrid ] && echo "$zone" || echo "")
    start=$(date +%s)
    mpirun -np 2 "$hfpd" prm/pressure_driven_mesh$mesh.prm \
      --set "Peridynamics/PD zone = $z" --set "Time/End time = $end" \
      --set "Output/Write VTU = false" \
      --set "Scene/Output directory = $out/$name" > "$out/$name.log" 2>&1
    echo $(($(date +%s) - start)) > "$out/$name.wall"
    names+=("$name")
  done
done
# Ex. 5 case 1 (prm/natural_cracks_case1.prm, fixed stress) at dx = 0.02 m
# and dt = 10 ms (the coarse runs of doc/examples.md) to 2.4 s, all-PD and
# with PD nodes in FLUID_ZONE only: p_inj and the crack's extent per step.
fluid_zone="-0.6, -0.2 : 0.6, 0.2"
ex5=(--set "Output/Write VTU = false")
ex5_dx=0.01
if [ "$resolution" != paper ]; then
  ex5+=(--set "Geometry/Lower left corner = -1.01, -1.01"
    --set "Geometry/Upper right corner = 1.01, 1.01"
    --set "Geometry/Grid spacing dx = 0.02" --set "Time/Time step = 1e-2")
  ex5_dx=0.02
fi
for variant in pd hybrid; do
  name=ex5_case1_${resolution}_$variant
  z=$([ $variant = hybrid ] && echo "$fluid_zone" || echo "")
  start=$(date +%s)
  mpirun -np 2 "$hfpd" prm/natural_cracks_case1.prm "${ex5[@]}" \
    --set "Peridynamics/PD zone = $z" \
    --set "Scene/Output directory = $out/$name" > "$out/$name.log" 2>&1
  echo $(($(date +%s) - start)) > "$out/$name.wall"
done
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(nproc) cores; PD zone of the Ex. 3 hybrid runs: $zone, of Ex. 5's: $fluid_zone"
[ ${#names[@]} -gt 0 ] && /usr/bin/python3 - "$out" "${names[@]}" <<'PY'
import csv, re, sys
from pathlib import Path
sys.path.insert(0, "scripts")
from pressure_driven_results import notch_exit_pressure
out, names = Path(sys.argv[1]), sys.argv[2:]
l_c = 0.05
def summary(name):
    log = (out / f"{name}.log").read_text()
    nodes = re.search(r"(\d+) PD nodes(?: and (\d+) finite element vertices)?", log)
    ver = list(csv.DictReader(open(out / name / "verification.csv")))
    centre = min((r for r in ver if r["quantity"] == "half_opening"),
                 key=lambda r: abs(float(r["x"])))
    first = next((float(r["computed"]) for r in ver
                  if r["quantity"] == "initiation_pressure"), None)
    leaves = notch_exit_pressure(str(out / name / "statistics.csv"),
                                 0.01 if name.startswith("mesh1") else 0.005, l_c)
    return dict(pd=int(nodes.group(1)), fe=int(nodes.group(2) or 0),
                opening=float(centre["computed"]), first=first, leaves=leaves,
                wall=int((out / f"{name}.wall").read_text()))
def mpa(x):
    return "none" if x is None else f"{x / 1e6:.3f}"
def rel(a, b):
    return "" if a is None or b is None else f" ({100 * (a / b - 1):+.2f} %)"
print("| run | PD nodes | finite element vertices | centre half opening at 30 MPa [m] | first bond breaks at [MPa] | fracture zone leaves the notch at [MPa] | wall [s] |")
print("|---|---|---|---|---|---|---|")
runs = {n: summary(n) for n in names}
for n, s in runs.items():
    ref = runs[n.replace("hybrid", "pd")]
    print(f"| {n} | {s['pd']} | {s['fe']} | {s['opening']:.4e}{rel(s['opening'], ref['opening']) if n != n.replace('hybrid', 'pd') else ''} | "
          f"{mpa(s['first'])}{rel(s['first'], ref['first']) if 'hybrid' in n else ''} | "
          f"{mpa(s['leaves'])}{rel(s['leaves'], ref['leaves']) if 'hybrid' in n else ''} | {s['wall']} |")
PY
/usr/bin/python3 - "$out" "ex5_case1_$resolution" "$ex5_dx" <<'PY'
import csv, re, sys
from pathlib import Path
out, prefix, dx = Path(sys.argv[1]), sys.argv[2], float(sys.argv[3])
def rows(name):
    return list(csv.DictReader(open(out / name / "statistics.csv")))
pd, hy = rows(prefix + "_pd"), rows(prefix + "_hybrid")
p_diff = max(abs(float(h["injection_pressure"]) / float(p["injection_pressure"]) - 1)
             for p, h in zip(pd, hy))
ext = max(max(abs(float(h["crack_x_min"]) - float(p["crack_x_min"])),
              abs(float(h["crack_x_max"]) - float(p["crack_x_max"]))) / dx
          for p, h in zip(pd, hy))
def log(name, what):
    m = re.search(what, (out / f"{name}.log").read_text())
    return m.group(1) if m else "?"
print(f"Ex. 5 case 1, dx = {dx}: {len(pd)} and {len(hy)} steps; "
      f"max |p_inj,hybrid/p_inj,PD - 1| over the steps = {p_diff:.4f} (target 0.02); "
      f"max crack-extent difference = {ext:.1f} dx (target 1)")
for name in (prefix + "_pd", prefix + "_hybrid"):
    last = rows(name)[-1]
    nodes = log(name, r"(\d+ PD nodes[^;]*) with")
    wall = (out / f"{name}.wall").read_text().strip()
    print(f"  {name}: {nodes}; last step t = {float(last['time']):.2f} s, "
          f"p_inj = {float(last['injection_pressure']) / 1e6:.4f} MPa, "
          f"crack x in [{float(last['crack_x_min']):.2f}, {float(last['crack_x_max']):.2f}] m; "
          f"wall {wall} s")
PY
