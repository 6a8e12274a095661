// The bad-input catalogue: one committed file per defect (tests/data/meshes/bad, listed in its
// README.md), plus a few Gmsh-specific defects written on the fly. Each test checks that the
// one-line message names the file, the line where there is one, and the defect.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/error.hpp"
#include "io/mesh_reader.hpp"
#include "mesh_fixtures.hpp"

namespace vesicle {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

std::string bad_file(const std::string& name) {
  return vesicle::testing::data_dir() + "/meshes/bad/" + name;
}

// The message of read_mesh(path), or "" if it did not throw.
std::string read_error(const std::string& path) {
  try {
    read_mesh(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// Every message is a single line that starts with the file (and line, if given).
void expect_one_line_about(const std::string& message, const std::string& prefix) {
  EXPECT_THAT(message, StartsWith(prefix));
  EXPECT_THAT(message, Not(HasSubstr("\n")));
}

TEST(BadMesh, OpenSurface) {
  const std::string path = bad_file("open.off");
  const std::string message = read_error(path);
  expect_one_line_about(message, path + ": ");
  EXPECT_THAT(message, HasSubstr("surface is not closed: edge (0, 3) belongs to only triangle 3"));
}

TEST(BadMesh, NonManifoldEdge) {
  const std::string path = bad_file("nonmanifold_edge.off");
  const std::string message = read_error(path);
  expect_one_line_about(message, path + ": ");
  EXPECT_THAT(message, HasSubstr("non-manifold edge (0, 1) shared by 4 triangles"));
}

TEST(BadMesh, NonManifoldVertex) {
  const std::string path = bad_file("nonmanifold_vertex.off");
  const std::string message = read_error(path);
  expect_one_line_about(message, path + ": ");
  EXPECT_THAT(message, HasSubstr("non-manifold vertex 0"));
}

TEST(BadMesh, InconsistentOrientation) {
  const std::string path = bad_file("inconsistent_orientation.obj");
  const std::string message = read_error(path);
  expect_one_line_about(message, path + ": ");
  EXPECT_THAT(message, AllOf(HasSubstr("inconsistent orientation: triangles 0 and 3"),
                             HasSubstr("in the same direction"),
                             HasSubstr("numbered from 0 in file order; OBJ indices are 1-based")));
}

TEST(BadMesh, InwardOrientation) {
  const std::string path = bad_file("inward.ply");
  const std::string message = read_error(path);
  expect_one_line_about(message, path + ": ");
  EXPECT_THAT(message, AllOf(HasSubstr("enclosed volume -1.33333 is negative"),
                             HasSubstr("normals point inward; reverse the vertex order")));
}

TEST(BadMesh, DuplicateTriangle) {
  const std::string path = bad_file("duplicate_triangle.off");
  const std::string message = read_error(path);
  expect_one_line_about(message, path + ": ");
  EXPECT_THAT(message, HasSubstr("duplicate triangle 8 (same vertices as triangle 0)"));
}

TEST(BadMesh, DegenerateTriangleRepeatedVertex) {
  const std::string path = bad_file("repeated_vertex.off");
  const std::string message = read_error(path);
  expect_one_line_about(message, path + ":11: ");
  EXPECT_THAT(message, HasSubstr("degenerate face 2: repeated vertex (1, 1, 4)"));
}

TEST(BadMesh, DegenerateTriangleZeroArea) {
  const std::string path = bad_file("zero_area.off");
  const std::string message = read_error(path);
  expect_one_line_about(message, path + ": ");
  EXPECT_THAT(message,
              AllOf(HasSubstr("degenerate triangle 5 (vertices 0, 4, 1)"), HasSubstr("zero area")));
}

TEST(BadMesh, IsolatedVertex) {
  const std::string path = bad_file("isolated_vertex.off");
  const std::string message = read_error(path);
  expect_one_line_about(message, path + ": ");
  EXPECT_THAT(message, HasSubstr("isolated vertex 6 (in no triangle)"));
}

TEST(BadMesh, NanCoordinate) {
  const std::string path = bad_file("nan_coordinate.obj");
  const std::string message = read_error(path);
  expect_one_line_about(message, path + ":3: ");
  EXPECT_THAT(message, HasSubstr("non-finite coordinate 'nan' for y coordinate of vertex 3"));
}

TEST(BadMesh, MalformedNumberWithLineNumber) {
  const std::string path = bad_file("malformed_number.off");
  const std::string message = read_error(path);
  expect_one_line_about(message, path + ":6: ");
  EXPECT_THAT(message, HasSubstr("malformed number '1.O' for y coordinate of vertex 3"));
}

TEST(BadMesh, ShortGmshNodeLine) {
  const std::string path = bad_file("short_node_line.msh");
  const std::string message = read_error(path);
  expect_one_line_about(message, path + ":8: ");
  EXPECT_THAT(message, HasSubstr("expected 4 numbers for node 3 of 6 ('tag x y z'), got 2"));
}

TEST(BadMesh, TruncatedOff) {
  const std::string path = bad_file("truncated.off");
  const std::string message = read_error(path);
  expect_one_line_about(message, path + ":13: ");
  EXPECT_THAT(message,
              AllOf(HasSubstr("unexpected end of file"), HasSubstr("expected face 5 of 8")));
}

TEST(BadMesh, TruncatedGmsh) {
  const std::string path = bad_file("truncated.msh");
  const std::string message = read_error(path);
  expect_one_line_about(message, path + ":18: ");
  EXPECT_THAT(message,
              AllOf(HasSubstr("unexpected end of file"), HasSubstr("expected element 5 of 8")));
}

TEST(BadMesh, UnsupportedGmshElement) {
  const std::string path = bad_file("quad.msh");
  const std::string message = read_error(path);
  expect_one_line_about(message, path + ":17: ");
  EXPECT_THAT(message, AllOf(HasSubstr("element 1 has unsupported type 3 (4-node quadrangle)"),
                             HasSubstr("only 3-node (type 2) and 6-node (type 9) triangles")));
}

TEST(BadMesh, ObjPolygon) {
  const std::string path = bad_file("polygon.obj");
  const std::string message = read_error(path);
  expect_one_line_about(message, path + ":9: ");
  EXPECT_THAT(message, AllOf(HasSubstr("polygon with 4 vertices"), HasSubstr("only triangles")));
}

TEST(BadMesh, PlyPolygon) {
  const std::string path = bad_file("polygon.ply");
  const std::string message = read_error(path);
  expect_one_line_about(message, path + ":14: ");
  EXPECT_THAT(message, AllOf(HasSubstr("face 0 has 4 vertices"), HasSubstr("only triangles")));
}

TEST(BadMesh, BinaryPly) {
  const std::string path = bad_file("binary.ply");
  const std::string message = read_error(path);
  expect_one_line_about(message, path + ":2: ");
  EXPECT_THAT(message, HasSubstr("'binary_little_endian' is not supported; expected 'ascii'"));
}

TEST(BadMesh, UnsupportedGmshVersion) {
  const std::string path = bad_file("version40.msh");
  const std::string message = read_error(path);
  expect_one_line_about(message, path + ":2: ");
  EXPECT_THAT(message, HasSubstr("version 4 is not supported; expected 2.2 or 4.1"));
}

TEST(BadMesh, UnknownObjStatement) {
  const std::string path = bad_file("unknown_statement.obj");
  const std::string message = read_error(path);
  expect_one_line_about(message, path + ":7: ");
  EXPECT_THAT(message, HasSubstr("unknown OBJ statement 'vx'"));
}

TEST(BadMesh, InconsistentGmshEdgeNodes) {
  const std::string path = bad_file("inconsistent_edge_nodes.msh");
  const std::string message = read_error(path);
  expect_one_line_about(message, path + ":29: ");
  EXPECT_THAT(message, AllOf(HasSubstr("inconsistent edge nodes: element 2"),
                             HasSubstr("edge node 200 but element 1 (line 28) gives it node 102")));
}

TEST(BadMesh, MissingFile) {
  EXPECT_EQ(read_error("no_such_mesh.off"),
            "cannot open mesh file 'no_such_mesh.off': No such file or directory");
  EXPECT_EQ(read_error("/no/such/dir/sphere.msh"),
            "cannot open mesh file '/no/such/dir/sphere.msh': No such file or directory");
}

TEST(BadMesh, EmptyFile) {
  const std::string path = bad_file("empty.off");
  const std::string message = read_error(path);
  expect_one_line_about(message, path + ":");
  EXPECT_THAT(message, AllOf(HasSubstr("unexpected end of file"), HasSubstr("expected the OFF header")));
}

TEST(BadMesh, DirectoryInsteadOfAFile) {
  const auto dir = std::filesystem::temp_directory_path() / "vesicle_a_folder.off";
  std::filesystem::create_directories(dir);
  EXPECT_EQ(read_error(dir.string()), "cannot open mesh file '" + dir.string() + "': Is a directory");
}

TEST(BadMesh, UnknownExtension) {
  const std::string message = read_error("sphere.stl");
  expect_one_line_about(message, "sphere.stl: unknown mesh file extension '.stl'");
  EXPECT_THAT(message, AllOf(HasSubstr("supported: .msh"), HasSubstr(".obj"), HasSubstr(".off"),
                             HasSubstr(".ply")));
  EXPECT_THAT(read_error("sphere"), HasSubstr("sphere: no file extension; supported: .msh"));
}

std::string replace_once(const std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.substr(0, at) + to + text.substr(at + from.size());
}

// Gmsh defects written on the fly: a 3-node octahedron with one modification.
class GmshDefect : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& nodes, const std::string& elements,
                    const std::string& format = "2.2 0 8") {
    const auto path = std::filesystem::temp_directory_path() / ("vesicle_" + name);
    std::ofstream(path) << "$MeshFormat\n"
                        << format << "\n$EndMeshFormat\n$Nodes\n"
                        << nodes << "$EndNodes\n$Elements\n"
                        << elements << "$EndElements\n";
    return path.string();
  }
  static constexpr const char* nodes =
      "6\n1 1 0 0\n2 -1 0 0\n3 0 1 0\n4 0 -1 0\n5 0 0 1\n6 0 0 -1\n";
  static constexpr const char* elements =
      "8\n1 2 0 1 3 5\n2 2 0 3 2 5\n3 2 0 2 4 5\n4 2 0 4 1 5\n"
      "5 2 0 3 1 6\n6 2 0 2 3 6\n7 2 0 4 2 6\n8 2 0 1 4 6\n";
};

TEST_F(GmshDefect, TheBaseFileIsGood) {
  EXPECT_EQ(read_error(write("good.msh", nodes, elements)), "");
}

TEST_F(GmshDefect, UndefinedNode) {
  const std::string e = replace_once(elements, "1 2 0 1 3 5", "1 2 0 1 3 9");
  const std::string path = write("undefined_node.msh", nodes, e);
  EXPECT_THAT(read_error(path),
              StartsWith(path + ":15: element 1 references node 9, which is not in $Nodes"));
}

TEST_F(GmshDefect, DuplicateNodeTag) {
  const std::string n = replace_once(nodes, "6 0 0 -1", "5 0 0 -1");
  const std::string path = write("duplicate_node.msh", n, elements);
  EXPECT_THAT(read_error(path),
              StartsWith(path + ":11: duplicate node tag 5 (first defined on line 10)"));
}

TEST_F(GmshDefect, BinaryFile) {
  const std::string path = write("binary.msh", nodes, elements, "2.2 1 8");
  EXPECT_THAT(read_error(path), StartsWith(path + ":2: binary Gmsh files are not supported"));
}

TEST_F(GmshDefect, MoreNodesThanAnnounced) {
  const std::string n = replace_once(nodes, "6\n1 1", "5\n1 1");
  const std::string path = write("extra_node.msh", n, elements);
  EXPECT_THAT(read_error(path),
              StartsWith(path + ":11: expected $EndNodes after 5 nodes, got '6 0 0 -1'"));
}

TEST_F(GmshDefect, FewerElementsThanAnnounced) {
  const std::string e = replace_once(elements, "8\n1 2", "9\n1 2");
  const std::string path = write("missing_element.msh", nodes, e);
  EXPECT_THAT(read_error(path), StartsWith(path + ":23: expected element 9 of 9"));
  EXPECT_THAT(read_error(path), HasSubstr("got '$EndElements' (section ends early)"));
}

TEST_F(GmshDefect, WrongNodeCountForTriangle) {
  const std::string e = replace_once(elements, "2 2 0 3 2 5", "2 2 0 3 2 5 4");
  const std::string path = write("long_triangle.msh", nodes, e);
  EXPECT_THAT(
      read_error(path),
      StartsWith(path +
                 ":16: expected 3 node tags for element 2 (type 2, 3-node triangle), got 4"));
}

TEST_F(GmshDefect, MixedTriangleOrders) {
  const std::string e = replace_once(elements, "2 2 0 3 2 5", "2 9 0 3 2 5 7 8 9");
  const std::string path = write("mixed_orders.msh", nodes, e);
  EXPECT_THAT(read_error(path), AllOf(StartsWith(path + ":16: element 2 is a 6-node triangle"),
                                      HasSubstr("expected all triangles of one order")));
}

TEST_F(GmshDefect, OpenSurfaceNotesTheNumbering) {
  const std::string e =
      replace_once(replace_once(elements, "8\n1 2", "7\n1 2"), "8 2 0 1 4 6\n", "");
  const std::string path = write("open.msh", nodes, e);
  EXPECT_THAT(read_error(path), AllOf(StartsWith(path + ": surface is not closed: edge"),
                                      HasSubstr("numbered from 0 in $Nodes order")));
}

TEST_F(GmshDefect, NoTriangles) {
  const std::string path = write("lines_only.msh", nodes, "1\n1 1 0 1 2\n");
  EXPECT_THAT(read_error(path), StartsWith(path + ": no triangles in $Elements"));
}

TEST_F(GmshDefect, UnknownSectionMustBeClosed) {
  const auto path = std::filesystem::temp_directory_path() / "vesicle_unclosed.msh";
  std::ofstream(path) << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n2 1 \"s\"\n";
  EXPECT_THAT(read_error(path.string()),
              AllOf(HasSubstr("unexpected end of file"),
                    HasSubstr("expected $EndPhysicalNames to close the section opened on line 4")));
}

}  // namespace
}  // namespace vesicle
