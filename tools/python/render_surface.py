#!/usr/bin/python3
"""PNG snapshots of a run's surface coloured by phi and by |P u| (the paper's figure 2). Run by
`vesicle render`; usable directly:

    /usr/bin/python3 tools/python/render_surface.py RUN_DIR [--steps first,last|all|N,M,...]
        [--output DIR] [--width 800] [--height 800] [--elevation 20] [--azimuth -60]
        [--pu-max VALUE]

Reads fields.pvd and the chosen VTU snapshots (python3-vtk9), splits each quadratic triangle
into 4 flat ones through its edge midpoints, and draws them with matplotlib's Agg backend
(headless): orthographic camera at the given elevation and azimuth, faces shaded by the angle
of their normal to a light next to the camera, back faces dropped. One call uses the same
camera, axis limits (a cube around every drawn step) and colour ranges (phi in [-1, 1], |P u|
in [0, --pu-max or the largest value of the drawn steps]) for every image, so frames compare.
Writes phi_NNNNNN.png and abs_Pu_NNNNNN.png (NNNNNN = step). Errors: one line on standard
error, exit status 1.
"""
import argparse
import os
import sys

from vesicle_files import fail, make_folder, read_pvd, read_vtu, require_matplotlib, require_numpy

DPI = 100
# The 4 flat triangles of a quadratic triangle (local nodes: 0, 1, 2 vertices; 3, 4, 5 the
# midpoints of the edges (0,1), (1,2), (2,0)), each counter-clockwise like the parent.
SUBTRIANGLES = [(0, 3, 5), (3, 1, 4), (5, 4, 2), (3, 4, 5)]
FIELDS = [("phi", r"$\phi$", "coolwarm"), ("abs_Pu", r"$|P u|$", "viridis")]


def parse_arguments():
    parser = argparse.ArgumentParser(prog="vesicle render", description=__doc__.split("\n\n")[0])
    parser.add_argument("dir", help="run output folder (with fields.pvd)")
    parser.add_argument("--steps", default="first,last",
                        help="'first', 'last', 'all' or step numbers, comma-separated")
    parser.add_argument("--output", help="folder for the PNGs (default: the run folder)")
    parser.add_argument("--width", type=int, default=800, help="image width in pixels")
    parser.add_argument("--height", type=int, default=800, help="image height in pixels")
    parser.add_argument("--elevation", type=float, default=20, help="camera elevation, degrees")
    parser.add_argument("--azimuth", type=float, default=-60, help="camera azimuth, degrees")
    parser.add_argument("--pu-max", type=float, help="upper end of the |P u| colour range")
    return parser.parse_args()


def choose_snapshots(snapshots, request, pvd):
    """The snapshots named by --steps, by increasing step."""
    by_step = {step: (step, time, path) for step, time, path in snapshots}
    chosen = set()
    for token in (t.strip() for t in request.split(",")):
        if token == "all":
            chosen.update(by_step)
        elif token == "first":
            chosen.add(snapshots[0][0])
        elif token == "last":
            chosen.add(snapshots[-1][0])
        elif token.isdigit() and int(token) in by_step:
            chosen.add(int(token))
        else:
            available = ", ".join(str(s) for s in sorted(by_step))
            fail(f"--steps '{token}': not a snapshot of {pvd} (expected first, last, all or "
                 f"one of the steps {available})")
    return [by_step[s] for s in sorted(chosen)]


def flat_triangles(numpy, points, triangles, values):
    """Corner positions (#faces x 3 x 3), unit normals and per-face values (mean of the
    corners) of the flat sub-triangles."""
    corners = triangles[:, SUBTRIANGLES].reshape(-1, 3)
    xyz = points[corners]
    normal = numpy.cross(xyz[:, 1] - xyz[:, 0], xyz[:, 2] - xyz[:, 0])
    normal /= numpy.maximum(numpy.linalg.norm(normal, axis=1), 1e-300)[:, None]
    face_values = {name: v[corners].mean(axis=1) for name, v in values.items()}
    return xyz, normal, face_values


def direction(numpy, elevation, azimuth):
    """Unit vector towards a camera at this elevation and azimuth (degrees), matplotlib's."""
    e, a = numpy.radians(elevation), numpy.radians(azimuth)
    return numpy.array([numpy.cos(e) * numpy.cos(a), numpy.cos(e) * numpy.sin(a), numpy.sin(e)])


def draw(plt, numpy, frame, field, value_range, limits, args, path):
    from matplotlib import cm, colors
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    step, time, xyz, normal, face_values = frame
    name, label, colormap = field
    eye = direction(numpy, args.elevation, args.azimuth)
    light = direction(numpy, args.elevation + 30, args.azimuth - 30)
    front = normal @ eye > -0.2  # back faces would only be painted over
    norm = colors.Normalize(*value_range)
    rgba = plt.get_cmap(colormap)(norm(face_values[name][front]))
    shade = 0.35 + 0.65 * numpy.clip(normal[front] @ light, 0, 1)
    rgba[:, :3] *= shade[:, None]

    figure = plt.figure(figsize=(args.width / DPI, args.height / DPI), dpi=DPI)
    axes = figure.add_axes([0, 0, 0.84, 0.92], projection="3d")
    axes.set_proj_type("ortho")
    axes.view_init(args.elevation, args.azimuth)
    axes.add_collection3d(Poly3DCollection(xyz[front], facecolors=rgba, edgecolors=rgba,
                                           linewidths=0.2))
    axes.set_xlim(*limits[0])
    axes.set_ylim(*limits[1])
    axes.set_zlim(*limits[2])
    axes.set_box_aspect((1, 1, 1), zoom=1.25)
    axes.set_axis_off()
    figure.colorbar(cm.ScalarMappable(norm=norm, cmap=colormap),
                    cax=figure.add_axes([0.86, 0.2, 0.03, 0.6]))  # the title names the field
    figure.suptitle(f"{label}    t = {time:.6g}  (step {step})")
    try:
        figure.savefig(path, dpi=DPI)
    except OSError as e:
        fail(f"cannot write '{path}': {e.strerror}")
    plt.close(figure)
    print(f"wrote {path}")


def main():
    args = parse_arguments()
    numpy = require_numpy()
    pvd = os.path.join(args.dir, "fields.pvd")
    snapshots = choose_snapshots(read_pvd(args.dir), args.steps, pvd)
    output = args.output or args.dir
    make_folder(output)
    plt = require_matplotlib()

    frames = []
    for step, time, path in snapshots:
        points, triangles, values = read_vtu(path, [name for name, _, _ in FIELDS])
        frames.append((step, time) + flat_triangles(numpy, points, triangles, values))
    low = numpy.min([f[2].reshape(-1, 3).min(axis=0) for f in frames], axis=0)
    high = numpy.max([f[2].reshape(-1, 3).max(axis=0) for f in frames], axis=0)
    centre, half = (low + high) / 2, (high - low).max() / 2
    limits = [(c - half, c + half) for c in centre]
    pu_max = args.pu_max or max(f[4]["abs_Pu"].max() for f in frames)
    ranges = {"phi": (-1.0, 1.0), "abs_Pu": (0.0, pu_max if pu_max > 0 else 1.0)}

    for frame in frames:
        for field in FIELDS:
            path = os.path.join(output, f"{field[0]}_{frame[0]:06d}.png")
            draw(plt, numpy, frame, field, ranges[field[0]], limits, args, path)


if __name__ == "__main__":
    sys.exit(main())
