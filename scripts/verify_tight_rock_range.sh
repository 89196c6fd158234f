#!/usr/bin/env bash
# Issue 19 point 3's range on the tight-rock scene at its own size
# (prm/tight_rock.prm: 4 m box, dx = 0.02, to 1 s, the monolithic step):
# the corners of k_r in [1e-20, 1e-10] m^2 and alpha_r in [0, 1] that the
# shipped scene (k_r = 1e-20, alpha_r = 1) does not cover, or those given
# as K:ALPHA arguments. Per run: whether it reached 1 s, the steps, the
# largest |mass_balance_error|, the largest coupling iterations per step,
# the peak injection pressure, the final crack length, the wall time. About
# 20 minutes per run on 2 ranks.
# Usage (after scripts/hfpd.sh builds hfpd):
#   bash scripts/verify_tight_rock_range.sh [K:ALPHA ...]
set -euo pipefail
cd "$(dirname "$0")/.."
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=hfpd-results/verify_tight_rock_range
mkdir -p "$out"
hfpd=${HFPD:-./build/hfpd}
cases=("$@")
[ ${#cases[@]} -gt 0 ] || cases=(1e-10:1 1e-20:0 1e-10:0)
for c in "${cases[@]}"; do
  k=${c%%:*}
  alpha=${c##*:}
  dir=$out/k${k}_alpha$alpha
  # Biot's storage is negative for alpha_r < n_r = 0.4 (the input check
  # refuses it): a matrix that does not couple stores n_r/K_w.
  storage=()
  if [ "$alpha" = 0 ]; then
    storage=(--set "Material/Storage model = given"
      --set "Material/Storage coefficient s_r = 4e-9")
  fi
  start=$(date +%s)
  status=0
  mpirun -np 2 "$hfpd" prm/tight_rock.prm \
    --set "Material/Permeability k_r = $k" \
    --set "Material/Biot coefficient alpha = $alpha" "${storage[@]}" \
    --set "Output/Write VTU = false" --set "Output/Sample times = " \
    --set "Scene/Output directory = $dir" > "$dir.log" 2>&1 || status=$?
  wall=$(($(date +%s) - start))
  /usr/bin/python3 - "$dir/statistics.csv" "$k" "$alpha" "$status" "$wall" <<'PY'
import csv, sys
path, k, alpha, status, wall = sys.argv[1:]
rows = list(csv.DictReader(open(path)))
last = rows[-1]
balance = max(abs(float(r["mass_balance_error"])) for r in rows)
coupling = max(int(float(r["coupling_iterations"])) for r in rows)
p_inj = max(float(r["injection_pressure"]) for r in rows)
print(f"k_r = {k}, alpha_r = {alpha}: exit {status}, t = {float(last['time']):.3f} s "
      f"after {last['step']} steps, max |balance error| {balance:.2e}, "
      f"max solves per step {coupling}, peak p_inj {p_inj / 1e6:.3f} MPa, "
      f"crack {float(last['crack_length']):.3f} m, wall {wall} s")
PY
done
