#!/usr/bin/env python3
"""The first-break loads of scripts/verify_initiation_convergence.sh: a
table, the extrapolation of the m = 3 series to dx = delta -> 0, and a
plot.

    initiation_convergence.py RESULTS_DIR FIGURE.png TABLE.md

The extrapolation fits p(h) = p0 + C h^a to the four m = 3 runs (h = dx,
least squares over a, then p0 and C linear), and states as its
uncertainty the spread of the three-point Richardson estimates (the three
coarsest and the three finest runs) around p0. Griffith's
sqrt(E' Gc/(pi l_c)) = 62.98 MPa is the target for both loadings (the
1 m plate raises K by 0.6 % under the remote stress: 62.60 MPa).
"""
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

results, figure, table = sys.argv[1:4]
griffith = 62.98
l_c = 0.05
runs = [("m3", 0.01, 3), ("m3", 0.005, 3), ("m3", 0.0025, 3),
        ("m3", 0.00125, 3), ("d20", 0.01, 2), ("d20", 0.005, 4),
        ("d20", 0.004, 5), ("d20", 0.0025, 8)]


def read(load, series, dx):
    name = f"{load}_{series}_d{dx * 1000:g}"
    path = os.path.join(results, name + ".log")
    if not os.path.exists(path):
        return None
    text = open(path).read()
    p = re.search(r"first bond breaks at ([0-9.]+) MPa", text)
    wall = re.search(r"^wall ([0-9.]+)", text, re.M)
    memory = re.search(r"Peak memory \(sum over ranks\): ([0-9.]+) MiB", text)
    if not p:
        return None
    return {"p": float(p.group(1)), "wall": float(wall.group(1)) if wall else
            float("nan"), "memory": float(memory.group(1)) / 1024 if memory
            else float("nan")}


def richardson(p1, p2, p3):
    """p0 and the order from three runs at h, h/2, h/4."""
    a = math.log2((p1 - p2) / (p2 - p3))
    return p3 - (p2 - p3) / (2 ** a - 1), a


def fit(h, p):
    """Least squares p = p0 + C h^a: the best a on a grid, p0 and C linear."""
    best = None
    for k in range(50, 3001):
        a = k / 1000
        x = [v ** a for v in h]
        n = len(x)
        sx, sy = sum(x), sum(p)
        sxx = sum(v * v for v in x)
        sxy = sum(u * v for u, v in zip(x, p))
        C = (n * sxy - sx * sy) / (n * sxx - sx * sx)
        p0 = (sy - C * sx) / n
        r = sum((p0 + C * u - v) ** 2 for u, v in zip(x, p))
        if best is None or r < best[0]:
            best = (r, p0, C, a)
    return best[1], best[2], best[3], math.sqrt(best[0] / len(h))


rows = []
data = {}
for load in ("pressure", "remote"):
    for series, dx, m in runs:
        r = read(load, series, dx)
        data[(load, series, dx)] = r
        if r:
            nodes = (round(1 / dx) + 1) * (round(1 / dx) + 2)
            rows.append(f"| {load} | {series} | {dx * 1000:g} | {m} | "
                        f"{m * dx / l_c:.3f} | {nodes} | {r['p']:.2f} | "
                        f"{r['p'] / griffith:.3f} | {r['wall']:.1f} | "
                        f"{r['memory']:.1f} |")

lines = ["| load | series | dx [mm] | m | delta/l_c | nodes | first break "
         "[MPa] | / Griffith | wall [s], 2 ranks | peak memory [GiB] |",
         "|---|---|---|---|---|---|---|---|---|---|"] + rows + [""]
limits = {}
for load in ("pressure", "remote"):
    points = [(dx, data[(load, "m3", dx)]["p"]) for s, dx, m in runs
              if s == "m3" and data[(load, "m3", dx)]]
    if len(points) < 4:
        continue
    h = [dx for dx, _ in points]
    p = [v for _, v in points]
    p0, C, a, rms = fit(h, p)
    coarse, a_coarse = richardson(*p[:3])
    fine, a_fine = richardson(*p[1:])
    spread = max(abs(coarse - p0), abs(fine - p0))
    limits[load] = (p0, spread, a)
    lines.append(
        f"- {load}: p(dx) = p0 + C dx^a over the m = 3 runs: p0 = {p0:.2f} "
        f"MPa = {p0 / griffith:.3f} x Griffith, a = {a:.2f} (rms "
        f"{rms:.2f} MPa); Richardson from the coarsest three {coarse:.2f} "
        f"MPa (a = {a_coarse:.2f}), the finest three {fine:.2f} MPa "
        f"(a = {a_fine:.2f}); uncertainty +- {spread:.2f} MPa "
        f"(+- {100 * spread / griffith:.1f} % of Griffith); within 5 % of "
        f"Griffith: {'yes' if abs(p0 / griffith - 1) + spread / griffith <= 0.05 else 'NO'}")
lines.append("")
lines.append(f"Griffith sqrt(E' Gc/(pi l_c)) = {griffith} MPa "
             "(the 1 m plate under the remote stress: 62.60 MPa).")
with open(table, "w") as f:
    f.write("\n".join(lines) + "\n")
print("\n".join(lines))

fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
for load, marker in (("pressure", "o"), ("remote", "s")):
    pts = [(m * dx / l_c, data[(load, "m3", dx)]["p"] / griffith)
           for s, dx, m in runs if s == "m3" and data[(load, "m3", dx)]]
    if pts:
        axes[0].plot(*zip(*pts), marker + "-", label=f"{load}, m = 3")
    if load in limits:
        p0, spread, a = limits[load]
        axes[0].errorbar([0], [p0 / griffith], yerr=[spread / griffith],
                         fmt=marker, capsize=4, color="k",
                         label=f"{load}: extrapolated, {p0 / griffith:.3f}")
    pts = [(dx * 1000, data[(load, "d20", dx)]["p"] / griffith)
           for s, dx, m in runs if s == "d20" and data[(load, "d20", dx)]]
    if pts:
        axes[1].plot(*zip(*pts), marker + "-", label=f"{load}, delta = 20 mm")
for ax in axes:
    ax.axhline(1, color="gray", lw=0.8)
    ax.axhspan(0.95, 1.05, color="gray", alpha=0.15)
    ax.set_ylabel("first-break load / Griffith")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
axes[0].set_xlabel("delta / l_c (dx = delta/3)")
axes[0].set_title("m = 3: dx and delta refined together")
axes[1].set_xlabel("dx [mm]")
axes[1].set_title("delta = 20 mm: dx refined (m = 2 ... 8)")
fig.tight_layout()
fig.savefig(figure, dpi=120)
