#!/usr/bin/env bash
# Pressurised holes against Lame's solutions (issue 18 point 1): the
# wellbore of prm/wellbore_lame.prm (a disc of radius 0.1 m, plane strain,
# u = 0 at b = 0.5 m) at dx = 0.02, 0.01, 0.005 and 0.0025 m, and the
# spherical cavity of prm/sphere_cavity_lame.prm (b = 0.3 m) at dx = 0.025
# and 0.0125 m, and the cylinder of prm/cylinder_lame.prm (the wellbore in
# a 3D slab, b = 0.5 m) at dx = 0.02 and 0.01 m, each with the wall-load
# correction ('Geometry/Hole load correction', the default) and without it;
# m = 3, 2 ranks; and the sealed spherical cavity filled by injection of
# prm/sphere_injection.prm at dx = 0.025 and 0.0125 m. Writes
# doc/wellbore_table.md, doc/cavity_injection_table.md and
# doc/figures/wellbore_lame.png from the runs' logs and verification.csv
# files.
# Usage (after scripts/hfpd.sh builds hfpd):
#   bash scripts/verify_wellbore.sh            (all runs; about 5 min, 9 GB)
#   bash scripts/verify_wellbore.sh --table    (the table from earlier runs)
#   bash scripts/verify_wellbore.sh --injection (the cavity runs alone)
set -euo pipefail
cd "$(dirname "$0")/.."
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
results=hfpd-results/wellbore
hfpd=${HFPD:-./build/hfpd}
mkdir -p "$results"
runs="disc:0.02 disc:0.01 disc:0.005 disc:0.0025 ball:0.025 ball:0.0125
cylinder:0.02 cylinder:0.01"
# run NAME PRM DX [--set ...]: one run on 2 ranks, its log and wall time.
run() {
  local name=$1 prm=$2 dx=$3
  shift 3
  echo "== $name"
  /usr/bin/time -f "%e" -o "$results/$name.time" \
    mpirun -np 2 "$hfpd" "$prm" \
    --set "Scene/Output directory = $results/$name" \
    --set "Geometry/Grid spacing dx = $dx" \
    --set "Output/Write VTU = false" "$@" > "$results/$name.log" < /dev/null
}
if [ "${1:-}" = "" ]; then
  for run in $runs; do
    shape=${run%%:*} dx=${run#*:}
    extra=()
    if [ "$shape" = disc ]; then
      prm=prm/wellbore_lame.prm
      layer=$(/usr/bin/python3 -c "print(6*$dx)")
    elif [ "$shape" = cylinder ]; then
      # A slab 18 dx thick: two layers of 2 delta and full families
      # between them.
      prm=prm/cylinder_lame.prm
      layer=$(/usr/bin/python3 -c "print(6*$dx)")
      z=$(/usr/bin/python3 -c "print(9*$dx)")
      extra=(--set "Geometry/Lower left corner = -0.5, -0.5, -$z"
             --set "Geometry/Upper right corner = 0.5, 0.5, $z")
    else
      prm=prm/sphere_cavity_lame.prm
      layer=0.075 # delta at the coarser, 2 delta at the finer resolution
    fi
    for correction in true false; do
      name=${shape}_${dx}_$correction
      run "$name" "$prm" "$dx" \
        --set "Geometry/Hole load correction = $correction" \
        --set "Solid boundary conditions/Layer thickness = $layer" \
        "${extra[@]}"
      grep -E "wall \(mean" "$results/$name.log"
    done
  done
fi
if [ "${1:-}" != --table ]; then
  for dx in 0.025 0.0125; do
    name=sphere_injection_$dx
    run "$name" prm/sphere_injection.prm "$dx"
    grep -E "Q0 t/\(C \+ V/K_w\) [0-9]" "$results/$name.log"
  done
fi
/usr/bin/python3 - "$results" <<'PY'
import os, re, sys
results = sys.argv[1]
with open("doc/cavity_injection_table.md", "w") as f:
    f.write("<!-- made by scripts/verify_wellbore.sh -->\n")
    f.write("| dx [m] | a/dx | PD nodes | t [s] | p_inj [MPa] | Q0 t/(C + V/K_w) [MPa] | error | wall u_r vs Lame at p_inj | wall time, 2 ranks [s] |\n")
    f.write("|---|---|---|---|---|---|---|---|---|\n")
    for dx in ("0.025", "0.0125"):
        log = os.path.join(results, f"sphere_injection_{dx}.log")
        if not os.path.exists(log):
            continue
        text = open(log).read()
        nodes = re.search(r"(\d+) PD nodes", text).group(1)
        t = open(os.path.join(results, f"sphere_injection_{dx}.time")).read().split()[-1]
        pressures = re.findall(r"t = ([0-9.]+) s: p_inj ([0-9.]+) MPa, Q0 t/\(C \+ V/K_w\) ([0-9.]+) MPa, ([+-][0-9.]+) %", text)
        walls = re.findall(r"wall \(mean r = [0-9.]+ m\) u_r \S+ m, Lame \S+ m, ([+-][0-9.]+) %", text)
        for (time, p, ref, err), wall in zip(pressures, walls):
            f.write(f"| {dx} | {0.1 / float(dx):g} | {int(nodes):,} | {float(time):g} | {p} | {ref} | {err} % | {wall} % | {float(t):.1f} |\n")
print(open("doc/cavity_injection_table.md").read())
PY
[ "${1:-}" = --injection ] && exit 0
/usr/bin/python3 - "$results" "$runs" <<'PY'
import csv, os, re, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
results, runs = sys.argv[1], sys.argv[2].split()
rows, rings = [], {}
for run in runs:
    shape, dx = run.split(":")
    for correction in ("true", "false"):
        name = f"{shape}_{dx}_{correction}"
        log = os.path.join(results, name + ".log")
        if not os.path.exists(log):
            continue
        text = open(log).read()
        nodes = re.search(r"(\d+) PD nodes with (\d+) bonds", text)
        load = re.search(r"put ([0-9.]+) p times", text).group(1)
        wall = re.search(r"wall \(mean r = ([0-9.]+) m\) u_r (\S+) m, Lame (\S+) m, ([+-][0-9.]+) %", text)
        interior = re.search(r"max \|u_r - u_L\|/u_L\(wall\) = ([0-9.]+); largest ring mean \|u_t\|/\|u_r\| = ([0-9.]+)", text)
        t = open(os.path.join(results, name + ".time")).read().split()[-1]
        rows.append(dict(shape=shape, dx=float(dx), corrected=correction == "true",
                         nodes=int(nodes.group(1)), bonds=int(nodes.group(2)),
                         load=float(load), r_wall=float(wall.group(1)),
                         wall=float(wall.group(4)), interior=100 * float(interior.group(1)),
                         tangential=100 * float(interior.group(2)), time=float(t)))
        r, q = [], []
        for rec in csv.DictReader(open(os.path.join(results, name, "verification.csv"))):
            r.append(float(rec["x"]) / 0.1)
            q.append(float(rec["computed"]) / float(rec["reference"]))
        rings[name] = (r, q)
with open("doc/wellbore_table.md", "w") as f:
    f.write("<!-- made by scripts/verify_wellbore.sh -->\n")
    f.write("| hole | dx [m] | a/dx | PD nodes | bonds | lattice's wall load / (p area) | load corrected | wall u_r against Lame | max ring error beyond delta | largest ring mean u_t/u_r | wall time, 2 ranks [s] |\n")
    f.write("|---|---|---|---|---|---|---|---|---|---|---|\n")
    for x in rows:
        hole = {"disc": "disc (2D, b = 0.5 m)", "ball": "ball (3D, b = 0.3 m)",
                "cylinder": "cylinder (3D slab, b = 0.5 m)"}[x["shape"]]
        f.write(f"| {hole} | {x['dx']:g} | {0.1 / x['dx']:g} | {x['nodes']:,} | {x['bonds']:,} | "
                f"{x['load']:.3f} | {'yes' if x['corrected'] else 'no'} | {x['wall']:+.2f} % | "
                f"{x['interior']:.2f} % | {x['tangential']:.1f} % | {x['time']:.1f} |\n")
fig, (a1, a2) = plt.subplots(1, 2, figsize=(11, 4.2))
for x in rows:
    name = f"{x['shape']}_{x['dx']:g}_{'true' if x['corrected'] else 'false'}"
    if x["shape"] != "disc" or (not x["corrected"] and x["dx"] != 0.01):
        continue
    r, q = rings[name]
    a1.plot(r, q, "-" if x["corrected"] else ":", marker=".",
            label=f"dx = {x['dx']:g} m" + ("" if x["corrected"] else ", uncorrected"))
a1.axhline(1, color="k", lw=0.8)
a1.set_xlabel("r / a")
a1.set_ylabel("ring mean u_r / Lame's")
a1.set_title("2D wellbore, a = 0.1 m, m = 3")
a1.legend(fontsize=8)
names = {"disc": "2D disc", "ball": "3D ball", "cylinder": "3D cylinder"}
for shape, marker in (("disc", "o"), ("ball", "s"), ("cylinder", "^")):
    for corrected in (True, False):
        sel = [x for x in rows if x["shape"] == shape and x["corrected"] == corrected]
        if sel:
            a2.plot([0.1 / x["dx"] for x in sel], [abs(x["wall"]) for x in sel],
                    marker=marker, ls="-" if corrected else ":",
                    label=f"{names[shape]}"
                          f"{'' if corrected else ', uncorrected'}")
a2.axhline(5, color="k", lw=0.8, ls="--")
a2.set_xscale("log")
a2.set_xlabel("a / dx")
a2.set_ylabel("|wall u_r / Lame's - 1| [%]")
a2.set_title("the wall's displacement")
a2.legend(fontsize=8)
fig.tight_layout()
os.makedirs("doc/figures", exist_ok=True)
fig.savefig("doc/figures/wellbore_lame.png", dpi=110)
print(open("doc/wellbore_table.md").read())
PY
