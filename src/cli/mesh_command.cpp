#include "cli/mesh_command.hpp"

#include <fmt/core.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "fe/lagrange.hpp"
#include "fe/quadrature.hpp"
#include "io/mesh_reader.hpp"
#include "io/vtk_writer.hpp"
#include "mesh/ellipsoid.hpp"
#include "mesh/icosphere.hpp"
#include "mesh/mesh_quality.hpp"
#include "mesh/torus.hpp"

namespace vesicle::cli {

namespace {

/// Options shared by every `vesicle mesh` subcommand.
struct OutputOptions {
  std::string output;  ///< .vtu path; empty: report only
  bool json = false;
};

struct IcosphereOptions {
  int level = 3;
  Real radius = 1.0;
};

struct EllipsoidOptions {
  int level = 3;
  std::vector<Real> axes = {1.0, 0.8, 0.6};
};

struct TorusOptions {
  Real R = 1.0;
  Real r = 0.4;
  int n_major = 48;
  int n_minor = 16;
};

/// Area and enclosed volume of the curved P2 surface (the isoparametric map of every
/// triangle), by quadrature; exact for the volume (degree-4 integrand), degree 6 for the area.
struct CurvedMeasures {
  Real area = 0;
  Real volume = 0;  ///< (1/3) int x . nu, positive for outward orientation
};

CurvedMeasures curved_measures(const TriangleMesh& mesh, const Points& nodes) {
  const QuadratureRule& rule = triangle_quadrature(6);
  std::vector<Eigen::VectorXd> values;
  std::vector<Eigen::MatrixX2d> gradients;
  for (const Vec2& point : rule.points) {
    values.push_back(lagrange_values(LagrangeOrder::P2, point));
    gradients.push_back(lagrange_gradients(LagrangeOrder::P2, point));
  }
  CurvedMeasures measures;
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    const auto element_nodes = mesh.p2_nodes(t);
    Eigen::Matrix<double, 3, 6> x;
    for (int a = 0; a < 6; ++a) x.col(a) = nodes.row(element_nodes[a]).transpose();
    for (Index q = 0; q < rule.size(); ++q) {
      const Vec3 position = x * values[q];
      const Mat32 J = x * gradients[q];
      const Vec3 normal_times_area = J.col(0).cross(J.col(1));
      measures.area += rule.weights[q] * normal_times_area.norm();
      measures.volume += rule.weights[q] * position.dot(normal_times_area) / 3.0;
    }
  }
  return measures;
}

/// Smallest interior angle of each flat vertex triangle, in degrees (#triangles x 1).
VecX min_angle_per_triangle(const TriangleMesh& mesh, const Points& nodes) {
  VecX result(mesh.n_triangles());
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    const auto& tri = mesh.triangle(t);
    result[t] = min_angle_degrees(nodes.row(tri[0]).transpose(), nodes.row(tri[1]).transpose(),
                                  nodes.row(tri[2]).transpose());
  }
  return result;
}

/// The report as JSON: the single source of both output forms.
nlohmann::ordered_json quality_report(const std::string& source, const SurfaceMeshData& data,
                                      const std::string& output) {
  const MeshQuality q = mesh_quality(data.mesh, data.nodes);
  const CurvedMeasures curved = curved_measures(data.mesh, data.nodes);
  nlohmann::ordered_json report = {
      {"source", source},
      {"triangles", q.n_triangles},
      {"vertices", q.n_vertices},
      {"edges", q.n_edges},
      {"p2_nodes", data.mesh.n_p2_nodes()},
      {"min_angle_degrees", q.min_angle_degrees},
      {"max_angle_degrees", q.max_angle_degrees},
      {"min_edge_length", q.min_edge_length},
      {"max_edge_length", q.max_edge_length},
      {"area", curved.area},
      {"volume", curved.volume},
      {"flat_area", q.area},
      {"flat_volume", q.volume},
      {"euler_characteristic", q.euler_characteristic},
      // A closed orientable surface (every mesh passed the load checks): chi = 2 - 2 g.
      {"genus", (2 - q.euler_characteristic) / 2},
      {"output",
       output.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(output)}};
  return report;
}

void print_report(const nlohmann::ordered_json& r) {
  fmt::print("mesh: {}\n", r["source"].get<std::string>());
  fmt::print("  triangles             {} (quadratic, P2)\n", r["triangles"].get<Index>());
  fmt::print("  vertices              {}\n", r["vertices"].get<Index>());
  fmt::print("  edges                 {}\n", r["edges"].get<Index>());
  fmt::print("  P2 nodes              {}\n", r["p2_nodes"].get<Index>());
  fmt::print("  min angle             {:.4f} deg\n", r["min_angle_degrees"].get<double>());
  fmt::print("  max angle             {:.4f} deg\n", r["max_angle_degrees"].get<double>());
  fmt::print("  min edge length       {:.6g}\n", r["min_edge_length"].get<double>());
  fmt::print("  max edge length       {:.6g}\n", r["max_edge_length"].get<double>());
  fmt::print("  area                  {:.10g} (flat triangles: {:.10g})\n", r["area"].get<double>(),
             r["flat_area"].get<double>());
  fmt::print("  enclosed volume       {:.10g} (flat triangles: {:.10g})\n",
             r["volume"].get<double>(), r["flat_volume"].get<double>());
  fmt::print("  Euler characteristic  {} (genus {})\n", r["euler_characteristic"].get<Index>(),
             r["genus"].get<Index>());
  if (!r["output"].is_null()) fmt::print("wrote {}\n", r["output"].get<std::string>());
}

/// Writes the .vtu (if requested), then prints the report.
void finish(const std::string& source, const SurfaceMeshData& data, const OutputOptions& options) {
  if (!options.output.empty()) {
    VtkWriter(data.mesh, data.nodes)
        .add_cell_scalar("min_angle", min_angle_per_triangle(data.mesh, data.nodes))
        .write(options.output);
  }
  const nlohmann::ordered_json report = quality_report(source, data, options.output);
  if (options.json) {
    fmt::print("{}\n", report.dump(2));
  } else {
    print_report(report);
  }
}

constexpr const char* report_note =
    "The report gives the area and enclosed volume of the curved P2 surface, and those of the "
    "flat vertex triangles; angles and edge lengths are those of the flat vertex triangles.";

/// Adds a subcommand with --output and --json whose callback builds the mesh with `make`
/// (returning the mesh and a one-line description of its source) and finishes.
CLI::App* add_mesh_subcommand(CLI::App& mesh, const std::string& name,
                              const std::string& description, const std::string& example,
                              std::function<std::pair<std::string, SurfaceMeshData>()> make) {
  auto output = std::make_shared<OutputOptions>();
  CLI::App* cmd = mesh.add_subcommand(name, description);
  cmd->footer("Example:\n  " + example + "\n" + report_note);
  cmd->add_option("--output,-o", output->output,
                  "write the mesh to this .vtu file (quadratic triangles, cell data min_angle "
                  "in degrees); without it only the report is printed");
  cmd->add_flag("--json", output->json, "print the quality report as one JSON object");
  cmd->callback([output, make = std::move(make)] {
    const auto [source, data] = make();
    finish(source, data, *output);
  });
  return cmd;
}

std::string format_real(Real value) { return fmt::format("{}", value); }

}  // namespace

void add_mesh_command(CLI::App& app) {
  CLI::App* mesh = app.add_subcommand(
      "mesh",
      "Generate or load a closed P2 surface mesh, print its quality report (element, vertex and "
      "P2 node counts, min/max angle, min/max edge length, area, enclosed volume, Euler "
      "characteristic and genus) and optionally write it to a .vtu file");
  mesh->require_subcommand(1);

  auto icosphere = std::make_shared<IcosphereOptions>();
  CLI::App* ico = add_mesh_subcommand(
      *mesh, "icosphere",
      "Icosphere of refinement level L (20 * 4^L triangles) and radius R, every P2 node on the "
      "exact sphere",
      "vesicle mesh icosphere --level 3 --output sphere.vtu", [icosphere] {
        return std::pair{fmt::format("icosphere (level {}, radius {})", icosphere->level,
                                     format_real(icosphere->radius)),
                         make_icosphere(icosphere->level, icosphere->radius)};
      });
  ico->add_option("--level,-l", icosphere->level, "refinement level L >= 0")->capture_default_str();
  ico->add_option("--radius", icosphere->radius, "sphere radius > 0")->capture_default_str();

  auto ellipsoid = std::make_shared<EllipsoidOptions>();
  CLI::App* ell = add_mesh_subcommand(
      *mesh, "ellipsoid",
      "Ellipsoid (x/a)^2 + (y/b)^2 + (z/c)^2 = 1: the level-L icosphere mapped by "
      "(x, y, z) -> (a x, b y, c z), every P2 node on the exact ellipsoid",
      "vesicle mesh ellipsoid --level 4 --axes 1.2 1 0.8 --json", [ellipsoid] {
        const auto& a = ellipsoid->axes;
        return std::pair{fmt::format("ellipsoid (level {}, axes {} {} {})", ellipsoid->level,
                                     format_real(a[0]), format_real(a[1]), format_real(a[2])),
                         make_ellipsoid(ellipsoid->level, a[0], a[1], a[2])};
      });
  ell->add_option("--level,-l", ellipsoid->level, "refinement level L >= 0 of the icosphere")
      ->capture_default_str();
  ell->add_option("--axes", ellipsoid->axes, "the three semi-axes a b c (along x, y, z), > 0")
      ->expected(3)
      ->capture_default_str();

  auto torus = std::make_shared<TorusOptions>();
  CLI::App* tor = add_mesh_subcommand(
      *mesh, "torus",
      "Torus of revolution about z, (sqrt(x^2 + y^2) - R)^2 + z^2 = r^2 (genus 1): a periodic "
      "n-major x n-minor grid, two triangles per cell, every P2 node on the exact torus",
      "vesicle mesh torus --R 1 --r 0.4 --n-major 48 --n-minor 16 --output torus.vtu", [torus] {
        return std::pair{
            fmt::format("torus (R {}, r {}, n_major {}, n_minor {})", format_real(torus->R),
                        format_real(torus->r), torus->n_major, torus->n_minor),
            make_torus(torus->R, torus->r, torus->n_major, torus->n_minor)};
      });
  tor->add_option("--R,--major-radius", torus->R, "major radius: z axis to the tube's centre")
      ->capture_default_str();
  tor->add_option("--r,--minor-radius", torus->r, "minor (tube) radius, 0 < r < R")
      ->capture_default_str();
  tor->add_option("--n-major", torus->n_major, "grid cells around the z axis, >= 3")
      ->capture_default_str();
  tor->add_option("--n-minor", torus->n_minor, "grid cells around the tube, >= 3")
      ->capture_default_str();

  auto file = std::make_shared<std::string>();
  std::string extensions;
  for (const auto& extension : supported_mesh_extensions()) {
    extensions += (extensions.empty() ? "" : ", ") + extension;
  }
  CLI::App* load = add_mesh_subcommand(
      *mesh, "load",
      "Read a mesh file (" + extensions +
          "; Gmsh 2.2/4.1 ASCII with 3- or 6-node triangles, OFF/OBJ/PLY linear triangles with "
          "edge nodes at the edge midpoints) and check it: closed 2-manifold, outward "
          "orientation, no degenerate or duplicate triangles",
      "vesicle mesh load surface.msh --output surface.vtu", [file] {
        return std::pair{*file, read_mesh(*file)};
      });
  load->add_option("file", *file, "mesh file (" + extensions + ")")->required();

  // Set after the subcommands: CLI11 copies a parent's footer into subcommands created later.
  mesh->footer(
      "Run `vesicle mesh <generator> --help` for its options. Examples:\n"
      "  vesicle mesh icosphere --level 3 --output sphere.vtu\n"
      "  vesicle mesh ellipsoid --level 4 --axes 1.2 1 0.8 --json\n"
      "  vesicle mesh torus --R 1 --r 0.4 --n-major 48 --n-minor 16 --output torus.vtu\n"
      "  vesicle mesh load surface.msh --output surface.vtu");
}

}  // namespace vesicle::cli
