// vesicle.Mesh: a closed surface from numpy arrays, with the checks of the mesh readers.
#include <pybind11/numpy.h>

#include <limits>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "io/surface_mesh_builder.hpp"
#include "python/bindings.hpp"

namespace py = pybind11;

namespace vesicle::python {

namespace {

constexpr const char* kSource = "vesicle.Mesh";
constexpr const char* kNumbering = " (vertices and triangles numbered from 0 in array order)";
constexpr const char* kP2Numbering =
    " (vertices: triangle corner nodes numbered from 0 in array order; triangles numbered from 0 "
    "in array order)";

Mesh make_mesh(const py::array& vertices, const py::array& triangles) {
  VESICLE_CHECK(vertices.ndim() == 2 && vertices.shape(1) == 3,
                kSource << ": vertices must be an n x 3 array, got shape "
                        << py::str(vertices.attr("shape")).cast<std::string>());
  const char kind = triangles.dtype().kind();
  VESICLE_CHECK(kind == 'i' || kind == 'u',
                kSource << ": triangles must hold integers (vertex indices), got dtype "
                        << py::str(triangles.dtype()).cast<std::string>());
  VESICLE_CHECK(triangles.ndim() == 2 && (triangles.shape(1) == 3 || triangles.shape(1) == 6),
                kSource << ": triangles must be an m x 3 or m x 6 array, got shape "
                        << py::str(triangles.attr("shape")).cast<std::string>());
  constexpr int flags = py::array::c_style | py::array::forcecast;
  const auto x = py::array_t<double, flags>::ensure(vertices);
  const auto t = py::array_t<std::int64_t, flags>::ensure(triangles);
  const auto xv = x.unchecked<2>();
  const auto tv = t.unchecked<2>();
  const Index n_nodes = static_cast<Index>(xv.shape(0));
  std::vector<Vec3> points(static_cast<std::size_t>(n_nodes));
  for (Index i = 0; i < n_nodes; ++i) points[i] = {xv(i, 0), xv(i, 1), xv(i, 2)};
  const int per_triangle = static_cast<int>(tv.shape(1));
  std::vector<std::array<std::size_t, 6>> rows(static_cast<std::size_t>(tv.shape(0)));
  for (py::ssize_t k = 0; k < tv.shape(0); ++k) {
    for (int j = 0; j < per_triangle; ++j) {
      const std::int64_t v = tv(k, j);
      VESICLE_CHECK(v >= 0 && v < n_nodes, kSource << ": triangle " << k << " has node index "
                                                   << v << ", expected 0 to " << n_nodes - 1);
      rows[k][j] = static_cast<std::size_t>(v);
    }
  }
  if (per_triangle == 3) {
    std::vector<TriangleMesh::Triangle> corners(rows.size());
    for (std::size_t k = 0; k < rows.size(); ++k) {
      for (int j = 0; j < 3; ++j) corners[k][j] = static_cast<Index>(rows[k][j]);
    }
    return {build_linear_surface(kSource, kNumbering, points, std::move(corners))};
  }
  P2SurfaceNames names;
  names.location = [](std::size_t) { return std::string(kSource); };
  names.triangle = [](std::size_t t) { return "triangle " + std::to_string(t); };
  names.other_triangle = names.triangle;
  names.node = [](std::size_t row) { return std::to_string(row); };
  return {build_p2_surface(kSource, kP2Numbering, points, rows, true, names)};
}

}  // namespace

py::object read_only_points(const Points& nodes) {
  py::array_t<double> a({static_cast<py::ssize_t>(nodes.rows()), py::ssize_t{3}});
  std::copy(nodes.data(), nodes.data() + nodes.size(), a.mutable_data());
  a.attr("flags").attr("writeable") = false;
  return a;
}

py::object p2_triangles(const TriangleMesh& mesh) {
  py::array_t<std::int64_t> a({static_cast<py::ssize_t>(mesh.n_triangles()), py::ssize_t{6}});
  auto v = a.mutable_unchecked<2>();
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    const auto nodes = mesh.p2_nodes(t);
    for (int j = 0; j < 6; ++j) v(t, j) = nodes[j];
  }
  a.attr("flags").attr("writeable") = false;
  return a;
}

void bind_mesh(py::module_& m) {
  py::class_<Mesh>(m, "Mesh", R"(A closed surface from arrays, for Simulation(mesh=...).

vertices: n x 3 floats. triangles: m x 3 vertex indices, counter-clockwise seen from outside
(the P2 edge nodes are put at the edge midpoints), or m x 6 node indices of curved (P2)
triangles: the 3 corners, then the nodes of the edges (0,1), (1,2), (2,0) (VTK's quadratic
triangle, Gmsh's 6-node triangle); there the corners become the vertices in row order and
rows no triangle uses are dropped. The checks are those of the mesh readers (closed, manifold,
outward-oriented, non-degenerate); a failed one raises vesicle.Error naming the triangle or
vertex.)")
      .def(py::init(&make_mesh), py::arg("vertices"), py::arg("triangles"))
      .def_property_readonly(
          "nodes", [](const Mesh& s) { return read_only_points(s.data.nodes); },
          "P2 node positions, n x 3 (vertices first, then one node per edge); a copy")
      .def_property_readonly(
          "triangles", [](const Mesh& s) { return p2_triangles(s.data.mesh); },
          "P2 node indices of each triangle, m x 6; a copy")
      .def_property_readonly("n_vertices", [](const Mesh& s) { return s.data.mesh.n_vertices(); })
      .def("__repr__", [](const Mesh& s) {
        return "<vesicle.Mesh: " + std::to_string(s.data.mesh.n_triangles()) + " triangles, " +
               std::to_string(s.data.mesh.n_p2_nodes()) + " P2 nodes>";
      });
}

}  // namespace vesicle::python
