"""Figures and the feature table of paper Ex. 5 and Ex. 6 from hfpd runs.

Usage: python3 plot_fluid_driven.py RESULTS FIGURES TABLE.md [DX HALF_WIDTH PREFIX DESCRIPTION]
(defaults: the coarse runs of scripts/verify_fluid_driven.sh, dx = 0.02,
half width 1.01, prefix fluid_driven). RESULTS holds case1, case2, case3, rate_2e-3, rate_4e-3, rate_6e-3 (each an
hfpd output folder with statistics.csv and solution.pvd). Writes
fluid_driven_pressure_cases.png (like Fig. 4_12), fluid_driven_pressure_rates.png
(like Fig. 4_10), fluid_driven_initiation.png (like Fig. 4_11), one
fluid_driven_fields_<run>.png per case (damage and pressure at the sample
times, like Figs. 4_6-4_8), fluid_driven_final_patterns_rates.png (damage at
the last record of each Ex. 6 run) and the table of the features of physics.md
section 4, each checked and reported as seen or not seen.
"""
import csv
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import matplotlib.tri as mtri

sys.path.insert(0, str(Path(__file__).parent))
from plot_vtu_field import read_record  # noqa: E402

DX = float(sys.argv[4]) if len(sys.argv) > 4 else 0.02
EDGE = float(sys.argv[5]) if len(sys.argv) > 5 else 1.01
PREFIX = sys.argv[6] if len(sys.argv) > 6 else "fluid_driven"
DESCRIPTION = (sys.argv[7] if len(sys.argv) > 7 else
               "dx = 0.02 m, delta = 0.06 m, dt = 10 ms, fixed stress at tolerance 1e-3 (scripts/verify_fluid_driven.sh).")


def read_stats(folder):
    with open(folder / "statistics.csv") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]} if rows else None


def growth_start(s):
    """First step at which the crack cluster is longer than at step 1."""
    L0 = s["crack_length"][0]
    for k, L in enumerate(s["crack_length"]):
        if L > L0 + 0.5 * DX:
            return k
    return None


def initiation(s):
    """The initiation pressure (Fig. 4_11): p_inj at the end of the step
    before the fracture zone first grows, the pressure that starts the
    propagation. (The peak of the first step is the pressure that opens the
    closed initial crack; the table gives it separately.)"""
    k = growth_start(s)
    if k is None:
        return None, None
    return s["time"][k - 1], s["injection_pressure"][k - 1]


def features(name, s):
    t, p, L = s["time"], s["injection_pressure"], s["crack_length"]
    xmin, xmax = s["crack_x_min"], s["crack_x_max"]
    ymin, ymax = s["crack_y_min"], s["crack_y_max"]
    out = []
    # The opening spike: the first step's pressure on the closed crack, then
    # the drop as it opens (before the crack grows).
    k0 = growth_start(s)
    end = k0 if k0 else len(p)
    low = min(range(1, end), key=lambda i: p[i]) if end > 1 else 0
    out.append(("spike, then a drop of p_inj", p[low] < 0.9 * p[0],
                f"first step {p[0]/1e6:.4f} MPa, then down to {p[low]/1e6:.4f} MPa at t = {t[low]:.3f} s"))
    if k0 is None:
        out.append(("crack growth", False, "the fracture zone at the injection point never grows"))
    else:
        grow = [i for i in range(k0, len(L)) if L[i] > L[i - 1] + 0.5 * DX]
        stepwise = len(grow) < 0.5 * (len(L) - k0)
        out.append(("crack growth", True,
                    f"starts at t = {t[k0]:.3f} s (p_inj = {p[k0]/1e6:.4f} MPa), length {L[k0-1]:.2f} -> {L[-1]:.2f} m"))
        out.append(("stepwise growth", stepwise,
                    f"the length grows in {len(grow)} of the {len(L) - k0} steps after the start"))
        drop = p[-1] < p[k0]
        out.append(("p_inj decreases during growth", drop,
                    f"{p[k0]/1e6:.4f} MPa at the start, {p[-1]/1e6:.4f} MPa at the end"))
        jumps = [i for i in range(1, len(L)) if L[i] - L[i - 1] > 0.4]
        if name in ("case2", "case3"):
            # Meeting a natural crack (at |x| = 0.5 in both cases): the
            # fracture zones merge (the cluster length jumps), or the tips
            # come within 2 delta of the natural crack, where the bonds to
            # it break and its transition zone connects the two without a
            # merge of the fracture zones.
            near = [i for i in range(k0, len(L)) if max(-xmin[i], xmax[i]) >= 0.5 - 6 * DX]
            met = sorted(jumps[:1] + near[:1])
            if met:
                m = met[0]
                how = "fracture zones merge" if jumps and m == jumps[0] else "tips within 2 delta"
                # The sharpest 10-step drop from then on: the connection
                # (the last bonds to the natural crack break) may come a
                # few growth steps after the tips arrive.
                def drop(k):
                    return p[k - 1] - min(p[k:k + 10])
                i = max(range(m, len(p)), key=lambda k: drop(k) / p[k - 1])
                window = range(i, min(i + 10, len(p)))
                j = min(window, key=lambda k: p[k])
                dropped = p[j] < 0.9 * p[i - 1]
                after = max(p[j + 1:]) if j + 1 < len(p) else p[j]
                out.append(("sudden drop on meeting a natural crack", dropped,
                            f"met ({how}) at t = {t[m]:.3f} s; sharpest drop after it at t = {t[i]:.3f} s: "
                            f"p_inj {p[i-1]/1e6:.4f} -> {p[j]/1e6:.4f} MPa by t = {t[j]:.3f} s"))
                out.append(("rise until new cracks start at its tips", after > 1.05 * p[j],
                            f"max p_inj after the drop {after/1e6:.4f} MPa"))
            else:
                out.append(("sudden drop on meeting a natural crack", False,
                            "the crack does not reach a natural crack"))
        reach = [i for i in range(len(L))
                 if max(-xmin[i], xmax[i], -ymin[i], ymax[i]) >= EDGE - 2 * DX]
        if reach:
            i = reach[0]
            out.append(("final drop when a crack reaches the p = 0 edge", min(p[i:]) < 0.9 * p[i - 1],
                        f"reached at t = {t[i]:.3f} s: p_inj {p[i-1]/1e6:.4f} -> {min(p[i:])/1e6:.4f} MPa"))
        else:
            out.append(("final drop when a crack reaches the p = 0 edge", False,
                        "no crack reaches the edge by the end"))
        if name in ("case1", "case2") or name.startswith("rate"):
            asym = abs(xmin[-1] + xmax[-1]) / 2
            out.append(("symmetric about x = 0 (tips within 2 dx)", asym <= 2 * DX + 1e-12,
                        f"abs(x_min + x_max)/2 = {asym:.3f} m = {asym/DX:.1f} dx"))
        if name == "case1" or name.startswith("rate"):
            height = max(ymax[-1], -ymin[-1])
            out.append(("branching (or leaving the crack line)", height > 2 * DX + 1e-12,
                        f"cluster reaches abs(y) = {height:.3f} m"))
    return out


def plot_histories(runs, labels, out, title):
    fig, ax = plt.subplots(figsize=(7, 4))
    for name, label in zip(runs, labels):
        s = stats.get(name)
        if s:
            ax.plot(s["time"], [v / 1e6 for v in s["injection_pressure"]], label=label, lw=1)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("injection pressure [MPa]")
    ax.set_title(title)
    ax.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def records(folder):
    root = ET.parse(folder / "solution.pvd").getroot()
    return [(float(d.get("timestep")), folder / d.get("file")) for d in root.iter("DataSet")]


def plot_fields(name, times, out):
    recs = records(results / name)
    fig, axes = plt.subplots(2, len(times), figsize=(4 * len(times), 7.4))
    for c, t in enumerate(times):
        tt, path = min(recs, key=lambda r: abs(r[0] - t))
        for r, (field, cmap) in enumerate([("node_damage", "inferno"), ("pressure", "viridis")]):
            xs, ys, vs = read_record(path, field)
            ax = axes[r][c]
            if field == "pressure":
                vs = [v / 1e6 for v in vs]
            m = ax.tricontourf(mtri.Triangulation(xs, ys), vs, levels=30, cmap=cmap)
            fig.colorbar(m, ax=ax, label="damage" if r == 0 else "p [MPa]", shrink=0.8)
            ax.set_aspect("equal")
            ax.set_title(f"{name}: {'damage' if r == 0 else 'pressure'}, t = {tt:.2f} s", fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    plt.close(fig)


def plot_final_patterns(runs, out):
    """Node damage at each run's last record, side by side: the final crack
    patterns of Ex. 6 (one panel per injection rate)."""
    fig, axes = plt.subplots(1, len(runs), figsize=(4 * len(runs), 3.9), squeeze=False)
    for c, (name, label) in enumerate(runs):
        tt, path = records(results / name)[-1]
        xs, ys, vs = read_record(path, "node_damage")
        ax = axes[0][c]
        m = ax.tricontourf(mtri.Triangulation(xs, ys), vs, levels=30, cmap="inferno")
        fig.colorbar(m, ax=ax, label="damage", shrink=0.8)
        ax.set_aspect("equal")
        ax.set_title(f"{label}: damage at t = {tt:.2f} s", fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=90)
    plt.close(fig)


results, figures, table = Path(sys.argv[1]), Path(sys.argv[2]), Path(sys.argv[3])
names = ["case1", "case2", "case3", "rate_2e-3", "rate_4e-3", "rate_6e-3"]
stats = {n: read_stats(results / n) for n in names if (results / n / "statistics.csv").exists()}
plot_histories(["case1", "case2", "case3"], ["case 1", "case 2", "case 3"],
               figures / f"{PREFIX}_pressure_cases.png", "Ex. 5: injection pressure (cf. Fig. 4_12)")
rates = [("case1", 1e-3), ("rate_2e-3", 2e-3), ("rate_4e-3", 4e-3), ("rate_6e-3", 6e-3)]
init = [(q, initiation(stats[n])) for n, q in rates if n in stats]
if any(n.startswith("rate") for n in stats):
    plot_histories(["case1", "rate_2e-3", "rate_4e-3", "rate_6e-3"],
                   ["Q = 1e-3", "Q = 2e-3", "Q = 4e-3", "Q = 6e-3"],
                   figures / f"{PREFIX}_pressure_rates.png", "Ex. 6: injection pressure (cf. Fig. 4_10)")
    fig, ax = plt.subplots(figsize=(5, 3.6))
    pts = [(q, p / 1e6) for q, (t, p) in init if p is not None]
    if pts:
        ax.plot([q for q, _ in pts], [p for _, p in pts], "o-")
    ax.set_xlabel("Q [m^2/s]")
    ax.set_ylabel("initiation pressure [MPa]")
    ax.set_title("Ex. 6: initiation pressure (cf. Fig. 4_11)")
    fig.tight_layout()
    fig.savefig(figures / f"{PREFIX}_initiation.png", dpi=110)
    plt.close(fig)
final = [(n, f"Q = {q:g}") for n, q in rates
         if n in stats and (results / n / "solution.pvd").exists()]
if any(n.startswith("rate") for n, _ in final):
    plot_final_patterns(final, figures / f"{PREFIX}_final_patterns_rates.png")
for n, times in [("case1", [0.1, 1.0, 2.4]), ("case2", [0.1, 1.2, 2.4]), ("case3", [0.1, 1.2, 2.4])]:
    if n in stats and (results / n / "solution.pvd").exists():
        plot_fields(n, times, figures / f"{PREFIX}_fields_{n}.png")

lines = ["# Ex. 5 and Ex. 6: checked features (generated by scripts/plot_fluid_driven.py)", "",
         DESCRIPTION, ""]
for n in names:
    if n not in stats:
        lines += [f"## {n}", "", "not run", ""]
        continue
    lines += [f"## {n}", "", "| feature | seen | measured |", "|---|---|---|"]
    for f, seen, what in features(n, stats[n]):
        lines.append(f"| {f} | {'seen' if seen else 'NOT seen'} | {what} |")
    s = stats[n]
    lines += ["", f"worst |mass balance error| = {max(abs(e) for e in s['mass_balance_error']):.2e}; "
              f"coupling iterations per step: mean {sum(s['coupling_iterations'])/len(s['time']):.2f}, "
              f"max {max(s['coupling_iterations']):.0f}", ""]
lines += ["## Initiation pressure against Q (Ex. 6)", "",
          "p_init: p_inj at the end of the step before the fracture zone first grows; peak: the largest p_inj of the run.", "",
          "| Q [m^2/s] | t_init [s] | p_init [MPa] | peak [MPa] | t_peak [s] |", "|---|---|---|---|---|"]
for (n, q), (q2, (t, p)) in zip([r for r in rates if r[0] in stats], init):
    pk = max(range(len(stats[n]["time"])), key=lambda i: stats[n]["injection_pressure"][i])
    lines.append(f"| {q:g} | {'-' if t is None else f'{t:.3f}'} | {'no growth' if p is None else f'{p/1e6:.4f}'} | "
                 f"{stats[n]['injection_pressure'][pk]/1e6:.4f} | {stats[n]['time'][pk]:.3f} |")
vals = [p for q, (t, p) in init if p is not None]
strict = len(vals) == len(init) and all(b > a for a, b in zip(vals, vals[1:]))
verdict = ("not checked (fewer than two rates run)" if len(init) < 2 else
           "seen" if strict else "NOT seen")
lines += ["", f"strict rise with Q: {verdict}", ""]
table.write_text("\n".join(lines) + "\n")
print("\n".join(lines))
