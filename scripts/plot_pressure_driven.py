"""Paper Ex. 3: the notch opening against Sneddon, the initiation pressure
and the crack growth pictures, from the runs under RESULTS.

Reads verification.csv, statistics.csv and the VTU records of
pressure_driven_mesh1, pressure_driven_mesh2 and (if present)
pressure_driven_mesh1_seepage and the ADR comparison, and writes
FIGDIR/pressure_driven_opening.png, FIGDIR/pressure_driven_growth_mesh*.png
and a Markdown table.
Usage: python3 plot_pressure_driven.py RESULTS FIGDIR TABLE.md
"""
import csv
import math
import os
import sys
import xml.etree.ElementTree as ET

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import matplotlib.tri as mtri

sys.path.insert(0, os.path.dirname(__file__))
from plot_vtu_field import read_record  # noqa: E402
from pressure_driven_results import notch_exit_pressure  # noqa: E402

results, figdir, table = sys.argv[1:4]
E, nu, Gc, l_c = 210e9, 0.3, 2700.0, 0.05
E_prime = E / (1 - nu * nu)
griffith = math.sqrt(E_prime * Gc / (math.pi * l_c))
runs = [
    ("pressure_driven_mesh1", "mesh 1: dx = 10 mm, delta = 30 mm"),
    ("pressure_driven_mesh2", "mesh 2: dx = 5 mm, delta = 15 mm"),
    ("pressure_driven_mesh1_seepage", "mesh 1, paper's k_r = 1e-15 (seepage)"),
    ("pressure_driven_mesh1_newton", "mesh 1, one step to 30 MPa, Newton-AMG"),
    ("pressure_driven_mesh1_adr", "mesh 1, one step to 30 MPa, ADR"),
]


def rows(run, quantity):
    path = os.path.join(results, run, "verification.csv")
    if not os.path.exists(path):
        return []
    return [r for r in csv.DictReader(open(path)) if r["quantity"] == quantity]


def wall_time(run):
    path = os.path.join(results, run + ".log")
    if os.path.exists(path):
        for line in open(path):
            if line.startswith("Wall time:"):
                return float(line.split()[2])
    return float("nan")


fig, ax = plt.subplots(figsize=(6.5, 4.2))
xs = [l_c * (-1 + 2 * k / 200) for k in range(201)]
p_check = None
lines = ["| run | p [MPa] | centre half opening [m] | Sneddon [m] | max abs(u/u_S - 1), abs(x) <= 0.8 l_c | first bond breaks at p [MPa] | fracture zone beyond the notch at p [MPa] | wall time [s] |",
         "|---|---|---|---|---|---|---|---|"]


def propagation(run):
    """Crack pressure at which the fracture zone leaves the notch."""
    return notch_exit_pressure(os.path.join(results, run, "statistics.csv"),
                               0.01 if "mesh1" in run else 0.005, l_c)
for run, label in runs:
    opening = rows(run, "half_opening")
    if not opening:
        continue
    t0 = opening[0]["t"]
    opening = [r for r in opening if r["t"] == t0]
    x = [float(r["x"]) for r in opening]
    u = [float(r["computed"]) for r in opening]
    ref = [float(r["reference"]) for r in opening]
    centre = min(range(len(x)), key=lambda k: abs(x[k]))
    p = ref[centre] * E_prime / (2 * l_c)
    p_check = p
    worst = max(abs(u[k] / ref[k] - 1) for k in range(len(x))
                if abs(x[k]) <= 0.8 * l_c + 1e-9 and ref[k] > 0)
    init = rows(run, "initiation_pressure")
    init_text = f"{float(init[0]['computed']) / 1e6:.3f}" if init else "none"
    prop = propagation(run)
    prop_text = f"{prop / 1e6:.3f}" if prop else "none"
    lines.append(f"| {label} | {p / 1e6:.1f} | {u[centre]:.4e} | {ref[centre]:.4e} | "
                 f"{worst:.4f} | {init_text} | {prop_text} | {wall_time(run):.0f} |")
    style = "s--" if "adr" in run else "o-"
    ax.plot(x, u, style, ms=3, label=label)
if p_check:
    ax.plot(xs, [2 * p_check * l_c / E_prime * math.sqrt(max(0, 1 - (v / l_c) ** 2)) for v in xs],
            "k-", lw=1, label="Sneddon (Eq. 4.5)")
ax.set_xlabel("x [m]")
ax.set_ylabel("half opening [m]")
ax.set_title("Ex. 3: notch opening at p = 30 MPa")
ax.legend(fontsize=7)
fig.tight_layout()
os.makedirs(figdir, exist_ok=True)
fig.savefig(os.path.join(figdir, "pressure_driven_opening.png"), dpi=110)

lines.append("")
lines.append(f"Griffith pressure sqrt(E' Gc/(pi l_c)) = {griffith / 1e6:.2f} MPa; paper: 59.235 MPa.")


def records(run, base):
    """(time, pvtu path) of a .pvd record."""
    path = os.path.join(results, run, base + ".pvd")
    if not os.path.exists(path):
        return []
    return [(float(d.get("timestep")), os.path.join(results, run, d.get("file")))
            for d in ET.parse(path).getroot().iter("DataSet")]


# Damage and pressure at three instants from the first growth on, like the
# paper's Fig. 4_4.
for run, label in runs[:2]:
    init = rows(run, "initiation_pressure")
    if not init:
        continue
    t_init = float(init[0]["t"])
    nodes = [r for r in records(run, "pd_nodes") if r[0] >= t_init - 1e-9]
    fields = [r for r in records(run, "solution") if r[0] >= t_init - 1e-9]
    picks = [0, len(nodes) // 2, len(nodes) - 1] if len(nodes) >= 3 else list(range(len(nodes)))
    if not picks:
        continue
    fig, axes = plt.subplots(2, len(picks), figsize=(3.6 * len(picks), 6.4))
    if len(picks) == 1:
        axes = [[axes[0]], [axes[1]]]
    for c, k in enumerate(picks):
        t, path = nodes[k]
        x, y, d = read_record(path, "damage")
        a = axes[0][c]
        sc = a.scatter(x, y, c=d, s=1.5, cmap="inferno", vmin=0, vmax=0.6)
        a.set_title(f"damage, t = {t:.1f} s", fontsize=8)
        a.set_aspect("equal")
        fig.colorbar(sc, ax=a, fraction=0.046)
        t2, path2 = min(fields, key=lambda r: abs(r[0] - t))
        x, y, p = read_record(path2, "pressure")
        a = axes[1][c]
        cs = a.tricontourf(mtri.Triangulation(x, y), [v / 1e6 for v in p], levels=30, cmap="viridis")
        a.set_title(f"pressure [MPa], t = {t2:.1f} s", fontsize=8)
        a.set_aspect("equal")
        fig.colorbar(cs, ax=a, fraction=0.046)
    fig.suptitle(f"Ex. 3, {label}: after initiation at t = {t_init:.0f} s")
    fig.tight_layout()
    fig.savefig(os.path.join(figdir, f"pressure_driven_growth_{run.split('_')[-1]}.png"), dpi=100)

# Tip positions at the end (symmetry).
for run, label in runs[:3]:
    path = os.path.join(results, run, "statistics.csv")
    if not os.path.exists(path):
        continue
    last = list(csv.DictReader(open(path)))[-1]
    lo, hi = float(last["fracture_zone_x_min"]), float(last["fracture_zone_x_max"])
    lines.append(f"- {label}: fracture zone at the end x in [{lo:.3f}, {hi:.3f}] m "
                 f"(p = {float(last['crack_pressure']) / 1e6:.2f} MPa), left/right asymmetry {abs(hi + lo):.3f} m.")
open(table, "w").write("\n".join(lines) + "\n")
print("\n".join(lines))
