"""Reading a vesicle run's output folder (diagnostics.csv, fields.pvd, VTU files) for the plot
and render scripts. Every problem ends the program with a one-line message naming the file
(fail), which `vesicle plot` / `vesicle render` report as their error."""
import os
import re
import sys
import xml.etree.ElementTree as ElementTree


def fail(message):
    """Prints the one-line error message and exits with status 1."""
    print(message.replace("\n", " "), file=sys.stderr)
    sys.exit(1)


def make_folder(path):
    """Creates the output folder `path` if needed."""
    try:
        os.makedirs(path, exist_ok=True)
    except OSError as e:
        fail(f"cannot create output folder '{path}': {e.strerror}")


def require_matplotlib():
    """matplotlib.pyplot on the headless Agg backend."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        fail(f"needs the Debian package python3-matplotlib (scripts/setup.sh): {e}")
    return plt


def require_numpy():
    try:
        import numpy
    except ImportError as e:
        fail(f"needs the Debian package python3-numpy (scripts/setup.sh): {e}")
    return numpy


def run_file(run_dir, name, what):
    """The path of `name` in the run folder; fails if the folder or the file is missing."""
    if not os.path.isdir(run_dir):
        fail(f"run folder '{run_dir}' does not exist")
    path = os.path.join(run_dir, name)
    if not os.path.isfile(path):
        fail(f"'{run_dir}' holds no {name} ({what}; is it a `vesicle run` output folder?)")
    return path


def read_diagnostics(run_dir, columns):
    """The `columns` of run_dir/diagnostics.csv as numpy arrays, by name. A last line without
    its line end (a run killed while writing it) is dropped."""
    numpy = require_numpy()
    path = run_file(run_dir, "diagnostics.csv", "one row per time step")
    with open(path, encoding="utf-8") as f:
        text = f.read()
    lines = text.split("\n")
    if lines and not text.endswith("\n"):
        lines.pop()  # incomplete last row (or everything, for a file without a line end)
    lines = [line for line in lines if line]
    if not lines:
        fail(f"{path}: empty file, expected a header line of column names")
    header = lines[0].split(",")
    missing = [c for c in columns if c not in header]
    if missing:
        fail(f"{path}: missing column(s) {', '.join(missing)}")
    if len(lines) < 2:
        fail(f"{path}: no data rows (the run has not written a step yet)")
    index = [header.index(c) for c in columns]
    rows = []
    for number, line in enumerate(lines[1:], start=2):
        cells = line.split(",")
        if len(cells) != len(header):
            fail(f"{path}:{number}: {len(cells)} values, expected {len(header)}")
        try:
            rows.append([float(cells[i]) for i in index])
        except ValueError:
            fail(f"{path}:{number}: malformed number in '{line}'")
    table = numpy.array(rows)
    return {c: table[:, i] for i, c in enumerate(columns)}


def read_pvd(run_dir):
    """The snapshots listed in run_dir/fields.pvd: (step, time, vtu path), in file order. The
    step is the number in the VTU name (fields_NNNNNN.vtu)."""
    path = run_file(run_dir, "fields.pvd", "the list of VTU snapshots")
    try:
        root = ElementTree.parse(path).getroot()
    except ElementTree.ParseError as e:
        fail(f"{path}: not valid XML: {e}")
    snapshots = []
    for dataset in root.iter("DataSet"):
        name = dataset.get("file", "")
        match = re.fullmatch(r"fields_(\d+)\.vtu", os.path.basename(name))
        if not match:
            fail(f"{path}: DataSet file '{name}' is not named fields_NNNNNN.vtu")
        try:
            time = float(dataset.get("timestep", ""))
        except ValueError:
            fail(f"{path}: DataSet '{name}' has no numeric timestep")
        snapshots.append((int(match.group(1)), time, os.path.join(run_dir, name)))
    if not snapshots:
        fail(f"{path}: lists no DataSet (no snapshot written)")
    return snapshots


def read_vtu(path, arrays):
    """Points (#points x 3), quadratic triangles (#cells x 6 point indices, VTK order: vertices,
    then the edge midpoints (0,1), (1,2), (2,0)) and the named point arrays of a VTU file."""
    numpy = require_numpy()
    try:
        from vtkmodules.util.numpy_support import vtk_to_numpy
        from vtkmodules.vtkIOXML import vtkXMLUnstructuredGridReader
    except ImportError as e:
        fail(f"needs the Debian package python3-vtk9 (scripts/setup.sh): {e}")
    if not os.path.isfile(path):
        fail(f"VTU file '{path}' (listed in fields.pvd) does not exist")
    reader = vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    if grid is None or grid.GetNumberOfPoints() == 0:
        fail(f"{path}: no points read (not a VTU file, or truncated)")
    types = vtk_to_numpy(grid.GetCellTypesArray())
    if not (types == 22).all():
        fail(f"{path}: expected only quadratic triangles (VTK type 22), found types "
             f"{sorted(set(types.tolist()))}")
    connectivity = vtk_to_numpy(grid.GetCells().GetConnectivityArray())
    triangles = connectivity.reshape(-1, 6)
    points = vtk_to_numpy(grid.GetPoints().GetData()).astype(float)
    values = {}
    for name in arrays:
        array = grid.GetPointData().GetArray(name)
        if array is None:
            fail(f"{path}: no point array '{name}'")
        values[name] = numpy.asarray(vtk_to_numpy(array), dtype=float)
    return points, triangles, values
