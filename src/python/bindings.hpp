#pragma once
// The parts of the Python module `vesicle`, each defined in its own file (module.cpp calls them).
#include <pybind11/pybind11.h>

#include "mesh/triangle_mesh.hpp"

namespace vesicle::python {

/// A closed surface given by arrays (vesicle.Mesh), as a Simulation's `mesh=`.
struct Mesh {
  SurfaceMeshData data;
};

/// vesicle.Mesh(vertices, triangles): mesh_binding.cpp.
void bind_mesh(pybind11::module_& m);
/// vesicle.Simulation: simulation_binding.cpp.
void bind_simulation(pybind11::module_& m);

/// The P2 triangles of `mesh` as an m x 6 int64 array (VTK / Gmsh local node order).
pybind11::object p2_triangles(const TriangleMesh& mesh);
/// A read-only copy of `nodes` as an n x 3 float64 array.
pybind11::object read_only_points(const Points& nodes);

}  // namespace vesicle::python
