"""Plot a node field of an hfpd .pvtu file (deal.II's compressed binary VTU).

Usage: python3 plot_vtu_field.py FILE.pvtu FIELD OUT.png [TITLE] [xmin xmax ymin ymax]
                                  [--slice AXIS=VALUE]
Reads every piece of the record, takes the points and the named point field
(e.g. pressure, node_damage) and draws filled contours in the x-y plane. In
3D, --slice z=0.02 (or x=..., y=...) keeps the points within 1e-6 of that
plane and draws the field over the other two coordinates.
"""
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.tri as mtri  # noqa: E402

sys.path.insert(0, str(Path(__file__).parent))
import vtu_reader  # noqa: E402


def read_record(pvtu, field):
    """All pieces of a .pvtu record: x, y, z and the named point field."""
    points, arrays = vtu_reader.read(str(pvtu))
    if field not in arrays:
        sys.exit(f"no point field '{field}' in {pvtu}")
    return (list(points[:, 0]), list(points[:, 1]), list(points[:, 2]),
            list(arrays[field]))


def sliced(xs, ys, zs, vs, spec):
    """The points on the plane AXIS = VALUE, over the other two axes (and
    their names), each point once (deal.II writes a vertex per cell)."""
    axis, value = spec.split("=")
    k = "xyz".index(axis)
    coords = (xs, ys, zs)
    a, b = [i for i in range(3) if i != k]
    seen, out = set(), ([], [], [])
    for i, v in enumerate(vs):
        if abs(coords[k][i] - float(value)) < 1e-6:
            key = (round(coords[a][i], 9), round(coords[b][i], 9))
            if key not in seen:
                seen.add(key)
                out[0].append(coords[a][i])
                out[1].append(coords[b][i])
                out[2].append(v)
    return out[0], out[1], out[2], "xyz"[a], "xyz"[b]


def main():
    args = sys.argv[1:]
    spec = None
    if "--slice" in args:
        spec = args[args.index("--slice") + 1]
        del args[args.index("--slice"):args.index("--slice") + 2]
    pvtu, field, out = args[0:3]
    title = args[3] if len(args) > 3 else field
    xs, ys, zs, vs = read_record(pvtu, field)
    names = ("x", "y")
    if spec:
        xs, ys, vs, *names = sliced(xs, ys, zs, vs, spec)
    width = max(xs) - min(xs)
    height = max(ys) - min(ys)
    fig, ax = plt.subplots(figsize=(6.5, max(2.5, 5.2 * height / width + 1.0)))
    triangulation = mtri.Triangulation(xs, ys)
    contours = ax.tricontourf(triangulation, vs, levels=30, cmap="viridis")
    fig.colorbar(contours, ax=ax, label=field)
    if len(args) > 7:
        ax.set_xlim(float(args[4]), float(args[5]))
        ax.set_ylim(float(args[6]), float(args[7]))
    ax.set_aspect("equal")
    ax.set_xlabel(f"{names[0]} [m]")
    ax.set_ylabel(f"{names[1]} [m]")
    ax.set_title(title)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
