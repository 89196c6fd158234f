#!/usr/bin/env python3
"""SIGTERM and SIGINT end a run after the current step (doc/user_guide.md).

    stop_signal.py SOURCE_DIR HFPD WORK_DIR MPIEXEC

Runs the small fluid-driven scene (40 steps) on 1 rank, sends SIGTERM once
five steps are in statistics.csv, and checks: exit code 5, the line that
says so, the summary printed, a statistics.csv whose every row is whole
(as many fields as the header, ending in a newline) and stops short of
the end. The same with SIGINT; then on 2 ranks with SIGTERM sent to both
ranks' processes (as a batch system does; Open MPI's mpirun kills its
ranks 1 s after passing a signal on), where both must stop after the same
step (mpirun's own exit code is not hfpd's). Each stop writes a
checkpoint: --resume then runs on to the end, every step once in
statistics.csv.
"""
import csv
import os
import shutil
import signal
import subprocess
import sys
import time

from kill_job import job_pids

source, hfpd, work, mpiexec = sys.argv[1:5]
scene = os.path.join(source, "tests", "scenes", "fluid_driven_small.prm")
failures = []


def rows_of(statistics):
    try:
        with open(statistics) as f:
            return f.read()
    except FileNotFoundError:
        return ""


def wait_for_rows(statistics, n, process, limit=120):
    start = time.time()
    while time.time() - start < limit:
        if rows_of(statistics).count("\n") > n or process.poll() is not None:
            return
        time.sleep(0.05)


def check_csv(name, statistics):
    text = rows_of(statistics)
    if not text.endswith("\n"):
        failures.append(f"{name}: statistics.csv ends mid-row")
    rows = list(csv.reader(text.splitlines()))
    widths = {len(r) for r in rows}
    if len(widths) != 1:
        failures.append(f"{name}: rows of {sorted(widths)} fields")
    steps = len(rows) - 1
    if not 5 <= steps < 40:
        failures.append(f"{name}: {steps} steps written (5 to 39 expected)")
    return steps


def run(name, ranks, sig):
    directory = os.path.join(work, name)
    shutil.rmtree(directory, ignore_errors=True)
    os.makedirs(directory)
    out = os.path.join(directory, "results")
    command = [hfpd, scene, "--set", "Scene/Output directory = " + out]
    if ranks > 1:
        command = [mpiexec, "-np", str(ranks)] + command
    process = subprocess.Popen(command, cwd=directory, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True)
    statistics = os.path.join(out, "statistics.csv")
    wait_for_rows(statistics, 6, process)
    if ranks == 1:
        process.send_signal(sig)
    else:
        # The ranks are the processes running hfpd on this output folder.
        pids = [p for p in job_pids(hfpd, out) if p != process.pid]
        if len(pids) != ranks:
            failures.append(f"{name}: found {len(pids)} rank processes")
        for pid in pids:
            os.kill(pid, sig)
    stdout, stderr = process.communicate(timeout=120)
    stopped = [l for l in stdout.splitlines() if l.startswith("hfpd: stopped by")]
    if ranks == 1 and process.returncode != 5:
        failures.append(f"{name}: exit code {process.returncode}, not 5")
    if len(stopped) != 1:
        failures.append(f"{name}: {len(stopped)} 'stopped by' lines")
    if "Fluid-driven run:" not in stdout:
        failures.append(f"{name}: no summary")
    steps = check_csv(name, statistics)
    if any(f.startswith(name + ":") for f in failures):
        print(f"{name}: exit code {process.returncode}\nstdout:\n{stdout}\n"
              f"stderr:\n{stderr}")
    said = stopped[0].split(" (t =")[0] if stopped else "(nothing)"
    if stopped and "checkpoint written" not in stopped[0]:
        failures.append(f"{name}: no checkpoint written")
    print(f"{name}: {said}, checkpoint written; statistics.csv whole, "
          f"{'5 to 39' if 5 <= steps < 40 else steps} steps")
    # The checkpoint continues the run to its end, each step once.
    resumed = subprocess.run(command + ["--resume"], cwd=directory,
                             capture_output=True, text=True, timeout=120)
    with open(statistics) as f:
        rows = list(csv.reader(f))[1:]
    numbers = [int(float(r[0])) for r in rows]
    if resumed.returncode != 0 or numbers != list(range(1, 41)):
        failures.append(f"{name}: resumed with exit {resumed.returncode}, "
                        f"steps {numbers}\n{resumed.stderr}")
    print(f"{name}: --resume: exit {resumed.returncode}, steps 1 to "
          f"{numbers[-1] if numbers else '-'} each once")


run("sigterm_one_rank", 1, signal.SIGTERM)
run("sigint_one_rank", 1, signal.SIGINT)
run("sigterm_two_ranks", 2, signal.SIGTERM)
if failures:
    sys.exit("FAILED:\n" + "\n".join(failures))
print("all checks hold")
