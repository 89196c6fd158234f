#!/usr/bin/env bash
# Speed against accuracy of the fluid-driven coupling schemes, on the small
# scene of tests/scenes/fluid_driven_small.prm (1,024 nodes, 40 steps of 2 ms,
# crack breakdown, growth to the drained edges). The reference is the
# fixed-stress iteration at tolerance 1e-6; each variant prints its wall
# time (one run each, in this one script run, so the ratios compare), the
# coupling iterations, the worst |fluid balance error| and the largest
# difference of its injection-pressure history from the reference.
# Usage (after scripts/hfpd.sh builds hfpd): bash benchmarks/fluid_driven_coupling.sh
set -euo pipefail
cd "$(dirname "$0")/.."
out=hfpd-results/benchmark_fluid_driven_coupling
mkdir -p "$out"
hfpd=${HFPD:-./build/hfpd}
variant() { # name, scheme, tolerance
  sed -e "s|set Output directory = hfpd-results|set Output directory = $out/$1|" \
      -e 's/set Screen    = quiet/set Screen    = progress/' tests/scenes/fluid_driven_small.prm
  printf 'subsection Fluid driven\n  set Coupling scheme = %s\n  set Coupling tolerance = %s\nend\n' "$2" "$3"
}
names=(fs_1e-6 fs_1e-4 fs_1e-3 fs_1e-2 stabilised staggered)
schemes=("fixed stress" "fixed stress" "fixed stress" "fixed stress" "stabilised staggered" "staggered")
tols=(1e-6 1e-4 1e-3 1e-2 1e-6 1e-6)
for i in "${!names[@]}"; do
  variant "${names[$i]}" "${schemes[$i]}" "${tols[$i]}" > "$out/${names[$i]}.prm"
  "$hfpd" "$out/${names[$i]}.prm" > "$out/${names[$i]}.log" 2>&1 || true
done
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(nproc) cores; load $(cut -d' ' -f1-3 /proc/loadavg)"
/usr/bin/python3 - "$out" "${names[@]}" <<'PY'
import csv, re, sys
from pathlib import Path
out, names = Path(sys.argv[1]), sys.argv[2:]
def hist(n):
    f = out / n / "statistics.csv"
    if not f.exists():
        return None
    rows = list(csv.DictReader(open(f)))
    return rows
ref = hist(names[0])
pref = [float(r["injection_pressure"]) for r in ref]
print("| variant | wall [s] | steps done | coupling it. (mean) | worst balance error | max abs p_inj diff [kPa] | (of peak) |")
print("|---|---|---|---|---|---|---|")
for n in names:
    log = (out / f"{n}.log").read_text()
    m = re.search(r"Wall time: ([0-9.]+)", log)
    wall = m.group(1) if m else "failed"
    rows = hist(n) or []
    if "numerical error" in log:
        wall = "stopped: " + log.split("numerical error:")[1].split(":")[0].strip()
    p = [float(r["injection_pressure"]) for r in rows]
    it = sum(float(r["coupling_iterations"]) for r in rows) / max(len(rows), 1)
    bal = max((abs(float(r["mass_balance_error"])) for r in rows), default=float("nan"))
    k = min(len(p), len(pref))
    d = max((abs(a - b) for a, b in zip(p[:k], pref[:k])), default=float("nan"))
    print(f"| {n} | {wall} | {len(rows)} | {it:.2f} | {bal:.2e} | {d/1e3:.1f} | {d/max(pref):.3f} |")
PY
