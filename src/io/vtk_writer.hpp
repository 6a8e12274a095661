#pragma once
// VTK XML UnstructuredGrid (.vtu) output of a P2 surface: one VTK_QUADRATIC_TRIANGLE per
// triangle, every P2 node a point, fields sampled at the P2 nodes (or per triangle).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/types.hpp"
#include "mesh/triangle_mesh.hpp"

namespace vesicle {

/// A field with one tuple per P2 node: `values` is #nodes x 1 (scalar) or #nodes x 3 (vector,
/// components x, y, z). Row i belongs to P2 node i in TriangleMesh's numbering.
struct PointField {
  std::string name;
  Eigen::MatrixXd values;
};

/// A field with one tuple per triangle: `values` is #triangles x 1 or #triangles x 3
/// (e.g. element quality, element index).
struct CellField {
  std::string name;
  Eigen::MatrixXd values;
};

/// Writes a P2 surface and fields sampled on it as a .vtu file for ParaView / VTK.
///
/// File layout: VTKFile version 1.0, header_type UInt64, native byte order; one Piece with
/// #P2 nodes points (Float64 x 3) and #triangles cells of type 22 (VTK_QUADRATIC_TRIANGLE),
/// whose 6 points are TriangleMesh::p2_nodes(t) in that order (3 vertices, then the edge nodes
/// of local edges (0,1), (1,2), (2,0): VTK's own order). Connectivity and offsets are Int64,
/// types UInt8, fields Float64. All arrays are binary, in one `<AppendedData encoding="raw">`
/// block (each array: a UInt64 byte count, then the bytes; `offset` counts from the byte after
/// the '_' marker). The optional time goes to FieldData "TimeValue" (ASCII, exact round trip).
///
/// Fields are checked when added: the name must be non-empty, unique within point (resp. cell)
/// data and free of control characters and XML-special characters `<>&"'`; the row count must
/// be #nodes (resp. #triangles) and the column count 1 or 3. Violations throw vesicle::Error
/// naming the field. Non-finite values are written as they are (useful to look at a blow-up).
///
/// The mesh and nodes are referenced, not copied: they must outlive the writer. Fields are
/// copied. The file is written atomically (AtomicFileWriter): a reader never sees half a file.
class VtkWriter {
 public:
  /// `nodes` is #P2 nodes x 3 (mesh.n_p2_nodes() rows); throws vesicle::Error otherwise.
  VtkWriter(const TriangleMesh& mesh, const Points& nodes);

  /// Adds a field per P2 node (#nodes x 1 or x 3). Returns *this for chaining.
  VtkWriter& add_point_field(PointField field);
  VtkWriter& add_point_scalar(std::string name, const VecX& values);
  /// `values` is #nodes x 3 (e.g. a velocity or the normal).
  VtkWriter& add_point_vector(std::string name, const Points& values);
  /// Adds a field per triangle (#triangles x 1 or x 3).
  VtkWriter& add_cell_field(CellField field);
  VtkWriter& add_cell_scalar(std::string name, const VecX& values);
  /// Stores the physical time in the file's FieldData as "TimeValue" (must be finite).
  VtkWriter& set_time(Real time);

  /// Writes the file atomically. Throws vesicle::Error naming `path` on an I/O error.
  void write(const std::filesystem::path& path) const;

 private:
  const TriangleMesh& mesh_;
  const Points& nodes_;
  std::vector<PointField> point_fields_;
  std::vector<CellField> cell_fields_;
  std::optional<Real> time_;
};

/// One-call form of VtkWriter: writes `mesh` with P2 node positions `nodes` (#nodes x 3) and the
/// given fields to `path`. Same checks and format as VtkWriter.
void write_vtu(const std::filesystem::path& path, const TriangleMesh& mesh, const Points& nodes,
               std::vector<PointField> point_data = {}, std::vector<CellField> cell_data = {});

}  // namespace vesicle
