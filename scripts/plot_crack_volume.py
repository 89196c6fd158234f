"""The crack's volume against the injected volume, and the injection
pressure, of fluid-driven runs (their statistics.csv).

Usage: python3 plot_crack_volume.py FIGURE.png LABEL=RESULTS [LABEL=RESULTS ...]
Writes a figure of two panels: p_inj(t), and the crack's opening volume
V_crack (the displacement jump integrated along the crack) against the
injected volume V_inj, with the line V_crack = V_inj that a sealed crack in
an incompressible fluid would follow.
"""
import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def read(folder):
    with open(Path(folder) / "statistics.csv") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows]
            for k in ("time", "injection_pressure", "injected_volume",
                      "crack_opening_volume")}


def main():
    figure, runs = sys.argv[1], [a.rsplit("=", 1) for a in sys.argv[2:]]
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4))
    top = 0
    for label, folder in runs:
        s = read(folder)
        left.plot(s["time"], [p / 1e6 for p in s["injection_pressure"]],
                  label=label)
        right.plot(s["injected_volume"], s["crack_opening_volume"], label=label)
        top = max(top, max(s["injected_volume"]))
    right.plot([0, top], [0, top], "k:", label="V_crack = V_inj")
    left.set_xlabel("t [s]")
    left.set_ylabel("injection pressure [MPa]")
    right.set_xlabel("injected volume V_inj [m^2]")
    right.set_ylabel("crack opening volume V_crack [m^2]")
    for axis in (left, right):
        axis.grid(alpha=0.3)
        axis.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(figure, dpi=120)
    print(f"wrote {figure}")


if __name__ == "__main__":
    main()
