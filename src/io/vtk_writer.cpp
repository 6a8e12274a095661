#include "io/vtk_writer.hpp"

#include <fmt/format.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <string_view>

#include "common/error.hpp"
#include "io/atomic_file.hpp"

namespace vesicle {

namespace {

constexpr std::uint8_t vtk_quadratic_triangle = 22;
constexpr int nodes_per_cell = 6;

/// Name rules shared by point and cell fields; `kind` is "point" or "cell".
template <typename Field>
void check_field(const Field& field, const std::vector<Field>& existing, Index expected_rows,
                 std::string_view kind, std::string_view row_meaning) {
  VESICLE_CHECK(!field.name.empty(), "VtkWriter: " << kind << " field with an empty name");
  for (char c : field.name) {
    const bool control = static_cast<unsigned char>(c) < 0x20 || c == 0x7f;
    VESICLE_CHECK(!control && c != '<' && c != '>' && c != '&' && c != '"' && c != '\'',
                  "VtkWriter: " << kind << " field name '" << field.name
                                << "' contains a control or XML-special character (<>&\"')");
  }
  for (const Field& other : existing) {
    VESICLE_CHECK(other.name != field.name,
                  "VtkWriter: " << kind << " field '" << field.name << "' added twice");
  }
  VESICLE_CHECK(field.values.rows() == expected_rows,
                "VtkWriter: " << kind << " field '" << field.name << "' has "
                              << field.values.rows() << " rows, expected " << expected_rows
                              << " (" << row_meaning << ")");
  VESICLE_CHECK(field.values.cols() == 1 || field.values.cols() == 3,
                "VtkWriter: " << kind << " field '" << field.name << "' has "
                              << field.values.cols() << " columns, expected 1 (scalar) or 3 "
                              << "(vector)");
}

/// One binary array of the appended block, described in the XML header.
struct AppendedArray {
  std::string xml_type;  // Float64, Int64, UInt8
  std::string name;
  Index components = 1;
  std::uint64_t bytes = 0;
};

/// One appended array: its UInt64 byte count, then its bytes.
template <typename T>
void write_block(AtomicFileWriter& out, const T* data, std::size_t count) {
  const std::uint64_t bytes = count * sizeof(T);
  out.write(std::string_view(reinterpret_cast<const char*>(&bytes), sizeof bytes));
  out.write(std::string_view(reinterpret_cast<const char*>(data), bytes));
}

/// Tuples interleaved (x0 y0 z0 x1 ...), as VTK stores multi-component arrays.
void write_block(AtomicFileWriter& out, const Eigen::MatrixXd& values) {
  std::vector<double> interleaved(static_cast<std::size_t>(values.size()));
  std::size_t k = 0;
  for (Index i = 0; i < values.rows(); ++i) {
    for (Index j = 0; j < values.cols(); ++j) interleaved[k++] = values(i, j);
  }
  write_block(out, interleaved.data(), interleaved.size());
}

std::string data_array_tag(const AppendedArray& array, std::uint64_t offset) {
  return fmt::format(
      "        <DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"appended\" "
      "offset=\"{}\"/>\n",
      array.xml_type, array.name, array.components, offset);
}

}  // namespace

VtkWriter::VtkWriter(const TriangleMesh& mesh, const Points& nodes) : mesh_(mesh), nodes_(nodes) {
  VESICLE_CHECK(nodes.rows() == mesh.n_p2_nodes(),
                "VtkWriter: node array has " << nodes.rows() << " rows, the mesh has "
                                             << mesh.n_p2_nodes() << " P2 nodes");
}

VtkWriter& VtkWriter::add_point_field(PointField field) {
  check_field(field, point_fields_, mesh_.n_p2_nodes(), "point", "one per P2 node");
  point_fields_.push_back(std::move(field));
  return *this;
}

VtkWriter& VtkWriter::add_point_scalar(std::string name, const VecX& values) {
  return add_point_field({std::move(name), values});
}

VtkWriter& VtkWriter::add_point_vector(std::string name, const Points& values) {
  return add_point_field({std::move(name), values});
}

VtkWriter& VtkWriter::add_cell_field(CellField field) {
  check_field(field, cell_fields_, mesh_.n_triangles(), "cell", "one per triangle");
  cell_fields_.push_back(std::move(field));
  return *this;
}

VtkWriter& VtkWriter::add_cell_scalar(std::string name, const VecX& values) {
  return add_cell_field({std::move(name), values});
}

VtkWriter& VtkWriter::set_time(Real time) {
  VESICLE_CHECK(std::isfinite(time), "VtkWriter: time must be finite, got " << time);
  time_ = time;
  return *this;
}

void VtkWriter::write(const std::filesystem::path& path) const {
  const auto n_points = static_cast<std::uint64_t>(mesh_.n_p2_nodes());
  const auto n_cells = static_cast<std::uint64_t>(mesh_.n_triangles());
  auto float_array = [](const std::string& name, Index components, std::uint64_t tuples) {
    return AppendedArray{"Float64", name, components,
                         tuples * static_cast<std::uint64_t>(components) * sizeof(double)};
  };

  // Header: every array's offset follows from the sizes of the arrays before it.
  std::uint64_t offset = 0;
  auto place = [&offset](const AppendedArray& array) {
    const std::uint64_t here = offset;
    offset += sizeof(std::uint64_t) + array.bytes;
    return data_array_tag(array, here);
  };
  std::string header = "<?xml version=\"1.0\"?>\n";
  header += fmt::format(
      "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"{}\" "
      "header_type=\"UInt64\">\n",
      std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian");
  header += "  <UnstructuredGrid>\n";
  if (time_) {
    header += fmt::format(
        "    <FieldData>\n"
        "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
        "format=\"ascii\">{}</DataArray>\n"
        "    </FieldData>\n",
        *time_);
  }
  header += fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", n_points,
                        n_cells);
  header += "      <PointData>\n";
  for (const PointField& field : point_fields_) {
    header += place(float_array(field.name, static_cast<Index>(field.values.cols()), n_points));
  }
  header += "      </PointData>\n      <CellData>\n";
  for (const CellField& field : cell_fields_) {
    header += place(float_array(field.name, static_cast<Index>(field.values.cols()), n_cells));
  }
  header += "      </CellData>\n      <Points>\n";
  header += place(float_array("Points", 3, n_points));
  header += "      </Points>\n      <Cells>\n";
  header += place({"Int64", "connectivity", 1, n_cells * nodes_per_cell * sizeof(std::int64_t)});
  header += place({"Int64", "offsets", 1, n_cells * sizeof(std::int64_t)});
  header += place({"UInt8", "types", 1, n_cells * sizeof(std::uint8_t)});
  header += "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n";
  header += "  <AppendedData encoding=\"raw\">\n   _";

  // Appended data, in the order of the header.
  AtomicFileWriter out(path);
  out.write(header);
  for (const PointField& field : point_fields_) write_block(out, field.values);
  for (const CellField& field : cell_fields_) write_block(out, field.values);
  write_block(out, nodes_.data(), static_cast<std::size_t>(nodes_.size()));  // row-major

  std::vector<std::int64_t> connectivity;
  connectivity.reserve(n_cells * nodes_per_cell);
  std::vector<std::int64_t> offsets;
  offsets.reserve(n_cells);
  for (Index t = 0; t < mesh_.n_triangles(); ++t) {
    for (Index node : mesh_.p2_nodes(t)) connectivity.push_back(node);
    offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
  }
  write_block(out, connectivity.data(), connectivity.size());
  write_block(out, offsets.data(), offsets.size());
  const std::vector<std::uint8_t> types(n_cells, vtk_quadratic_triangle);
  write_block(out, types.data(), types.size());

  out.write("\n  </AppendedData>\n</VTKFile>\n");
  out.commit();
}

void write_vtu(const std::filesystem::path& path, const TriangleMesh& mesh, const Points& nodes,
               std::vector<PointField> point_data, std::vector<CellField> cell_data) {
  VtkWriter writer(mesh, nodes);
  for (PointField& field : point_data) writer.add_point_field(std::move(field));
  for (CellField& field : cell_data) writer.add_cell_field(std::move(field));
  writer.write(path);
}

}  // namespace vesicle
