#include "cli/run_command.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli/simulation_keys.hpp"
#include "cli/simulation_setup.hpp"
#include "common/error.hpp"
#include "common/version.hpp"
#include "io/atomic_file.hpp"
#include "io/config/config_reader.hpp"
#include "io/config/config_writer.hpp"

namespace vesicle::cli {

namespace {

namespace fs = std::filesystem;

struct RunOptions {
  std::string config_file;
  std::string output = "vesicle-output";
  std::vector<std::string> overrides;
  bool overwrite = false;
  bool quiet = false;
};

std::atomic<bool> interrupted{false};
extern "C" void on_signal(int) { interrupted.store(true); }

nlohmann::json config_json(const Config& config) {
  nlohmann::json j = nlohmann::json::object();
  for (const KeyDeclaration& key : config.schema().keys()) {
    std::visit([&](const auto& v) { j[key.name] = v; }, config.value(key.name));
  }
  return j;
}

void prepare_output(const fs::path& dir, bool overwrite) {
  for (const char* marker : {"summary.json", "diagnostics.csv"}) {
    VESICLE_CHECK(overwrite || !fs::exists(dir / marker),
                  "output folder '" << dir.string() << "' already holds a run (" << marker
                                    << "); choose another --output or pass --overwrite");
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  VESICLE_CHECK(!ec, "cannot create output folder '" << dir.string() << "': " << ec.message());
  const fs::path probe = dir / ".vesicle-write-test";
  try {
    write_file_atomically(probe, "");
  } catch (const Error& e) {
    VESICLE_THROW("output folder '" << dir.string() << "' is not writable: " << e.what());
  }
  fs::remove(probe, ec);
}

class Progress {
 public:
  explicit Progress(bool enabled, Real t_end)
      : enabled_(enabled && isatty(STDERR_FILENO)), t_end_(t_end),
        start_(std::chrono::steady_clock::now()) {}
  void update(const Simulation& s) {
    if (!enabled_) return;
    const Real wall = std::chrono::duration<Real>(std::chrono::steady_clock::now() - start_).count();
    const Real eta = s.time() > 0 ? wall * (t_end_ - s.time()) / s.time() : 0.0;
    fmt::print(stderr, "\rt = {:.4f}/{:.4g}  step {:6d}  E = {:.6e}  r = {:+.2e}  ETA {:6.0f} s ",
               s.time(), t_end_, s.step_count(), s.diagnostics().E_total,
               s.diagnostics().energy_residual, eta);
  }
  void finish() {
    if (enabled_) fmt::print(stderr, "\n");
  }

 private:
  bool enabled_;
  Real t_end_;
  std::chrono::steady_clock::time_point start_;
};

void run(const RunOptions& options) {
  const std::optional<fs::path> file =
      options.config_file.empty() ? std::nullopt : std::optional<fs::path>(options.config_file);
  const Config config = read_config(simulation_schema(), file, options.overrides);
  const fs::path dir = options.output;
  prepare_output(dir, options.overwrite);
  write_file_atomically(dir / "config.toml", to_toml(config));

  SimulationSetup setup = make_simulation_setup(config);
  const auto wall_start = std::chrono::steady_clock::now();
  Simulation simulation(std::move(setup.surface), setup.settings);
  if (!options.quiet) {
    fmt::print("vesicle run: {} triangles, {} P2 nodes, tau = {}, to t = {} (output in {})\n",
               simulation.mesh().n_triangles(), simulation.mesh().n_p2_nodes(),
               setup.settings.tau, setup.stop.t_end, dir.string());
  }
  simulation.initialize();
  if (!options.quiet) {
    fmt::print("initial mesh relaxed in {} solves", simulation.relaxation_iterations());
    if (simulation.n_gaussians() > 0) fmt::print("; phi1 uses {} Gaussians", simulation.n_gaussians());
    fmt::print("\n");
  }
  SimulationOutput output(dir, setup.output_interval);
  output.record(simulation);

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  Progress progress(!options.quiet, setup.stop.t_end);
  const RunResult result = run_simulation(simulation, output, setup.stop, &interrupted,
                                          [&](const Simulation& s) { progress.update(s); });
  progress.finish();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);

  const StepDiagnostics& d = simulation.diagnostics();
  nlohmann::json summary = {
      {"stop_reason", to_string(result.reason)},
      {"T", result.T ? nlohmann::json(*result.T) : nlohmann::json(nullptr)},
      {"t", simulation.time()},
      {"steps", simulation.step_count()},
      {"wall_s", std::chrono::duration<Real>(std::chrono::steady_clock::now() - wall_start).count()},
      {"energies", {{"E_K", d.E_K}, {"E_GL", d.E_GL}, {"E_H", d.E_H}, {"E_total", d.E_total}}},
      {"area", d.area},
      {"volume", d.volume},
      {"n_gaussians", simulation.n_gaussians()},
      {"pre_relaxation_solves", simulation.relaxation_iterations()},
      {"version", version},
      {"parameters", config_json(config)}};
  if (!result.message.empty()) summary["message"] = result.message;
  write_file_atomically(dir / "summary.json", summary.dump(2) + "\n");

  if (result.reason == StopReason::failure) {
    VESICLE_THROW("run failed at step " << simulation.step_count() + 1 << " (t = "
                                        << simulation.time() << "): " << result.message
                                        << "; results up to the last good step are in '"
                                        << dir.string() << "'");
  }
  if (!options.quiet) {
    fmt::print("stopped: {} at t = {} after {} steps ({:.1f} s)\n", to_string(result.reason),
               simulation.time(), simulation.step_count(), summary["wall_s"].get<double>());
    fmt::print("results in {}: diagnostics.csv (one row per step), summary.json, config.toml,\n"
               "  fields.pvd (open in ParaView: phi, mu, u, Pu, p, H, K per node)\n",
               dir.string());
  }
  if (result.reason == StopReason::interrupted) throw RunInterrupted{};
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand(
      "run",
      "run a simulation; without a config file, the built-in default example (phi0, Re = 3, "
      "k = 0.02, icosphere level 4)");
  cmd->add_option("config", options->config_file, "TOML configuration (see `vesicle config --list`)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--output,-o", options->output, "output folder")->capture_default_str();
  cmd->add_option("--set", options->overrides, "override a key: --set key=value (repeatable)");
  cmd->add_flag("--overwrite", options->overwrite, "replace a run already in the output folder");
  cmd->add_flag("--quiet,-q", options->quiet, "no progress output");
  cmd->callback([options] { run(*options); });
}

}  // namespace vesicle::cli
