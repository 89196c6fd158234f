"""Read the point data of hfpd's VTU output (deal.II's zlib-compressed,
base64-encoded XML) without ParaView or VTK: the points and every
point-data array of one .pvtu (all its pieces) or one .vtu file. Used by
plot_vtu_field.py (one field in a plane) and plot_3d_scene.py (panels of
a 3D scene).

deal.II writes each binary DataArray as a base64 header of UInt32 words
(the number of blocks, the block size, the last block's size, then each
block's compressed size) followed by the base64 of the zlib blocks.
"""

import base64
import os
import re
import struct
import zlib

import numpy

_TYPES = {"Float32": numpy.float32, "Float64": numpy.float64,
          "Int32": numpy.int32, "UInt32": numpy.uint32, "UInt8": numpy.uint8,
          "Int64": numpy.int64, "UInt64": numpy.uint64}


def _decode(text, dtype):
    """One binary DataArray's values."""
    text = text.strip()
    first = base64.b64decode(text[:8])  # the first 3 words: 16 characters
    n_blocks = struct.unpack("<I", first[:4])[0]
    header_words = 3 + n_blocks
    header_chars = 4 * ((4 * header_words + 2) // 3)
    header = struct.unpack("<%dI" % header_words,
                           base64.b64decode(text[:header_chars])
                           [:4 * header_words])
    data = base64.b64decode(text[header_chars:])
    out, offset = [], 0
    for size in header[3:]:
        out.append(zlib.decompress(data[offset:offset + size]))
        offset += size
    return numpy.frombuffer(b"".join(out), dtype=dtype)


def read_piece(path):
    """(points (n, 3), {name: values (n,) or (n, components)}) of a .vtu."""
    with open(path) as f:
        xml = f.read()
    arrays = {}
    pattern = re.compile(r"<DataArray([^>]*)>(.*?)</DataArray>", re.S)
    points_part = xml[xml.index("<Points>"):xml.index("</Points>")]
    attributes, text = pattern.search(points_part).groups()
    points = _decode(text, _TYPES[re.search(r'type="(\w+)"',
                                            attributes).group(1)])
    points = points.reshape(-1, 3).astype(float)
    if "<PointData" in xml:
        point_data = xml[xml.index("<PointData"):xml.index("</PointData>")]
        for attributes, text in pattern.findall(point_data):
            name = re.search(r'Name="([^"]+)"', attributes).group(1)
            kind = re.search(r'type="(\w+)"', attributes).group(1)
            components = re.search(r'NumberOfComponents="(\d+)"', attributes)
            values = _decode(text, _TYPES[kind]).astype(float)
            if components and int(components.group(1)) > 1:
                values = values.reshape(-1, int(components.group(1)))
            arrays[name] = values
    return points, arrays


def read(path):
    """read_piece() over all pieces of a .pvtu, or of one .vtu."""
    if not path.endswith(".pvtu"):
        return read_piece(path)
    with open(path) as f:
        sources = re.findall(r'<Piece\s+Source="([^"]+)"', f.read())
    pieces = [read_piece(os.path.join(os.path.dirname(path), s))
              for s in sources]
    points = numpy.concatenate([p for p, _ in pieces])
    arrays = {name: numpy.concatenate([a[name] for _, a in pieces])
              for name in pieces[0][1]}
    return points, arrays


def last_output(directory, stem):
    """The last STEM_NNNN.pvtu in DIRECTORY."""
    files = sorted(f for f in os.listdir(directory)
                   if f.startswith(stem + "_") and f.endswith(".pvtu"))
    if not files:
        raise SystemExit("no %s_*.pvtu in %s" % (stem, directory))
    return os.path.join(directory, files[-1])
