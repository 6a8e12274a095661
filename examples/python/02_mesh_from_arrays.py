#!/usr/bin/python3
"""Load a mesh from arrays.

Description: a surface made in numpy (here an ellipsoid with semi-axes 1.2, 1, 0.8: a
subdivided octahedron pushed onto it, the vertex triangles counter-clockwise seen from outside)
becomes a vesicle.Mesh, with the checks of the mesh readers (closed, manifold, outward,
non-degenerate), and a simulation runs on it. Arrays from meshio, pyvista or trimesh
(points, cells) go in the same way. `--small` takes 3 steps.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/02_mesh_from_arrays.py
"""
import argparse

import numpy as np

import vesicle


def octahedron():
    vertices = np.array([[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]],
                        dtype=float)
    triangles = np.array([[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4],
                          [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]])
    return vertices, triangles


def subdivide(vertices, triangles):
    """Splits each triangle into four at its edge midpoints (one new vertex per edge)."""
    vertices = list(vertices)
    midpoint = {}

    def middle(a, b):
        key = (min(a, b), max(a, b))
        if key not in midpoint:
            midpoint[key] = len(vertices)
            vertices.append((vertices[a] + vertices[b]) / 2)
        return midpoint[key]

    out = []
    for a, b, c in triangles:
        ab, bc, ca = middle(a, b), middle(b, c), middle(c, a)
        out += [[a, ab, ca], [ab, b, bc], [ca, bc, c], [ab, bc, ca]]
    return np.array(vertices), np.array(out)


def ellipsoid(levels, axes):
    vertices, triangles = octahedron()
    for _ in range(levels):
        vertices, triangles = subdivide(vertices, triangles)
    vertices /= np.linalg.norm(vertices, axis=1, keepdims=True)
    return vertices * np.array(axes), triangles


def run(output, small):
    vertices, triangles = ellipsoid(levels=2 if small else 4, axes=(1.2, 1.0, 0.8))
    mesh = vesicle.Mesh(vertices, triangles)
    print(mesh)
    sim = vesicle.Simulation(mesh=mesh, output=output, overwrite=True,
                             max_steps=3 if small else 0, t_end=0.2, pre_relax_steps=20)
    reason = sim.run()
    d = sim.diagnostics
    print(f"stopped: {reason} at t = {sim.time:.4g}; area {d['area']:.6f}, volume "
          f"{d['volume']:.6f}, E_total {d['E_total']:.6e}")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--output", default="vesicle-mesh-from-arrays")
    parser.add_argument("--small", action="store_true", help="a coarse mesh, 3 steps")
    args = parser.parse_args()
    run(args.output, args.small)
