#include "io/ply_reader.hpp"

#include <algorithm>
#include <array>
#include <string>

#include "common/error.hpp"
#include "io/line_reader.hpp"
#include "io/surface_mesh_builder.hpp"

namespace vesicle {

namespace {

struct Property {
  std::string name;
  bool is_list = false;
};

struct Element {
  std::string name;
  long long count = 0;
  std::vector<Property> properties;
};

bool is_ply_type(std::string_view type) {
  static constexpr std::array<std::string_view, 16> types = {
      "char", "uchar", "short", "ushort", "int",   "uint",   "float",   "double",
      "int8", "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64"};
  return std::find(types.begin(), types.end(), type) != types.end();
}

std::vector<Element> read_header(LineReader& in) {
  in.expect_line("'ply'");
  VESICLE_CHECK(in.line() == "ply",
                in.location() << ": expected the PLY magic line 'ply', got '" << in.line() << "'");
  in.expect_line("'format ascii 1.0'");
  VESICLE_CHECK(in.size() == 3 && in.token(0) == "format",
                in.location() << ": expected 'format ascii 1.0', got '" << in.line() << "'");
  VESICLE_CHECK(in.token(1) == "ascii", in.location() << ": PLY format '" << in.token(1)
                                                      << "' is not supported; expected 'ascii'");
  std::vector<Element> elements;
  while (true) {
    in.expect_line("'end_header'");
    const std::string_view keyword = in.token(0);
    if (keyword == "end_header") break;
    if (keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "element") {
      in.expect_tokens(3, "words in 'element <name> <count>'");
      const long long count = in.integer(2, "the element count");
      VESICLE_CHECK(count >= 0 && count < (1LL << 30),
                    in.location() << ": expected a non-negative element count, got " << count);
      elements.push_back({std::string(in.token(1)), count, {}});
    } else if (keyword == "property") {
      VESICLE_CHECK(!elements.empty(), in.location()
                                           << ": 'property' before any 'element' declaration");
      if (in.size() >= 2 && in.token(1) == "list") {
        in.expect_tokens(5, "words in 'property list <count type> <item type> <name>'");
        VESICLE_CHECK(is_ply_type(in.token(2)) && is_ply_type(in.token(3)),
                      in.location() << ": unknown PLY type in '" << in.line() << "'");
        elements.back().properties.push_back({std::string(in.token(4)), true});
      } else {
        in.expect_tokens(3, "words in 'property <type> <name>'");
        VESICLE_CHECK(is_ply_type(in.token(1)),
                      in.location() << ": unknown PLY type '" << in.token(1) << "'");
        elements.back().properties.push_back({std::string(in.token(2)), false});
      }
    } else {
      VESICLE_THROW(in.location() << ": unexpected PLY header line '" << in.line()
                                  << "'; expected element, property, comment or end_header");
    }
  }
  return elements;
}

// Index of the property called one of `names` in `element`, or -1.
int find_property(const Element& element, std::initializer_list<std::string_view> names) {
  for (std::size_t p = 0; p < element.properties.size(); ++p) {
    for (std::string_view name : names) {
      if (element.properties[p].name == name) return static_cast<int>(p);
    }
  }
  return -1;
}

SurfaceMeshData parse_ply(LineReader& in) {
  const std::string& path = in.path();
  const std::vector<Element> elements = read_header(in);

  // Face indices are checked against the declared vertex count (elements may come in any order).
  long long n_vertices = 0;
  for (const Element& element : elements) {
    if (element.name == "vertex") n_vertices = element.count;
  }
  // Grown as lines are read, not sized from the header: a header may claim 10^9 vertices.
  std::vector<Vec3> vertices;
  std::vector<TriangleMesh::Triangle> triangles;
  bool have_vertices = false;
  bool have_faces = false;
  for (const Element& element : elements) {
    const bool is_vertex = element.name == "vertex";
    const bool is_face = element.name == "face";
    std::array<int, 3> xyz{-1, -1, -1};
    int indices = -1;
    if (is_vertex) {
      have_vertices = true;
      for (int k = 0; k < 3; ++k) {
        xyz[k] = find_property(element, {std::string_view(&"xyz"[k], 1)});
        VESICLE_CHECK(xyz[k] >= 0 && !element.properties[xyz[k]].is_list,
                      path << ": element 'vertex' has no scalar property '"
                           << "xyz"[k] << "'");
      }
      vertices.clear();  // a later 'element vertex' replaces an earlier one
    }
    if (is_face) {
      have_faces = true;
      indices = find_property(element, {"vertex_indices", "vertex_index"});
      VESICLE_CHECK(indices >= 0 && element.properties[indices].is_list,
                    path << ": element 'face' has no list property 'vertex_indices'");
    }
    for (long long i = 0; i < element.count; ++i) {
      const std::string name = element.name + " " + std::to_string(i);
      in.expect_line(name + " of " + std::to_string(element.count) +
                     " (file has fewer than its header says)");
      // Walk the properties in declaration order over the tokens of the line.
      std::size_t token = 0;
      TriangleMesh::Triangle tri{};
      Vec3 x;
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const Property& property = element.properties[p];
        const std::string what = "property '" + property.name + "' of " + name;
        if (!property.is_list) {
          if (is_vertex && (int(p) == xyz[0] || int(p) == xyz[1] || int(p) == xyz[2])) {
            const int k = int(p) == xyz[0] ? 0 : (int(p) == xyz[1] ? 1 : 2);
            x[k] = in.coordinate(token, what);
          } else {
            in.real(token, what);
          }
          ++token;
          continue;
        }
        const long long n = in.integer(token++, "the list length of " + what);
        VESICLE_CHECK(n >= 0, in.location() << ": negative list length " << n << " for " << what);
        if (is_face && int(p) == indices) {
          VESICLE_CHECK(n == 3, in.location() << ": " << name << " has " << n
                                              << " vertices; only triangles are supported "
                                                 "(expected 3)");
          for (int k = 0; k < 3; ++k) {
            const long long index = in.integer(token++, "a vertex index of " + name);
            VESICLE_CHECK(index >= 0 && index < n_vertices,
                          in.location() << ": " << name << " has vertex index " << index
                                        << " outside [0, " << n_vertices << ")");
            tri[k] = static_cast<Index>(index);
          }
        } else {
          for (long long k = 0; k < n; ++k) in.real(token++, what);
        }
      }
      VESICLE_CHECK(token == in.size(), in.location() << ": expected " << token << " numbers for "
                                                      << name << ", got " << in.size());
      if (is_vertex) vertices.push_back(x);
      if (is_face) {
        VESICLE_CHECK(tri[0] != tri[1] && tri[1] != tri[2] && tri[2] != tri[0],
                      in.location() << ": degenerate " << name << ": repeated vertex (" << tri[0]
                                    << ", " << tri[1] << ", " << tri[2] << ")");
        triangles.push_back(tri);
      }
    }
  }
  VESICLE_CHECK(have_vertices, path << ": no 'element vertex' declared in the PLY header");
  VESICLE_CHECK(have_faces, path << ": no 'element face' declared in the PLY header");
  VESICLE_CHECK(!in.next(), in.location()
                                << ": expected end of file after the declared elements, got '"
                                << in.line() << "'");
  return build_linear_surface(path, "", vertices, std::move(triangles));
}

}  // namespace

SurfaceMeshData read_ply(const std::string& path) {
  LineReader in(path);
  return parse_ply(in);
}

SurfaceMeshData read_ply(std::istream& stream, const std::string& source) {
  LineReader in(stream, source);
  return parse_ply(in);
}

}  // namespace vesicle
