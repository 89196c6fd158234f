#!/usr/bin/env python3
"""Checkpoint and resume (doc/user_guide.md, "Checkpoints and --resume").

    restart.py SOURCE_DIR HFPD WORK_DIR MPIEXEC

For one small scene of every scene kind (and a 3D one), on 1 and on 2
ranks: a run with
'Output/Checkpoint interval' to its end, and the same run killed with
SIGKILL once some rows are in statistics.csv and resumed with --resume.
statistics.csv, probes.csv and verification.csv of the two must be the
same bytes, and the summaries the same text; where the uninterrupted run
does not repeat itself bit for bit (MUMPS on 2 ranks: two runs differ in
the last digits), every column must lie within 10 times the difference
between two uninterrupted runs (the killed run's rows before its
checkpoint count as one; plus 1e-9 of the column's largest value). Then a checkpoint written on
2 ranks resumed on 1 and one written on 1 resumed on 2: the summary must
be the uninterrupted run's (as the mpirun=2 tests compare them: numbers
within 1e-6 absolute or 1e-8 relative), and each column of statistics.csv
may differ from the uninterrupted 1-rank run's by at most 10 times (plus
1e-12) the largest difference between uninterrupted 1- and 2-rank runs:
the solvers' tolerance, not more. Last, a resume whose scene changed in
an entry that matters is refused (exit 2) and leaves the files alone,
one with a changed 'Output/Output interval' is accepted, and a run whose
'Time/End time' is moved later on --resume goes on to the longer run's
results.
"""
import csv
import os
import re
import shutil
import subprocess
import sys
import time

from kill_job import kill_job

source, hfpd, work, mpiexec = sys.argv[1:5]
failures = []


def scene_path(name):
    return os.path.join(source, "tests", "scenes", name + ".prm")


def command(scene, out, ranks, interval, extra=()):
    c = [hfpd, scene_path(scene), "--set", "Scene/Output directory = " + out,
         "--set", "Output/Checkpoint interval = " + interval] + list(extra)
    return ([mpiexec, "-np", str(ranks)] + c) if ranks > 1 else c


def n_rows(out):
    try:
        with open(os.path.join(out, "statistics.csv")) as f:
            return f.read().count("\n") - 1
    except FileNotFoundError:
        return -1


def run(scene, out, ranks, interval, extra=()):
    p = subprocess.run(command(scene, out, ranks, interval, extra),
                       capture_output=True, text=True, timeout=600)
    return p.returncode, p.stdout, p.stderr


def killed_run(scene, out, ranks, interval, rows):
    """Starts the run, SIGKILLs every rank once statistics.csv has @p rows
    rows; returns whether it was killed before its end."""
    p = subprocess.Popen(command(scene, out, ranks, interval),
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    while n_rows(out) < rows and p.poll() is None:
        time.sleep(0.002)
    if p.poll() is not None:
        return False
    kill_job(p, hfpd, out)
    return True


def files(out):
    result = {}
    for name in ("statistics.csv", "probes.csv", "verification.csv"):
        path = os.path.join(out, name)
        if os.path.exists(path):
            with open(path, "rb") as f:
                result[name] = f.read()
    return result


def summary(stdout):
    # An adaptive run's rejections are printed as they happen: those before
    # the checkpoint are the killed run's (statistics.csv's rejected_steps
    # counts them in both).
    return "\n".join(l for l in stdout.splitlines()
                     if not l.startswith("hfpd: resumed from")
                     and not re.match(r"step \d+ \(t = .*\): rejected, ", l))


def numbers_agree(a, b):
    """numdiff -a 1e-6 -r 1e-8 on whitespace-separated fields."""
    ta, tb = a.split(), b.split()
    if len(ta) != len(tb):
        return False
    for x, y in zip(ta, tb):
        if x == y:
            continue
        try:
            fx, fy = float(x.strip(",;()%")), float(y.strip(",;()%"))
        except ValueError:
            return False
        if abs(fx - fy) > 1e-6 and abs(fx - fy) > 1e-8 * max(abs(fx), abs(fy)):
            return False
    return True


def column_differences(a_out, b_out, before_step=None):
    """Largest difference of each column of statistics.csv; with
    @p before_step, over the rows of the steps before it only."""
    with open(os.path.join(a_out, "statistics.csv")) as f:
        a = list(csv.reader(f))
    with open(os.path.join(b_out, "statistics.csv")) as f:
        b = list(csv.reader(f))
    if before_step is not None:
        a = a[:1] + [r for r in a[1:] if int(r[0]) < before_step]
        b = b[:1] + [r for r in b[1:] if int(r[0]) < before_step]
    if len(a) != len(b) or a[0] != b[0]:
        return None
    worst = {h: 0.0 for h in a[0]}
    for ra, rb in zip(a[1:], b[1:]):
        for h, x, y in zip(a[0], ra, rb):
            worst[h] = max(worst[h], abs(float(x) - float(y)))
    return worst


def column_scales(out):
    with open(os.path.join(out, "statistics.csv")) as f:
        rows = list(csv.reader(f))
    return {h: max(abs(float(r[k])) for r in rows[1:])
            for k, h in enumerate(rows[0])}


def directory(name):
    d = os.path.join(work, name)
    shutil.rmtree(d, ignore_errors=True)
    return d


# (scene, kind, checkpoint interval, rows before the kill)
cases = [("fluid_driven_small", "fluid driven, fixed stress", "5 steps", 17),
         ("fluid_driven_small_monolithic", "fluid driven, monolithic",
          "5 steps", 17),
         ("kgd_small_growth", "fluid driven, PD zone growth, KGD check",
          "10 steps", 25),
         ("griffith_tension_small", "pressure driven, bonds breaking",
          "3 steps", 8),
         ("mandel_small", "consolidation, force plate, Mandel check",
          "10 steps", 25),
         ("consolidation_small_hybrid", "consolidation, hybrid solid",
          "5 steps", 12),
         ("single_crack_diffusion_small", "flow only, crack",
          "25 steps", 60),
         ("flow_3d_small", "flow only, 3D, crack", "10 steps", 25),
         ("penny_injection_small_cut",
          "fluid driven, 3D, cut cells' whole content", "1 steps", 2),
         ("adaptive_initiation_small",
          "pressure driven, adaptive steps, rejections", "3 steps", 7)]

print("same ranks: uninterrupted against killed and resumed")
for scene, kind, interval, rows in cases:
    for ranks in (1, 2):
        name = f"{scene}_{ranks}"
        ref = directory(name + "_uninterrupted")
        start = time.time()
        rc, ref_stdout, err = run(scene, ref, ranks, interval)
        wall = time.time() - start
        if rc != 0:
            failures.append(f"{name}: uninterrupted run exit {rc}: {err}")
            continue
        out = directory(name + "_resumed")
        killed = False
        for attempt_rows in (rows, rows // 2, 2):
            shutil.rmtree(out, ignore_errors=True)
            if killed_run(scene, out, ranks, interval, attempt_rows):
                killed = True
                break
        at = n_rows(out)
        rc, stdout, err = run(scene, out, ranks, interval, ["--resume"])
        resumed = re.search(r"resumed from .* at step (\d+)", stdout)
        same_files = files(ref) == files(out)
        same_summary = summary(stdout) == summary(ref_stdout)
        verdict = "bitwise the same"
        if not same_files:
            # A run that does not repeat itself bit for bit (MUMPS on 2
            # ranks) is held to what it repeats: 10 times the difference
            # between two uninterrupted runs, plus 1e-9 of the column.
            # Two runs may agree by chance: the rows the killed run wrote
            # before its checkpoint are a second uninterrupted run, and up
            # to four more runs follow; the largest difference of each
            # column.
            noise = (column_differences(ref, out, int(resumed.group(1)))
                     if resumed else None)
            for attempt in range(4):
                if noise is not None and any(v > 0 for v in noise.values()):
                    break
                again = directory(f"{name}_again_{attempt}")
                run(scene, again, ranks, interval)
                more = column_differences(ref, again)
                noise = more if noise is None or more is None else {
                    h: max(noise[h], more[h]) for h in noise}
            diff = column_differences(ref, out)
            scale = column_scales(ref)
            repeats = noise is not None and all(v == 0 for v in noise.values())
            within = (noise is not None and diff is not None and not repeats
                      and all(diff[h] <= 10 * noise[h] + 1e-9 * scale[h]
                              for h in diff))
            same_files = within
            same_summary = numbers_agree(summary(stdout), summary(ref_stdout))
            verdict = ("within the run-to-run difference (not repeatable "
                       "bitwise)" if within else "DIFFERENT")
        ok = rc == 0 and killed and same_files and same_summary
        print(f"  {kind:44s} {ranks} rank(s): killed at {at:3d} rows, resumed "
              f"from step {resumed.group(1) if resumed else '-':>3s}: "
              f"{verdict if ok else 'DIFFERENT'} ({wall:.1f} s)")
        if not ok:
            failures.append(f"{name}: exit {rc}, killed {killed}, files "
                            f"{same_files}, summary {same_summary}\n{err}")

print("another rank count: a checkpoint of N ranks resumed on M")
for scene, kind, interval, rows in cases[:2] + cases[4:5]:
    one = os.path.join(work, scene + "_1_uninterrupted")
    two = os.path.join(work, scene + "_2_uninterrupted")
    base = column_differences(one, two)
    ref_stdout = run(scene, directory(scene + "_summary"), 1, interval)[1]
    for first, then in ((2, 1), (1, 2)):
        out = directory(f"{scene}_{first}_to_{then}")
        killed = killed_run(scene, out, first, interval, rows)
        rc, stdout, err = run(scene, out, then, interval, ["--resume"])
        resumed = re.search(r"resumed from .* at step (\d+)", stdout)
        diff = column_differences(one, out)
        worse = [h for h in diff or {}
                 if diff[h] > 10 * base[h] + 1e-12] if diff else ["rows"]
        agree = numbers_agree(summary(stdout), summary(ref_stdout))
        ok = rc == 0 and killed and resumed and agree and not worse
        p_col = "injection_pressure" if "injection_pressure" in base else "p_max"
        print(f"  {kind:44s} {first} -> {then} rank(s) from step "
              f"{resumed.group(1) if resumed else '-':>3s}: summary "
              f"{'agrees' if agree else 'DIFFERS'}, max |d {p_col}| "
              f"{diff[p_col] if diff else float('nan'):.2e} Pa (1 vs 2 "
              f"ranks: {base[p_col]:.2e}){'' if not worse else ', beyond: ' + ', '.join(worse)}")
        if not ok:
            failures.append(f"{scene} {first}->{then}: exit {rc}, killed "
                            f"{killed}, summary {agree}, columns {worse}\n"
                            f"{stdout}\n{err}")

print("a changed scene")
out = os.path.join(work, "fluid_driven_small_1_resumed")
before = files(out)
rc, stdout, err = run("fluid_driven_small", out, 1, "5 steps",
                      ["--resume", "--set", "Material/Young's modulus = 2e10"])
refused = rc == 2 and "Material/Young's modulus" in err and files(out) == before
print(f"  Young's modulus changed: exit {rc}, "
      f"{'refused naming the entry, files untouched' if refused else 'NOT refused'}")
if not refused:
    failures.append(f"changed modulus: exit {rc}\n{stdout}\n{err}")
rc, stdout, err = run("fluid_driven_small", out, 1, "5 steps",
                      ["--resume", "--set", "Output/Output interval = 3"])
accepted = rc == 0 and files(out) == before
print(f"  Output interval changed: exit {rc}, "
      f"{'accepted, the same results' if accepted else 'NOT accepted'}")
if not accepted:
    failures.append(f"changed output interval: exit {rc}\n{stdout}\n{err}")

# A run to 0.06 s whose end is moved to 0.08 s on --resume: it goes on from
# its last checkpoint (at its end) to the uninterrupted run's results.
out = directory("fluid_driven_small_extended")
run("fluid_driven_small", out, 1, "5 steps", ["--set", "Time/End time = 0.06"])
rc, stdout, err = run("fluid_driven_small", out, 1, "5 steps", ["--resume"])
ref = os.path.join(work, "fluid_driven_small_1_uninterrupted")
diff = column_differences(ref, out)
scale = column_scales(ref)
extended = (rc == 0 and diff is not None and
            all(diff[h] <= 1e-9 * scale[h] for h in diff))
print(f"  End time 0.06 s, then 0.08 s on --resume: exit {rc}, "
      f"{'the uninterrupted results (to 1e-9 of each column)' if extended else 'DIFFERENT'}")
if not extended:
    failures.append(f"extended end time: exit {rc}, {diff}\n{stdout}\n{err}")

if failures:
    sys.exit("FAILED:\n" + "\n".join(failures))
print("all checks hold")
