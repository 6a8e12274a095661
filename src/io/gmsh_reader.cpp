#include "io/gmsh_reader.hpp"

#include <array>
#include <string>
#include <unordered_map>

#include "common/error.hpp"
#include "io/line_reader.hpp"
#include "io/surface_mesh_builder.hpp"

namespace vesicle {

namespace {

struct GmshElementType {
  int type;
  int dimension;
  int n_nodes;
  const char* name;
};

// The fixed-size element types of the Gmsh format (gmsh/src/common/GmshDefines.h).
constexpr GmshElementType element_types[] = {{1, 1, 2, "2-node line"},
                                             {2, 2, 3, "3-node triangle"},
                                             {3, 2, 4, "4-node quadrangle"},
                                             {4, 3, 4, "4-node tetrahedron"},
                                             {5, 3, 8, "8-node hexahedron"},
                                             {6, 3, 6, "6-node prism"},
                                             {7, 3, 5, "5-node pyramid"},
                                             {8, 1, 3, "3-node line"},
                                             {9, 2, 6, "6-node triangle"},
                                             {10, 2, 9, "9-node quadrangle"},
                                             {11, 3, 10, "10-node tetrahedron"},
                                             {12, 3, 27, "27-node hexahedron"},
                                             {13, 3, 18, "18-node prism"},
                                             {14, 3, 14, "14-node pyramid"},
                                             {15, 0, 1, "point"},
                                             {16, 2, 8, "8-node quadrangle"},
                                             {17, 3, 20, "20-node hexahedron"},
                                             {18, 3, 15, "15-node prism"},
                                             {19, 3, 13, "13-node pyramid"},
                                             {20, 2, 9, "9-node triangle"},
                                             {21, 2, 10, "10-node triangle"},
                                             {22, 2, 12, "12-node triangle"},
                                             {23, 2, 15, "15-node triangle"},
                                             {24, 2, 15, "15-node incomplete triangle"},
                                             {25, 2, 21, "21-node triangle"},
                                             {26, 1, 4, "4-node line"},
                                             {27, 1, 5, "5-node line"},
                                             {28, 1, 6, "6-node line"},
                                             {29, 3, 20, "20-node tetrahedron"},
                                             {30, 3, 35, "35-node tetrahedron"},
                                             {31, 3, 56, "56-node tetrahedron"},
                                             {92, 3, 64, "64-node hexahedron"},
                                             {93, 3, 125, "125-node hexahedron"}};

const GmshElementType* find_element_type(long long type) {
  for (const GmshElementType& t : element_types) {
    if (t.type == type) return &t;
  }
  return nullptr;
}

constexpr const char* supported_triangles =
    "only 3-node (type 2) and 6-node (type 9) triangles are supported";

class GmshParser {
 public:
  explicit GmshParser(LineReader& in) : in_(in) {}

  SurfaceMeshData parse() {
    bool have_format = false, have_nodes = false, have_elements = false;
    while (in_.next()) {
      const std::string section = in_.line();
      VESICLE_CHECK(section.size() > 1 && section[0] == '$' && in_.size() == 1,
                    in_.location()
                        << ": expected a section header such as $Nodes, got '" << section << "'");
      if (!have_format) {
        VESICLE_CHECK(section == "$MeshFormat", in_.location()
                                                    << ": expected $MeshFormat as the first "
                                                       "section of a Gmsh file, got '"
                                                    << section << "'");
        parse_format();
        have_format = true;
      } else if (section == "$Nodes") {
        VESICLE_CHECK(!have_nodes, in_.location() << ": second $Nodes section; expected one");
        version4_ ? parse_nodes_v4() : parse_nodes_v2();
        have_nodes = true;
      } else if (section == "$Elements") {
        VESICLE_CHECK(!have_elements, in_.location() << ": second $Elements section; expected one");
        version4_ ? parse_elements_v4() : parse_elements_v2();
        have_elements = true;
      } else {
        skip_section(section.substr(1));
      }
    }
    VESICLE_CHECK(have_format, in_.path() << ": empty file; expected a Gmsh $MeshFormat section");
    VESICLE_CHECK(have_nodes, in_.path() << ": no $Nodes section");
    VESICLE_CHECK(have_elements, in_.path() << ": no $Elements section");
    VESICLE_CHECK(!triangles_.empty(),
                  in_.path() << ": no triangles in $Elements; " << supported_triangles);
    return assemble();
  }

 private:
  struct Node {
    Vec3 x;
    int line;
  };
  struct Triangle {
    long long tag;
    std::array<long long, 6> nodes;  // node tags
    int n_nodes;
    int line;
  };

  std::string file_line(int line) const { return in_.path() + ":" + std::to_string(line); }

  // Next line of a section body; a '$' line here means the section ended early.
  void data_line(const std::string& what) {
    in_.expect_line(what);
    VESICLE_CHECK(in_.token(0)[0] != '$', in_.location() << ": expected " << what << ", got '"
                                                         << in_.line() << "' (section ends early)");
  }

  void expect_end(const std::string& name, const std::string& after) {
    in_.expect_line("$End" + name);
    VESICLE_CHECK(in_.line() == "$End" + name, in_.location()
                                                   << ": expected $End" << name << " after "
                                                   << after << ", got '" << in_.line() << "'");
  }

  void skip_section(const std::string& name) {
    const std::string end = "$End" + name;
    const int start = in_.line_number();
    while (true) {
      VESICLE_CHECK(in_.next(), in_.path()
                                    << ":" << in_.line_number()
                                    << ": unexpected end of file (truncated?): expected " << end
                                    << " to close the section opened on line " << start);
      if (in_.line() == end) return;
    }
  }

  void parse_format() {
    data_line("the format line 'version file-type data-size'");
    in_.expect_tokens(3, "fields in the format line 'version file-type data-size'");
    const std::string version(in_.token(0));
    const long long file_type = in_.integer(1, "the file type (0 = ASCII)");
    VESICLE_CHECK(file_type == 0, in_.location() << ": binary Gmsh files are not supported; "
                                                    "expected ASCII (file-type 0), got "
                                                 << file_type);
    const Real number = in_.real(0, "the format version");
    if (number >= 2.0 && number < 3.0) {
      version4_ = false;
    } else if (version == "4.1") {
      version4_ = true;
    } else {
      VESICLE_THROW(in_.location() << ": Gmsh format version " << version
                                   << " is not supported; expected 2.2 or 4.1 (ASCII)");
    }
    expect_end("MeshFormat", "the format line");
  }

  void add_node(long long tag, const Vec3& x) {
    const auto [it, inserted] = node_row_.try_emplace(tag, nodes_.size());
    VESICLE_CHECK(inserted, in_.location()
                                << ": duplicate node tag " << tag << " (first defined on line "
                                << nodes_[it->second].line << ")");
    nodes_.push_back({x, in_.line_number()});
    node_tags_.push_back(tag);
  }

  Vec3 read_coordinates(std::size_t first, const std::string& name) {
    Vec3 x;
    for (int k = 0; k < 3; ++k) {
      x[k] = in_.coordinate(first + k, std::string(1, "xyz"[k]) + " coordinate of " + name);
    }
    return x;
  }

  void parse_nodes_v2() {
    data_line("the number of nodes");
    in_.expect_tokens(1, "number (the node count)");
    const long long n = in_.integer(0, "the node count");
    VESICLE_CHECK(n >= 0, in_.location() << ": expected a non-negative node count, got " << n);
    for (long long i = 0; i < n; ++i) {
      const std::string name = "node " + std::to_string(i + 1) + " of " + std::to_string(n);
      data_line(name + " ('tag x y z')");
      in_.expect_tokens(4, "numbers for " + name + " ('tag x y z')");
      const long long tag = in_.integer(0, "the tag of " + name);
      add_node(tag, read_coordinates(1, name + " (tag " + std::to_string(tag) + ")"));
    }
    expect_end("Nodes", std::to_string(n) + " nodes");
  }

  void parse_nodes_v4() {
    data_line("the $Nodes header 'numEntityBlocks numNodes minNodeTag maxNodeTag'");
    in_.expect_tokens(
        4, "numbers in the $Nodes header 'numEntityBlocks numNodes minNodeTag maxNodeTag'");
    const long long n_blocks = in_.integer(0, "numEntityBlocks");
    const long long n_nodes = in_.integer(1, "numNodes");
    long long count = 0;
    for (long long b = 0; b < n_blocks; ++b) {
      const std::string block =
          "node block " + std::to_string(b + 1) + " of " + std::to_string(n_blocks);
      data_line("the header of " + block + " ('entityDim entityTag parametric numNodesInBlock')");
      in_.expect_tokens(4, "numbers in the header of " + block +
                               " ('entityDim entityTag parametric numNodesInBlock')");
      const long long dim = in_.integer(0, "entityDim");
      const long long parametric = in_.integer(2, "parametric");
      const long long n = in_.integer(3, "numNodesInBlock");
      VESICLE_CHECK(dim >= 0 && dim <= 3 && (parametric == 0 || parametric == 1) && n >= 0,
                    in_.location() << ": expected entityDim in 0..3, parametric 0 or 1 and "
                                      "numNodesInBlock >= 0 in the header of "
                                   << block << ", got '" << in_.line() << "'");
      std::vector<long long> tags;  // not reserved: n comes from the file unchecked
      for (long long i = 0; i < n; ++i) {
        data_line("the tag of node " + std::to_string(i + 1) + " of " + block);
        in_.expect_tokens(1, "node tag");
        tags.push_back(in_.integer(0, "a node tag"));
      }
      const std::size_t n_numbers = 3 + (parametric == 1 ? dim : 0);
      for (long long i = 0; i < n; ++i) {
        const std::string name = "node " + std::to_string(tags[i]);
        data_line("the coordinates of " + name);
        in_.expect_tokens(n_numbers,
                          std::string("numbers for ") + name +
                              (n_numbers == 3 ? " ('x y z')" : " ('x y z' + parameters)"));
        add_node(tags[i], read_coordinates(0, name));
      }
      count += n;
    }
    VESICLE_CHECK(count == n_nodes, in_.location() << ": the $Nodes header announces " << n_nodes
                                                   << " nodes but its blocks hold " << count);
    expect_end("Nodes", std::to_string(n_nodes) + " nodes");
  }

  // One element; `first_node` is the token index of its first node tag.
  void add_element(long long tag, long long type, long long dim, std::size_t first_node) {
    const GmshElementType* info = find_element_type(type);
    if (dim < 0) {
      VESICLE_CHECK(info != nullptr, in_.location() << ": unknown Gmsh element type " << type
                                                    << " for element " << tag);
      dim = info->dimension;
    }
    if (dim != 2) return;  // points, lines and volume elements are not part of the surface
    VESICLE_CHECK(type == 2 || type == 9,
                  in_.location() << ": element " << tag << " has unsupported type " << type
                                 << (info ? std::string(" (") + info->name + ")" : std::string())
                                 << "; " << supported_triangles);
    const int n_nodes = type == 2 ? 3 : 6;
    VESICLE_CHECK(in_.size() - first_node == std::size_t(n_nodes),
                  in_.location() << ": expected " << n_nodes << " node tags for element " << tag
                                 << " (type " << type << ", " << info->name << "), got "
                                 << in_.size() - first_node);
    if (!triangles_.empty()) {
      VESICLE_CHECK(triangles_.front().n_nodes == n_nodes,
                    in_.location()
                        << ": element " << tag << " is a " << info->name << " but element "
                        << triangles_.front().tag << " (line " << triangles_.front().line
                        << ") has " << triangles_.front().n_nodes
                        << " nodes; expected all triangles of one order");
    }
    Triangle t{tag, {}, n_nodes, in_.line_number()};
    for (int k = 0; k < n_nodes; ++k) {
      t.nodes[k] = in_.integer(first_node + k, "a node tag of element " + std::to_string(tag));
      for (int l = 0; l < k; ++l) {
        VESICLE_CHECK(t.nodes[l] != t.nodes[k], in_.location() << ": degenerate element " << tag
                                                               << ": repeated node " << t.nodes[k]);
      }
    }
    triangles_.push_back(t);
  }

  void parse_elements_v2() {
    data_line("the number of elements");
    in_.expect_tokens(1, "number (the element count)");
    const long long n = in_.integer(0, "the element count");
    VESICLE_CHECK(n >= 0, in_.location() << ": expected a non-negative element count, got " << n);
    for (long long i = 0; i < n; ++i) {
      const std::string name = "element " + std::to_string(i + 1) + " of " + std::to_string(n);
      data_line(name + " ('tag type n-tags tags... nodes...')");
      VESICLE_CHECK(in_.size() >= 3, in_.location() << ": expected 'tag type n-tags tags... "
                                                       "nodes...' for "
                                                    << name << ", got '" << in_.line() << "'");
      const long long tag = in_.integer(0, "the tag of " + name);
      const long long type = in_.integer(1, "the type of element " + std::to_string(tag));
      const long long n_tags = in_.integer(2, "the tag count of element " + std::to_string(tag));
      VESICLE_CHECK(n_tags >= 0 && n_tags <= static_cast<long long>(in_.size()) - 3,
                    in_.location()
                        << ": element " << tag << " announces " << n_tags
                        << " tags but the line has only " << in_.size() - 3 << " more numbers");
      add_element(tag, type, -1, 3 + n_tags);
    }
    expect_end("Elements", std::to_string(n) + " elements");
  }

  void parse_elements_v4() {
    data_line("the $Elements header 'numEntityBlocks numElements minElementTag maxElementTag'");
    in_.expect_tokens(4,
                      "numbers in the $Elements header 'numEntityBlocks numElements "
                      "minElementTag maxElementTag'");
    const long long n_blocks = in_.integer(0, "numEntityBlocks");
    const long long n_elements = in_.integer(1, "numElements");
    long long count = 0;
    for (long long b = 0; b < n_blocks; ++b) {
      const std::string block =
          "element block " + std::to_string(b + 1) + " of " + std::to_string(n_blocks);
      data_line("the header of " + block +
                " ('entityDim entityTag elementType numElementsInBlock')");
      in_.expect_tokens(4, "numbers in the header of " + block +
                               " ('entityDim entityTag elementType numElementsInBlock')");
      const long long dim = in_.integer(0, "entityDim");
      const long long type = in_.integer(2, "elementType");
      const long long n = in_.integer(3, "numElementsInBlock");
      VESICLE_CHECK(dim >= 0 && dim <= 3 && n >= 0,
                    in_.location() << ": expected entityDim in 0..3 and numElementsInBlock >= 0 "
                                      "in the header of "
                                   << block << ", got '" << in_.line() << "'");
      for (long long i = 0; i < n; ++i) {
        data_line("element " + std::to_string(i + 1) + " of " + block + " ('tag nodes...')");
        const long long tag = in_.integer(0, "an element tag");
        add_element(tag, type, dim, 1);
      }
      count += n;
    }
    VESICLE_CHECK(count == n_elements, in_.location()
                                           << ": the $Elements header announces " << n_elements
                                           << " elements but its blocks hold " << count);
    expect_end("Elements", std::to_string(n_elements) + " elements");
  }

  SurfaceMeshData assemble() {
    const std::string note =
        " (vertices: triangle corner nodes numbered from 0 in $Nodes order; triangles numbered "
        "from 0 in $Elements order)";
    std::vector<std::array<std::size_t, 6>> rows(triangles_.size());
    for (std::size_t t = 0; t < triangles_.size(); ++t) {
      const Triangle& tri = triangles_[t];
      for (int k = 0; k < tri.n_nodes; ++k) {
        const auto it = node_row_.find(tri.nodes[k]);
        VESICLE_CHECK(it != node_row_.end(), file_line(tri.line)
                                                 << ": element " << tri.tag << " references node "
                                                 << tri.nodes[k] << ", which is not in $Nodes");
        rows[t][k] = it->second;
      }
    }
    std::vector<Vec3> positions(nodes_.size());
    for (std::size_t i = 0; i < nodes_.size(); ++i) positions[i] = nodes_[i].x;
    P2SurfaceNames names;
    names.location = [&](std::size_t t) { return file_line(triangles_[t].line); };
    names.triangle = [&](std::size_t t) { return "element " + std::to_string(triangles_[t].tag); };
    names.other_triangle = [&](std::size_t t) {
      return "element " + std::to_string(triangles_[t].tag) + " (line " +
             std::to_string(triangles_[t].line) + ")";
    };
    names.node = [&](std::size_t row) { return std::to_string(node_tags_[row]); };
    return build_p2_surface(in_.path(), note, positions, rows,
                            triangles_.front().n_nodes == 6, names);
  }

  LineReader& in_;
  bool version4_ = false;
  std::vector<Node> nodes_;
  std::vector<long long> node_tags_;
  std::unordered_map<long long, std::size_t> node_row_;
  std::vector<Triangle> triangles_;
};

}  // namespace

SurfaceMeshData read_gmsh(const std::string& path) {
  LineReader in(path);
  return GmshParser(in).parse();
}

SurfaceMeshData read_gmsh(std::istream& stream, const std::string& source) {
  LineReader in(stream, source);
  return GmshParser(in).parse();
}

}  // namespace vesicle
