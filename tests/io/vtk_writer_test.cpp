// Tests of io/vtk_writer and io/pvd_writer: the .vtu is parsed back by a minimal reader of our
// own format (header XML + raw appended blocks) and compared bit for bit with the inputs. The
// real VTK library reads the same kind of file in the io_check_vtu_with_vtk test
// (write_sample_vtu.cpp + check_vtu.py).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "io/pvd_writer.hpp"
#include "io/vtk_writer.hpp"
#include "mesh/icosphere.hpp"

#include "temporary_folder.hpp"

namespace vesicle {
namespace {

namespace fs = std::filesystem;

class IoFolder : public testing::TemporaryFolderTest {};
using testing::read_file;


std::map<std::string, std::string> xml_attributes(const std::string& text) {
  std::map<std::string, std::string> result;
  const std::regex attribute(R"re(([A-Za-z_]+)="([^"]*)")re");
  for (std::sregex_iterator it(text.begin(), text.end(), attribute), end; it != end; ++it) {
    result[(*it)[1]] = (*it)[2];
  }
  return result;
}

/// One DataArray of the file: its attributes, the section it is in and its decoded bytes.
struct ParsedArray {
  std::string section;  // PointData, CellData, Points, Cells
  std::map<std::string, std::string> attributes;
  std::string bytes;
};

/// Minimal reader of the files VtkWriter writes (not a general VTK reader).
struct ParsedVtu {
  std::map<std::string, std::string> root;  // VTKFile attributes
  long n_points = -1;
  long n_cells = -1;
  std::string time_value;  // FieldData TimeValue text, empty if absent
  std::map<std::string, ParsedArray> arrays;  // key "section/name"

  explicit ParsedVtu(const std::string& file) {
    const std::string marker = "<AppendedData encoding=\"raw\">";
    const std::size_t appended = file.find(marker);
    if (appended == std::string::npos) throw Error("no raw AppendedData");
    const std::string header = file.substr(0, appended);
    const std::size_t underscore = file.find('_', appended + marker.size());
    if (underscore == std::string::npos) throw Error("no '_' marker");
    const std::size_t data_start = underscore + 1;

    std::smatch match;
    if (!std::regex_search(header, match, std::regex("<VTKFile([^>]*)>"))) {
      throw Error("no VTKFile");
    }
    root = xml_attributes(match[1]);
    if (!std::regex_search(header, match, std::regex("<Piece([^>]*)>"))) throw Error("no Piece");
    const auto piece = xml_attributes(match[1]);
    n_points = std::stol(piece.at("NumberOfPoints"));
    n_cells = std::stol(piece.at("NumberOfCells"));
    if (std::regex_search(header, match,
                          std::regex(R"re(Name="TimeValue"[^>]*>([^<]*)</DataArray>)re"))) {
      time_value = match[1];
    }

    const std::regex data_array("<DataArray([^>]*)/>");
    const std::regex section_tag("<(PointData|CellData|Points|Cells)>");
    std::size_t end_of_data = data_start;
    for (std::sregex_iterator it(header.begin(), header.end(), data_array), end; it != end;
         ++it) {
      ParsedArray array;
      array.attributes = xml_attributes((*it)[1]);
      // The section is the last section start tag before this DataArray.
      const std::string before = header.substr(0, static_cast<std::size_t>(it->position()));
      for (std::sregex_iterator s(before.begin(), before.end(), section_tag), send; s != send;
           ++s) {
        array.section = (*s)[1];
      }
      if (array.attributes.at("format") != "appended") throw Error("not appended");
      const std::size_t at = data_start + std::stoull(array.attributes.at("offset"));
      std::uint64_t size = 0;
      std::memcpy(&size, file.data() + at, sizeof size);
      if (at + sizeof size + size > file.size()) throw Error("block past the end of the file");
      array.bytes = file.substr(at + sizeof size, size);
      end_of_data = std::max<std::size_t>(end_of_data, at + sizeof size + size);
      arrays[array.section + "/" + array.attributes.at("Name")] = std::move(array);
    }
    if (file.substr(end_of_data) != "\n  </AppendedData>\n</VTKFile>\n") {
      throw Error("unexpected bytes after the appended data");
    }
  }

  const ParsedArray& array(const std::string& key) const {
    auto it = arrays.find(key);
    if (it == arrays.end()) throw Error("no array " + key);
    return it->second;
  }
};

template <typename T>
std::string as_bytes(const std::vector<T>& values) {
  return std::string(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

/// Row-major (tuple-interleaved) bytes of a matrix.
std::string as_bytes(const Eigen::MatrixXd& values) {
  std::vector<double> interleaved;
  for (Eigen::Index i = 0; i < values.rows(); ++i) {
    for (Eigen::Index j = 0; j < values.cols(); ++j) interleaved.push_back(values(i, j));
  }
  return as_bytes(interleaved);
}

std::string thrown_message(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& error) {
    return error.what();
  }
  return "<nothing thrown>";
}

class VtkWriterTest : public IoFolder {};

TEST_F(VtkWriterTest, IcosphereRoundTripIsBitExact) {
  const SurfaceMeshData sphere = make_icosphere(2);
  const TriangleMesh& mesh = sphere.mesh;
  ASSERT_EQ(mesh.n_triangles(), 320);
  ASSERT_EQ(mesh.n_p2_nodes(), 642);

  // Values with full 53-bit mantissas, so a lossy conversion anywhere would show.
  VecX phi(mesh.n_p2_nodes());
  Points u(mesh.n_p2_nodes(), 3);
  for (Index i = 0; i < mesh.n_p2_nodes(); ++i) {
    phi(i) = std::sin(1.0 + i) / 3.0;
    for (int k = 0; k < 3; ++k) u(i, k) = std::cos(0.5 * i + k) / 7.0;
  }
  VecX quality = VecX::LinSpaced(mesh.n_triangles(), 0.0, 1.0 / 3.0);

  const fs::path path = folder_ / "sphere.vtu";
  VtkWriter(mesh, sphere.nodes)
      .add_point_scalar("phi", phi)
      .add_point_vector("u", u)
      .add_cell_scalar("quality", quality)
      .set_time(0.1)
      .write(path);
  EXPECT_EQ(files(), std::vector<std::string>{"sphere.vtu"});

  const ParsedVtu vtu(read_file(path));
  EXPECT_EQ(vtu.root.at("type"), "UnstructuredGrid");
  EXPECT_EQ(vtu.root.at("version"), "1.0");
  EXPECT_EQ(vtu.root.at("header_type"), "UInt64");
  EXPECT_EQ(vtu.root.at("byte_order"), "LittleEndian");
  EXPECT_EQ(vtu.n_points, 642);
  EXPECT_EQ(vtu.n_cells, 320);
  EXPECT_EQ(vtu.time_value, "0.1");
  EXPECT_EQ(vtu.arrays.size(), 7u);

  const ParsedArray& points = vtu.array("Points/Points");
  EXPECT_EQ(points.attributes.at("type"), "Float64");
  EXPECT_EQ(points.attributes.at("NumberOfComponents"), "3");
  EXPECT_EQ(points.bytes, as_bytes(Eigen::MatrixXd(sphere.nodes)));

  std::vector<std::int64_t> connectivity, offsets;
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    for (Index node : mesh.p2_nodes(t)) connectivity.push_back(node);
    offsets.push_back(6 * (t + 1));
  }
  EXPECT_EQ(vtu.array("Cells/connectivity").attributes.at("type"), "Int64");
  EXPECT_EQ(vtu.array("Cells/connectivity").bytes, as_bytes(connectivity));
  EXPECT_EQ(vtu.array("Cells/offsets").attributes.at("type"), "Int64");
  EXPECT_EQ(vtu.array("Cells/offsets").bytes, as_bytes(offsets));
  EXPECT_EQ(vtu.array("Cells/types").attributes.at("type"), "UInt8");
  EXPECT_EQ(vtu.array("Cells/types").bytes, std::string(320, char{22}));

  const ParsedArray& phi_array = vtu.array("PointData/phi");
  EXPECT_EQ(phi_array.attributes.at("type"), "Float64");
  EXPECT_EQ(phi_array.attributes.at("NumberOfComponents"), "1");
  EXPECT_EQ(phi_array.bytes, as_bytes(Eigen::MatrixXd(phi)));
  const ParsedArray& u_array = vtu.array("PointData/u");
  EXPECT_EQ(u_array.attributes.at("NumberOfComponents"), "3");
  EXPECT_EQ(u_array.bytes, as_bytes(Eigen::MatrixXd(u)));
  EXPECT_EQ(vtu.array("CellData/quality").bytes, as_bytes(Eigen::MatrixXd(quality)));
}

TEST_F(VtkWriterTest, FreeFunctionWritesTheSameFile) {
  const SurfaceMeshData sphere = make_icosphere(1);
  const VecX z = sphere.nodes.col(2);
  write_vtu(folder_ / "a.vtu", sphere.mesh, sphere.nodes, {{"z", z}, {"x", sphere.nodes}});
  VtkWriter(sphere.mesh, sphere.nodes)
      .add_point_scalar("z", z)
      .add_point_vector("x", sphere.nodes)
      .write(folder_ / "b.vtu");
  EXPECT_EQ(read_file(folder_ / "a.vtu"), read_file(folder_ / "b.vtu"));
  const ParsedVtu vtu(read_file(folder_ / "a.vtu"));
  EXPECT_EQ(vtu.n_cells, 80);
  EXPECT_TRUE(vtu.time_value.empty());
}

TEST_F(VtkWriterTest, RewriteReplacesTheFileWhole) {
  const SurfaceMeshData sphere = make_icosphere(1);
  const fs::path path = folder_ / "out.vtu";
  write_vtu(path, sphere.mesh, sphere.nodes, {{"phi", VecX::Ones(sphere.mesh.n_p2_nodes())}});
  write_vtu(path, sphere.mesh, sphere.nodes);
  const ParsedVtu vtu(read_file(path));
  EXPECT_EQ(vtu.arrays.count("PointData/phi"), 0u);
  EXPECT_EQ(files(), std::vector<std::string>{"out.vtu"});
}

TEST_F(VtkWriterTest, RejectsBadFieldsWithClearMessages) {
  const SurfaceMeshData sphere = make_icosphere(1);
  const Index n = sphere.mesh.n_p2_nodes();
  VtkWriter writer(sphere.mesh, sphere.nodes);
  writer.add_point_scalar("phi", VecX::Zero(n));

  EXPECT_NE(thrown_message([&] { writer.add_point_scalar("short", VecX::Zero(n - 1)); })
                .find("point field 'short' has 161 rows, expected 162"),
            std::string::npos);
  EXPECT_NE(thrown_message([&] {
              writer.add_point_field({"tensor", Eigen::MatrixXd::Zero(n, 2)});
            }).find("'tensor' has 2 columns, expected 1 (scalar) or 3"),
            std::string::npos);
  EXPECT_NE(thrown_message([&] { writer.add_point_scalar("phi", VecX::Zero(n)); })
                .find("point field 'phi' added twice"),
            std::string::npos);
  EXPECT_NE(thrown_message([&] { writer.add_point_scalar("", VecX::Zero(n)); })
                .find("empty name"),
            std::string::npos);
  EXPECT_NE(thrown_message([&] { writer.add_point_scalar("a<b", VecX::Zero(n)); })
                .find("'a<b' contains a control or XML-special character"),
            std::string::npos);
  EXPECT_NE(thrown_message([&] { writer.add_cell_scalar("q", VecX::Zero(n)); })
                .find("cell field 'q' has 162 rows, expected 80 (one per triangle)"),
            std::string::npos);
  EXPECT_NE(thrown_message([&] { writer.set_time(std::nan("")); }).find("time must be finite"),
            std::string::npos);
  // The same name may be used once in point data and once in cell data.
  EXPECT_NO_THROW(writer.add_cell_scalar("phi", VecX::Zero(80)));

  const Points too_few = sphere.nodes.topRows(n - 1);
  EXPECT_NE(thrown_message([&] { VtkWriter(sphere.mesh, too_few); })
                .find("node array has 161 rows, the mesh has 162 P2 nodes"),
            std::string::npos);
}

TEST_F(VtkWriterTest, UnwritableFolderNamesThePath) {
  const SurfaceMeshData sphere = make_icosphere(0);
  const fs::path path = folder_ / "missing" / "out.vtu";
  const std::string message = thrown_message([&] { write_vtu(path, sphere.mesh, sphere.nodes); });
  EXPECT_NE(message.find(path.string()), std::string::npos) << message;
  EXPECT_NE(message.find("No such file or directory"), std::string::npos) << message;
}

class PvdWriterTest : public IoFolder {};

TEST_F(PvdWriterTest, EveryAddLeavesAValidCollection) {
  const fs::path path = folder_ / "run.pvd";
  PvdWriter pvd = PvdWriter::create(path);
  EXPECT_TRUE(read_pvd(path).empty());
  const std::vector<double> times = {0.0, 0.1, 0.30000000000000004, 1.0 / 3.0 + 0.5, 2.5e7};
  for (std::size_t k = 0; k < times.size(); ++k) {
    pvd.add(times[k], "out_" + std::to_string(k) + ".vtu");
    const std::vector<PvdEntry> read = read_pvd(path);
    ASSERT_EQ(read.size(), k + 1);
    for (std::size_t j = 0; j <= k; ++j) {
      EXPECT_EQ(read[j].time, times[j]);  // exact: shortest round-trip decimal
      EXPECT_EQ(read[j].file, "out_" + std::to_string(j) + ".vtu");
    }
  }
  EXPECT_EQ(files(), std::vector<std::string>{"run.pvd"});
  const std::string text = read_file(path);
  EXPECT_NE(text.find("<VTKFile type=\"Collection\""), std::string::npos);
  EXPECT_NE(text.find("<DataSet timestep=\"0.1\" group=\"\" part=\"0\" file=\"out_1.vtu\"/>"),
            std::string::npos);
}

TEST_F(PvdWriterTest, ReopenAppendsAndRemoveAfterDropsLaterSteps) {
  const fs::path path = folder_ / "run.pvd";
  {
    PvdWriter pvd = PvdWriter::create(path);
    pvd.add(0.0, "s0.vtu");
    pvd.add(1.0, "s1.vtu");
    pvd.add(2.0, "s2.vtu");
  }
  PvdWriter pvd = PvdWriter::reopen(path);
  ASSERT_EQ(pvd.entries().size(), 3u);
  EXPECT_EQ(pvd.entries()[2].file, "s2.vtu");
  pvd.remove_after(1.0);  // restart from a checkpoint at t = 1
  EXPECT_EQ(read_pvd(path).size(), 2u);
  pvd.add(1.5, "restart/s1.5 & more.vtu");
  const std::vector<PvdEntry> read = read_pvd(path);
  ASSERT_EQ(read.size(), 3u);
  EXPECT_EQ(read[2].time, 1.5);
  EXPECT_EQ(read[2].file, "restart/s1.5 & more.vtu");
  EXPECT_NE(read_file(path).find("s1.5 &amp; more.vtu"), std::string::npos);
}

TEST_F(PvdWriterTest, RejectsBadEntries) {
  const fs::path path = folder_ / "run.pvd";
  PvdWriter pvd = PvdWriter::create(path);
  pvd.add(1.0, "a.vtu");
  EXPECT_NE(thrown_message([&] { pvd.add(1.0, "b.vtu"); })
                .find("time 1 of 'b.vtu' is not after the last entry's time 1"),
            std::string::npos);
  EXPECT_NE(thrown_message([&] { pvd.add(2.0, "/abs/b.vtu"); }).find("must be relative"),
            std::string::npos);
  EXPECT_NE(thrown_message([&] { pvd.add(2.0, ""); }).find("empty file name"),
            std::string::npos);
  EXPECT_NE(thrown_message([&] { pvd.add(INFINITY, "c.vtu"); }).find("time must be finite"),
            std::string::npos);
  EXPECT_EQ(read_pvd(path).size(), 1u);  // failed adds change nothing
  EXPECT_EQ(pvd.entries().size(), 1u);
}

TEST_F(PvdWriterTest, MalformedCollectionNamesFileAndLine) {
  const fs::path path = folder_ / "bad.pvd";
  std::ofstream(path) << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\">\n"
                         "<Collection>\n<DataSet timestep=\"x1\" file=\"a.vtu\"/>\n"
                         "</Collection>\n</VTKFile>\n";
  const std::string message = thrown_message([&] { PvdWriter::reopen(path); });
  EXPECT_NE(message.find(path.string() + ":4: timestep 'x1' is not a number"),
            std::string::npos)
      << message;

  std::ofstream(path) << "<VTKFile type=\"UnstructuredGrid\"></VTKFile>";
  EXPECT_NE(thrown_message([&] { read_pvd(path); }).find("is not of type=\"Collection\""),
            std::string::npos);
  const std::string missing = thrown_message([&] { read_pvd(folder_ / "none.pvd"); });
  EXPECT_NE(missing.find("cannot open '" + (folder_ / "none.pvd").string() + "'"),
            std::string::npos)
      << missing;
}

}  // namespace
}  // namespace vesicle
