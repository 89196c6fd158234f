#!/usr/bin/env bash
# Benchmark: one theta step of the Q1 Darcy solver (assembly, AMG set-up and
# CG solve) on N x N meshes, on 1 and 2 ranks. Writes a Markdown table to
# stdout (and to doc/benchmarks_flow_step.md when given --write).
# Usage: bash benchmarks/flow_step.sh [--write]   (after scripts/hfpd.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
hfpd=./build/hfpd
work=$(mktemp -d)
machine="$(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores, $(free -g | awk '/Mem:/{print $2}') GiB"

table="| mesh | solver | unknowns | ranks | step wall time [s] | assembly [s] | AMG set-up [s] | CG [s] | CG iterations | peak memory [MiB] | memory per unknown [B] |
|---|---|---|---|---|---|---|---|---|---|---|"
for config in "250 cg amg" "500 cg amg" "1000 cg amg" "1000 cg amg low memory"; do
  n=${config%% *}
  solver=${config#* }
  dx=$(python3 -c "print(1/$n)")
  cat > "$work/flow_$n.prm" <<PRM
subsection Scene
  set Output directory = $work/out_$n
end
subsection Geometry
  set Upper right corner = 1, 1
  set Grid spacing dx = $dx
end
subsection Material
  set Permeability k_r = 1e-12
  set Storage model = given
  set Storage coefficient s_r = 1e-9
end
subsection Flow boundary conditions
  subsection Left
    set Type = pressure
    set Value = 1e6
  end
end
subsection Injection
  set Points = 0.5, 0.5
  set Rates = 1e-4
end
subsection Time
  set End time = 1
  set Time step = 1
  set Theta = 1
end
subsection Linear solver
  set Type = $solver
end
subsection Output
  set Screen = quiet
  set Write VTU = false
  set Timing = true
end
PRM
  for ranks in 1 2; do
    # The machine is a shared VM: run three times and keep the fastest run.
    best=""
    for repeat in 1 2 3; do
      mpirun -np $ranks $hfpd "$work/flow_$n.prm" > "$work/try_$repeat"
      t=$(grep "flow step" "$work/try_$repeat" | awk -F'|' '{print $6}' | sed 's/s//; s/ //g')
      if [ -z "$best" ] || python3 -c "import sys; sys.exit(0 if $t < $best else 1)"; then
        best=$t
        cp "$work/try_$repeat" "$work/log_${n}_$ranks"
      fi
    done
    log="$work/log_${n}_$ranks"
    # print_wall_time_statistics: | section | calls | min | min rank | avg | max | max rank |
    section() { grep "$1" "$log" | awk -F'|' '{print $6}' | sed 's/s//; s/ //g'; }
    wall=$(section "flow step")
    setup=$(section "preconditioner set-up")
    cg_time=$(section "flow: CG")
    assembly=$(section "flow: assembly")
    mem=$(sed -n 's/Peak memory (sum over ranks): \([0-9.]*\) MiB/\1/p' "$log")
    cg=$(tail -1 "$work/out_$n/statistics.csv" | cut -d, -f4)
    unknowns=$(( (n + 1) * (n + 1) ))
    per=$(python3 -c "print(round($mem*1048576/$unknowns))")
    table="$table
| ${n}^2 | $solver | $unknowns | $ranks | $wall | $assembly | $setup | $cg_time | $cg | $mem | $per |"
  done
done
out="Machine: $machine; $(date -u +%Y-%m-%d). Wall time of the first (and only) step: matrix assembly, ML AMG set-up, CG to 1e-10 relative, checks and fluid balance (the step total, the average over ranks of TimerOutput's 'flow step' section, fastest of three runs); peak memory is the resident set summed over the ranks (whole process: mesh, DoFs, matrix, AMG hierarchy, vectors).

$table"
echo "$out"
if [ "${1:-}" = "--write" ]; then
  echo "$out" > doc/benchmarks_flow_step.md
fi
rm -rf "$work"
