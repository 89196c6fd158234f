"""Plot a node field of an hfpd .pvtu file (deal.II's compressed binary VTU).

Usage: python3 plot_vtu_field.py FILE.pvtu FIELD OUT.png [TITLE] [xmin xmax ymin ymax]
Reads every piece of the record, takes the points and the named point field
(e.g. pressure, node_damage) and draws filled contours in the x-y plane.
"""
import base64
import struct
import sys
import xml.etree.ElementTree as ET
import zlib
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import matplotlib.tri as mtri


def decode(text, dtype):
    """deal.II's binary DataArray: a base64 header of uint32 (blocks, block
    size, last block size, compressed sizes...) then the zlib blocks."""
    text = text.strip()
    first = base64.b64decode(text[:24])
    n_blocks = struct.unpack("<I", first[:4])[0]
    header_len = 4 * (3 + n_blocks)
    header_b64 = ((header_len + 2) // 3) * 4
    header = base64.b64decode(text[:header_b64])
    sizes = struct.unpack("<%dI" % n_blocks, header[12:12 + 4 * n_blocks])
    data = base64.b64decode(text[header_b64:])
    raw, offset = b"", 0
    for s in sizes:
        raw += zlib.decompress(data[offset:offset + s])
        offset += s
    code = {"Float32": "f", "Float64": "d"}[dtype]
    return struct.unpack("<%d%s" % (len(raw) // struct.calcsize(code), code), raw)


def read_piece(path, field):
    root = ET.parse(path).getroot()
    piece = root.find(".//Piece")
    points = piece.find("Points/DataArray")
    xyz = decode(points.text, points.get("type"))
    values = None
    for array in piece.find("PointData"):
        if array.get("Name") == field:
            values = decode(array.text, array.get("type"))
    if values is None:
        sys.exit(f"no point field '{field}' in {path}")
    return xyz[0::3], xyz[1::3], values


def read_record(pvtu, field):
    """All pieces of a .pvtu record: x, y and the named point field."""
    xs, ys, vs = [], [], []
    for piece in ET.parse(pvtu).getroot().iter("Piece"):
        x, y, v = read_piece(Path(pvtu).parent / piece.get("Source"), field)
        xs += x
        ys += y
        vs += v
    return xs, ys, vs


def main():
    pvtu, field, out = sys.argv[1:4]
    title = sys.argv[4] if len(sys.argv) > 4 else field
    xs, ys, vs = read_record(pvtu, field)
    width = max(xs) - min(xs)
    height = max(ys) - min(ys)
    fig, ax = plt.subplots(figsize=(6.5, max(2.5, 5.2 * height / width + 1.0)))
    triangulation = mtri.Triangulation(xs, ys)
    contours = ax.tricontourf(triangulation, vs, levels=30, cmap="viridis")
    fig.colorbar(contours, ax=ax, label=field)
    if len(sys.argv) > 8:
        ax.set_xlim(float(sys.argv[5]), float(sys.argv[6]))
        ax.set_ylim(float(sys.argv[7]), float(sys.argv[8]))
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(title)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
