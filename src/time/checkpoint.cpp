#include "time/checkpoint.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <regex>

#include "common/error.hpp"
#include "common/version.hpp"
#include "io/record_file.hpp"

namespace vesicle {

namespace fs = std::filesystem;

namespace {

const char* const field_names[] = {"phi", "mu", "u", "p", "H", "Y"};

// The fields in the order of field_names (const or not).
template <typename Fields>
auto fields_of(Fields& f) {
  return std::array{&f.phi, &f.mu, &f.u, &f.p, &f.H, &f.Y};
}

std::string joined_columns() {
  std::string s;
  for (const std::string& c : StepDiagnostics::columns()) s += c + ",";
  return s;
}

Eigen::MatrixXd as_matrix(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::MatrixXd>(v.data(), static_cast<Eigen::Index>(v.size()), 1);
}

}  // namespace

Checkpoint read_checkpoint(const fs::path& path) {
  const RecordFile file = RecordFile::read(path);
  VESICLE_CHECK(file.text("diagnostics_columns") == joined_columns(),
                "checkpoint '" << path.string() << "' was written by vesicle "
                               << file.text("version")
                               << " with other diagnostics columns; it cannot be continued by "
                                  "this version ("
                               << version << ")");
  Checkpoint c;
  c.version = file.text("version");
  c.config = file.text("config");
  c.triangles = file.integers("triangles");
  if (file.has("bisection_history")) c.bisection_history = file.integers("bisection_history");
  SimulationState& s = c.state;
  const Index n = static_cast<Index>(file.integer("n_p2_nodes"));
  s.nodes = file.reals("nodes", n, 3);
  const auto fields = fields_of(s.fields);
  for (int k = 0; k < 6; ++k) *fields[k] = file.reals(field_names[k], -1, 1);
  s.w = file.reals("w", 3 * n, 1);
  s.t = file.real("t");
  s.step = static_cast<Index>(file.integer("step"));
  const Eigen::MatrixXd d = file.reals("diagnostics", -1, 1);
  s.diagnostics = StepDiagnostics::from_values({d.data(), static_cast<std::size_t>(d.size())});
  s.relaxation_iterations = static_cast<int>(file.integer("relaxation_iterations"));
  s.n_gaussians = static_cast<int>(file.integer("n_gaussians"));
  const Eigen::MatrixXd m = file.reals("momenta", 6, 1);
  s.momenta = {m.col(0).head<3>(), m.col(0).tail<3>()};
  s.volume = file.real("volume");
  c.controller.tau = file.real("controller_tau");
  c.controller.previous_tau = file.real("controller_previous_tau");
  c.controller.previous_dphi = file.reals("controller_previous_dphi", -1, 1);
  c.controller.previous_du = file.reals("controller_previous_du", -1, 1);
  // Checkpoints before the PI rule have no previous estimate: its first step is elementary.
  if (file.has("controller_previous_error")) {
    c.controller.previous_error = file.real("controller_previous_error");
  }
  if (file.has("controller_settling_steps")) {
    c.controller.settling_steps = static_cast<int>(file.integer("controller_settling_steps"));
  }
  if (file.has("wall_s")) c.wall_s = file.real("wall_s");
  if (file.has("equilibrium_since")) c.equilibrium_since = file.real("equilibrium_since");
  return c;
}

void check_checkpoint_mesh(const Checkpoint& checkpoint, const TriangleMesh& mesh,
                           const fs::path& path) {
  bool same = checkpoint.state.nodes.rows() == mesh.n_p2_nodes() &&
              checkpoint.triangles.size() == 3 * static_cast<std::size_t>(mesh.n_triangles());
  for (Index t = 0; same && t < mesh.n_triangles(); ++t) {
    for (int j = 0; j < 3; ++j) same = same && checkpoint.triangles[3 * t + j] == mesh.triangle(t)[j];
  }
  VESICLE_CHECK(same, "checkpoint '" << path.string() << "' was written on another mesh ("
                                     << checkpoint.triangles.size() / 3
                                     << " triangles) than the configuration's ("
                                     << mesh.n_triangles() << " triangles)");
}

std::vector<fs::path> list_checkpoints(const fs::path& run_directory) {
  const fs::path folder = run_directory / "checkpoints";
  std::vector<std::pair<long, fs::path>> found;
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return {};
  static const std::regex name(R"(checkpoint_(\d+)\.vckp)");
  for (const fs::directory_entry& e : fs::directory_iterator(folder)) {
    std::smatch m;
    const std::string file = e.path().filename().string();
    if (std::regex_match(file, m, name)) found.emplace_back(std::stol(m[1]), e.path());
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::vector<fs::path> paths;
  for (auto& [step, path] : found) paths.push_back(std::move(path));
  return paths;
}

CheckpointWriter::CheckpointWriter(fs::path run_directory, std::string config, int interval,
                                   Clock::time_point start, Real wall_s_before, int keep)
    : directory_(std::move(run_directory)), config_(std::move(config)), interval_(interval),
      start_(start), wall_s_before_(wall_s_before), keep_(keep) {
  VESICLE_CHECK(keep_ >= 1, "must keep at least one checkpoint");
  std::error_code ec;
  fs::create_directories(directory_ / "checkpoints", ec);
  VESICLE_CHECK(!ec, "cannot create checkpoint folder '" << (directory_ / "checkpoints").string()
                                                         << "': " << ec.message());
}

fs::path CheckpointWriter::write(const Simulation& simulation,
                                 const TimeStepController& controller,
                                 std::optional<Real> equilibrium_since) {
  const SimulationState s = simulation.state();
  RecordFile file;
  file.set_text("version", version);
  file.set_text("config", config_);
  file.set_text("diagnostics_columns", joined_columns());
  const TriangleMesh& mesh = simulation.surface().mesh();
  std::vector<std::int64_t> triangles;
  triangles.reserve(3 * static_cast<std::size_t>(mesh.n_triangles()));
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    for (int j = 0; j < 3; ++j) triangles.push_back(mesh.triangle(t)[j]);
  }
  file.set_integers("triangles", std::move(triangles));
  if (const SurfaceAdaptation* adaptation = simulation.adaptation()) {
    file.set_integers("bisection_history", adaptation->bisection().history());
  }
  file.set_integers("n_p2_nodes", {mesh.n_p2_nodes()});
  file.set_reals("nodes", s.nodes);
  const auto fields = fields_of(s.fields);
  for (int k = 0; k < 6; ++k) file.set_reals(field_names[k], *fields[k]);
  file.set_reals("w", s.w);
  file.set_reals("t", Eigen::MatrixXd::Constant(1, 1, s.t));
  file.set_integers("step", {s.step});
  file.set_reals("diagnostics", as_matrix(s.diagnostics.values()));
  file.set_integers("relaxation_iterations", {s.relaxation_iterations});
  file.set_integers("n_gaussians", {s.n_gaussians});
  Eigen::MatrixXd momenta(6, 1);
  momenta << s.momenta.linear, s.momenta.angular;
  file.set_reals("momenta", momenta);
  file.set_reals("volume", Eigen::MatrixXd::Constant(1, 1, s.volume));
  const TimeStepControllerState& c = controller.state();
  file.set_reals("controller_tau", Eigen::MatrixXd::Constant(1, 1, c.tau));
  file.set_reals("controller_previous_tau", Eigen::MatrixXd::Constant(1, 1, c.previous_tau));
  file.set_reals("controller_previous_dphi", c.previous_dphi);
  file.set_reals("controller_previous_du", c.previous_du);
  file.set_reals("controller_previous_error", Eigen::MatrixXd::Constant(1, 1, c.previous_error));
  file.set_integers("controller_settling_steps", {c.settling_steps});
  file.set_reals("wall_s", Eigen::MatrixXd::Constant(1, 1, wall_s()));
  if (equilibrium_since) {
    file.set_reals("equilibrium_since", Eigen::MatrixXd::Constant(1, 1, *equilibrium_since));
  }
  const fs::path path =
      directory_ / "checkpoints" / fmt::format("checkpoint_{:06d}.vckp", s.step);
  file.write(path);
  const std::vector<fs::path> all = list_checkpoints(directory_);
  for (std::size_t k = static_cast<std::size_t>(keep_); k < all.size(); ++k) {
    std::error_code ec;
    fs::remove(all[k], ec);  // an old checkpoint left behind costs only disk space
  }
  return path;
}

}  // namespace vesicle
