#!/usr/bin/env bash
# Ex. 5 case 1 at the paper's resolution (prm/natural_cracks_case1.prm:
# dx = 0.01 m, 40,804 nodes, dt = 1 ms), the first STEPS steps (default 30),
# in three settings of the fixed-stress iteration, each on RANKS ranks
# (default 2), plus the scene's own setting on 1 rank:
#   exact:    every inner solid solve to the tolerance, start from p^n, u^n,
#             solid tolerance 1e-8 (the scene's settings before commit 69f71ff);
#   inexact:  inner solid reduction 0.3, extrapolated start, 1e-8;
#   scene:    the scene as shipped (0.3, extrapolated, solid tolerance 1e-6).
# One run each, one after the other in this script run, so that the ratios
# compare. Prints wall time, coupling iterations, solid CG iterations and
# the largest relative difference of the p_inj and CMOD histories from the
# exact variant. With FULL=1 it runs the whole scene (2,400 steps) instead,
# with Output/Timing, and prints the timing table.
# Usage (after scripts/hfpd.sh builds hfpd):
#   bash benchmarks/fluid_driven_paper_resolution.sh [STEPS [RANKS]]
#   FULL=1 bash benchmarks/fluid_driven_paper_resolution.sh 0 RANKS
set -euo pipefail
cd "$(dirname "$0")/.."
steps=${1:-30}
ranks=${2:-2}
hfpd=${HFPD:-$PWD/build/hfpd}
out=hfpd-results/benchmark_fluid_driven_paper_resolution
mkdir -p "$out"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(nproc) cores; load $(cut -d' ' -f1-3 /proc/loadavg); $(date -u)"
scene() { # name, reduction, guess, solid tolerance
  sed -e "s|set Output directory = .*|set Output directory = $out/$1|" \
      -e 's/set Output interval = 100/set Output interval = 100000/' \
      prm/natural_cracks_case1.prm
  printf 'subsection Fluid driven\n  set Inner solid reduction = %s\n  set Initial guess = %s\nend\n' "$2" "$3"
  printf 'subsection Output\n  set Timing = true\nend\n'
  # The solid's tolerance, the end and the sample time are overrides
  # (run()): the scene sets them already, and an entry may not be set
  # twice in one file.
  tolerance_of[$1]=$4
}
declare -A tolerance_of
run() { # name, ranks
  local sets=(--set "Solid/Residual tolerance = ${tolerance_of[$1]}")
  if [ -z "${FULL:-}" ]; then
    local end
    end=$(awk "BEGIN { print $steps * 1e-3 }")
    sets+=(--set "Time/End time = $end" --set "Output/Sample times = $end")
  fi
  mpirun -np "$2" "$hfpd" "$out/$1.prm" "${sets[@]}" > "$out/$1.log" 2>&1 || echo "$1 failed (see $out/$1.log)"
}
if [ -n "${FULL:-}" ]; then
  scene full 0.3 extrapolated 1e-6 > "$out/full.prm"
  run full "$ranks"
  sed -n '/Fluid-driven run/,$p' "$out/full.log"
  exit 0
fi
scene exact 0 "previous step" 1e-8 > "$out/exact.prm"
scene inexact 0.3 extrapolated 1e-8 > "$out/inexact.prm"
scene scene 0.3 extrapolated 1e-6 > "$out/scene.prm"
cp "$out/scene.prm" "$out/scene_1rank.prm"
sed -i "s|$out/scene$|$out/scene_1rank|" "$out/scene_1rank.prm"
tolerance_of[scene_1rank]=${tolerance_of[scene]}
run exact "$ranks"
run inexact "$ranks"
run scene "$ranks"
run scene_1rank 1
/usr/bin/python3 - "$out" "$ranks" <<'PY'
import csv, re, sys
from pathlib import Path
out, ranks = Path(sys.argv[1]), sys.argv[2]
def rows(n):
    f = out / n / "statistics.csv"
    return list(csv.DictReader(open(f))) if f.exists() else []
ref = rows("exact")
print("| variant | ranks | wall [s] | steps | coupling it. per step | solid CG it. per step | solid CG [s] | max rel. diff p_inj | max rel. diff CMOD | worst balance error |")
print("|---|---|---|---|---|---|---|---|---|---|")
for n, r in (("exact", ranks), ("inexact", ranks), ("scene", ranks), ("scene_1rank", "1")):
    log = (out / f"{n}.log").read_text()
    m = re.search(r"Wall time: ([0-9.]+)", log)
    cg = re.search(r"\| solid: (?:CG|linear solve) +\| +\d+ \| +([0-9.]+)s", log)
    x = rows(n)
    k = min(len(x), len(ref))
    def diff(q):
        return max((abs(float(a[q]) - float(b[q])) / abs(float(b[q])) for a, b in zip(x[:k], ref[:k])), default=float("nan"))
    it = sum(float(r["coupling_iterations"]) for r in x) / max(len(x), 1)
    sc = sum(float(r["solid_cg_iterations"]) for r in x) / max(len(x), 1)
    bal = max((abs(float(r["mass_balance_error"])) for r in x), default=float("nan"))
    print(f"| {n} | {r} | {m.group(1) if m else 'failed'} | {len(x)} | {it:.1f} | {sc:.1f} | {cg.group(1) if cg else '-'} | {diff('injection_pressure'):.1e} | {diff('crack_mouth_opening'):.1e} | {bal:.1e} |")
PY
