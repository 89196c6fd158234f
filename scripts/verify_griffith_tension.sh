#!/usr/bin/env bash
# Griffith's test of the PD solid alone (prm/griffith_tension_mesh1.prm):
# the notch of Ex. 3, dry, under a remote stress sigma = t MPa, on mesh 1
# (dx = 10 mm), mesh 2 (5 mm) and mesh 3 (2.5 mm), delta = 3 dx. Reads the
# stress of the first broken bond and of the first fracture cell beyond the
# notch from statistics.csv, next to the crack-pressure runs of
# scripts/verify_initiation_study.sh, and writes doc/griffith_tension_table.md.
# Usage (after scripts/hfpd.sh builds hfpd):
#   bash scripts/verify_griffith_tension.sh [mesh1 mesh2 mesh3]
#   bash scripts/verify_griffith_tension.sh --table   (the table from earlier runs)
set -euo pipefail
cd "$(dirname "$0")/.."
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
results=hfpd-results
hfpd=${HFPD:-./build/hfpd}
meshes=${*:-mesh1 mesh2 mesh3}
[ "$meshes" = --table ] && meshes=
for mesh in $meshes; do
  case $mesh in
    mesh1) dx=0.01 ;;
    mesh2) dx=0.005 ;;
    mesh3) dx=0.0025 ;;
    *) echo "unknown mesh $mesh" >&2; exit 1 ;;
  esac
  name=griffith_tension_$mesh
  H=$(/usr/bin/python3 -c "print(0.5 + 0.5*$dx)")
  layer=$(/usr/bin/python3 -c "print(6*$dx)")
  sed -e "s|set Output directory = .*|set Output directory = $results/$name|" \
      -e "s|set Lower left corner  = .*|set Lower left corner  = -0.5, -$H|" \
      -e "s|set Upper right corner = .*|set Upper right corner = 0.5, $H|" \
      -e "s|set Grid spacing dx    = .*|set Grid spacing dx    = $dx|" \
      -e "s|set Layer thickness = .*|set Layer thickness = $layer|" \
      prm/griffith_tension_mesh1.prm > "$results/$name.prm"
  echo "== $name"
  mpirun -np 2 "$hfpd" "$results/$name.prm" > "$results/$name.log" < /dev/null
  tail -1 "$results/$name.log"
done
/usr/bin/python3 - "$results" doc/griffith_tension_table.md <<'PY'
import csv, math, os, re, sys
results, table = sys.argv[1:3]
E, nu, Gc, l = 210e9, 0.3, 2700.0, 0.05
griffith = math.sqrt(E / (1 - nu**2) * Gc / (math.pi * l)) / 1e6
study = {}
path = "doc/initiation_study_table.md"
if os.path.exists(path):
    for line in open(path):
        c = [x.strip() for x in line.split("|")]
        if len(c) > 10 and c[1] in ("d10_m3", "d5_m3", "d2.5_m3"):
            study[float(c[2])] = float(c[10])
rows = []
for mesh, dx in [("mesh1", 0.01), ("mesh2", 0.005), ("mesh3", 0.0025)]:
    f = os.path.join(results, "griffith_tension_" + mesh, "statistics.csv")
    if not os.path.exists(f):
        continue
    first = prop = None
    last = None
    for r in csv.DictReader(open(f)):
        t = float(r["time"])
        if first is None and float(r["bonds_broken"]) > 0:
            first = t
        lo, hi = float(r["fracture_zone_x_min"]), float(r["fracture_zone_x_max"])
        if prop is None and (lo < -l - 0.5 * dx - 1e-9 or hi > l + 0.5 * dx + 1e-9):
            prop = t
        last = (t, lo, hi)
    wall = re.search(r"Wall time: (\S+)", open(os.path.join(results, "griffith_tension_" + mesh + ".log")).read())
    # Westergaard, along the line ahead of the tip at r = dx/2: remote
    # sigma gives sigma x/sqrt(x^2 - l^2); the crack pressure p gives that
    # minus p (the uniform field removed in the superposition).
    x = l + 0.5 * dx
    west = x / math.sqrt(x * x - l * l)
    rows.append((mesh, dx, first, prop, last, study.get(1e3 * dx), (west - 1) / west,
                 float(wall.group(1)) if wall else float("nan")))
with open(table, "w") as out:
    out.write("| mesh | dx [mm] | remote sigma at the first broken bond [MPa] | / Griffith "
              "| remote sigma when the fracture zone leaves the notch [MPa] | / Griffith "
              "| crack pressure at the first broken bond [MPa] (initiation study) "
              "| ratio of the two first-break loads | LEFM ratio sigma_yy(p)/sigma_yy(remote) at r = dx/2 "
              "| fracture zone at the end (t = 110 MPa) [m] | wall time [s], 2 ranks |\n")
    out.write("|" + "---|" * 11 + "\n")
    for mesh, dx, first, prop, last, p_first, lefm, wall in rows:
        f = lambda v: "%.1f" % v if v is not None else "none"
        g = lambda v: "%.3f" % (v / griffith) if v is not None else "-"
        ratio = "%.3f" % (first / p_first) if (first and p_first) else "-"
        out.write("| %s | %g | %s | %s | %s | %s | %s | %s | %.3f | [%.3f, %.3f] | %.0f |\n" % (
            mesh, 1e3 * dx, f(first), g(first), f(prop), g(prop),
            "%.2f" % p_first if p_first else "-", ratio, lefm, last[1], last[2], wall))
    out.write("\nGriffith sqrt(E' Gc/(pi l_c)) = %.2f MPa (finite width: K x 1.006). "
              "Remote stress resolution 0.2 MPa.\n" % griffith)
print(open(table).read())
PY
