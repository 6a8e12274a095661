#include "time/simulation_output.hpp"

#include <fmt/core.h>

#include <regex>

#include "common/error.hpp"
#include "io/vtk_writer.hpp"

namespace vesicle {

namespace {
std::filesystem::path ensure_directory(const std::filesystem::path& directory) {
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  VESICLE_CHECK(!ec, "cannot create output folder '" << directory.string() << "': " << ec.message());
  return directory;
}

/// The VTU file of a step's snapshot, as listed in fields.pvd.
std::string snapshot_name(Index step) { return fmt::format("fields_{:06d}.vtu", step); }
}  // namespace

SimulationOutput::SimulationOutput(std::filesystem::path directory, int output_interval)
    : directory_(std::move(directory)),
      output_interval_(output_interval),
      diagnostics_(ensure_directory(directory_) / "diagnostics.csv", StepDiagnostics::columns()),
      pvd_(PvdWriter::create(directory_ / "fields.pvd")) {}

SimulationOutput::SimulationOutput(std::filesystem::path directory, int output_interval,
                                   CsvWriter diagnostics, PvdWriter pvd)
    : directory_(std::move(directory)),
      output_interval_(output_interval),
      diagnostics_(std::move(diagnostics)),
      pvd_(std::move(pvd)) {}

SimulationOutput SimulationOutput::resume(std::filesystem::path directory, int output_interval,
                                          const Simulation& simulation) {
  const Index step = simulation.step_count();
  CsvWriter diagnostics = CsvWriter::reopen(directory / "diagnostics.csv",
                                            StepDiagnostics::columns(),
                                            static_cast<std::size_t>(step) + 1);
  PvdWriter pvd = PvdWriter::reopen(directory / "fields.pvd");
  pvd.remove_after(simulation.time());
  // Snapshots of steps after the checkpoint are no longer listed: remove them so the folder
  // holds only this run's files.
  static const std::regex snapshot(R"(fields_(\d+)\.vtu)");
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    std::smatch m;
    const std::string name = entry.path().filename().string();
    if (std::regex_match(name, m, snapshot) && std::stol(m[1]) > step) {
      std::filesystem::remove(entry.path());
    }
  }
  const bool has_this_step = !pvd.entries().empty() &&
                            pvd.entries().back().file == snapshot_name(step);
  SimulationOutput output(std::move(directory), output_interval, std::move(diagnostics),
                          std::move(pvd));
  // A run stopped at this step wrote its snapshot already: the restart must not add it again.
  if (has_this_step) output.last_field_step_ = step;
  return output;
}

void SimulationOutput::record(const Simulation& simulation) {
  const std::vector<double> row = simulation.diagnostics().values();
  diagnostics_.write_row(std::span<const double>(row));
  const Index step = simulation.step_count();
  if (output_interval_ > 0 && step % output_interval_ == 0) write_fields(simulation);
}

void SimulationOutput::record_fields_if_missing(const Simulation& simulation) {
  if (output_interval_ > 0 && simulation.step_count() != last_field_step_) write_fields(simulation);
}

void SimulationOutput::write_fields(const Simulation& simulation) {
  const std::string name = snapshot_name(simulation.step_count());
  write_simulation_vtu(directory_ / name, simulation);
  pvd_.add(simulation.time(), name);
  last_field_step_ = simulation.step_count();
}

NodalCurvature nodal_normal_and_gaussian_curvature(const Simulation& simulation) {
  const TriangleMesh& mesh = simulation.surface().mesh();
  const SurfaceGeometry& geometry = simulation.surface().geometry();
  const Index n = mesh.n_p2_nodes();
  NodalCurvature c{Points::Zero(n, 3), VecX::Zero(n)};
  VecX count = VecX::Zero(n);
  const Eigen::MatrixX2d ref = lagrange_nodes(LagrangeOrder::P2);
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    const auto dofs = mesh.p2_nodes(t);
    for (int a = 0; a < 6; ++a) {
      const QuadraturePointGeometry g = geometry.evaluate(t, ref.row(a).transpose());
      c.nu.row(dofs[a]) += g.nu.transpose();
      c.K[dofs[a]] += g.K;
      count[dofs[a]] += 1;
    }
  }
  for (Index i = 0; i < n; ++i) {
    c.nu.row(i).normalize();
    c.K[i] /= count[i];
  }
  return c;
}

void write_simulation_vtu(const std::filesystem::path& path, const Simulation& simulation) {
  const TriangleMesh& mesh = simulation.surface().mesh();
  const SurfaceGeometry& geometry = simulation.surface().geometry();
  const SurfaceFields& f = simulation.fields();
  const Index n = mesh.n_p2_nodes();
  const auto [nu, K] = nodal_normal_and_gaussian_curvature(simulation);
  const Points u = to_points(f.u);
  Points u_tangential(n, 3);
  VecX u_normal(n), u_tangential_norm(n);
  for (Index i = 0; i < n; ++i) {
    u_normal[i] = u.row(i).dot(nu.row(i));
    u_tangential.row(i) = u.row(i) - u_normal[i] * nu.row(i);
    u_tangential_norm[i] = u_tangential.row(i).norm();
  }
  VecX p(n);
  p.head(mesh.n_vertices()) = f.p;
  for (Index e = 0; e < mesh.n_edges(); ++e) {
    p[mesh.n_vertices() + e] = 0.5 * (f.p[mesh.edge(e)[0]] + f.p[mesh.edge(e)[1]]);
  }
  VtkWriter writer(mesh, geometry.nodes());
  writer.set_time(simulation.time());
  writer.add_point_scalar("phi", f.phi).add_point_scalar("mu", f.mu);
  writer.add_point_vector("u", u).add_point_vector("Pu", u_tangential);
  writer.add_point_scalar("abs_Pu", u_tangential_norm).add_point_scalar("u_normal", u_normal);
  writer.add_point_scalar("p", p).add_point_scalar("K", K).add_point_vector("nu", nu);
  if (f.H.size() == n) writer.add_point_scalar("H", f.H);
  writer.write(path);
}

}  // namespace vesicle
