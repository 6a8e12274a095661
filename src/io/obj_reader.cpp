#include "io/obj_reader.hpp"

#include <array>
#include <string>

#include "common/error.hpp"
#include "io/line_reader.hpp"
#include "io/surface_mesh_builder.hpp"

namespace vesicle {

namespace {

SurfaceMeshData parse_obj(LineReader& in) {
  const std::string& path = in.path();
  std::vector<Vec3> vertices;
  struct Face {
    std::array<long long, 3> corner;   // 0-based; forward references are checked at the end
    std::array<long long, 3> written;  // as in the file, for messages
    int line;
  };
  std::vector<Face> faces;
  while (in.next()) {
    const std::string_view keyword = in.token(0);
    if (keyword == "v") {
      const std::string name = "vertex " + std::to_string(vertices.size() + 1);
      VESICLE_CHECK(in.size() == 4 || in.size() == 5 || in.size() == 7,
                    in.location() << ": expected 'v x y z [w]' or 'v x y z r g b' for " << name
                                  << ", got " << in.size() - 1 << " numbers");
      Vec3 x;
      for (int k = 0; k < 3; ++k) {
        x[k] = in.coordinate(1 + k, std::string(1, "xyz"[k]) + " coordinate of " + name);
      }
      for (std::size_t k = 4; k < in.size(); ++k) in.real(k, "the weight or colour of " + name);
      vertices.push_back(x);
    } else if (keyword == "f") {
      const std::string name = "face " + std::to_string(faces.size() + 1);
      VESICLE_CHECK(in.size() >= 4, in.location() << ": " << name << " has " << in.size() - 1
                                                  << " vertices; expected 3 ('f a b c')");
      VESICLE_CHECK(in.size() == 4, in.location()
                                        << ": " << name << " is a polygon with " << in.size() - 1
                                        << " vertices; only triangles are supported (expected "
                                           "'f a b c'; triangulate the polygons)");
      Face face{{}, {}, in.line_number()};
      for (int k = 0; k < 3; ++k) {
        // Corner forms a, a/t, a/t/n, a//n: the vertex index is before the first '/'.
        const std::string_view corner = in.token(1 + k);
        const long long index =
            in.parse_integer(corner.substr(0, corner.find('/')), "a vertex index of " + name);
        VESICLE_CHECK(index != 0, in.location() << ": " << name
                                                << " has vertex index 0; OBJ indices start at 1");
        // Negative indices count back from the latest vertex (-1 = the latest).
        const long long resolved =
            index > 0 ? index - 1 : static_cast<long long>(vertices.size()) + index;
        VESICLE_CHECK(resolved >= 0, in.location() << ": " << name << " has relative vertex index "
                                                   << index << " but only " << vertices.size()
                                                   << " vertices precede it");
        face.corner[k] = resolved;
        face.written[k] = index;
      }
      VESICLE_CHECK(face.corner[0] != face.corner[1] && face.corner[1] != face.corner[2] &&
                        face.corner[2] != face.corner[0],
                    in.location() << ": degenerate " << name << ": repeated vertex ("
                                  << face.written[0] << ", " << face.written[1] << ", "
                                  << face.written[2] << ")");
      faces.push_back(face);
    } else if (keyword == "vt" || keyword == "vn" || keyword == "vp" || keyword == "g" ||
               keyword == "o" || keyword == "s" || keyword == "l" || keyword == "p" ||
               keyword == "usemtl" || keyword == "mtllib") {
      continue;
    } else {
      VESICLE_THROW(in.location() << ": unknown OBJ statement '" << keyword
                                  << "'; expected 'v' or 'f' (vt, vn, vp, g, o, s, l, p, usemtl, "
                                     "mtllib are ignored)");
    }
  }
  VESICLE_CHECK(!vertices.empty(), path << ": no vertices ('v x y z' lines) found");
  VESICLE_CHECK(!faces.empty(), path << ": no faces ('f a b c' lines) found");
  const long long n_vertices = static_cast<long long>(vertices.size());
  std::vector<TriangleMesh::Triangle> triangles;
  triangles.reserve(faces.size());
  for (const Face& face : faces) {
    TriangleMesh::Triangle tri{};
    for (int k = 0; k < 3; ++k) {
      VESICLE_CHECK(face.corner[k] < n_vertices, path << ":" << face.line << ": vertex index "
                                                      << face.written[k] << " is beyond the "
                                                      << n_vertices << " vertices of the file");
      tri[k] = static_cast<Index>(face.corner[k]);
    }
    triangles.push_back(tri);
  }
  return build_linear_surface(
      path, " (vertices and triangles numbered from 0 in file order; OBJ indices are 1-based)",
      vertices, std::move(triangles));
}

}  // namespace

SurfaceMeshData read_obj(const std::string& path) {
  LineReader in(path, '#');
  return parse_obj(in);
}

SurfaceMeshData read_obj(std::istream& stream, const std::string& source) {
  LineReader in(stream, source, '#');
  return parse_obj(in);
}

}  // namespace vesicle
