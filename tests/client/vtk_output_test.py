"""`dynderiv grid --format vtk` writes well-formed VTK XML that describes the
same grid as the Plot3D output: parsed with ElementTree (not our writer's
code), compared point by point with the ASCII Plot3D file."""

import json
import pathlib
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

CLI, CASES = sys.argv[1], pathlib.Path(sys.argv[2])


def grid(case, out, fmt):
    done = subprocess.run([CLI, "grid", str(case), "--out", str(out),
                           "--format", fmt, "--json", "--quality"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


def plot3d_ascii(path):
    tokens = path.read_text().split()
    nblocks = int(tokens[0])
    dims = [tuple(int(t) for t in tokens[1 + 3 * b:4 + 3 * b])
            for b in range(nblocks)]
    values = [float(t) for t in tokens[1 + 3 * nblocks:]]
    ni, nj, nk = dims[0]
    n = ni * nj * nk
    return dims[0], values[0:n], values[n:2 * n], values[2 * n:3 * n]


def check(case):
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        doc = grid(case, tmp / "vtk", "vtk")
        grid(case, tmp / "p3d", "plot3d-ascii")
        root = ET.parse(tmp / "vtk" / "grid.vts").getroot()
        assert root.tag == "VTKFile" and root.get("type") == "StructuredGrid"
        sg = root.find("StructuredGrid")
        (ni, nj, nk), xs, ys, zs = plot3d_ascii(tmp / "p3d" / "grid.xyz")
        assert sg.get("WholeExtent") == f"0 {ni - 1} 0 {nj - 1} 0 {nk - 1}"
        piece = sg.find("Piece")
        points = [float(t) for t in
                  piece.find("Points/DataArray").text.split()]
        assert len(points) == 3 * ni * nj * nk, len(points)
        assert points[0::3] == xs and points[1::3] == ys and points[2::3] == zs
        volume = piece.find("CellData/DataArray[@Name='volume']")
        volumes = [float(t) for t in volume.text.split()]
        assert len(volumes) == doc["cells"] == (ni - 1) * (nj - 1) * (nk - 1)
        assert min(volumes) > 0
        assert abs(sum(volumes) - doc["quality"]["total_volume"]) <= \
            1e-9 * doc["quality"]["total_volume"]
        print(f"{case.name}: {ni}x{nj}x{nk} points, {len(volumes)} cells ok")


for case in ("blunt_cone_10deg_free.json", "sections/biconvex2_m2_h0.25_pitch.json"):
    check(CASES / case)
