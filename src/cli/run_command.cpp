#include "cli/run_command.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <optional>
#include <set>
#include <nlohmann/json.hpp>

#include "cli/simulation_keys.hpp"
#include "cli/simulation_setup.hpp"
#include "common/error.hpp"
#include "common/version.hpp"
#include "io/atomic_file.hpp"
#include "io/config/config_reader.hpp"
#include "io/config/config_value.hpp"
#include "io/config/config_writer.hpp"
#include "mesh/mesh_quality.hpp"
#include "time/checkpoint.hpp"

namespace vesicle::cli {

namespace {

namespace fs = std::filesystem;

struct RunOptions {
  std::string config_file;
  std::string output = "vesicle-output";
  std::vector<std::string> overrides;
  std::string restart;
  bool overwrite = false;
  bool quiet = false;
};

// Keys a restart may change: when and how the run stops and what it writes, not the physics
// or the discretization (those would make the continued run a different run).
const std::set<std::string>& restart_keys() {
  static const std::set<std::string> keys = {
      "t_end", "max_steps", "t_max", "K0", "equilibrium_kinetic_tol",
      "equilibrium_energy_rate_tol", "output_interval", "checkpoint_interval", "max_retries"};
  return keys;
}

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
  if (overwrite) {
    // A replaced run must not leave checkpoints or snapshots a restart would mix in.
    fs::remove_all(dir / "checkpoints", ec);
    for (const auto& entry : fs::directory_iterator(dir)) {
      const std::string name = entry.path().filename().string();
      if (name.starts_with("fields_") && name.ends_with(".vtu")) fs::remove(entry.path(), ec);
    }
  }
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

// The newest checkpoint of `dir` that reads back intact (a corrupt newest one is reported and
// the one before it used).
std::pair<Checkpoint, fs::path> newest_valid_checkpoint(const fs::path& dir) {
  const std::vector<fs::path> paths = list_checkpoints(dir);
  VESICLE_CHECK(!paths.empty(), "cannot restart: '" << dir.string()
                                                    << "' holds no checkpoints/checkpoint_*.vckp");
  std::string problems;
  for (const fs::path& path : paths) {
    try {
      return {read_checkpoint(path), path};
    } catch (const Error& e) {
      fmt::print(stderr, "vesicle: warning: {}; trying an older checkpoint\n", e.what());
      problems += std::string(problems.empty() ? "" : "; ") + e.what();
    }
  }
  VESICLE_THROW("cannot restart from '" << dir.string() << "': no valid checkpoint (" << problems
                                        << ")");
}

// The energy law holds on coarser meshes, but the flow is slowed there: in phi0, Re 3, k 0.02 at
// t = 0.6, E_K with eps = 0.02 is 41 % below level 5's on level 4 (h/2 = 2.1 eps), and with
// eps = 0.05 23 % below on level 3 (1.65 eps) and 3 % on level 4 (0.83 eps); docs/validation.md
// section 4.
constexpr Real kMaxNodeSpacingPerEps = 1.25;

void print_interface_resolution_note(const SimulationSetup& setup) {
  const ModelParameters& m = setup.settings.model;
  if (!m.has_phase_field()) return;
  const Real spacing = mesh_quality(setup.surface.mesh, setup.surface.nodes).max_edge_length / 2;
  if (spacing <= kMaxNodeSpacingPerEps * m.eps) return;
  fmt::print(stderr,
             "vesicle: note: the P2 node spacing h/2 = {:.3g} is {:.2g} eps (eps = {}): the "
             "interface is under-resolved, which slows the flow (critical times come out late); "
             "resolved needs h/2 <= {} eps, e.g. a finer level (docs/validation.md section 4)\n",
             spacing, spacing / m.eps, m.eps, kMaxNodeSpacingPerEps);
}

Config restart_config(const Checkpoint& checkpoint, const fs::path& path,
                      const std::vector<std::string>& overrides) {
  Config config(simulation_schema());
  apply_toml_text(config, checkpoint.config, path.string() + " (configuration)");
  for (const std::string& assignment : overrides) {
    std::string key = assignment.substr(0, assignment.find('='));
    key.erase(0, key.find_first_not_of(" \t"));
    key.erase(key.find_last_not_of(" \t") + 1);
    if (!restart_keys().count(key)) {
      // An override that repeats the run's own value changes nothing (vesicle sweep passes
      // its grid values again when it continues a run).
      Config changed = config;
      apply_override(changed, assignment);
      if (changed.value(key) == config.value(key)) continue;
      std::string allowed;
      for (const std::string& k : restart_keys()) allowed += (allowed.empty() ? "" : ", ") + k;
      VESICLE_THROW("--set " << assignment << ": '" << key << "' is "
                             << format_value(config.value(key)) << " in the checkpoint and"
                             << " cannot change on restart (it would change the physics or the "
                                "discretization of the run; start a new run instead); a restart "
                                "may change "
                             << allowed);
    }
    apply_override(config, assignment);
  }
  config.check_constraints();
  return config;
}

void run(const RunOptions& options) {
  const bool restarting = !options.restart.empty();
  const fs::path dir = restarting ? fs::path(options.restart) : fs::path(options.output);
  std::optional<Checkpoint> checkpoint;
  std::optional<Config> resolved;
  if (restarting) {
    VESICLE_CHECK(options.config_file.empty() && !options.overwrite,
                  "--restart continues the run in its folder with its own configuration: give "
                  "no config file and no --overwrite");
    auto [c, path] = newest_valid_checkpoint(dir);
    resolved.emplace(restart_config(c, path, options.overrides));
    checkpoint = std::move(c);
    if (!options.quiet) fmt::print("vesicle run: restarting from {}\n", path.string());
  } else {
    const std::optional<fs::path> file =
        options.config_file.empty() ? std::nullopt : std::optional<fs::path>(options.config_file);
    resolved.emplace(read_config(simulation_schema(), file, options.overrides));
    prepare_output(dir, options.overwrite);
  }
  const Config& config = *resolved;
  const std::string config_text = to_toml(config);
  write_file_atomically(dir / "config.toml", config_text);

  SimulationSetup setup = make_simulation_setup(config);
  print_interface_resolution_note(setup);
  const Clock::time_point wall_start = Clock::now();
  Simulation simulation(std::move(setup.surface), setup.settings);
  TimeStepController controller(setup.time_step);
  if (!options.quiet) {
    fmt::print("vesicle run: {} triangles, {} P2 nodes, tau = {}{}, to t = {} (output in {})\n",
               simulation.surface().mesh().n_triangles(),
               simulation.surface().mesh().n_p2_nodes(),
               setup.settings.tau, setup.time_step.adaptive ? " (adaptive)" : "",
               setup.stop.t_end, dir.string());
  }
  std::optional<SimulationOutput> output;
  if (checkpoint) {
    check_checkpoint_mesh(*checkpoint, simulation.surface().mesh(), dir);
    simulation.restore(checkpoint->state);
    controller.restore(checkpoint->controller);
    output.emplace(SimulationOutput::resume(dir, setup.output_interval, simulation));
    // The previous process's summary describes a stop this run goes past: a reader (sweep,
    // critical-times) must not take it for this run's until the new one is written.
    std::error_code ec;
    fs::remove(dir / "summary.json", ec);
    VESICLE_CHECK(!ec, "cannot remove the previous summary '" << (dir / "summary.json").string()
                                                               << "': " << ec.message());
    if (!options.quiet) {
      fmt::print("continuing at step {}, t = {}\n", simulation.step_count(), simulation.time());
    }
  } else {
    simulation.initialize();
    if (!options.quiet) {
      fmt::print("initial mesh relaxed in {} solves", simulation.relaxation_iterations());
      if (simulation.n_gaussians() > 0) {
        fmt::print("; phi1 uses {} Gaussians", simulation.n_gaussians());
      }
      fmt::print("\n");
    }
    output.emplace(dir, setup.output_interval);
    output->record(simulation);
  }
  CheckpointWriter checkpoints(dir, config_text, setup.checkpoint_interval, wall_start,
                               checkpoint ? checkpoint->wall_s : 0);

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  Progress progress(!options.quiet, setup.stop.t_end);
  RunHooks hooks;
  hooks.interrupt = &interrupted;
  hooks.on_step = [&](const Simulation& s) { progress.update(s); };
  hooks.on_notice = [&](const std::string& text) {
    progress.finish();
    fmt::print(stderr, "vesicle: {}\n", text);
  };
  hooks.checkpoints = &checkpoints;
  const RunResult result = run_simulation(simulation, *output, setup.stop, controller, hooks);
  progress.finish();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);

  const StepDiagnostics& d = simulation.diagnostics();
  nlohmann::json summary = {
      {"stop_reason", to_string(result.reason)},
      {"T", result.T ? nlohmann::json(*result.T) : nlohmann::json(nullptr)},
      {"t", simulation.time()},
      {"steps", simulation.step_count()},
      {"wall_s", checkpoints.wall_s()},
      {"energies", {{"E_K", d.E_K}, {"E_GL", d.E_GL}, {"E_H", d.E_H}, {"E_total", d.E_total}}},
      {"area", d.area},
      {"volume", d.volume},
      {"tau_last", d.tau},
      {"retried_steps", result.retries},
      {"rejected_steps", result.rejected},
      {"n_gaussians", simulation.n_gaussians()},
      {"pre_relaxation_solves", simulation.relaxation_iterations()},
      {"version", version},
      {"parameters", config_json(config)}};
  if (checkpoint) {
    summary["restarted_at_step"] = checkpoint->state.step;
    summary["wall_s_this_process"] = seconds_since(wall_start);
  }
  if (result.reason == StopReason::failure) {
    summary["message"] = result.message;
    summary["failed_step"] = result.failed_step;
    summary["failed_t"] = result.failed_t;
  }
  write_file_atomically(dir / "summary.json", summary.dump(2) + "\n");

  if (result.reason == StopReason::failure) {
    VESICLE_THROW("run failed: " << result.message
                                        << "; results and a checkpoint of the last good step ("
                                        << simulation.step_count() << ") are in '"
                                        << dir.string() << "'");
  }
  if (!options.quiet) {
    fmt::print("stopped: {} at t = {} after {} steps ({:.1f} s)\n", to_string(result.reason),
               simulation.time(), simulation.step_count(), summary["wall_s"].get<double>());
    fmt::print("results in {}: diagnostics.csv (one row per step), summary.json, config.toml,\n"
               "  fields.pvd (open in ParaView: phi, mu, u, Pu, p, H, K per node), "
               "checkpoints/ (vesicle run --restart {})\n",
               dir.string(), dir.string());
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
  cmd->add_option("config", options->config_file, "TOML configuration (see `vesicle config --list`)");
  cmd->add_option("--output,-o", options->output, "output folder")->capture_default_str();
  cmd->add_option("--set", options->overrides, "override a key: --set key=value (repeatable)");
  cmd->add_flag("--overwrite", options->overwrite, "replace a run already in the output folder");
  cmd->add_option("--restart", options->restart,
                  "continue the run in this folder from its newest valid checkpoint; --set may "
                  "change only the stopping, output and checkpoint keys (docs/checkpoints.md)")
      ->check(CLI::ExistingDirectory);
  cmd->add_flag("--quiet,-q", options->quiet, "no progress output");
  cmd->callback([options] { run(*options); });
}

}  // namespace vesicle::cli
