#!/usr/bin/env bash
# What checkpoints cost: prm/natural_cracks_case1_graded.prm (Ex. 5 case 1,
# hybrid solid, graded mesh, 12,206 vertices) for its first STEPS steps
# (default 300, 0.3 s; sample time 0.1 s) on RANKS ranks (default 2),
# without checkpoints and with one every 100, 20 and 5 steps, one run after
# the other. Prints per run the wall time, the checkpoints written, the
# checkpoint file's size, the time in TimerOutput's "checkpoint" section
# (writing and reading) and "setup" section (the restarts build the
# problem again), and the largest difference of the injection pressure
# from the run without checkpoints (the restarts rebuild the multigrid
# hierarchies, which changes the iterates at the solvers' tolerance).
# Usage (after scripts/hfpd.sh builds hfpd):
#   bash benchmarks/checkpoint.sh [STEPS [RANKS]]
set -euo pipefail
cd "$(dirname "$0")/.."
steps=${1:-300}
ranks=${2:-2}
hfpd=${HFPD:-$PWD/build/hfpd}
out=hfpd-results/benchmark_checkpoint
rm -rf "$out"
mkdir -p "$out"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
echo "machine: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), $(nproc) cores; load $(cut -d' ' -f1-3 /proc/loadavg); $(date -u)"
end=$(awk "BEGIN { print $steps * 1e-3 }")
echo "natural_cracks_case1_graded.prm to t = $end s ($steps steps) on $ranks rank(s)"
printf "%-10s %9s %12s %10s %14s %9s %14s\n" interval "wall [s]" checkpoints "size [MB]" "checkpoint [s]" "setup [s]" "max |dp_inj| [Pa]"
for interval in none "100 steps" "20 steps" "5 steps"; do
  name=${interval// /_}
  start=$(date +%s.%N)
  mpirun -np "$ranks" "$hfpd" prm/natural_cracks_case1_graded.prm \
    --set "Scene/Output directory = $out/$name" --set "Time/End time = $end" \
    --set "Output/Sample times = 0.1" --set "Output/Write VTU = false" \
    --set "Output/Timing = true" --set "Output/Checkpoint interval = $interval" \
    > "$out/$name.log" 2>&1 || echo "$name failed (see $out/$name.log)"
  wall=$(awk "BEGIN { print $(date +%s.%N) - $start }")
  section() { # the wall time of a TimerOutput section (max over ranks)
    awk -F'|' -v s="$1" '$2 ~ "^ *"s" *$" { gsub(/s/, "", $5); print $5 + 0 }' "$out/$name.log" | head -1
  }
  count=$(awk -F'|' '$2 ~ "^ *checkpoint *$" { print $3 + 0 }' "$out/$name.log" | head -1)
  size=0
  [ -f "$out/$name/checkpoint.bin" ] && size=$(awk "BEGIN { print $(stat -c %s "$out/$name/checkpoint.bin") / 1e6 }")
  diff=$(python3 - "$out/none/statistics.csv" "$out/$name/statistics.csv" <<'EOF'
import csv, sys
a = list(csv.DictReader(open(sys.argv[1])))
b = list(csv.DictReader(open(sys.argv[2])))
print(f"{max(abs(float(x['injection_pressure']) - float(y['injection_pressure'])) for x, y in zip(a, b)):.3g}")
EOF
)
  printf "%-10s %9.1f %12s %10.2f %14s %9s %14s\n" "$interval" "$wall" "${count:-0}" "$size" "$(section checkpoint)" "$(section setup)" "$diff"
done
