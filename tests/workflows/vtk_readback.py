#!/usr/bin/python3
"""Reads the .vtu/.pvd files of `wvbi export --vtu` back with VTK's own XML reader
(vtkXMLUnstructuredGridReader, Debian python3-vtk9) and compares every number with the HDF5
file they came from, read with h5py (no wvbi code). Prints `files N` and `max_abs_error E`
(`max_rel_error` and `points`, of the last file, for histories); exits 1 on a mismatch or a reader error.

  vtk_readback.py modes MODES.h5 DIR                  DIR/modes.vtu (+ modes.pvd)
  vtk_readback.py buffeting RESPONSE.h5 MODES.h5 DIR  DIR/response.pvd
  vtk_readback.py vbi RUN.h5 MODES.h5 DIR             DIR/bridge.pvd
"""
import os
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy


def read_vtu(path):
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    if r.GetErrorCode() != 0:
        sys.exit(f"{path}: VTK reader error {r.GetErrorCode()}")
    g = r.GetOutput()
    if g.GetNumberOfPoints() == 0:
        sys.exit(f"{path}: VTK read no points")
    return g


def point_array(g, name):
    a = g.GetPointData().GetArray(name)
    if a is None:
        sys.exit(f"point array {name} missing")
    return vtk_to_numpy(a)


def field_array(g, name):
    a = g.GetFieldData().GetArray(name)
    if a is None:
        sys.exit(f"field array {name} missing")
    return vtk_to_numpy(a)


def pvd_entries(path):
    root = ET.parse(path).getroot()
    return [(float(d.get("timestep")), os.path.join(os.path.dirname(path), d.get("file")))
            for d in root.iter("DataSet")]


def rows_of(g, f):
    """Basis rows of the VTU points, through their node ids."""
    row = {int(n): i for i, n in enumerate(f["nodes/id"][:])}
    return np.array([row[int(n)] for n in point_array(g, "node_id")])


def check_mesh(g, f, rows):
    err = np.abs(vtk_to_numpy(g.GetPoints().GetData()) - f["nodes/xyz"][:][rows]).max()
    types = set(int(g.GetCellType(i)) for i in range(g.GetNumberOfCells()))
    if not types <= {1, 3, 21}:
        sys.exit(f"unexpected cell types {types}")
    return err


def modes(h5, d):
    f = h5py.File(h5, "r")
    shapes = f["modes/shapes"][:]
    freq = f["modes/frequency_hz"][:]
    g = read_vtu(os.path.join(d, "modes.vtu"))
    rows = rows_of(g, f)
    err = check_mesh(g, f, rows)
    err = max(err, np.abs(field_array(g, "frequency_hz") - freq).max())
    width = max(3, len(str(len(freq))))
    for i in range(len(freq)):
        tag = f"mode_{i + 1:0{width}d}_"
        err = max(err, np.abs(point_array(g, tag + "displacement") - shapes[i][rows, :3]).max())
        err = max(err, np.abs(point_array(g, tag + "rotation") - shapes[i][rows, 3:]).max())
    files = 1
    pvd = os.path.join(d, "modes.pvd")
    if os.path.exists(pvd):
        entries = pvd_entries(pvd)
        if len(entries) != len(freq):
            sys.exit(f"{pvd}: {len(entries)} entries for {len(freq)} modes")
        for step, path in entries:
            i = int(round(step)) - 1
            g = read_vtu(path)
            err = max(err, abs(field_array(g, "frequency_hz")[0] - freq[i]))
            err = max(err, np.abs(point_array(g, "displacement") - shapes[i][rows, :3]).max())
            err = max(err, np.abs(point_array(g, "rotation") - shapes[i][rows, 3:]).max())
            files += 1
    print(f"files {files}")
    print(f"max_abs_error {err:.3e}")
    return err == 0


def history(kind, h5, modes_h5, d):
    r = h5py.File(h5, "r")
    f = h5py.File(modes_h5, "r")
    shapes = f["modes/shapes"][:]                      # (m, n, 6)
    if kind == "buffeting":
        t, q, stem = r["t"][:], r["modal/q"][:], "response"       # q: m x L
    else:
        t, q, stem = r["bridge/t_s"][:], r["bridge/q"][:].T, "bridge"
    entries = pvd_entries(os.path.join(d, stem + ".pvd"))
    worst = scale = 0.0
    mon = {}
    # wvbi's own monitor histories, an independent check of u = sum phi_i q_i at those nodes.
    if kind == "buffeting":  # p = UY, h = UZ
        for k, n in enumerate(r["monitor/node_id"][:]):
            mon[int(n)] = {1: r["monitor/displacement/p"][k], 2: r["monitor/displacement/h"][k]}
    else:  # vbi: UX..RZ of each monitor node, 6 columns per node, one row per step
        hist = r["bridge/monitor"][:]
        for k, n in enumerate(r["bridge/monitor_node_id"][:]):
            mon[int(n)] = {c: hist[:, 6 * k + c] for c in range(3)}
    mon_err = 0.0
    for step, path in entries:
        k = int(np.argmin(np.abs(t - step)))
        if abs(t[k] - step) > 1e-9 * max(1.0, abs(step)):
            sys.exit(f"{path}: time {step} is not a time of the response")
        g = read_vtu(path)
        rows = rows_of(g, f)
        check_mesh(g, f, rows)
        u = np.einsum("i,ijk->jk", q[:, k], shapes[:, rows, :])   # sum_i q_i phi_i
        du = point_array(g, "displacement")
        worst = max(worst, np.abs(du - u[:, :3]).max(), np.abs(point_array(g, "rotation") - u[:, 3:]).max())
        scale = max(scale, np.abs(u).max())
        for p, n in enumerate(point_array(g, "node_id")):
            if int(n) in mon:
                for c, series in mon[int(n)].items():
                    mon_err = max(mon_err, abs(du[p, c] - series[k]))
    print(f"files {len(entries)}")
    print(f"points {g.GetNumberOfPoints()}")
    print(f"max_rel_error {worst / scale if scale > 0 else worst:.3e}")
    if mon:
        print(f"monitor_rel_error {mon_err / scale if scale > 0 else mon_err:.3e}")
    return worst <= 1e-12 * scale and mon_err <= 1e-12 * scale


def main():
    kind = sys.argv[1]
    ok = modes(sys.argv[2], sys.argv[3]) if kind == "modes" else history(kind, *sys.argv[2:5])
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
