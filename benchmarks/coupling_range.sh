#!/usr/bin/env bash
# The fluid-driven coupling across the range of issue 19 point 3: the
# fixed-stress iteration (the default) and the monolithic step ('Fluid
# driven/Coupling scheme = monolithic', with 'Solid/Broken bond pressure =
# more damaged end'), one parameter at a time,
#   - on the tight-rock scene (prm/tight_rock.prm on a 1 m box, 2,704
#     nodes) to 1 s: k_r from 1e-20 to 1e-10 m^2, alpha_r from 0 to 1;
#   - on Ex. 5 case 1 at dx = 0.04 (prm/natural_cracks_case1.prm on a
#     2.04 m box, 2,601 nodes), its first five steps: dt from 1e-9 to
#     1e-1 s, K_w from 1e6 to 1e11 Pa, E from 1e3 to 1e12 Pa, Gc from 1e-2
#     to 1e4 N/m, m from 2 to 5.
# Each run prints whether it completed (or where it stopped), the steps
# done, the worst |fluid balance error| of statistics.csv, the largest
# number of coupling iterations (fixed stress) or u-p solves (monolithic)
# in a step, and its wall time.
# Usage (after scripts/hfpd.sh builds hfpd): bash benchmarks/coupling_range.sh
set -uo pipefail
cd "$(dirname "$0")/.."
out=hfpd-results/benchmark_coupling_range
mkdir -p "$out"
hfpd=${HFPD:-./build/hfpd}
quiet=(--set "Output/Write VTU = false" --set "Output/Screen = quiet"
  --set "Output/Sample times = ")
fixed_stress=(--set "Fluid driven/Coupling scheme = fixed stress"
  --set "Solid/Broken bond pressure = larger end")
monolithic=(--set "Fluid driven/Coupling scheme = monolithic"
  --set "Solid/Broken bond pressure = more damaged end")
tight=(prm/tight_rock.prm --set "Geometry/Lower left corner = -0.51, -0.51"
  --set "Geometry/Upper right corner = 0.51, 0.51")
ex5=(prm/natural_cracks_case1.prm --set "Geometry/Grid spacing dx = 0.04"
  --set "Geometry/Lower left corner = -1.02, -1.02"
  --set "Geometry/Upper right corner = 1.02, 1.02")
names=()
# run NAME SCENE_AND_OVERRIDES...: both schemes.
run() {
  local name=$1
  shift
  for scheme in fs mono; do
    local extra=("${fixed_stress[@]}")
    [ "$scheme" = mono ] && extra=("${monolithic[@]}")
    local start=$SECONDS
    "$hfpd" "$@" "${quiet[@]}" "${extra[@]}" \
      --set "Scene/Output directory = $out/${name}_$scheme" \
      > "$out/${name}_$scheme.log" 2>&1
    echo "$? $((SECONDS - start))" > "$out/${name}_$scheme.exit"
    names+=("${name}_$scheme")
  done
}
for k in 1e-20 1e-18 1e-16 1e-14 1e-12 1e-10; do
  run "tight_k$k" "${tight[@]}" --set "Material/Permeability k_r = $k"
done
# Biot's storage is negative for alpha_r < n_r = 0.4 (the input check
# refuses it): a matrix that does not couple stores n_r/K_w.
run "tight_alpha0" "${tight[@]}" --set "Material/Biot coefficient alpha = 0" \
  --set "Material/Storage model = given" \
  --set "Material/Storage coefficient s_r = 4e-9"
run "tight_alpha0.5" "${tight[@]}" --set "Material/Biot coefficient alpha = 0.5"
for dt in 1e-9 1e-6 1e-3 1e-1; do
  run "ex5_dt$dt" "${ex5[@]}" --set "Time/Time step = $dt" \
    --set "Time/End time = $(python3 -c "print(5*$dt)")"
done
five=(--set "Time/End time = 5e-3")
for kw in 1e6 1e11; do
  run "ex5_Kw$kw" "${ex5[@]}" "${five[@]}" --set "Material/Fluid bulk modulus K_w = $kw"
done
for e in 1e3 1e12; do
  run "ex5_E$e" "${ex5[@]}" "${five[@]}" --set "Material/Young's modulus E = $e"
done
for gc in 1e-2 1e4; do
  run "ex5_Gc$gc" "${ex5[@]}" "${five[@]}" --set "Material/Fracture energy Gc = $gc"
done
for m in 2 5; do
  run "ex5_m$m" "${ex5[@]}" "${five[@]}" --set "Peridynamics/Horizon ratio m = $m"
done
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(nproc) cores; load $(cut -d' ' -f1-3 /proc/loadavg)"
/usr/bin/python3 - "$out" "${names[@]}" <<'PY'
import csv, re, sys
from pathlib import Path
out, names = Path(sys.argv[1]), sys.argv[2:]
print("| case | scheme | result | steps | worst balance error | max iterations/step | bonds broken | frozen nodes | wall [s] |")
print("|---|---|---|---|---|---|---|---|---|")
for n in names:
    case, scheme = n.rsplit("_", 1)
    log = (out / f"{n}.log").read_text()
    code, wall = (out / f"{n}.exit").read_text().split()
    f = out / n / "statistics.csv"
    rows = list(csv.DictReader(open(f))) if f.exists() else []
    if code == "0":
        result = "completed"
    else:
        e = re.search(r"(numerical|input) error: (.*)", log)
        result = f"exit {code}: " + (e.group(2)[:100] if e else log[-100:])
    bal = max((abs(float(r["mass_balance_error"])) for r in rows), default=float("nan"))
    it = max((int(float(r["coupling_iterations"])) for r in rows), default=0)
    broken = sum(int(float(r["bonds_broken"])) for r in rows)
    frozen = max((int(float(r["frozen_nodes"])) for r in rows), default=0)
    print(f"| {case} | {'monolithic' if scheme == 'mono' else 'fixed stress'} | {result} | {len(rows)} | {bal:.1e} | {it} | {broken} | {frozen} | {wall} |")
PY
