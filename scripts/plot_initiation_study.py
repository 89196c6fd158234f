"""Table and figure of scripts/verify_initiation_study.sh: the first-break
pressure (from the largest intact-bond stretch at 30 MPa) and the opening
error against Sneddon, for each run's dx, m, quadrature and box."""
import glob, os, re, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

results, figure, table = sys.argv[1:4]
l_c, griffith = 0.05, None
rows = []
for prm in sorted(glob.glob(os.path.join(results, "*.prm"))):
    name = os.path.basename(prm)[:-4]
    log = prm[:-4] + ".log"
    if not os.path.exists(log):
        continue
    text, setup = open(log).read(), open(prm).read()
    get = lambda pattern, s=text: re.search(pattern, s)
    dx = float(get(r"Grid spacing dx\s*=\s*(\S+)", setup).group(1))
    m = float(get(r"Horizon ratio m = (\S+)", setup).group(1))
    partial = "partial volume" in setup
    W = float(get(r"Upper right corner = ([^,]+),", setup).group(1))
    err = get(r"max \|u/u_S - 1\| at \|x\| <= 0.8 l_c = (\S+)")
    brk = get(r"first bond breaks at (\S+) MPa")
    s = get(r"largest intact-bond stretch (\S+), bond (\(\S+ \S+\)-\(\S+ \S+\))")
    g = get(r"Griffith (\S+) MPa")
    wall = get(r"Wall time: (\S+) s")
    nodes = get(r"(\d+) PD nodes")
    if not (err and brk):
        continue
    griffith = float(g.group(1)) if g else griffith
    rows.append(dict(name=name, dx=dx, m=m, delta=m * dx, partial=partial,
                     box=2 * W, error=float(err.group(1)),
                     first_break=float(brk.group(1)), stretch=float(s.group(1)),
                     where=s.group(2), wall=float(wall.group(1)) if wall else float("nan"),
                     nodes=nodes.group(1) if nodes else "?"))
rows.sort(key=lambda r: (r["partial"], r["box"], r["m"], -r["dx"]))
with open(table, "w") as out:
    out.write("| run | dx [mm] | m | delta/l_c | quadrature | box [m] | PD nodes "
              "| max abs(u/u_S - 1), abs(x) <= 0.8 l_c | largest stretch at 30 MPa (bond midpoint) "
              "| first bond breaks at [MPa] | / Griffith | wall time [s], 2 ranks |\n")
    out.write("|" + "---|" * 12 + "\n")
    for r in rows:
        out.write("| %s | %g | %g | %.2f | %s | %g | %s | %.4f | %.4e (%s) | %.2f | %.3f | %.1f |\n" % (
            r["name"], 1e3 * r["dx"], r["m"], r["delta"] / l_c,
            "partial volume" if r["partial"] else "whole volume", r["box"], r["nodes"],
            r["error"], r["stretch"], r["where"], r["first_break"],
            r["first_break"] / griffith if griffith else float("nan"), r["wall"]))
    out.write("\nGriffith pressure sqrt(E' Gc/(pi l_c)) = %.2f MPa; paper: 59.235 MPa.\n" % griffith)
fig, (a, b) = plt.subplots(1, 2, figsize=(10, 4))
for partial, marker, label in [(False, "o", "whole volumes"), (True, "s", "partial volumes")]:
    sel = [r for r in rows if r["partial"] == partial and r["m"] == 3 and r["box"] == 1]
    sel.sort(key=lambda r: r["dx"])
    a.plot([r["delta"] / l_c for r in sel], [r["first_break"] for r in sel], marker + "-", label=label + ", m = 3")
    b.plot([1e3 * r["dx"] for r in sel], [r["error"] for r in sel], marker + "-", label=label + ", m = 3")
sel = [r for r in rows if not r["partial"] and r["m"] != 3]
if sel:
    a.plot([r["delta"] / l_c for r in sel], [r["first_break"] for r in sel], "^", color="C3", label="whole volumes, m = 4, 6")
# The dry notch under remote stress (scripts/verify_griffith_tension.sh),
# when its table exists.
tension = os.path.join(os.path.dirname(table), "griffith_tension_table.md")
if os.path.exists(tension):
    pts = []
    for line in open(tension):
        c = [x.strip() for x in line.split("|")]
        if len(c) > 4 and c[1].startswith("mesh") and c[1] != "mesh":
            pts.append((3 * float(c[2]) * 1e-3 / l_c, float(c[3])))
    if pts:
        a.plot([x for x, _ in pts], [y for _, y in pts], "d-", color="C2",
               label="whole volumes, m = 3, remote stress (dry)")
a.axhline(griffith, color="k", ls="--", label="Griffith")
a.axhline(59.235, color="gray", ls=":", label="paper")
a.set_xlabel("delta / l_c"); a.set_ylabel("first bond breaks at p (or remote sigma) [MPa]"); a.legend(fontsize=7, loc="center right")
a.set_xlim(0, 1.05)
b.set_xlabel("dx [mm]"); b.set_ylabel("max |u/u_S - 1| at |x| <= 0.8 l_c, 30 MPa"); b.legend(fontsize=8)
b.set_xlim(left=0); b.set_ylim(bottom=0)
fig.suptitle("Ex. 3, sealed notch, l_c = 0.05 m, 1 m box")
fig.tight_layout(); fig.savefig(figure, dpi=120)
print(open(table).read())
