"""Pictures of a 3D scene's last output without ParaView: each panel one
field on one plane of points, the PD nodes' (pd_nodes_*.pvtu) or the
mesh's (solution_*.pvtu), as seen along the plane's normal.

Usage:
  python3 scripts/plot_3d_scene.py RESULTS OUT.png "TITLE" PANEL [PANEL ...]
with PANEL = SOURCE:FIELD[:COMPONENT]@AXIS=VALUE[:SCALE[:UNIT]], e.g.
  pd:displacement:2@y=0:1e6:um   the PD nodes' u_z in micrometres on y = 0
  pd:damage@z=0                  the PD nodes' damage on z = 0
  mesh:pressure@y=0:1e-6:MPa     the mesh's pressure on y = 0
The plane is the layer of points nearest to AXIS = VALUE (deal.II writes
each cell's vertices, so a mesh vertex appears once per cell around it).
"""

import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy  # noqa: E402

sys.path.insert(0, __file__.rsplit("/", 1)[0])
import vtu_reader  # noqa: E402

AXES = {"x": 0, "y": 1, "z": 2}


def local_spacing(x, y):
    """Each point's distance to its nearest neighbours along its row and
    its column (the smaller of the two; a point alone on both: the
    largest spacing found)."""
    spacing = numpy.full(len(x), numpy.inf)
    for along, across in ((x, y), (y, x)):
        key = numpy.round(across, 9)
        order = numpy.lexsort((along, key))
        a, k = along[order], key[order]
        gap = numpy.diff(a)
        same = (numpy.diff(k) == 0) & (gap > 1e-12)
        left = numpy.where(same, gap, numpy.inf)
        near = numpy.minimum(numpy.append(left, numpy.inf),
                             numpy.insert(left, 0, numpy.inf))
        spacing[order] = numpy.minimum(spacing[order], near)
    finite = numpy.isfinite(spacing)
    spacing[~finite] = spacing[finite].max() if finite.any() else 1.0
    return spacing


def panel(ax, results, spec):
    what, where = spec.split("@")
    source, field, *component = what.split(":")
    plane, *scaling = where.split(":")
    axis, value = plane.split("=")
    scale = float(scaling[0]) if scaling else 1.0
    unit = scaling[1] if len(scaling) > 1 else ""
    stem = {"pd": "pd_nodes", "mesh": "solution"}[source]
    points, arrays = vtu_reader.read(vtu_reader.last_output(results, stem))
    if field not in arrays:
        raise SystemExit("%s has no field '%s' (it has: %s)"
                         % (stem, field, ", ".join(sorted(arrays))))
    values = arrays[field]
    if component:
        values = values[:, int(component[0])]
    a = AXES[axis]
    coordinate = points[:, a]
    nearest = coordinate[numpy.argmin(abs(coordinate - float(value)))]
    on_plane = abs(coordinate - nearest) < 1e-9 * (1 + abs(nearest)) + 1e-12
    u, v = [b for b in range(3) if b != a]
    x, y = points[on_plane, u], points[on_plane, v]
    c = values[on_plane] * scale
    # Markers that tile the plane: each point's spacing on a graded mesh,
    # the coarse ones drawn first.
    # A long, thin plane (a column) is drawn stretched, not to scale.
    spacing = local_spacing(x, y)
    order = numpy.argsort(-spacing)
    span_x = x.max() - x.min() + spacing.max()
    span_y = y.max() - y.min() + spacing.max()
    to_scale = max(span_x, span_y) < 4 * min(span_x, span_y)
    box = ax.get_position()
    width = box.width * ax.figure.get_figwidth() * 72
    height = box.height * ax.figure.get_figheight() * 72
    if to_scale:
        points_per_metre = min(width, height) / max(span_x, span_y)
        size = (points_per_metre * spacing) ** 2
        image = ax.scatter(x[order], y[order], c=c[order], s=size[order],
                           marker="s", cmap="viridis", linewidths=0)
        ax.set_aspect("equal")
    else:
        # Interpolated over a triangulation of the distinct points (a mesh
        # vertex is written once per cell around it).
        _, first = numpy.unique(numpy.round(numpy.c_[x, y], 9), axis=0,
                                return_index=True)
        image = ax.tripcolor(x[first], y[first], c[first], shading="gouraud",
                             cmap="viridis")
    ax.set_xlabel("xyz"[u] + " [m]")
    ax.set_ylabel("xyz"[v] + " [m]")
    name = field + ("[%s]" % "xyz"[int(component[0])] if component else "")
    at = nearest if abs(nearest) > 1e-12 else 0.0
    ax.set_title("%s %s on %s = %.3g m" % ("PD" if source == "pd" else "mesh",
                                           name, axis, at), fontsize=9)
    ax.figure.colorbar(image, ax=ax, label=unit, shrink=0.8)


def main():
    if len(sys.argv) < 5:
        raise SystemExit(__doc__)
    results, out, title, specs = sys.argv[1], sys.argv[2], sys.argv[3], \
        sys.argv[4:]
    figure, axes = plt.subplots(1, len(specs),
                                figsize=(4.6 * len(specs), 4.2))
    for ax, spec in zip(numpy.atleast_1d(axes), specs):
        panel(ax, results, spec)
    figure.suptitle(title, fontsize=10)
    figure.tight_layout()
    figure.savefig(out, dpi=110)
    print("wrote", out)


if __name__ == "__main__":
    main()
