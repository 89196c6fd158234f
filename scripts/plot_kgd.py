"""KGD (paper Ex. 4): half-length, CMOD and injection pressure against time
from statistics.csv of one or more runs, with the viscosity-dominated
solution for an impermeable rock (the formulas of the 'kgd' check,
source/verification/kgd_check.cc), in the manner of the paper's Figs.
4_5_1-3.

Usage: python3 scripts/plot_kgd.py FIGURE_DIR RUN_DIR [RUN_DIR ...]
"""
import csv
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def parameters(run):
    """E', mu' and Q0 from the run's used_parameters.prm."""
    text = open(os.path.join(run, "used_parameters.prm")).read()

    def entry(name):
        return float(re.search(r"set " + re.escape(name) + r"\s*=\s*(\S+)",
                               text).group(1))
    E, nu = entry("Young's modulus E"), entry("Poisson's ratio nu")
    rate = re.search(r"set Rates\s*=\s*(\S+)", text).group(1)
    return E / (1 - nu * nu), 12 * entry("Fluid viscosity mu_w"), float(rate)


def main():
    figures, runs = sys.argv[1], sys.argv[2:]
    os.makedirs(figures, exist_ok=True)
    panels = [("half_length", "half-length l [m]"),
              ("crack_mouth_opening", "CMOD [m]"),
              ("injection_pressure", "injection pressure [MPa]")]
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.2))
    for run in runs:
        rows = list(csv.DictReader(open(os.path.join(run, "statistics.csv"))))
        t = [float(r["time"]) for r in rows]
        values = {
            "half_length": [0.5 * (float(r["crack_x_max"]) -
                                   float(r["crack_x_min"])) for r in rows],
            "crack_mouth_opening": [float(r["crack_mouth_opening"])
                                    for r in rows],
            "injection_pressure": [1e-6 * float(r["injection_pressure"])
                                   for r in rows]}
        label = os.path.basename(run.rstrip("/"))
        for ax, (key, _) in zip(axes, panels):
            ax.plot(t, values[key], lw=1, label="hfpd " + label)
    Ep, mup, Q0 = parameters(runs[0])
    ts = [0.05 * k for k in range(1, 201)]
    exact = {
        "half_length": [0.6152 * (Ep * Q0**3 * s**4 / mup)**(1 / 6)
                        for s in ts],
        "crack_mouth_opening": [1.1265 * (mup * Q0**3 * s**2 / Ep)**(1 / 6)
                                for s in ts],
        "injection_pressure": [1e-6 * 0.553 * (mup * Ep**2 / s)**(1 / 3)
                               for s in ts]}
    for ax, (key, title) in zip(axes, panels):
        ax.plot(ts, exact[key], "k--", lw=1,
                label="viscosity-dominated, impermeable")
        ax.set_xlabel("t [s]")
        ax.set_ylabel(title)
        ax.grid(alpha=0.3)
    axes[2].set_ylim(0, 2)
    axes[0].legend(fontsize=8)
    fig.tight_layout()
    path = os.path.join(figures, "kgd_history.png")
    fig.savefig(path, dpi=120)
    print("wrote", path)


if __name__ == "__main__":
    main()
