#!/usr/bin/env bash
# Benchmark: the peridynamic solid (issue 3, item 8). (1) One force
# evaluation (dilatation + internal force) on a 2D box of 1000^2 nodes and a
# 3D box of 35^3 nodes, m = 3, on 1 and 2 ranks, with a STREAM triad in the
# same run; (2) a 2D plate of 100^2, 200^2, 400^2 nodes stretched by 1e-4 m,
# solved by Newton-AMG and by ADR on one rank. Writes Markdown tables to
# stdout (and to doc/benchmarks_solid.md when given --write).
# Usage: bash benchmarks/pd_solid.sh [--write]   (after scripts/hfpd.sh)
# HFPD_BENCH_WAIT_TRIES (default 40) caps the 3 s looks for a quiet machine
# before each run: on a machine that stays busy, fewer tries end the waits
# sooner (the runs then say how many cores the others used).
set -euo pipefail
cd "$(dirname "$0")/.."
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export DEAL_II_NUM_THREADS=1 # one rank = one core
work=$(mktemp -d)
# Run a snapshot of the program and the library: another build in build/
# must not relink libhfpd_lib.so in the middle of the runs (the RUNPATH of
# the program gives way to LD_LIBRARY_PATH). A copy taken mid-link does not
# load (exit code 127, not the usage's 1): build and copy again.
mkdir "$work/bin"
for try in 1 2 3; do
  cmake --build build --target pd_solid_benchmark -j2 > /dev/null
  cp build/benchmarks/pd_solid_benchmark build/libhfpd_lib.so "$work/bin/"
  rc=0
  LD_LIBRARY_PATH="$work/bin" "$work/bin/pd_solid_benchmark" > /dev/null 2>&1 || rc=$?
  [ $rc = 1 ] && break
done
export LD_LIBRARY_PATH="$work/bin${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
bench=$work/bin/pd_solid_benchmark
code="commit $(git rev-parse --short HEAD)$(git diff --quiet HEAD -- source include || echo ' with uncommitted changes in source/ or include/')"
cap=1200 # seconds per solver run; ADR stops (and says so) near the cap
machine="$(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores, $(free -g | awk '/Mem:/{print $2}') GiB, load average $(cut -d' ' -f1 /proc/loadavg) before the runs"
start=$(date +%s)
value() { sed -n "s/^$2 = //p" "$1"; }
# The VM is shared: each run waits (at most 2 minutes) for the other
# processes to use less than 0.2 cores, and records how many cores they
# (and the hypervisor's steal) used during the run: the busy time of
# /proc/stat less the run's own CPU time, over its wall time.
hz=$(getconf CLK_TCK)
busy_jiffies() { awk '/^cpu /{print $2+$3+$4+$7+$8+$9}' /proc/stat; }
wait_quiet() {
  local b0 b1
  for try in $(seq "${HFPD_BENCH_WAIT_TRIES:-40}"); do
    b0=$(busy_jiffies); sleep 3; b1=$(busy_jiffies)
    python3 -c "import sys; sys.exit(0 if ($b1-$b0)/$hz/3 < 0.2 else 1)" && return 0
  done
  return 0
}
run() { # run OUT CMD...: CMD's output to OUT, then "other cores = X"
  local out=$1 b0 t0 b1 t1 rc=0
  shift
  wait_quiet
  b0=$(busy_jiffies); t0=$(date +%s.%N)
  /usr/bin/time -f "%U %S" -o "$work/cpu" "$@" > "$out" || rc=$?
  b1=$(busy_jiffies); t1=$(date +%s.%N)
  python3 -c "u, s = map(float, open('$work/cpu').read().split()[-2:]); print('other cores = %.2f' % max(0, (($b1-$b0)/$hz - u - s)/($t1-$t0)))" >> "$out"
  return $rc
}

# Force evaluations: three clean runs per case (other processes below 0.3
# cores; at most six tries), keep the fastest evaluation, a clean run before
# any other (its triad is the bandwidth of that same run).
for config in "2 1000" "3 35"; do
  for ranks in 1 2; do
    best="" best_clean=0 clean=0
    for try in 1 2 3 4 5 6; do
      run "$work/try" mpirun -np $ranks $bench forces $config
      t=$(value "$work/try" "force time")
      is_clean=$(python3 -c "print(int($(value "$work/try" "other cores") < 0.3))")
      clean=$((clean + is_clean))
      if [ -z "$best" ] || [ $is_clean -gt $best_clean ] ||
         { [ $is_clean = $best_clean ] && python3 -c "import sys; sys.exit(0 if $t < $best else 1)"; }; then
        best=$t best_clean=$is_clean
        cp "$work/try" "$work/forces_${config% *}_$ranks"
      fi
      [ $clean -ge 3 ] && break
    done
  done
done

# Solver runs: one each (the ADR runs dominate the script's time).
for n in 100 200 400; do
  for solver in newton adr; do
    run "$work/solve_${solver}_$n" timeout $((cap + 300)) mpirun -np 1 $bench solve $solver $n $cap ||
      echo "status = failed or killed (exit $?)" >> "$work/solve_${solver}_$n"
  done
done
# Newton with plain aggregation at 160k nodes, and the process's own
# memory (libraries, MPI) from a 10^2 plate, which the per-node figures
# carry as a fixed part.
run "$work/solve_newton-plain_400" mpirun -np 1 $bench solve newton-plain 400
run "$work/solve_base" mpirun -np 1 $bench solve newton 10
elapsed=$(( $(date +%s) - start ))

out=$(python3 - "$work" "$machine" "$(date -u +%Y-%m-%d)" "$elapsed" "$cap" "$code" <<'PY'
import sys
work, machine, date, elapsed, cap, code = sys.argv[1:]

def read(name):
    d = {}
    for line in open(f"{work}/{name}"):
        if " = " in line:
            k, v = line.rstrip("\n").split(" = ", 1)
            d[k] = v
    return d

def verdict(ok, *runs):
    # A run that shared the machine is named: its verdict is not clean.
    busy = [float(r["other cores"]) for r in runs if float(r.get("other cores", 0)) >= 0.3]
    note = (f" (other processes used {max(busy):.2f} cores during a run: "
            "not a clean measurement)") if busy else ""
    return ("met" if ok else "NOT met") + note

print(f"Machine: {machine}; {date}; {code}; the runs took {elapsed} s. "
      "One force evaluation is OsbForceState::dilatation() (all nodes with "
      "families, halo included) then internal_force() (owned nodes), m = 3, "
      "one thread per rank, fastest of 10 evaluations in each of three runs "
      "during which other processes used < 0.3 cores (at most six tries; "
      "each run first waits up to 2 min for them to use < 0.2 cores; the last "
      "column says how many they used during the kept run); "
      "bonds are those of the owned nodes (each bond counted once per end). "
      "The triad a = b + s c on 2^25 doubles per rank ran in the same process "
      "right after (24 bytes per element, fastest of 10); 'bytes per bond' is "
      "the triad bandwidth over the bond rate: the traffic per bond at which "
      "the force loops would be bound by memory (the per-bond arrays of the "
      "sliced layout they read come to 32 B per slot: the 4 B neighbour index "
      "and the 8 B intact weight in both loops, the 8 B bond stiffness in "
      "internal_force(); a neighbour's position and u, and in 3D theta/m, come "
      "in one 32 or 64 B record per node, mostly from cache).\n")
print("| box | nodes | bonds | 1 rank: bonds/s per core | 2 ranks: bonds/s per core | 2 ranks / 1 rank | triad GB/s (1 rank; 2 ranks) | bytes per bond (1 rank; 2 ranks) | dilatation : internal force [s] (1 rank) | other processes [cores] (1 rank; 2 ranks) |")
print("|---|---|---|---|---|---|---|---|---|---|")
force, notes, runs = {}, [], {}
for dim, n in (("2", "1000"), ("3", "35")):
    one, two = read(f"forces_{dim}_1"), read(f"forces_{dim}_2")
    r1 = float(one["bonds per second"])
    r2 = float(two["bonds per second"])
    force[dim] = (r1, r2)
    runs[dim] = (one, two)
    print(f"| {n}^{dim} | {one['nodes']} | {one['bonds']} | {r1/1e6:.0f} M | "
          f"{r2/2e6:.0f} M | {r2/r1:.2f}x | {float(one['triad GB/s']):.1f}; "
          f"{float(two['triad GB/s']):.1f} | "
          f"{float(one['bytes per bond at triad bandwidth']):.0f}; "
          f"{float(two['bytes per bond at triad bandwidth']):.0f} | "
          f"{float(one['dilatation time']):.3g} : {float(one['internal force time']):.3g} | "
          f"{one['other cores']}; {two['other cores']} |")
    notes.append(f"{n}^{dim}: the sliced layout has {float(one['slots per bond']):.3f} "
                 f"slots per bond (padding); the matrix-free tangent product K v "
                 f"(OsbTangentOperator::vmult: the two loops, the halo exchange, "
                 f"the vector copies) took {float(one['tangent product time'])*1e3:.3g} ms "
                 f"on 1 rank ({r1*float(one['force time'])/float(one['tangent product time'])/1e6:.0f} M "
                 f"bonds/s), {float(two['tangent product time'])*1e3:.3g} ms on 2 ranks "
                 f"({r2*float(two['force time'])/float(two['tangent product time'])/2e6:.0f} M "
                 f"bonds/s per core).")
    notes.append(f"{n}^{dim} on 2 ranks: dilatation() also visits the halo nodes' "
                 f"families, {int(two['bonds with halo families'])/int(two['bonds']):.2f}x "
                 f"the bonds; the halo exchange of u (not in the rate) took "
                 f"{float(two['halo exchange time'])*1e3:.2g} ms per evaluation; "
                 f"dilatation : internal force {float(two['dilatation time']):.3g} : "
                 f"{float(two['internal force time']):.3g} s.")
print()
for note in notes:
    print(f"- {note}")

print(f"\nQuasi-static solve of a 1 m x 1 m plate (plane strain, E = 1 GPa, "
      "nu = 0.25, m = 3), left side fixed, right side u = (1e-4, 0) m, no "
      "breaking, |r| <= 1e-6 |r_0|, one rank, one run each; ADR is capped "
      f"near {cap} s. Peak memory is VmHWM of the whole process (mesh, "
      "particles, families, solver); 'tangent + AMG' is the peak above the "
      "resident set before the solve, which is zero for ADR. centre u_x "
      "compares the two answers (about 5e-5 m).\n")
print("| nodes | solver | status | wall time [s] | of which [s] | iterations | CG iterations | centre u_x [m] | peak memory [MiB] | peak per node [B] | tangent + AMG per node [B] | time ADR / Newton | other processes [cores] |")
print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")

def split(s):
    # The solver's "solid: ..." TimerOutput sections, where the library has them.
    names = (("tangent pattern", "pattern"), ("tangent assembly", "assembly"),
             ("AMG set-up", "AMG set-up"), ("CG", "CG"),
             ("force evaluation", "force evaluations"))
    parts = [f"{short} {float(s['section solid: ' + name]):.3g}"
             for name, short in names if "section solid: " + name in s]
    return ", ".join(parts) if parts else "-"
solves = {}
for n in ("100", "200", "400"):
    for solver in ("newton", "adr"):
        s = read(f"solve_{solver}_{n}")
        solves[(solver, n)] = s
    nw, ad = solves[("newton", n)], solves[("adr", n)]
    for solver, s in (("newton amg", nw), ("adr", ad)):
        status = s.get("status", "failed")
        if status == "capped":
            status = f"> cap: |r|/|r_0| = {s['relative residual']}"
        if "solve time" not in s:
            print(f"| {n}^2 | {solver} | {status} | - | - | - | - | - | - | - | - | - | {s.get('other cores', '-')} |")
            continue
        ratio = ""
        if solver == "adr" and "solve time" in nw:
            ratio = f"{float(s['solve time'])/float(nw['solve time']):.1f}"
            if s.get("status") != "converged":
                ratio = "> " + ratio
        print(f"| {s['nodes']} | {solver} | {status} | {float(s['solve time']):.2f} | {split(s)} | "
              f"{s['iterations']} | {s['CG iterations'] if solver != 'adr' else '-'} | "
              f"{s['centre u_x']} | {float(s['peak memory MiB']):.0f} | "
              f"{float(s['peak memory per node B']):.0f} | "
              f"{float(s['solve memory per node B']):.0f} | {ratio} | {s['other cores']} |")

print("\nAgainst the targets of issues 3 and 20:\n")
print("| target | measured | verdict |")
print("|---|---|---|")
r1, r2 = force["2"]
one, two = runs["2"]
print(f"| 2D force evaluation >= 250 M bonds/s per core | {r1/1e6:.0f} M (1 rank) | {verdict(r1 >= 250e6, one)} |")
print(f"| 2D on 2 cores >= 1.7x one core | {r2/r1:.2f}x | {verdict(r2 >= 1.7 * r1, one, two)} |")
r1, r2 = force["3"]
one, two = runs["3"]
print(f"| 3D force evaluation >= 120 M bonds/s per core | {r1/1e6:.0f} M (1 rank) | {verdict(r1 >= 120e6, one)} |")
print(f"| 3D force evaluation >= 440 M bonds/s per core (issue 20) | {r1/1e6:.0f} M (1 rank) | {verdict(r1 >= 440e6, one)} |")
print(f"| 3D on 2 cores >= 1.8 x 440 M bonds/s (issue 20) | {r2/1e6:.0f} M ({r2/r1:.2f}x one core) | {verdict(r2 >= 1.8 * 440e6, one, two)} |")
r1, r2 = force["2"]
one, two = runs["2"]
print(f"| 2D force evaluation >= 500 M bonds/s per core (issue 20) | {r1/1e6:.0f} M (1 rank) | {verdict(r1 >= 500e6, one)} |")
print(f"| 2D on 2 cores >= 1.8 x 500 M bonds/s (issue 20) | {r2/1e6:.0f} M ({r2/r1:.2f}x one core) | {verdict(r2 >= 1.8 * 500e6, one, two)} |")
nw, ad = solves[("newton", "400")], solves[("adr", "400")]
if "solve time" in nw and "solve time" in ad:
    ratio = float(ad["solve time"]) / float(nw["solve time"])
    capped = ad.get("status") != "converged"
    print(f"| Newton-AMG >= 5x faster than ADR at 160k nodes | {'> ' if capped else ''}{ratio:.1f}x "
          f"({float(nw['solve time']):.1f} s against {float(ad['solve time']):.1f} s) | "
          f"{verdict(ratio >= 5, nw, ad) if (ratio >= 5 or not capped) else 'unknown (ADR capped)'} |")
else:
    print("| Newton-AMG >= 5x faster than ADR at 160k nodes | a run failed | NOT met |")
# "Nearly flat": CG iterations per Newton step at 160k within 1.5x of 10k.
cg = []
for n in ("100", "200", "400"):
    s = solves[("newton", n)]
    cg.append(int(s["CG iterations"]) / max(1, int(s["iterations"])) if "solve time" in s else float("nan"))
print(f"| CG iterations nearly flat (per Newton step, 160k within 1.5x of 10k) | "
      f"{', '.join(f'{c:g}' for c in cg)} | {verdict(cg[2] <= 1.5 * cg[0])} |")
if "solve time" in nw:
    peak, solver_part = float(nw["peak memory per node B"]), float(nw["solve memory per node B"])
    without = float(ad["peak memory per node B"]) if "peak memory per node B" in ad else float("nan")
    print(f"| <= 6 KB per node with the tangent (160k nodes) | {peak/1000:.1f} KB peak per node with "
          f"the tangent, {without/1000:.1f} KB without (ADR); tangent + AMG {solver_part/1000:.1f} KB "
          f"| {verdict(peak <= 6000)} |")
    pl, base = read("solve_newton-plain_400"), read("solve_base")
    if "peak memory MiB" in pl and "peak memory MiB" in base:
        nodes = float(nw["nodes"])
        b = float(base["peak memory MiB"]) * 1048576
        print(f"| the same, plain aggregation (`Solid/Multigrid aggregation = plain`) | "
              f"{float(pl['peak memory per node B'])/1000:.2f} KB peak per node, {pl['CG iterations']} CG iterations "
              f"(smoothed: {nw['CG iterations']}), solve {float(pl['solve time']):.2f} s (smoothed: "
              f"{float(nw['solve time']):.2f} s) | {verdict(float(pl['peak memory per node B']) <= 6000)} |")
        print(f"| per node above the process's fixed {b/1048576:.0f} MiB (libraries, MPI; a 10^2 plate's peak) | "
              f"smoothed {(float(nw['peak memory MiB'])*1048576 - b)/nodes/1000:.2f} KB, plain "
              f"{(float(pl['peak memory MiB'])*1048576 - b)/nodes/1000:.2f} KB, ADR "
              f"{(float(ad['peak memory MiB'])*1048576 - b)/nodes/1000:.2f} KB | "
              f"{verdict((float(nw['peak memory MiB'])*1048576 - b)/nodes <= 6000)} |")
PY
)
echo "$out"
if [ "${1:-}" = "--write" ]; then
  echo "$out" > doc/benchmarks_solid.md
fi
rm -rf "$work"
