#!/usr/bin/env python3
"""p/p_0 along y = b/2 of Mandel's problem at the scene's sample times, for
several runs, against the exact series (Abousleiman et al. 1996; the same
formulas as include/hfpd/verification/mandel_solution.h).

Usage: plot_mandel.py SCENE.prm OUT.png LABEL=RUN_DIRECTORY...
The constants are read from SCENE.prm (E, nu, alpha, S, k, mu_w, the box,
the plate's force, the sample times); each run directory holds
sample_line_0_time_K.csv.
"""
import csv
import math
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def entry(text, name):
    match = re.search(r"set\s+" + re.escape(name) + r"\s*=\s*(.+)", text)
    return match.group(1).strip()


def mandel(prm):
    text = open(prm).read()
    E = float(entry(text, "Young's modulus E"))
    nu = float(entry(text, "Poisson's ratio nu"))
    alpha = float(entry(text, "Biot coefficient alpha"))
    S = float(entry(text, "Storage coefficient s_r"))
    mobility = float(entry(text, "Permeability k_r")) / float(
        entry(text, "Fluid viscosity mu_w"))
    lower = [float(v) for v in entry(text, "Lower left corner").split(",")]
    upper = [float(v) for v in entry(text, "Upper right corner").split(",")]
    a = upper[0] - lower[0]
    G = E / (2 * (1 + nu))
    K = E / (3 * (1 - 2 * nu))
    M = 1 / S
    K_u = K + alpha**2 * M
    B = alpha * M / K_u
    nu_u = (3 * K_u - 2 * G) / (2 * (3 * K_u + G))
    c = mobility * M * (K + 4 * G / 3) / (K_u + 4 * G / 3)
    A = (1 - nu) / (nu_u - nu)
    roots = []
    for n in range(400):
        lo, hi = n * math.pi + (1e-9 if n == 0 else 0), n * math.pi + math.pi / 2
        g = lambda x: math.sin(x) - A * x * math.cos(x)
        for _ in range(100):
            mid = 0.5 * (lo + hi)
            if (g(mid) < 0) == (g(lo) < 0):
                lo = mid
            else:
                hi = mid
        roots.append(0.5 * (lo + hi))

    def ratio(x, t):
        total = 0
        for r in roots:
            decay = math.exp(-r * r * c * t / (a * a))
            if decay < 1e-18:
                break
            s, co = math.sin(r), math.cos(r)
            total += s / (r - s * co) * (math.cos(r * x / a) - co) * decay
        return 2 * total

    times = [float(v) for v in entry(text, "Sample times").split(",")]
    force = float(re.search(r"Type\s*=\s*rigid plate.*?set\s+Value\s*=\s*(\S+)", text,
                            re.S).group(1))
    p0 = force * B * (1 + nu_u) / (3 * a)
    return a, ratio, times, B, nu_u, c, p0


def main():
    prm, out = sys.argv[1], sys.argv[2]
    runs = [arg.split("=", 1) for arg in sys.argv[3:]]
    a, ratio, times, B, nu_u, c, p0 = mandel(prm)
    fig, ax = plt.subplots(figsize=(7, 4.5))
    colours = ["C0", "C1", "C2", "C3"]
    styles = ["--", "-.", ":"]
    for k, t in enumerate(times):
        xs = [a * i / 200 for i in range(201)]
        ax.plot([x / a for x in xs], [ratio(x, t) for x in xs], "k-",
                lw=1.2, label="exact" if k == 0 else None)
        for r, (label, directory) in enumerate(runs):
            rows = list(csv.DictReader(
                open(f"{directory}/sample_line_0_time_{k}.csv")))
            x = [float(row["x"]) / a for row in rows]
            p = [float(row["pressure"]) / p0 for row in rows]
            ax.plot(x, p, styles[r % 3], color=colours[r % 4],
                    label=label if k == 0 else None)
        ax.annotate(f"t = {t:g} s", (0.8, ratio(0.8 * a, t)),
                    xytext=(8, 6), textcoords="offset points")
    ax.set_xlabel("x / a (y = b/2)")
    ax.set_ylabel("p / p_0")
    ax.set_title(f"Mandel's problem: B = {B:.3f}, nu_u = {nu_u:.3f}, "
                 f"c = {c:g} m^2/s")
    ax.legend()
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=120)


if __name__ == "__main__":
    main()
