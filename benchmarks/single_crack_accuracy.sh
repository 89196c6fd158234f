#!/usr/bin/env bash
# Accuracy against cost for paper Ex. 2 (fine and coarse grid): the worst
# |P - P_exact|/P0 and the wall time for several time steps and both theta.
# Prints a Markdown table (and writes doc/benchmarks_single_crack.md with
# --write). Usage (after scripts/hfpd.sh): bash benchmarks/single_crack_accuracy.sh
set -euo pipefail
cd "$(dirname "$0")/.."
work=$(mktemp -d)
machine="$(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores"
D=165  # K_w a^2/(12 mu_w) [m^2/s], L = 1 m
table="| grid | theta | dt as T_d | steps | worst error | wall time [s] |
|---|---|---|---|---|---|"
for grid in coarse fine; do
  for theta in 0.5 1; do
    for dT in 0.00025 0.001 0.004 0.016; do
      dt=$(python3 -c "print($dT/$D)")
      sed -e "s/set Theta     = 0.5/set Theta     = $theta/" \
          -e "s/set Time step = 1.515e-6/set Time step = $dt/" \
          -e "s|set Output directory = .*|set Output directory = $work/out|" \
          -e "s/set Output interval = 200/set Output interval = 100000/" \
          -e "/set Sample lines/d" -e "/set Sample times/d" \
          "prm/single_crack_diffusion_$grid.prm" > "$work/run.prm"
      echo "subsection Output
  set Write VTU = false
  set Screen = quiet
end" >> "$work/run.prm"
      start=$(date +%s.%N)
      ./build/hfpd "$work/run.prm" > "$work/log"
      end=$(date +%s.%N)
      worst=$(sed -n 's/.*worst = \([0-9.]*\).*/\1/p' "$work/log")
      steps=$(tail -1 "$work/out/statistics.csv" | cut -d, -f1)
      table="$table
| $grid | $theta | $dT | $steps | $worst | $(python3 -c "print(f'{$end-$start:.1f}')") |"
    done
  done
done
out="Machine: $machine; $(date -u +%Y-%m-%d); one rank, no VTU output.

$table"
echo "$out"
[ "${1:-}" = "--write" ] && echo "$out" > doc/benchmarks_single_crack.md
rm -rf "$work"
