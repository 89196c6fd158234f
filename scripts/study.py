#!/usr/bin/python3
"""Accuracy against cost of one hfpd scene: run it at many settings, measure.

    python3 scripts/study.py SCENE.prm --knob NAME "Subsection/Entry" V1 V2 ...
        [--knob ...] [--mode grid|one-at-a-time] [--jobs N] [--ranks R]
        [--set "Subsection/Entry = TEMPLATE"] [--reference RUN|DIR]
        [--baseline RUN] [--measure QUANTITY] [--out DIR] [--title TEXT]

Each run is `hfpd SCENE.prm --set ...` (the knobs' values, then the --set
entries given here) into its own folder OUT/runs/NAME; a run that finished
before with the same overrides is reused, so a study grows by re-running it
with more values. The error of a run is taken from its verification.csv
where the scene writes one (an exact solution), otherwise against a
reference run (--reference, or the study's costliest run) on the quantities
its scene kind writes (QUANTITIES below). Writes OUT/study.csv,
OUT/study.md (a Markdown table, the Pareto front and the cheapest settings
for 1, 5 and 10 % error) and OUT/study.png (error against wall time,
log-log). doc/accuracy_cost.md has the usage and the tables it made.

Python 3 and Debian's matplotlib only (scripts/ensure_matplotlib.sh).
"""

import argparse
import concurrent.futures
import csv
import datetime
import itertools
import json
import math
import os
import platform
import re
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_HFPD = os.path.join(HERE, "..", "build", "hfpd")

# What a run is compared on when its scene has no exact solution: time
# series of statistics.csv columns and of every probe of probes.csv, per
# scene kind. The error of a quantity is max_t |q(t) - q_ref(t)| over
# max_t |q_ref(t)|, on the reference run's times within both runs' span.
QUANTITIES = {
    "flow only": ["p_max", "probes"],
    "consolidation": ["skeleton_volume_change", "probes"],
    "pressure driven": ["fracture_zone_x_min", "fracture_zone_x_max",
                        "probes"],
    "fluid driven": ["injection_pressure", "crack_mouth_opening",
                     "crack_length", "probes"],
}

ERROR_TARGETS = (0.01, 0.05, 0.10)


# ---------------------------------------------------------------------------
# The runs of a study


def parse_arguments(argv):
    parser = argparse.ArgumentParser(
        description=__doc__.split("\n\n")[0],
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="See doc/accuracy_cost.md for examples.")
    parser.add_argument("scene", help="the scene's .prm file")
    parser.add_argument(
        "--knob", nargs="+", action="append", default=[],
        metavar=("NAME", "PATH VALUE"),
        help="a knob: its short NAME (used in run names and in --set "
        "templates), the entry's PATH 'Subsection/Entry' ('-' for a knob "
        "that only --set templates use), and its values")
    parser.add_argument(
        "--mode", choices=["grid", "one-at-a-time"], default="grid",
        help="grid: every combination; one-at-a-time: the first value of "
        "each knob is the base, each other value is varied alone")
    parser.add_argument(
        "--skip", action="append", default=[], metavar="EXPRESSION",
        help="leave out the settings for which EXPRESSION (of the knobs' "
        "values as numbers, like a --set template's) is true, e.g. "
        "'tol > 0 and dt > 1e-3'")
    parser.add_argument(
        "--set", action="append", default=[], dest="extra",
        metavar="OVERRIDE",
        help="an override passed to every run, 'Subsection/Entry = value'; "
        "{expression} in the value is evaluated with the knobs' values as "
        "numbers (and math's functions), e.g. "
        "'Cracks/Initial cracks = 0, {(floor(0.25/dx)+0.5)*dx} : 1, "
        "{(floor(0.25/dx)+0.5)*dx}'")
    parser.add_argument("--jobs", type=int, default=1,
                        help="how many runs at once (default 1)")
    parser.add_argument("--ranks", type=int, default=1,
                        help="MPI ranks per run (default 1: no mpirun)")
    parser.add_argument(
        "--reference", default=None,
        help="the run to compare with, as 'name=value,name=value' or a "
        "run's folder (one with statistics.csv); given, it is used even "
        "where the scene has an exact solution (whose verification.csv "
        "is used otherwise); default the study's costliest run")
    parser.add_argument(
        "--baseline", default=None,
        help="the run of the paper's settings, 'name=value,...': the "
        "cheapest settings are given relative to its cost")
    parser.add_argument(
        "--norm", choices=["max", "l2"], default="max",
        help="against a reference run: the largest difference over the "
        "largest reference value (max, the default), or the root of the "
        "summed squares of the differences over that of the reference "
        "values (l2: kinder to a peak that comes a step early or late)")
    parser.add_argument(
        "--measure", default=None,
        help="the quantity whose error the table and the plot show "
        "(default the largest over all quantities)")
    parser.add_argument("--out", default=None,
                        help="study folder (default study-results/SCENE)")
    parser.add_argument("--title", default=None, help="the plot's title")
    parser.add_argument("--hfpd", default=DEFAULT_HFPD,
                        help="the hfpd executable (default build/hfpd)")
    parser.add_argument("--retry-failed", action="store_true",
                        help="run again the runs that failed before")
    parser.add_argument("--dry-run", action="store_true",
                        help="list the runs and their overrides, run none")
    args = parser.parse_args(argv)
    knobs = []
    for knob in args.knob:
        if len(knob) < 3:
            parser.error("--knob needs NAME, PATH and at least one value")
        if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*", knob[0]):
            parser.error(f"knob name '{knob[0]}' is not an identifier")
        knobs.append({"name": knob[0], "path": knob[1], "values": knob[2:]})
    if not knobs:
        parser.error("give at least one --knob")
    args.knobs = knobs
    if args.out is None:
        stem = os.path.splitext(os.path.basename(args.scene))[0]
        args.out = os.path.join("study-results", stem)
    return args


def settings_of(knobs, mode):
    """The studied settings, each a dict knob name -> value (a string)."""
    if mode == "grid":
        return [dict(zip([k["name"] for k in knobs], values))
                for values in itertools.product(*[k["values"]
                                                  for k in knobs])]
    base = {k["name"]: k["values"][0] for k in knobs}
    settings = [dict(base)]
    for knob in knobs:
        for value in knob["values"][1:]:
            if value != base[knob["name"]]:
                settings.append(dict(base, **{knob["name"]: value}))
    return settings


def run_name(setting):
    text = "_".join(f"{name}={value}" for name, value in setting.items())
    return re.sub(r"[^A-Za-z0-9_.=+-]", "-", text)


def as_number(text):
    try:
        return float(text)
    except ValueError:
        return text


def evaluate(expression, setting):
    """@p expression with the setting's knob values as numbers and math's
    functions."""
    names = {name: as_number(value) for name, value in setting.items()}
    namespace = {k: getattr(math, k) for k in dir(math)
                 if not k.startswith("_")}
    return eval(expression, {"__builtins__": {}, **namespace}, names)


def expand(template, setting):
    """A --set value with its {expressions} evaluated for this setting."""
    def value_of(match):
        value = evaluate(match.group(1), setting)
        return f"{value:.10g}" if isinstance(value, float) else str(value)

    return re.sub(r"\{([^{}]*)\}", value_of, template)


def studied_settings(args):
    """settings_of() without those a --skip leaves out."""
    return [s for s in settings_of(args.knobs, args.mode)
            if not any(evaluate(e, s) for e in args.skip)]


def overrides_of(args, setting, results):
    overrides = [f"{k['path']} = {setting[k['name']]}" for k in args.knobs
                 if k["path"] != "-"]
    overrides += [expand(extra, setting) for extra in args.extra]
    # Last, so that no --set moves a run's output elsewhere.
    overrides.append(f"Scene/Output directory = {results}")
    return overrides


def command_of(args, overrides):
    command = [os.path.abspath(args.hfpd), os.path.abspath(args.scene)]
    if args.ranks > 1:
        command = ["mpirun", "-np", str(args.ranks)] + command
    for override in overrides:
        command += ["--set", override]
    return command


# ---------------------------------------------------------------------------
# Running


def run_one(args, setting):
    """Run (or reuse) one setting; return its record (run.json)."""
    name = run_name(setting)
    folder = os.path.abspath(os.path.join(args.out, "runs", name))
    results = os.path.join(folder, "results")
    overrides = overrides_of(args, setting, results)
    record_file = os.path.join(folder, "run.json")
    if os.path.exists(record_file):
        with open(record_file) as f:
            record = json.load(f)
        same = (record.get("overrides") == overrides
                and record.get("scene") == os.path.abspath(args.scene)
                and record.get("ranks") == args.ranks)
        if same and (record["exit_code"] == 0 or not args.retry_failed):
            record["reused"] = True
            return record
    os.makedirs(folder, exist_ok=True)
    command = command_of(args, overrides)
    # Other work on the machine slows a run: the load is kept with it.
    load = os.getloadavg()[0]
    with open(os.path.join(folder, "stdout.txt"), "w") as out, \
            open(os.path.join(folder, "stderr.txt"), "w") as err:
        start = time.monotonic()
        process = subprocess.Popen(command, stdout=out, stderr=err,
                                   cwd=folder)
        # wait4 gives this child's own resource use (with mpirun: the
        # largest of its ranks), which getrusage(RUSAGE_CHILDREN) cannot
        # when several runs go at once.
        _, status, usage = os.wait4(process.pid, 0)
        wall = time.monotonic() - start
        process.returncode = os.waitstatus_to_exitcode(status)
    record = {
        "name": name,
        "setting": setting,
        "scene": os.path.abspath(args.scene),
        "ranks": args.ranks,
        "overrides": overrides,
        "command": command,
        "exit_code": process.returncode,
        "wall_time_s": wall,
        "cpu_time_s": usage.ru_utime + usage.ru_stime,
        "peak_memory_mib": usage.ru_maxrss / 1024.0,  # KiB on Linux
        "load_average_at_start": load,
        "finished": datetime.datetime.now().isoformat(timespec="seconds"),
    }
    with open(record_file, "w") as f:
        json.dump(record, f, indent=1)
    record["reused"] = False
    return record


def run_all(args, settings):
    records = []
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = [pool.submit(run_one, args, s) for s in settings]
        for future in concurrent.futures.as_completed(futures):
            record = future.result()
            how = "reused" if record["reused"] else "ran"
            status = ("ok" if record["exit_code"] == 0 else
                      f"FAILED (exit {record['exit_code']}, see "
                      f"{os.path.join(args.out, 'runs', record['name'])}"
                      "/stderr.txt)")
            print(f"  {how:6} {record['name']}: "
                  f"{record['wall_time_s']:.1f} s, "
                  f"{record['peak_memory_mib']:.0f} MiB, {status}",
                  flush=True)
            records.append(record)
    order = [run_name(s) for s in settings]
    return sorted(records, key=lambda r: order.index(r["name"]))


# ---------------------------------------------------------------------------
# Reading a run's results


def read_csv(path):
    """Columns of a CSV file as a dict name -> list of strings."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return {}
    header = [h.strip() for h in rows[0]]
    return {h: [row[i] for row in rows[1:] if len(row) > i]
            for i, h in enumerate(header)}


def scene_kind(results):
    """Scene/Kind from the run's used_parameters.prm."""
    path = os.path.join(results, "used_parameters.prm")
    subsection = []
    with open(path) as f:
        for line in f:
            line = line.split("#")[0].strip()
            if line.startswith("subsection "):
                subsection.append(line[len("subsection "):].strip())
            elif line == "end" and subsection:
                subsection.pop()
            elif subsection == ["Scene"] and re.match(r"set\s+Kind\s*=",
                                                      line):
                return line.split("=", 1)[1].strip()
    return None


def verification_errors(results):
    """Per quantity of verification.csv, its largest error. A dimensionless
    quantity (a '/' in its name: Ex. 2's P/P0, Ex. 1's p/P0) is scaled by
    the scene already, so its error is the largest abs_error, the scene's
    own measure; a dimensional one (Ex. 3's half opening [m], pressures
    [Pa]) is scaled here by its largest reference value."""
    path = os.path.join(results, "verification.csv")
    if not os.path.exists(path):
        return None
    columns = read_csv(path)
    errors = {}
    for quantity in sorted(set(columns.get("quantity", []))):
        rows = [i for i, q in enumerate(columns["quantity"]) if q == quantity]
        computed = [float(columns["computed"][i]) for i in rows]
        reference = [float(columns["reference"][i]) for i in rows]
        scale = 1.0 if "/" in quantity else \
            (max(abs(r) for r in reference) or 1.0)
        errors[quantity] = max(abs(c - r) for c, r in
                               zip(computed, reference)) / scale
    return errors


def time_series(results, kind):
    """The quantities of QUANTITIES[kind] as name -> (times, values)."""
    series = {}
    statistics = read_csv(os.path.join(results, "statistics.csv"))
    for quantity in QUANTITIES.get(kind, ["p_max", "probes"]):
        if quantity == "probes":
            path = os.path.join(results, "probes.csv")
            if not os.path.exists(path):
                continue
            probes = read_csv(path)
            times = [float(t) for t in probes.get("time", [])]
            for column, values in probes.items():
                if column != "time":
                    series[column] = (times, [float(v) for v in values])
        elif quantity in statistics:
            series[quantity] = ([float(t) for t in statistics["time"]],
                                [float(v) for v in statistics[quantity]])
    return series


def interpolate(times, values, t):
    """Piecewise linear; None outside [times[0], times[-1]]."""
    if not times or t < times[0] - 1e-12 * abs(t) or \
            t > times[-1] + 1e-12 * abs(t):
        return None
    lo, hi = 0, len(times) - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if times[mid] <= t:
            lo = mid
        else:
            hi = mid
    if times[hi] == times[lo]:
        return values[hi]
    w = min(max((t - times[lo]) / (times[hi] - times[lo]), 0.0), 1.0)
    return (1 - w) * values[lo] + w * values[hi]


def series_errors(series, reference, norm):
    errors = {}
    for quantity, (t_ref, v_ref) in reference.items():
        if quantity not in series:
            continue
        times, values = series[quantity]
        pairs = [(interpolate(times, values, t), v)
                 for t, v in zip(t_ref, v_ref)]
        pairs = [(a, b) for a, b in pairs if a is not None]
        if norm == "l2":
            scale = math.sqrt(sum(b * b for _, b in pairs))
            difference = math.sqrt(sum((a - b)**2 for a, b in pairs))
        else:
            scale = max((abs(b) for _, b in pairs), default=0.0)
            difference = max((abs(a - b) for a, b in pairs), default=0.0)
        if pairs and scale > 0:
            errors[quantity] = difference / scale
    return errors


def steps_of(results):
    statistics = read_csv(os.path.join(results, "statistics.csv"))
    steps = statistics.get("step", [])
    return int(float(steps[-1])) if steps else 0


def find_run(records, text, what):
    """The record named by 'name=value,...' (or None for a folder)."""
    if text is None:
        return None
    parts = [part.split("=", 1) for part in text.split(",")]
    if any(len(part) != 2 for part in parts):
        sys.exit(f"study.py: the {what} '{text}' is not 'name=value,...' "
                 "(nor a results folder)")
    wanted = {k.strip(): v.strip() for k, v in parts}
    for record in records:
        if all(record["setting"].get(k) == v for k, v in wanted.items()):
            return record
    sys.exit(f"study.py: the {what} '{text}' is not a run of this study")


def measure(args, records):
    """Fill in each record's errors; return the source of the errors."""
    finished = [r for r in records if r["exit_code"] == 0]
    for record in records:
        record["results"] = os.path.join(args.out, "runs", record["name"],
                                         "results")
        record["errors"] = {}
        record["steps"] = (steps_of(record["results"])
                           if record["exit_code"] == 0 else 0)
    if not finished:
        return "no finished run"
    exact = {r["name"]: verification_errors(r["results"]) for r in finished}
    if args.reference is None and all(e is not None for e in exact.values()):
        for record in finished:
            record["errors"] = exact[record["name"]]
        return "verification.csv (against the exact solution)"
    reference = None
    if args.reference and os.path.isdir(args.reference):
        reference_dir, label = args.reference, args.reference
    else:
        reference = find_run(finished, args.reference, "reference") or \
            max(finished, key=lambda r: r["wall_time_s"])
        reference_dir, label = reference["results"], reference["name"]
    kind = scene_kind(reference_dir)
    reference_series = time_series(reference_dir, kind)
    for record in finished:
        record["errors"] = series_errors(time_series(record["results"], kind),
                                         reference_series, args.norm)
    if reference is not None:
        # Its error is zero by definition: not a point of the trade.
        reference["errors"] = None
    return (f"the reference run {label} ({args.norm} norm over time; {kind}: "
            f"{', '.join(sorted(reference_series))})")


def error_of(args, record):
    errors = record.get("errors") or {}
    if args.measure:
        return errors.get(args.measure)
    return max(errors.values()) if errors else None


# ---------------------------------------------------------------------------
# Tables and plot


def pareto_front(points):
    """Names of the runs that no other run beats in both time and error."""
    front, best = set(), math.inf
    for name, cost, error in sorted(points, key=lambda p: (p[1], p[2])):
        if error < best:
            front.add(name)
            best = error
    return front


def machine():
    model = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    memory = ""
    try:
        with open("/proc/meminfo") as f:
            kib = int(f.readline().split()[1])
            memory = f", {kib / 2**20:.0f} GiB"
    except (OSError, ValueError, IndexError):
        pass
    return f"{model}, {os.cpu_count()} cores{memory}"


def load_range(records):
    loads = [r["load_average_at_start"] for r in records
             if "load_average_at_start" in r]
    if not loads:
        return ""
    return (f"; load average {min(loads):.1f} to {max(loads):.1f} at the "
            f"runs' start ({os.cpu_count()} cores)")


def format_error(error):
    return "-" if error is None else f"{error:.2e}"


def write_outputs(args, records, source):
    knobs = [k["name"] for k in args.knobs]
    quantities = sorted({q for r in records for q in r["errors"] or {}})
    points = [(r["name"], r["wall_time_s"], error_of(args, r))
              for r in records if error_of(args, r) is not None]
    front = pareto_front(points)
    measure_name = args.measure or (quantities[0] if len(quantities) == 1
                                    else "largest over the quantities")

    with open(os.path.join(args.out, "study.csv"), "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["run"] + knobs + ["exit_code", "steps", "wall_time_s",
                                           "cpu_time_s", "peak_memory_mib",
                                           "error", "pareto"] +
                        [f"error:{q}" for q in quantities])
        for r in records:
            error = error_of(args, r)
            writer.writerow(
                [r["name"]] + [r["setting"][k] for k in knobs] +
                [r["exit_code"], r["steps"], f"{r['wall_time_s']:.3f}",
                 f"{r['cpu_time_s']:.3f}", f"{r['peak_memory_mib']:.1f}",
                 "" if error is None else f"{error:.6e}",
                 int(r["name"] in front)] +
                [f"{r['errors'][q]:.6e}" if q in (r["errors"] or {}) else ""
                 for q in quantities])

    paths = ", ".join(f"{k['name']} = `{k['path']}`" if k["path"] != "-"
                      else f"{k['name']} (in the --set templates)"
                      for k in args.knobs)
    lines = [
        f"Scene `{args.scene}`; knobs {paths} ({args.mode}); "
        f"{args.ranks} rank(s) per run, {args.jobs} run(s) at once.",
        f"Machine: {machine()}; {datetime.date.today().isoformat()}"
        f"{load_range(records)}.",
        f"Error: {measure_name}, from {source}.",
    ]
    if args.extra:
        lines.append("Every run also: " +
                     "; ".join(f"`--set \"{e}\"`" for e in args.extra) + ".")
    lines += ["", "| " + " | ".join(knobs) +
              " | steps | wall time [s] | peak memory [MiB] | error | Pareto |",
              "|" + "---|" * (len(knobs) + 5)]
    for r in sorted(records, key=lambda r: r["wall_time_s"]):
        error = error_of(args, r)
        status = format_error(error) if r["exit_code"] == 0 else \
            f"failed (exit {r['exit_code']})"
        if r["errors"] is None:
            status = "reference"
        lines.append("| " + " | ".join(r["setting"][k] for k in knobs) +
                     f" | {r['steps']} | {r['wall_time_s']:.1f} | "
                     f"{r['peak_memory_mib']:.0f} | {status} | "
                     f"{'*' if r['name'] in front else ''} |")
    baseline = find_run(records, args.baseline, "baseline")
    lines += ["", "Cheapest settings found:", ""]
    for target in ERROR_TARGETS:
        meeting = [p for p in points if p[2] <= target]
        if not meeting:
            lines.append(f"- error <= {target:.0%}: none of these runs")
            continue
        name, cost, error = min(meeting, key=lambda p: p[1])
        setting = next(r["setting"] for r in records if r["name"] == name)
        text = ", ".join(f"{k} = {setting[k]}" for k in knobs)
        relative = ""
        if baseline is not None and baseline["wall_time_s"] > 0:
            relative = (f", {cost / baseline['wall_time_s']:.2f} x the "
                        f"baseline's {baseline['wall_time_s']:.1f} s")
        lines.append(f"- error <= {target:.0%}: {text} "
                     f"(error {error:.2e}, {cost:.1f} s{relative})")
    table = "\n".join(lines) + "\n"
    with open(os.path.join(args.out, "study.md"), "w") as f:
        f.write(table)
    plot(args, records, points, front, measure_name)
    return table


def plot(args, records, points, front, measure_name):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("study.py: no matplotlib (bash scripts/ensure_matplotlib.sh): "
              "no plot", file=sys.stderr)
        return
    usable = [p for p in points if p[1] > 0 and p[2] > 0]
    if not usable:
        return
    figure, axes = plt.subplots(figsize=(7, 5))
    others = [p for p in usable if p[0] not in front]
    on_front = sorted((p for p in usable if p[0] in front),
                      key=lambda p: p[1])
    axes.loglog([p[1] for p in others], [p[2] for p in others], "o",
                color="0.6", label="run")
    axes.loglog([p[1] for p in on_front], [p[2] for p in on_front], "o-",
                color="C3", drawstyle="steps-post", label="Pareto front")
    # Only the front is labelled: the other runs' names would overlap; the
    # table has them all. One knob at a time, a run is named by what it
    # changes from the base.
    settings = {r["name"]: r["setting"] for r in records}
    base = settings_of(args.knobs, args.mode)[0]

    def label(name):
        setting = settings[name]
        if args.mode == "one-at-a-time":
            changed = [f"{k}={v}" for k, v in setting.items() if base[k] != v]
            return ", ".join(changed) or "base"
        return ", ".join(f"{k}={v}" for k, v in setting.items())

    for name, cost, error in on_front:
        axes.annotate(label(name), (cost, error), textcoords="offset points",
                      xytext=(5, 3), fontsize=7, color="C3")
    for target in ERROR_TARGETS:
        axes.axhline(target, color="0.85", linewidth=0.8, zorder=0)
    axes.set_xlabel(f"wall time [s] ({args.ranks} rank(s))")
    axes.set_ylabel(f"error ({measure_name})")
    axes.set_title(args.title or os.path.basename(args.scene), fontsize=9)
    axes.grid(True, which="both", linewidth=0.3)
    axes.legend()
    figure.tight_layout()
    figure.savefig(os.path.join(args.out, "study.png"), dpi=130)
    plt.close(figure)


def main(argv=None):
    args = parse_arguments(argv)
    settings = studied_settings(args)
    if args.dry_run:
        for setting in settings:
            print(run_name(setting))
            for override in overrides_of(args, setting, "RESULTS"):
                print(f"  --set \"{override}\"")
        return 0
    if not os.path.isfile(args.hfpd):
        sys.exit(f"study.py: no hfpd at {args.hfpd} (build it, or --hfpd)")
    os.makedirs(args.out, exist_ok=True)
    print(f"study.py: {len(settings)} runs of {args.scene} into {args.out}",
          flush=True)
    records = run_all(args, settings)
    source = measure(args, records)
    print(write_outputs(args, records, source), end="")
    print(f"study.py: wrote {args.out}/study.csv, study.md, study.png")
    return 0 if all(r["exit_code"] == 0 for r in records) else 1


if __name__ == "__main__":
    sys.exit(main())
