"""Injection pressure and crack tip against time of an all-PD run and a
hybrid run of the same fluid-driven scene (statistics.csv of each), and
the hybrid's relative difference in p_inj, for doc/verification_hybrid.md.

Usage: python3 scripts/plot_hybrid_history.py FIGURE ALL_PD_DIR HYBRID_DIR
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def history(run):
    rows = list(csv.DictReader(open(f"{run}/statistics.csv")))
    return ([float(r["time"]) for r in rows],
            [float(r["injection_pressure"]) / 1e6 for r in rows],
            [float(r["crack_x_max"]) for r in rows])


def main():
    figure, reference, hybrid = sys.argv[1:4]
    t_a, p_a, x_a = history(reference)
    t_b, p_b, x_b = history(hybrid)
    n = min(len(t_a), len(t_b))
    fig, axes = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    axes[0].plot(t_a, p_a, label="all PD", lw=1)
    axes[0].plot(t_b, p_b, label="hybrid, graded", lw=1, ls="--")
    axes[0].set_ylabel("p_inj [MPa]")
    axes[0].legend()
    axes[1].plot(t_a, x_a, label="all PD", lw=1)
    axes[1].plot(t_b, x_b, label="hybrid, graded", lw=1, ls="--")
    axes[1].set_ylabel("crack tip x_max [m]")
    axes[2].plot(t_a[:n], [100 * (b / a - 1) for a, b in zip(p_a, p_b)],
                 lw=0.8)
    for level in (-2, 2):
        axes[2].axhline(level, color="grey", lw=0.5, ls=":")
    axes[2].set_ylabel("p_inj difference [%]")
    axes[2].set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(figure, dpi=120)


if __name__ == "__main__":
    main()
