"""Paper Ex. 1 figures and table from the runs of verify_consolidation.sh.

Usage: plot_consolidation.py RESULTS_DIR FIGURE_DIR TABLE_FILE
Reads RESULTS_DIR/consolidation_1d*/ (verification.csv, sample lines,
probes.csv) and the logs; writes consolidation_pressure.png,
consolidation_settlement.png and consolidation_early.png into FIGURE_DIR
and the error table into TABLE_FILE.
"""
import csv
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# Eqs. 4.1-4.2 (errata E6, E7) with the constants of physics.md section 4.
E, NU, ALPHA, K, MU_W, S, L, P0 = 1e8, 0.0, 0.5, 1e-12, 1e-3, 1 / 6.06e9, 10.0, 1e5
A = (1 + NU) * (1 - 2 * NU) / (E * (1 - NU))
B = A / (1 + A * ALPHA**2 / S)
V = (A - B) / (A * ALPHA)
C = K / ((A * ALPHA**2 + S) * MU_W)
TIMES = [20, 40, 60, 80, 100]
VARIANTS = [
    ("consolidation_1d", "theta = 1, FE pore force (prm)"),
    ("consolidation_1d_crank_nicolson", "theta = 0.5, FE pore force"),
    ("consolidation_1d_pd_pore_force", "theta = 1, PD pore force (paper)"),
    ("consolidation_1d_2ranks", "theta = 1, FE pore force, 2 ranks"),
]


def series(x, t, term):
    total = 0.0
    for m in range(100000):
        big_m = (2 * m + 1) * math.pi / 2
        decay = math.exp(-big_m * big_m * C * t / L**2)
        if decay < 1e-17:
            break
        total += term(m, big_m, x) * decay
    return total


def pressure(x, t):
    if t <= 0:
        return V if x > 0 else 0.0
    return 4 * V / math.pi * series(x, t, lambda m, M, x: math.sin(M * x / L) / (2 * m + 1))


def settlement(x, t):
    s = 1 - x / L
    if t <= 0:
        return B / A * s
    cos_sum = series(x, t, lambda m, M, x: math.cos(M * x / L) / (2 * m + 1) ** 2)
    c_m = (A - B) / V
    return c_m * V / A * (s - 8 / math.pi**2 * cos_sum) + B / A * s


def read_rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def profiles(run):
    """(x/L, p/P0, u/(aP0L)) along the axis at each time of TIMES."""
    out = []
    for k in range(len(TIMES)):
        rows = read_rows(os.path.join(run, f"sample_line_0_time_{k}.csv"))
        out.append(
            (
                [float(r["x"]) / L for r in rows],
                [float(r["pressure"]) / P0 for r in rows],
                [float(r["u_x"]) / (A * P0 * L) for r in rows],
            )
        )
    return out


def errors(run):
    """Worst |p/P0 - exact| and settlement relative error for t > 0."""
    worst_p = worst_u = 0.0
    for r in read_rows(os.path.join(run, "verification.csv")):
        if float(r["t"]) <= 0:
            continue
        if r["quantity"] == "p/P0":
            worst_p = max(worst_p, float(r["abs_error"]))
        elif float(r["x"]) == 0.0:
            worst_u = max(worst_u, abs(float(r["computed"]) / float(r["reference"]) - 1))
    return worst_p, worst_u


def wall_time(log):
    with open(log) as f:
        found = re.findall(r"Wall time: ([0-9.]+) s", f.read())
    return float(found[-1]) if found else float("nan")


def plot_profiles(results, figures, column, exact, ylabel, name):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), sharey=True)
    xs = [i / 200 for i in range(201)]
    for axis, (variant, label) in zip(axes, [VARIANTS[0], VARIANTS[2]]):
        data = profiles(os.path.join(results, variant))
        for k, t in enumerate(TIMES):
            line = axis.plot(xs, [exact(x * L, t) for x in xs], lw=1)[0]
            x, p, u = data[k]
            values = p if column == "p" else u
            axis.plot(x[::8], values[::8], "o", ms=3, color=line.get_color(), label=f"t = {t} s")
        axis.set_title(label, fontsize=10)
        axis.set_xlabel("x/L (from the loaded face)")
        axis.grid(alpha=0.3)
    axes[0].set_ylabel(ylabel)
    axes[0].legend(fontsize=8)
    fig.suptitle("Paper Ex. 1: lines Eqs. 4.1-4.2, dots hfpd (dx = 0.05 m, delta = 0.15 m, dt = 1 s)", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(figures, name), dpi=120)


def plot_early(results, figures):
    fig, axis = plt.subplots(figsize=(6.5, 4))
    ts = [i * 0.1 for i in range(1, 201)]
    axis.plot(ts, [pressure(0.5, t) for t in ts], "k-", lw=1, label="exact")
    for variant, label in VARIANTS[:3]:
        rows = read_rows(os.path.join(results, variant, "probes.csv"))
        key = [k for k in rows[0] if k.startswith("p(0.5")][0]
        axis.plot([float(r["time"]) for r in rows], [float(r[key]) / P0 for r in rows], ".-", ms=3, lw=0.7, label=label)
    axis.set_xlim(0, 20)
    # The PD pore force's undrained state (t = 0) lies far below; see the table.
    axis.set_ylim(-0.5, 2.5)
    axis.set_xlabel("t [s]")
    axis.set_ylabel("p/P0 at x = 0.05 L")
    axis.legend(fontsize=8)
    axis.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(figures, "consolidation_early.png"), dpi=120)


def main():
    results, figures, table = sys.argv[1:4]
    plot_profiles(results, figures, "p", pressure, "p/P0", "consolidation_pressure.png")
    plot_profiles(results, figures, "u", settlement, "u/(a P0 L)", "consolidation_settlement.png")
    plot_early(results, figures)
    lines = [
        "| run | worst abs. error p/P0 (t >= 20 s) | worst rel. error top settlement | wall time [s] |",
        "|---|---|---|---|",
    ]
    for variant, label in VARIANTS:
        run = os.path.join(results, variant)
        p, u = errors(run)
        lines.append(f"| {label} | {p:.4f} | {u:.4f} | {wall_time(os.path.join(results, variant + '.log')):.1f} |")
    lines += ["", "Per check time, theta = 1, FE pore force (verification.csv):", "",
              "| t [s] | max abs. error p/P0 | u(0)/(aP0L) hfpd | exact | rel. error |", "|---|---|---|---|---|"]
    rows = read_rows(os.path.join(results, VARIANTS[0][0], "verification.csv"))
    for t in sorted({float(r["t"]) for r in rows}):
        at = [r for r in rows if float(r["t"]) == t]
        p = max(float(r["abs_error"]) for r in at if r["quantity"] == "p/P0")
        u = [r for r in at if r["quantity"] != "p/P0" and float(r["x"]) == 0.0][0]
        cu, ru = float(u["computed"]), float(u["reference"])
        lines.append(f"| {t:g} | {p:.4f} | {cu:.4f} | {ru:.4f} | {abs(cu / ru - 1):.4f} |")
    with open(table, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
