#!/usr/bin/python3
"""Loads a .vtu written by vesicle's VtkWriter with the real VTK library and checks it.

Usage:
  check_vtu.py FILE.vtu N_CELLS ARRAY [ARRAY ...] [--pvd FILE.pvd --pvd-entries N]
               [--sphere-radius R]

Checks: VTK reads the file without error or warning; N_CELLS cells, all of type 22
(VTK_QUADRATIC_TRIANGLE) with 6 points; every named ARRAY exists as point data (one tuple per
point) or cell data (one tuple per cell). With --sphere-radius R (the sample written by
write_sample_vtu): every point lies on the sphere of radius R, the edge points 3, 4, 5 of each
cell are the radial projections of the midpoints of its edges (0,1), (1,2), (2,0) (VTK's node
order), phi equals z and u equals the point position exactly. With --pvd: the collection parses
as XML, has N DataSet entries with increasing timesteps, and every listed file loads with
N_CELLS cells.

Needs Debian's python3-vtk9 (apt-get install python3-vtk9). Exits non-zero on any failure.
"""
import argparse
import math
import os
import sys
import xml.etree.ElementTree as ElementTree

try:
    from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow
    from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
except ImportError as error:
    sys.exit(f"check_vtu.py: the VTK Python module is missing ({error}); "
             "install it with: apt-get install python3-vtk9")

VTK_QUADRATIC_TRIANGLE = 22

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def load(path):
    """Reads a .vtu; VTK's errors and warnings go to a string window so they can be checked."""
    window = vtkStringOutputWindow()
    vtkOutputWindow.SetInstance(window)
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    log = window.GetOutput()
    check("ERROR" not in log and "Warning" not in log, f"{path}: VTK reported: {log.strip()}")
    grid = reader.GetOutput()
    check(grid is not None and grid.GetNumberOfPoints() > 0, f"{path}: no points read")
    return grid


def check_cells(path, grid, n_cells):
    check(grid.GetNumberOfCells() == n_cells,
          f"{path}: {grid.GetNumberOfCells()} cells, expected {n_cells}")
    for c in range(grid.GetNumberOfCells()):
        if grid.GetCellType(c) != VTK_QUADRATIC_TRIANGLE:
            check(False, f"{path}: cell {c} has type {grid.GetCellType(c)}, expected 22")
            break
        if grid.GetCell(c).GetNumberOfPoints() != 6:
            check(False, f"{path}: cell {c} does not have 6 points")
            break


def check_arrays(path, grid, names):
    point_data, cell_data = grid.GetPointData(), grid.GetCellData()
    for name in names:
        array = point_data.GetArray(name)
        expected = grid.GetNumberOfPoints()
        if array is None:
            array = cell_data.GetArray(name)
            expected = grid.GetNumberOfCells()
        check(array is not None, f"{path}: no point or cell array '{name}'")
        if array is not None:
            check(array.GetNumberOfTuples() == expected,
                  f"{path}: array '{name}' has {array.GetNumberOfTuples()} tuples, "
                  f"expected {expected}")


def check_sphere_sample(path, grid, radius):
    points = grid.GetPoints()
    phi = grid.GetPointData().GetArray("phi")
    u = grid.GetPointData().GetArray("u")
    check(phi is not None and u is not None, f"{path}: sample arrays phi/u missing")
    if phi is None or u is None:
        return
    check(u.GetNumberOfComponents() == 3, f"{path}: u is not a 3-vector")
    for i in range(grid.GetNumberOfPoints()):
        x = points.GetPoint(i)
        if abs(math.dist(x, (0, 0, 0)) - radius) > 1e-12 * radius:
            check(False, f"{path}: point {i} at {x} is not on the sphere of radius {radius}")
            return
        if phi.GetValue(i) != x[2] or u.GetTuple3(i) != x:
            check(False, f"{path}: phi/u at point {i} differ from the point position")
            return
    for c in range(grid.GetNumberOfCells()):
        ids = grid.GetCell(c).GetPointIds()
        corner = [points.GetPoint(ids.GetId(k)) for k in range(3)]
        for j in range(3):
            a, b = corner[j], corner[(j + 1) % 3]
            mid = [(p + q) / 2 for p, q in zip(a, b)]
            norm = math.dist(mid, (0, 0, 0))
            expected = [radius * m / norm for m in mid]
            got = points.GetPoint(ids.GetId(3 + j))
            if math.dist(expected, got) > 1e-12 * radius:
                check(False, f"{path}: cell {c} point {3 + j} is not the midpoint of edge "
                             f"({j},{(j + 1) % 3})")
                return


def check_pvd(path, n_entries, n_cells):
    root = ElementTree.parse(path).getroot()
    check(root.tag == "VTKFile" and root.get("type") == "Collection",
          f"{path}: root is not a VTKFile Collection")
    datasets = root.findall("./Collection/DataSet")
    check(len(datasets) == n_entries, f"{path}: {len(datasets)} DataSets, expected {n_entries}")
    times = [float(d.get("timestep")) for d in datasets]
    check(times == sorted(set(times)), f"{path}: timesteps {times} are not increasing")
    folder = os.path.dirname(os.path.abspath(path))
    for dataset in datasets:
        file = os.path.join(folder, dataset.get("file"))
        check(os.path.isfile(file), f"{path}: listed file {file} does not exist")
        if os.path.isfile(file):
            check_cells(file, load(file), n_cells)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("vtu")
    parser.add_argument("n_cells", type=int)
    parser.add_argument("arrays", nargs="*")
    parser.add_argument("--pvd")
    parser.add_argument("--pvd-entries", type=int, default=0)
    parser.add_argument("--sphere-radius", type=float)
    args = parser.parse_args()

    grid = load(args.vtu)
    check_cells(args.vtu, grid, args.n_cells)
    check_arrays(args.vtu, grid, args.arrays)
    if args.sphere_radius is not None:
        check_sphere_sample(args.vtu, grid, args.sphere_radius)
    if args.pvd:
        check_pvd(args.pvd, args.pvd_entries, args.n_cells)

    for failure in failures:
        print("FAIL:", failure)
    if failures:
        return 1
    print(f"check_vtu.py: {args.vtu} ok ({grid.GetNumberOfPoints()} points, "
          f"{grid.GetNumberOfCells()} quadratic triangles, arrays {args.arrays})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
