"""Writes a sweep folder of three synthetic runs with known critical times for the
`vesicle critical-times` tests: DIR/a (stopped at K0 = -20; min K passes -5, -10, -20 at
t = 2, 3, 4), DIR/b (equilibrium, min K never below -3: T = inf), DIR/c (still running: open),
DIR/d (reached t_max: end_time with t_end = 0, T = inf), DIR/e (end_time of t_end = 4: open),
and one cell at two interface spacings, DIR/f and DIR/g (eps 0.05, a snapshot of two quadratic
triangles each: a coarse one with phi = 1 and longest edge sqrt 2, and one at the interface
with phi = 0 and that edge / 4 (f) or / 8 (g): h/2 = 3.54 and 1.77 eps, level 3 + 2 and 3 + 3;
T_coarser of g is f's T). The first five wrote no snapshot: empty h_over_eps, level 3.
With --check FILE instead: FILE must be the CSV `vesicle critical-times DIR --K0 -5,-10,-20`
writes for them."""
import json
import os
import sys

EXPECTED_CSV = """Re,kappa,T,level,K0,h_over_eps,T_coarser
3,0.02,2,3,-5,,
3,0.02,3,3,-10,,
3,0.02,4,3,-20,,
0.1,0.5,inf,3,-5,,
0.1,0.5,inf,3,-10,,
0.1,0.5,inf,3,-20,,
1,0.1,inf,3,-5,,
1,0.1,inf,3,-10,,
1,0.1,inf,3,-20,,
3,0.1,2,5,-5,3.54,
3,0.1,3,5,-10,3.54,
3,0.1,4,5,-20,3.54,
3,0.1,1,6,-5,1.77,2
3,0.1,4,6,-10,1.77,3
3,0.1,5,6,-20,1.77,4
"""
if sys.argv[1] == "--check":
    with open(sys.argv[2], encoding="utf-8") as f:
        got = f.read()
    sys.exit(0 if got == EXPECTED_CSV else f"{sys.argv[2]}: expected\n{EXPECTED_CSV}got\n{got}")

root = sys.argv[1]


def write_snapshot(folder, band_scale):
    """fields.pvd and one VTU: the coarse triangle (phi = 1) and the interface one (phi = 0),
    `band_scale` times its size."""
    corners = [(0, 0, 0), (1, 0, 0), (0, 1, 0)]
    points, phi = [], []
    for scale, shift, value in ((1, 0, 1.0), (band_scale, 2, 0.0)):
        vertices = [(shift + scale * x, scale * y, z) for x, y, z in corners]
        midpoints = [tuple((a + b) / 2 for a, b in zip(vertices[i], vertices[(i + 1) % 3]))
                     for i in range(3)]
        points += vertices + midpoints
        phi += [value] * 6
    coordinates = " ".join(f"{c:.17g}" for point in points for c in point)
    with open(os.path.join(folder, "fields_000004.vtu"), "w") as f:
        f.write(f"""<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="0.1" byte_order="LittleEndian">
<UnstructuredGrid><Piece NumberOfPoints="12" NumberOfCells="2">
<PointData><DataArray type="Float64" Name="phi" format="ascii">{" ".join(map(str, phi))}</DataArray></PointData>
<Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">{coordinates}</DataArray></Points>
<Cells><DataArray type="Int64" Name="connectivity" format="ascii">{" ".join(map(str, range(12)))}</DataArray>
<DataArray type="Int64" Name="offsets" format="ascii">6 12</DataArray>
<DataArray type="UInt8" Name="types" format="ascii">22 22</DataArray></Cells>
</Piece></UnstructuredGrid></VTKFile>
""")
    with open(os.path.join(folder, "fields.pvd"), "w") as f:
        f.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1"><Collection>'
                '<DataSet timestep="4" file="fields_000004.vtu"/></Collection></VTKFile>\n')


runs = {
    "a": (3, 0.02, 0.02, "critical_time", [-1, -4, -6, -12, -25]),
    "b": (0.1, 0.5, 0.5, "equilibrium", [-1, -2, -3, -3, -3]),
    "c": (1, 0.02, 0.5, None, [-1, -2]),
    "d": (1, 0.1, 0.1, "end_time", [-1, -2, -3, -3, -3]),
    "e": (3, 0.1, 0.1, "end_time", [-1, -2, -3, -3, -3]),
    "f": (3, 0.1, 0.1, "critical_time", [-1, -4, -6, -12, -25]),
    "g": (3, 0.1, 0.1, "critical_time", [-1, -6, -8, -9, -12, -25]),
}
band_scales = {"f": 0.25, "g": 0.125}
for name, (re_, k1, k2, reason, K_min) in runs.items():
    t_end = 4.0 if name == "e" else 0.0
    folder = os.path.join(root, name)
    os.makedirs(folder, exist_ok=True)
    with open(os.path.join(folder, "config.toml"), "w") as f:
        f.write(f"Re = {re_}\nk1 = {k1}\nk2 = {k2}\nlevel = 3\neps = 0.05\nK0 = -20.0\n"
                f"t_end = {t_end}\n")
        if name in band_scales:
            f.write(f"adapt = true\nadapt_interface_spacing = {band_scales[name]}\n")
            write_snapshot(folder, band_scales[name])
    with open(os.path.join(folder, "diagnostics.csv"), "w") as f:
        f.write("step,t,K_min\n")
        for step, K in enumerate(K_min):
            f.write(f"{step},{float(step)},{K}\n")
    if reason:
        with open(os.path.join(folder, "summary.json"), "w") as f:
            json.dump({"stop_reason": reason, "steps": len(K_min) - 1, "wall_s": 1.0}, f)
