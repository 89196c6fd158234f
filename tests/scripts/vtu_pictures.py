#!/usr/bin/env python3
"""The VTU reader and the 3D pictures (scripts/vtu_reader.py,
scripts/plot_3d_scene.py; doc/verification_3d.md's pictures).

    vtu_pictures.py SOURCE_DIR HFPD WORK_DIR MPIEXEC

The small penny scene (tests/scenes/penny_small.prm, a/dx = 4) with its
VTU output, on 1 and on 2 ranks (two pieces): the reader must find every
PD node once (15,625), and the crack's centre opening from the PD nodes'
displacement (the nodes nearest the centre either side of the crack's
plane) must be the one the scene prints to its 5 printed digits (3e-5
relative; the VTU's single precision is finer); the mesh's pressure must
hold the crack pressure, 1 MPa, and no more. Then the picture script
must write its figure.
"""
import os
import re
import shutil
import subprocess
import sys

source, hfpd, work, mpiexec = sys.argv[1:5]
sys.path.insert(0, os.path.join(source, "scripts"))
import vtu_reader  # noqa: E402

failures = []
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
for ranks in (1, 2):
    out = os.path.join(work, "ranks%d" % ranks)
    command = [hfpd, os.path.join(source, "tests", "scenes", "penny_small.prm"),
               "--set", "Scene/Output directory = " + out,
               "--set", "Output/Write VTU = true"]
    if ranks > 1:
        command = [mpiexec, "-np", str(ranks)] + command
    run = subprocess.run(command, capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit("the scene failed on %d ranks:\n%s" % (ranks, run.stderr))
    printed = float(re.search(r"centre opening ([0-9.e+-]+) m",
                              run.stdout).group(1))
    record = vtu_reader.last_output(out, "pd_nodes")
    with open(record) as f:
        pieces = f.read().count("<Piece ")
    if pieces != ranks:
        failures.append("%d ranks: %d pieces in %s" % (ranks, pieces, record))
    points, arrays = vtu_reader.read(record)
    n_unique = len({tuple(p) for p in points.round(9)})
    if len(points) != 15625 or n_unique != 15625:
        failures.append("%d ranks: %d PD nodes read, %d distinct (15625)"
                        % (ranks, len(points), n_unique))
    # The crack's plane z = 0.01 (the disc's centre) lies between two node
    # layers; the nodes nearest the axis on either side.
    above = points[:, 2] > 0.01
    r2 = points[:, 0] ** 2 + points[:, 1] ** 2
    top = min(range(len(points)), key=lambda k: (not above[k], r2[k],
                                                 points[k, 2]))
    bottom = min(range(len(points)), key=lambda k: (above[k], r2[k],
                                                    -points[k, 2]))
    u = arrays["displacement"][:, 2]
    opening = u[top] - u[bottom]
    error = abs(opening / printed - 1)
    print("%d ranks: %d PD nodes, centre opening %.6e m from the VTU, "
          "%.6e m printed, relative difference %.1e"
          % (ranks, len(points), opening, printed, error))
    if error > 3e-5:
        failures.append("%d ranks: opening %.6e against %.6e printed"
                        % (ranks, opening, printed))
    _, mesh = vtu_reader.read(vtu_reader.last_output(out, "solution"))
    p_max = mesh["pressure"].max()
    print("%d ranks: the mesh's largest pressure %.6g Pa" % (ranks, p_max))
    if abs(p_max / 1e6 - 1) > 1e-6:
        failures.append("%d ranks: largest pressure %g, not 1 MPa" % (ranks,
                                                                     p_max))
figure = os.path.join(work, "penny.png")
plot = subprocess.run(
    [sys.executable, os.path.join(source, "scripts", "plot_3d_scene.py"),
     os.path.join(work, "ranks2"), figure, "penny_small",
     "pd:displacement:2@y=0:1e6:um", "pd:damage@z=0",
     "mesh:pressure@y=0:1e-6:MPa"], capture_output=True, text=True)
if plot.returncode != 0 or not os.path.getsize(figure):
    failures.append("plot_3d_scene.py failed: " + plot.stderr)
for f in failures:
    print("FAILED:", f)
sys.exit(1 if failures else 0)
