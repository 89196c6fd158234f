"""scripts/study.py on a small Ex. 2 (tests/scenes/single_crack_diffusion_small):
two time steps, the errors read from verification.csv (the smaller step's
is the scene's own 'worst = 0.0241'), the finished runs reused on a second
call, and without the exact solution the errors against the costlier run.

Usage: study_driver.py SOURCE_DIR HFPD WORK
"""
import csv
import os
import shutil
import subprocess
import sys

source, hfpd, work = sys.argv[1:4]
scene = os.path.join(source, "tests", "scenes",
                     "single_crack_diffusion_small.prm")
shutil.rmtree(work, ignore_errors=True)
failures = []


def check(condition, what):
    print(("ok   " if condition else "FAIL ") + what)
    if not condition:
        failures.append(what)


def study(out, *extra):
    command = [sys.executable, os.path.join(source, "scripts", "study.py"),
               scene, "--hfpd", hfpd, "--out", out,
               "--knob", "dt", "Time/Time step", "3.03e-5", "1.212e-4",
               "--set", "Output/Write VTU = false", *extra]
    result = subprocess.run(command, capture_output=True, text=True)
    print(result.stdout + result.stderr)
    check(result.returncode == 0, f"study.py exits 0 ({result.returncode})")
    rows = []
    if os.path.exists(os.path.join(out, "study.csv")):
        with open(os.path.join(out, "study.csv"), newline="") as f:
            rows = {row["run"]: row for row in csv.DictReader(f)}
    return result.stdout, rows


exact = os.path.join(work, "exact")
stdout, rows = study(exact, "--baseline", "dt=3.03e-5")
check(sorted(rows) == ["dt=1.212e-4", "dt=3.03e-5"], "two runs in study.csv")
if len(rows) == 2:
    error = float(rows["dt=3.03e-5"]["error"])
    check(abs(error - 0.0241) < 5e-5,
          f"error from verification.csv is the scene's worst ({error:.4f})")
    check(float(rows["dt=1.212e-4"]["steps"]) <
          float(rows["dt=3.03e-5"]["steps"]), "the larger step, fewer steps")
    check(all(float(r["peak_memory_mib"]) > 10 for r in rows.values()),
          "peak memory measured")
for name in ("study.md", "study.csv"):
    check(os.path.exists(os.path.join(exact, name)), f"{name} written")
with open(os.path.join(exact, "study.md")) as f:
    table = f.read()
check("error <= 5%: dt = " in table, "cheapest settings for 5 % listed")

stdout, _ = study(exact, "--baseline", "dt=3.03e-5")
check(stdout.count("reused") == 2, "a second call reuses both runs")

reference = os.path.join(work, "reference")
stdout, rows = study(reference, "--set", "Verification/Exact solution = none",
                     "--reference", "dt=3.03e-5")
if len(rows) == 2:
    check(rows["dt=3.03e-5"]["error"] == "", "the reference has no error")
    error = rows["dt=1.212e-4"]["error"]
    check(error != "" and float(error) > 0,
          f"the other run's error against the reference ({error})")
    check(rows["dt=1.212e-4"].get("error:p_max", "") != "",
          "flow only: p_max compared")

print(f"study_driver: {len(failures)} check(s) failed" if failures else
      "study_driver: all checks passed")
sys.exit(1 if failures else 0)
