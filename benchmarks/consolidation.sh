#!/usr/bin/env bash
# Benchmark: the paper's Ex. 1 (prm/consolidation_1d.prm as shipped, with
# Output/Timing), N runs on 1 rank and N on 2 ranks, interleaved so that a
# slow spell of this shared machine hits both alike. For each it gives the
# minimum and the median over the runs of
#   - the run's own wall time (hfpd's "Wall time:", from the start of the
#     scene to the end of its output),
#   - the process time, launch to exit (adds loading deal.II, Trilinos and
#     PETSc, and MPI's start-up),
#   - the sections of the u-p solve (TimerOutput).
# Writes a Markdown table to stdout (and to doc/benchmarks_consolidation.md
# with --write; doc/benchmarks_consolidation_fast.md for SCENE=fast).
# Usage: bash benchmarks/consolidation.sh [N] [--write]   (after scripts/hfpd.sh;
#        HFPD=/path/to/hfpd times another build; SCENE=fast times
#        prm/consolidation_1d_fast.prm, the same column with a hybrid solid)
set -euo pipefail
cd "$(dirname "$0")/.."
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
hfpd=${HFPD:-./build/hfpd}
runs=${1:-5}
work=$(mktemp -d)
machine="$(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores, $(free -g | awk '/Mem:/{print $2}') GiB"
name=consolidation_1d${SCENE:+_$SCENE}
sed -e "s|set Output directory = hfpd-results/$name|set Output directory = $work/out|" \
    -e 's/set Output interval = 20/set Output interval = 20\n  set Timing = true/' \
    "prm/$name.prm" > "$work/ex1.prm"
for r in $(seq "$runs"); do
  for ranks in 1 2; do
    start=$(date +%s.%N)
    mpirun -np "$ranks" "$hfpd" "$work/ex1.prm" > "$work/run_${ranks}_$r.log"
    end=$(date +%s.%N)
    echo "process $(python3 -c "print($end - $start)")" >> "$work/run_${ranks}_$r.log"
  done
done
python3 - "$work" "$runs" "$machine" "$(git rev-parse --short HEAD)" "$name" > "$work/table.md" <<'PY'
import re, statistics, sys
work, runs, machine, commit, name = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4], sys.argv[5]
rows = [("whole run (hfpd's wall time)", r"^Wall time: ([0-9.]+) s"),
        ("process, launch to exit", r"^process ([0-9.]+)"),
        ("u-p steps (101 solves incl. the undrained one)", r"^\| consolidation step \(u-p solve\) +\| +\d+ \| +([0-9.]+)s"),
        ("assemble the Jacobian (2x)", r"^\| consolidation: assemble Jacobian +\| +\d+ \| +([0-9.]+)s"),
        ("factorise (2x)", r"^\| consolidation: factorise +\| +\d+ \| +([0-9.]+)s"),
        ("solve (101x)", r"^\| consolidation: solve +\| +\d+ \| +([0-9.]+)s"),
        ("output (6 VTU records)", r"^\| output +\| +\d+ \| +([0-9.]+)s")]
def values(ranks, pattern):
    out = []
    for r in range(1, runs + 1):
        text = open(f"{work}/run_{ranks}_{r}.log").read()
        m = re.search(pattern, text, re.M)
        out.append(float(m.group(1)) if m else float("nan"))
    return out
first = open(f"{work}/run_1_1.log").read()
system = re.search(r"^u-p system: (.*)$", first, re.M)
print(f"Ex. 1, `prm/{name}.prm` ({system.group(1) if system else '?'}); "
      f"{runs} runs each on 1 and 2 ranks, interleaved; commit {commit}; {machine}.")
print()
print("| | 1 rank: min | 1 rank: median | 2 ranks: min | 2 ranks: median |")
print("|---|---|---|---|---|")
for name, pattern in rows:
    a, b = values(1, pattern), values(2, pattern)
    print(f"| {name} | {min(a):.2f} s | {statistics.median(a):.2f} s | {min(b):.2f} s | {statistics.median(b):.2f} s |")
worst = re.search(r"^  worst for t > 0: (.*)$", first, re.M)
print()
print(f"Accuracy in the same runs: {worst.group(1) if worst else '?'}")
PY
cat "$work/table.md"
if [ "${2:-}" = "--write" ]; then
  { echo "# Benchmark: Ex. 1 wall time"; echo; echo "Made by \`${SCENE:+SCENE=$SCENE }bash benchmarks/consolidation.sh $runs --write\`."; echo; cat "$work/table.md"; } > "doc/benchmarks_consolidation${SCENE:+_$SCENE}.md"
fi
rm -rf "$work"
