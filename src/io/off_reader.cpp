#include "io/off_reader.hpp"

#include <string>
#include <vector>

#include "common/error.hpp"
#include "io/line_reader.hpp"
#include "io/surface_mesh_builder.hpp"

namespace vesicle {

namespace {

SurfaceMeshData parse_off(LineReader& in) {
  in.expect_line("the OFF header");
  const std::string_view header = in.token(0);
  VESICLE_CHECK(header == "OFF", in.location()
                                     << ": expected the header 'OFF' (plain ASCII OFF; COFF, NOFF "
                                        "and binary OFF are not supported), got '"
                                     << header << "'");
  VESICLE_CHECK(!(in.size() > 1 && in.token(1) == "BINARY"),
                in.location() << ": binary OFF is not supported; expected ASCII OFF");
  // The counts may follow the header on the same line.
  std::size_t first = 1;
  if (in.size() == 1) {
    in.expect_line("the counts 'n_vertices n_faces n_edges'");
    first = 0;
  }
  VESICLE_CHECK(in.size() - first == 2 || in.size() - first == 3,
                in.location() << ": expected the counts 'n_vertices n_faces [n_edges]', got '"
                              << in.line() << "'");
  const long long n_vertices = in.integer(first, "the number of vertices");
  const long long n_faces = in.integer(first + 1, "the number of faces");
  VESICLE_CHECK(n_vertices > 0 && n_vertices < (1LL << 30),
                in.location() << ": expected a positive number of vertices, got " << n_vertices);
  VESICLE_CHECK(n_faces > 0 && n_faces < (1LL << 30),
                in.location() << ": expected a positive number of faces, got " << n_faces);

  // Grown as lines are read, not sized from the header: a header may claim 10^9 vertices.
  std::vector<Vec3> vertices;
  for (long long v = 0; v < n_vertices; ++v) {
    const std::string name = "vertex " + std::to_string(v);
    in.expect_line(name + " of " + std::to_string(n_vertices) +
                   " (file has fewer vertices than its header says)");
    in.expect_tokens(3, "coordinates 'x y z' for " + name);
    Vec3 x;
    for (int k = 0; k < 3; ++k) {
      x[k] = in.coordinate(k, std::string(1, "xyz"[k]) + " coordinate of " + name);
    }
    vertices.push_back(x);
  }
  std::vector<TriangleMesh::Triangle> triangles;
  for (long long f = 0; f < n_faces; ++f) {
    const std::string name = "face " + std::to_string(f);
    in.expect_line(name + " of " + std::to_string(n_faces) +
                   " (file has fewer faces than its header says)");
    const long long n = in.integer(0, "the vertex count of " + name);
    VESICLE_CHECK(n == 3, in.location() << ": " << name << " has " << n
                                        << " vertices; only triangles are supported (expected 3)");
    VESICLE_CHECK(in.size() >= 4, in.location() << ": expected 3 vertex indices for " << name
                                                << ", got " << in.size() - 1);
    TriangleMesh::Triangle tri{};
    for (int k = 0; k < 3; ++k) {
      const long long index = in.integer(1 + k, "vertex index of " + name);
      VESICLE_CHECK(index >= 0 && index < n_vertices,
                    in.location() << ": " << name << " has vertex index " << index
                                  << " outside [0, " << n_vertices << ")");
      tri[k] = static_cast<Index>(index);
    }
    VESICLE_CHECK(tri[0] != tri[1] && tri[1] != tri[2] && tri[2] != tri[0],
                  in.location() << ": degenerate " << name << ": repeated vertex (" << tri[0]
                                << ", " << tri[1] << ", " << tri[2] << ")");
    for (std::size_t k = 4; k < in.size(); ++k) in.real(k, "the colour of " + name);
    triangles.push_back(tri);
  }
  VESICLE_CHECK(!in.next(), in.location() << ": expected end of file after " << n_faces
                                          << " faces, got '" << in.line() << "'");
  return build_linear_surface(in.path(), "", vertices, std::move(triangles));
}

}  // namespace

SurfaceMeshData read_off(const std::string& path) {
  LineReader in(path, '#');
  return parse_off(in);
}

SurfaceMeshData read_off(std::istream& stream, const std::string& source) {
  LineReader in(stream, source, '#');
  return parse_off(in);
}

}  // namespace vesicle
