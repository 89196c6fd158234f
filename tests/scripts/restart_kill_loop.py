#!/usr/bin/env python3
"""A run killed again and again always resumes (doc/user_guide.md).

    restart_kill_loop.py SOURCE_DIR HFPD WORK_DIR MPIEXEC [SEED]

The small fluid-driven scene (40 steps) with a checkpoint every 2 steps,
on 1 rank and on 2: started with --resume, killed with SIGKILL (every
rank) at a random moment, 20 times (a run that ends before its kill is
started again from nothing), then resumed to its end. After every
kill each CSV file must be whole (ending in a newline, every row as many
fields as the header); at the end statistics.csv, probes.csv and the
summary must be those of the uninterrupted run, bit for bit. The random
moments come from SEED (printed; the time of day if not given), so that a
failure can be repeated.
"""
import csv
import os
import random
import shutil
import subprocess
import sys
import time

from kill_job import kill_job

source, hfpd, work, mpiexec = sys.argv[1:5]
seed = int(sys.argv[5]) if len(sys.argv) > 5 else int(time.time())
rng = random.Random(seed)
scene = os.path.join(source, "tests", "scenes", "fluid_driven_small.prm")
kills = 20
failures = []
print(f"seed {seed}")


def command(out, ranks, resume):
    c = [hfpd, scene, "--set", "Scene/Output directory = " + out,
         "--set", "Output/Checkpoint interval = 2 steps"]
    c += ["--resume"] if resume else []
    return ([mpiexec, "-np", str(ranks)] + c) if ranks > 1 else c


def whole(out):
    """The CSV files that are not whole."""
    bad = []
    for name in ("statistics.csv", "probes.csv"):
        path = os.path.join(out, name)
        if not os.path.exists(path):
            continue
        with open(path) as f:
            text = f.read()
        rows = list(csv.reader(text.splitlines()))
        if text and (not text.endswith("\n") or
                     len({len(r) for r in rows}) != 1):
            bad.append(name)
    return bad


def contents(out):
    result = []
    for name in ("statistics.csv", "probes.csv"):
        with open(os.path.join(out, name), "rb") as f:
            result.append(f.read())
    return result


def summary(stdout):
    return [l for l in stdout.splitlines() if not l.startswith("hfpd: ")]


for ranks in (1, 2):
    ref = os.path.join(work, f"uninterrupted_{ranks}")
    shutil.rmtree(ref, ignore_errors=True)
    start = time.time()
    p = subprocess.Popen(command(ref, ranks, False), stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True)
    statistics = os.path.join(ref, "statistics.csv")
    while p.poll() is None and not (os.path.exists(statistics) and
                                    open(statistics).read().count("\n") > 1):
        time.sleep(0.005)
    startup = time.time() - start
    stdout, _ = p.communicate(timeout=600)
    step_time = (time.time() - start - startup) / 40
    out = os.path.join(work, f"killed_{ranks}")
    shutil.rmtree(out, ignore_errors=True)
    rows_at_kill = []
    k = 0
    while len(rows_at_kill) < kills:
        p = subprocess.Popen(command(out, ranks, True),
                             stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL)
        # From before the first step to a few steps in (the checkpoints'
        # restarts cost time too), so that the kills land all over the run;
        # one that comes after its end starts it again.
        time.sleep(rng.uniform(0.5 * startup, startup + 6 * step_time))
        if p.poll() is not None:
            shutil.rmtree(out, ignore_errors=True)
            continue
        k += 1
        kill_job(p, hfpd, out)
        bad = whole(out)
        if bad:
            failures.append(f"{ranks} rank(s), kill {k}: {bad} not whole")
        try:
            with open(os.path.join(out, "statistics.csv")) as f:
                rows_at_kill.append(f.read().count("\n") - 1)
        except FileNotFoundError:
            rows_at_kill.append(-1)
    last = subprocess.run(command(out, ranks, True), capture_output=True,
                          text=True, timeout=600)
    same = (last.returncode == 0 and contents(out) == contents(ref) and
            summary(last.stdout) == summary(stdout))
    print(f"{ranks} rank(s): {kills} kills, statistics.csv rows after each: "
          f"{rows_at_kill}; whole after every kill: "
          f"{'yes' if not any(f.startswith(str(ranks)) for f in failures) else 'NO'}; "
          f"resumed to the end: {'bitwise the uninterrupted run' if same else 'DIFFERENT'}")
    if not same:
        failures.append(f"{ranks} rank(s): exit {last.returncode}, "
                        f"results differ\n{last.stdout}\n{last.stderr}")

if failures:
    sys.exit("FAILED:\n" + "\n".join(failures))
print("all checks hold")
