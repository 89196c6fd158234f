#!/usr/bin/env bash
# Fewer multigrid set-ups (issue 20 point 3): Ex. 5 case 1
# (prm/natural_cracks_case1.prm, dt = 1 ms, to 2.4 s) at DX (default
# 0.02 m; the box widened to 2 + DX so that the crack line stays half a cell
# off the node rows) on RANKS ranks (default 2), with each 'Solid/Multigrid
# reuse' (rebuild every time, reuse within a step, reuse while fast), one
# after the other, REPEAT times each (default 1, in turn), in this one
# script run so that the ratios compare. Prints the multigrid set-ups and the solid's CG
# iterations per step (the rebuild run's set-ups from the timer's call
# count), the CG iterations per breaking step, the timer's
# solid time (every 'solid: ...' section), the wall time and the largest
# relative difference of p_inj at the sample times and over all steps.
# Usage (after scripts/hfpd.sh builds hfpd):
#   bash benchmarks/multigrid_reuse.sh [DX [RANKS [REPEAT]]]
set -euo pipefail
cd "$(dirname "$0")/.."
dx=${1:-0.02}
ranks=${2:-2}
repeat=${3:-1}
hfpd=${HFPD:-$PWD/build/hfpd}
out=hfpd-results/benchmark_multigrid_reuse_dx$dx
mkdir -p "$out"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(nproc) cores; load $(cut -d' ' -f1-3 /proc/loadavg); $(date -u)"
half=$(awk "BEGIN { print 1 + $dx / 2 }")
names=()
for r in $(seq 1 "$repeat"); do
  for policy in "rebuild every time" "reuse within a step" "reuse while fast"; do
    name=$(echo "${policy% a step}" | tr ' ' _)_$r
    names+=("$name")
    start=$(date +%s)
    mpirun -np "$ranks" "$hfpd" prm/natural_cracks_case1.prm \
      --set "Scene/Output directory = $out/$name" \
      --set "Geometry/Grid spacing dx = $dx" \
      --set "Geometry/Lower left corner = -$half, -$half" \
      --set "Geometry/Upper right corner = $half, $half" \
      --set "Solid/Multigrid reuse = $policy" \
      --set "Output/Timing = true" --set "Output/Write VTU = false" \
      --set "Output/Output interval = 1000000" \
      > "$out/$name.log" 2>&1 || echo "$name failed (see $out/$name.log)"
    echo "$name: $(( $(date +%s) - start )) s, load $(cut -d' ' -f1-3 /proc/loadavg)"
  done
done
/usr/bin/python3 - "$out" "${names[@]}" <<'PY'
import csv, re, sys
from pathlib import Path
out, names = Path(sys.argv[1]), sys.argv[2:]
def rows(n):
    f = out / n / "statistics.csv"
    return list(csv.DictReader(open(f))) if f.exists() else []
def sections(log):
    # name -> (calls, wall seconds averaged over the ranks) from TimerOutput's table
    return {m.group(1).strip(): (int(m.group(2)), float(m.group(3)))
            for m in re.finditer(r"^\| ([^|]+?)\s*\|\s*(\d+)\s*\|\s*[0-9.e+-]+s\s+\d+\s*\|\s*([0-9.e+-]+)s", log, re.M)}
def at_samples(x):
    # p_inj at the scene's sample times (0.1, 1, 2.4 s)
    return [float(min(x, key=lambda r: abs(float(r["time"]) - t))["injection_pressure"])
            for t in (0.1, 1.0, 2.4)] if x else []
ref = rows(names[0])
p_ref = [float(r["injection_pressure"]) for r in ref]
sample_ref = at_samples(ref)
print("| run | steps | set-ups | set-ups per step | set-ups per breaking step | CG it. per step | CG it. per breaking step | AMG set-up [s] | solid [s] | wall [s] | max rel. diff p_inj, sample times | all steps |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|")
for n in names:
    log = (out / f"{n}.log").read_text()
    m = re.search(r"Wall time: ([0-9.]+)", log)
    wall = float(m.group(1)) if m else float("nan")
    s = sections(log)
    setup_calls, setup_time = s.get("solid: AMG set-up", (0, 0.))
    solid = sum(t for k, (c, t) in s.items() if k.startswith("solid: "))
    x = rows(n)
    steps = len(x)
    cg = sum(float(r["solid_cg_iterations"]) for r in x) / max(steps, 1)
    broke = [r for r in x if float(r["bonds_broken"]) > 0]
    breaking = len(broke)
    cg_break = sum(float(r["solid_cg_iterations"]) for r in broke) / max(breaking, 1)
    p = [float(r["injection_pressure"]) for r in x]
    k = min(len(p), len(p_ref))
    rel = lambda a, b: abs(a - b) / max(abs(b), 1e-300)
    d = max((rel(a, b) for a, b in zip(p[:k], p_ref[:k])), default=float("nan"))
    ds = max((rel(a, b) for a, b in zip(at_samples(x), sample_ref)), default=float("nan"))
    print(f"| {n} | {steps} | {setup_calls} | {setup_calls / max(steps, 1):.3f} | "
          f"{setup_calls / max(breaking, 1):.2f} | {cg:.2f} | {cg_break:.1f} | {setup_time:.1f} | {solid:.1f} | {wall:.1f} | {ds:.1e} | {d:.1e} |")
PY
