#!/usr/bin/env python3
"""Run one case of the extremes matrix and compare its summary.

A case file (NAME.case) has lines
  scene PATH                 the scene, relative to the source tree
  set SUBSECTION/ENTRY = V   an override (any number, in order)
  ranks N                    run on N ranks (default 1)
  expect run|stop|refuse     exit code 0, 3 (numerical error) or 2 (input)
  assert max|min|last|max_abs COLUMN <=|>=|< |> VALUE
                             a bound on a statistics.csv column
  assert message TEXT        hfpd's message contains TEXT
and '#' comments. The run must also leave no NaN or inf in any CSV file
(a stopped run included), and a stopped run's message must name the step
and the time. The summary (exit code, message, rows, the bounds and
whether they hold) goes to WORK/output and is compared with the reference
by numdiff as deal.II's tests are; the script exits nonzero when an
expectation fails or the summary differs.
"""
import argparse
import csv
import glob
import os
import re
import shutil
import subprocess
import sys

EXIT = {"run": 0, "refuse": 2, "stop": 3}


def parse_case(path):
    case = {"sets": [], "ranks": 1, "expect": "run", "asserts": []}
    for raw in open(path):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        word, _, rest = line.partition(" ")
        if word == "scene":
            case["scene"] = rest.strip()
        elif word == "set":
            case["sets"].append(rest.strip())
        elif word == "ranks":
            case["ranks"] = int(rest)
        elif word == "expect":
            case["expect"] = rest.strip()
        elif word == "assert":
            case["asserts"].append(rest.strip())
        else:
            sys.exit(f"{path}: unknown line '{line}'")
    return case


def read_statistics(work):
    files = glob.glob(os.path.join(work, "**", "statistics.csv"), recursive=True)
    if not files:
        return None
    with open(files[0]) as f:
        return list(csv.DictReader(f))


def non_finite_csv_values(work):
    bad = []
    for name in glob.glob(os.path.join(work, "**", "*.csv"), recursive=True):
        with open(name) as f:
            for number, row in enumerate(csv.reader(f), start=1):
                for value in row:
                    if re.fullmatch(r"[+-]?(nan|inf|infinity)", value.strip(), re.I):
                        bad.append(f"{os.path.relpath(name, work)} line {number}")
                        break
    return bad


def overview(rows):
    """What every run states: the time reached, the pressure's range, the
    worst fluid balance and, with a solid, the bonds broken and the nodes
    detached."""
    if not rows:
        return []
    column = lambda c: [float(r[c]) for r in rows]
    lines = [f"last time {float(rows[-1]['time']):.6e} s",
             f"p from {min(column('p_min')):.4e} to {max(column('p_max')):.4e} Pa",
             "worst |fluid balance error| "
             f"{max(abs(v) for v in column('mass_balance_error')):.2e}"]
    if "bonds_broken" in rows[0]:
        lines.append(f"bonds broken {sum(column('bonds_broken')):.0f}")
    if "frozen_nodes" in rows[0]:
        lines.append(f"detached nodes at the end {column('frozen_nodes')[-1]:.0f}")
    return lines


def check_bound(text, rows, message):
    """(description, holds) of one assertion."""
    if text.startswith("message "):
        wanted = text[len("message "):].strip().strip('"')
        return f"message contains '{wanted}'", wanted in message
    m = re.fullmatch(r"(max|min|last|max_abs) (\S+) (<=|>=|<|>) (\S+)", text)
    if not m:
        sys.exit(f"cannot read 'assert {text}'")
    how, column, op, value = m.groups()
    if not rows or column not in rows[0]:
        return f"{how} {column}: no such column", False
    values = [float(r[column]) for r in rows]
    x = {"max": max(values), "min": min(values), "last": values[-1],
         "max_abs": max(abs(v) for v in values)}[how]
    bound = float(value)
    holds = {"<=": x <= bound, ">=": x >= bound, "<": x < bound,
             ">": x > bound}[op]
    return f"{how} {column} = {x:.4e} {op} {bound:g}", holds


def main():
    a = argparse.ArgumentParser()
    for option in ("hfpd", "case", "source", "work", "reference", "numdiff",
                   "mpiexec"):
        a.add_argument("--" + option, required=True)
    args = a.parse_args()
    case = parse_case(args.case)

    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    command = [args.hfpd, os.path.join(args.source, case["scene"])]
    for s in case["sets"]:
        command += ["--set", s]
    if case["ranks"] > 1:
        command = [args.mpiexec, "-np", str(case["ranks"])] + command
    run = subprocess.run(command, cwd=args.work, capture_output=True, text=True)
    messages = [l for l in run.stderr.splitlines() if l.startswith("hfpd:")]
    message = "\n".join(messages)

    summary = [f"exit code {run.returncode} (expected "
               f"{EXIT[case['expect']]}: {case['expect']})"]
    failures = []
    if run.returncode != EXIT[case["expect"]]:
        failures.append("exit code")
        summary.append("stdout:\n" + run.stdout + "\nstderr:\n" + run.stderr)
    summary += messages
    if case["expect"] == "stop" and not re.search(r"step \d+ \(t = ", message):
        failures.append("the message does not name the step and the time")
    rows = read_statistics(args.work)
    if case["expect"] == "refuse":
        written = [p for p in glob.glob(os.path.join(args.work, "**"),
                                        recursive=True) if p != args.work + "/"]
        summary.append(f"files written: {len(written)}")
        if written:
            failures.append("a refused run wrote files")
    else:
        summary.append(f"statistics.csv: {len(rows) if rows else 0} rows")
        summary += overview(rows)
    bad = non_finite_csv_values(args.work)
    summary.append("every CSV value finite" if not bad else
                   "NaN or inf in " + ", ".join(bad[:5]))
    if bad:
        failures.append("NaN or inf written")
    for text in case["asserts"]:
        description, holds = check_bound(text, rows, message)
        summary.append(f"assert {description}: {'holds' if holds else 'FAILS'}")
        if not holds:
            failures.append(description)

    output = os.path.join(args.work, "output")
    with open(output, "w") as f:
        f.write("\n".join(summary) + "\n")
    print("\n".join(summary))
    if failures:
        sys.exit("FAILED: " + "; ".join(failures))
    if not os.path.exists(args.reference):
        sys.exit(f"no reference {args.reference}")
    diff = subprocess.run([args.numdiff, "-q", "-a", "1e-6", "-r", "1e-8", "-s",
                           " \t\n=,:;<>[](){}^", output, args.reference])
    if diff.returncode != 0:
        subprocess.run([args.numdiff, "-a", "1e-6", "-r", "1e-8", "-s",
                        " \t\n=,:;<>[](){}^", output, args.reference])
        sys.exit("the summary differs from the reference")


if __name__ == "__main__":
    main()
