"""Paper Ex. 2: P/P0 along the crack, computed against Eq. 4.3.

Reads verification.csv of the coarse, fine and fine-theta-1 runs under
RESULTS, plots the profiles and writes a Markdown error table.
Usage: python3 plot_single_crack.py RESULTS FIGURE.png TABLE.md
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

results, figure, table = sys.argv[1:4]
runs = [
    ("single_crack_diffusion_coarse", "coarse: dx = 10 mm, delta = 30 mm, theta = 0.5"),
    ("single_crack_diffusion_fine", "fine: dx = 5 mm, delta = 15 mm, theta = 0.5"),
    ("single_crack_diffusion_fine_theta1", "fine, theta = 1"),
    ("single_crack_diffusion_fine_lumped", "fine, theta = 0.5, lumped storage"),
]
L = 1.0
D = 2.2e9 * (3e-5) ** 2 / 12 / 1e-3


def exact(x_over_L, T):
    zeta = 1 - x_over_L
    s = 0.0
    for n in range(400):
        k = 2 * n + 1
        s += math.exp(-k * k * T * math.pi ** 2 / 4) * math.cos(k * math.pi * zeta / 2) * (-1) ** (n + 1) / k
    return 1 + 4 / math.pi * s


wall = {}
path = os.path.join(results, "single_crack_wall_times.txt")
if os.path.exists(path):
    for line in open(path):
        name, seconds = line.split()
        wall[name] = seconds

data = {}
for name, _ in runs:
    rows = list(csv.DictReader(open(os.path.join(results, name, "verification.csv"))))
    by_time = {}
    for r in rows:
        by_time.setdefault(float(r["t"]), []).append(r)
    data[name] = by_time

fig, axes = plt.subplots(2, 2, figsize=(10, 7.5), sharex=True, sharey=True)
times = sorted(data[runs[1][0]].keys())
xs = [i / 200 for i in range(201)]
markers = {"single_crack_diffusion_coarse": "s", "single_crack_diffusion_fine": "o",
           "single_crack_diffusion_fine_theta1": "x", "single_crack_diffusion_fine_lumped": "+"}
for ax, t in zip(axes.flat, times):
    T = D * t / L ** 2
    ax.plot(xs, [exact(x, T) for x in xs], "k-", label="exact (Eq. 4.3)")
    for name, label in runs:
        rows = data[name][min(data[name].keys(), key=lambda s: abs(s - t))]
        ax.plot([float(r["x"]) / L for r in rows], [float(r["computed"]) for r in rows],
                markers[name], mfc="none", label=label)
    ax.set_title(f"T_d = {T:.2f}")
    ax.grid(alpha=0.3)
for ax in axes[1]:
    ax.set_xlabel("x / L")
for ax in axes[:, 0]:
    ax.set_ylabel("P / P0")
axes[0, 0].legend(fontsize=8)
fig.suptitle("Paper Ex. 2: pressure along a single crack, hfpd against Eq. 4.3")
fig.tight_layout()
fig.savefig(figure, dpi=110)

with open(table, "w") as out:
    out.write("| run | " + " | ".join(f"T_d = {D * t / L ** 2:.1f}" for t in times) +
              " | worst | min p/P0 over the run | wall time [s] |\n")
    out.write("|---" * (len(times) + 4) + "|\n")
    for name, label in runs:
        errors = []
        for t in times:
            rows = data[name][min(data[name].keys(), key=lambda s: abs(s - t))]
            errors.append(max(float(r["abs_error"]) for r in rows))
        stats = list(csv.DictReader(open(os.path.join(results, name, "statistics.csv"))))
        p_min = min(float(r["p_min"]) for r in stats) / 9.5e6
        out.write(f"| {label} | " + " | ".join(f"{e:.4f}" for e in errors) +
                  f" | {max(errors):.4f} | {p_min:.3f} | {wall.get(name, '-')} |\n")
print(open(table).read())
