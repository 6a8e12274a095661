#include "time/simulation_run.hpp"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <algorithm>

#include "common/error.hpp"
#include "common/version.hpp"
#include "io/atomic_file.hpp"
#include "io/config/config_reader.hpp"
#include "io/config/config_writer.hpp"
#include "models/adaptation_marking.hpp"
#include "time/simulation_keys.hpp"

namespace vesicle {

namespace fs = std::filesystem;

namespace {

void notify(const SimulationRun::Notice& notice, const std::string& text) {
  if (notice) notice(text);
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

// The newest checkpoint of `dir` that reads back intact (a corrupt newest one is reported and
// the one before it used).
std::pair<Checkpoint, fs::path> newest_valid_checkpoint(const fs::path& dir,
                                                        const SimulationRun::Notice& notice) {
  const std::vector<fs::path> paths = list_checkpoints(dir);
  VESICLE_CHECK(!paths.empty(), "cannot restart: '" << dir.string()
                                                    << "' holds no checkpoints/checkpoint_*.vckp");
  std::string problems;
  for (const fs::path& path : paths) {
    try {
      return {read_checkpoint(path), path};
    } catch (const Error& e) {
      notify(notice, std::string("warning: ") + e.what() + "; trying an older checkpoint");
      problems += std::string(problems.empty() ? "" : "; ") + e.what();
    }
  }
  VESICLE_THROW("cannot restart from '" << dir.string() << "': no valid checkpoint (" << problems
                                        << ")");
}

Config restart_config(const Checkpoint& checkpoint, const fs::path& path,
                      const std::vector<std::string>& overrides) {
  Config config(simulation_schema());
  apply_toml_text(config, checkpoint.config, path.string() + " (configuration)");
  const std::vector<std::string>& allowed_keys = SimulationRun::restart_keys();
  for (const std::string& assignment : overrides) {
    std::string key = assignment.substr(0, assignment.find('='));
    key.erase(0, key.find_first_not_of(" \t"));
    key.erase(key.find_last_not_of(" \t") + 1);
    if (std::find(allowed_keys.begin(), allowed_keys.end(), key) == allowed_keys.end()) {
      // An override that repeats the run's own value changes nothing (vesicle sweep passes
      // its grid values again when it continues a run).
      Config changed = config;
      apply_override(changed, assignment);
      if (changed.value(key) == config.value(key)) continue;
      std::string allowed;
      for (const std::string& k : allowed_keys) allowed += (allowed.empty() ? "" : ", ") + k;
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

nlohmann::json config_json(const Config& config) {
  nlohmann::json j = nlohmann::json::object();
  for (const KeyDeclaration& key : config.schema().keys()) {
    std::visit([&](const auto& v) { j[key.name] = v; }, config.value(key.name));
  }
  return j;
}

// The energy law holds on coarser meshes, but the flow is slowed there: in phi0, Re 3, k 0.02 at
// t = 0.6, E_K with eps = 0.02 is 41 % below level 5's on level 4 (h/2 = 2.1 eps), and with
// eps = 0.05 23 % below on level 3 (1.65 eps) and 3 % on level 4 (0.83 eps); docs/validation.md
// section 4.
constexpr Real kMaxNodeSpacingPerEps = 1.25;

}  // namespace

std::optional<std::string> interface_resolution_note(const Simulation& simulation) {
  const ModelParameters& m = simulation.settings().model;
  if (!m.has_phase_field()) return std::nullopt;
  // Where the interface is (a P2 node with |phi| < 0.9), else anywhere.
  const TriangleMesh& mesh = simulation.surface().mesh();
  const std::vector<bool> band = interface_band(mesh, simulation.fields().phi, 0.1, 0);
  const std::vector<Real> h = element_sizes(mesh, simulation.surface().geometry().nodes());
  const bool has_band = std::find(band.begin(), band.end(), true) != band.end();
  Real spacing = 0;
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    if (band[t] || !has_band) spacing = std::max(spacing, h[t] / 2);
  }
  if (spacing <= kMaxNodeSpacingPerEps * m.eps) return std::nullopt;
  return fmt::format(
      "note: the P2 node spacing h/2 = {:.3g} {} is {:.2g} eps (eps = {}): the interface is "
      "under-resolved, which slows the flow (critical times come out late); resolved needs "
      "h/2 <= {} eps, e.g. a finer level or adapt (docs/validation.md section 4)",
      spacing, has_band ? "at the interface" : "of the mesh", spacing / m.eps, m.eps,
      kMaxNodeSpacingPerEps);
}

const std::vector<std::string>& SimulationRun::restart_keys() {
  static const std::vector<std::string> keys = {
      "K0", "checkpoint_interval", "equilibrium_energy_rate_tol", "equilibrium_kinetic_tol",
      "equilibrium_window",
      "max_retries", "max_steps", "output_interval", "t_end", "t_max"};
  return keys;
}

SimulationRun::SimulationRun(Config config, std::optional<SurfaceMeshData> surface,
                             fs::path directory)
    : config_(std::move(config)),
      config_text_(to_toml(config_)),
      setup_(make_simulation_setup(config_, std::move(surface))),
      directory_(std::move(directory)),
      wall_start_(Clock::now()) {
  if (!directory_.empty()) write_file_atomically(directory_ / "config.toml", config_text_);
}

std::unique_ptr<SimulationRun> SimulationRun::start(Config config,
                                                    std::optional<SurfaceMeshData> surface,
                                                    const fs::path& directory, bool overwrite,
                                                    const Notice& notice) {
  if (!directory.empty()) prepare_output(directory, overwrite);
  std::unique_ptr<SimulationRun> run(
      new SimulationRun(std::move(config), std::move(surface), directory));
  SimulationSetup& setup = run->setup_;
  run->simulation_ = std::make_unique<Simulation>(std::move(setup.surface), setup.settings);
  run->controller_ = std::make_unique<TimeStepController>(setup.time_step);
  run->simulation_->initialize();
  if (auto note = interface_resolution_note(*run->simulation_)) notify(notice, *note);
  if (!directory.empty()) {
    run->output_ = std::make_unique<SimulationOutput>(directory, setup.output_interval);
    run->output_->record(*run->simulation_);
    run->checkpoints_ = std::make_unique<CheckpointWriter>(
        directory, run->config_text_, setup.checkpoint_interval, run->wall_start_, 0);
  }
  RunHooks hooks;
  hooks.checkpoints = run->checkpoints_.get();
  run->loop_ = std::make_unique<RunLoop>(*run->simulation_, run->output_.get(), setup.stop,
                                         *run->controller_, hooks);
  return run;
}

std::unique_ptr<SimulationRun> SimulationRun::restart(const fs::path& directory,
                                                      const std::vector<std::string>& overrides,
                                                      std::optional<SurfaceMeshData> surface,
                                                      const Notice& notice) {
  auto [checkpoint, path] = newest_valid_checkpoint(directory, notice);
  std::unique_ptr<SimulationRun> run(new SimulationRun(
      restart_config(checkpoint, path, overrides), std::move(surface), directory));
  SimulationSetup& setup = run->setup_;
  run->simulation_ = std::make_unique<Simulation>(std::move(setup.surface), setup.settings);
  run->controller_ = std::make_unique<TimeStepController>(setup.time_step);
  Simulation& simulation = *run->simulation_;
  if (!checkpoint.bisection_history.empty()) {
    simulation.restore_mesh(checkpoint.bisection_history, checkpoint.state.nodes,
                            "checkpoint '" + path.string() + "'");
  }
  check_checkpoint_mesh(checkpoint, simulation.surface().mesh(), directory);
  simulation.restore(checkpoint.state);
  if (auto note = interface_resolution_note(simulation)) notify(notice, *note);
  run->controller_->restore(checkpoint.controller);
  run->restarted_from_ = path;
  run->restarted_at_step_ = checkpoint.state.step;
  run->wall_s_before_ = checkpoint.wall_s;
  run->output_ = std::make_unique<SimulationOutput>(
      SimulationOutput::resume(directory, setup.output_interval, simulation));
  // The previous process's summary describes a stop this run goes past: a reader (sweep,
  // critical-times) must not take it for this run's until the new one is written.
  std::error_code ec;
  fs::remove(directory / "summary.json", ec);
  VESICLE_CHECK(!ec, "cannot remove the previous summary '"
                         << (directory / "summary.json").string() << "': " << ec.message());
  run->checkpoints_ = std::make_unique<CheckpointWriter>(
      directory, run->config_text_, setup.checkpoint_interval, run->wall_start_,
      checkpoint.wall_s);
  RunHooks hooks;
  hooks.checkpoints = run->checkpoints_.get();
  run->loop_ = std::make_unique<RunLoop>(simulation, run->output_.get(), setup.stop,
                                         *run->controller_, hooks);
  run->loop_->restore_equilibrium_since(checkpoint.equilibrium_since);
  return run;
}

Real SimulationRun::wall_s() const { return wall_s_before_ + seconds_since(wall_start_); }

std::optional<StopReason> SimulationRun::step() {
  if (const std::optional<StopReason> reason = loop_->stop_before_step()) {
    VESICLE_THROW("the run has stopped (" << to_string(*reason) << " at t = "
                                          << simulation_->time() << ", step "
                                          << simulation_->step_count()
                                          << "); a later end time or more max_steps continue it");
  }
  if (stopped_) {
    simulation_->refresh_solvers();
    stopped_ = false;
  }
  const std::optional<StopReason> reason = loop_->step();
  VESICLE_CHECK(reason != StopReason::failure, loop_->result().message);
  return reason;
}

const RunResult& SimulationRun::run(const RunHooks& hooks) {
  if (stopped_) {
    simulation_->refresh_solvers();
    stopped_ = false;
  }
  RunHooks& own = loop_->hooks();
  own.interrupt = hooks.interrupt;
  own.on_step = hooks.on_step;
  own.on_notice = hooks.on_notice;
  const RunResult& result = loop_->run();
  stopped_ = true;
  own.interrupt = nullptr;
  own.on_step = nullptr;
  own.on_notice = nullptr;
  if (!directory_.empty()) write_summary(result);
  if (result.reason == StopReason::failure) {
    if (directory_.empty()) VESICLE_THROW("run failed: " << result.message);
    VESICLE_THROW("run failed: " << result.message
                                 << "; results and a checkpoint of the last good step ("
                                 << simulation_->step_count() << ") are in '"
                                 << directory_.string() << "'");
  }
  return result;
}

void SimulationRun::write_summary(const RunResult& result) const {
  const StepDiagnostics& d = simulation_->diagnostics();
  nlohmann::json summary = {
      {"stop_reason", to_string(result.reason)},
      {"T", result.T ? nlohmann::json(*result.T) : nlohmann::json(nullptr)},
      {"t", simulation_->time()},
      {"steps", simulation_->step_count()},
      {"wall_s", wall_s()},
      {"energies", {{"E_K", d.E_K}, {"E_GL", d.E_GL}, {"E_H", d.E_H}, {"E_total", d.E_total}}},
      {"area", d.area},
      {"volume", d.volume},
      {"tau_last", d.tau},
      {"retried_steps", result.retries},
      {"rejected_steps", result.rejected},
      {"n_gaussians", simulation_->n_gaussians()},
      {"pre_relaxation_solves", simulation_->relaxation_iterations()},
      {"version", version},
      {"parameters", config_json(config_)}};
  if (restarted_at_step_) {
    summary["restarted_at_step"] = *restarted_at_step_;
    summary["wall_s_this_process"] = seconds_since(wall_start_);
  }
  if (result.reason == StopReason::failure) {
    summary["message"] = result.message;
    summary["failed_step"] = result.failed_step;
    summary["failed_t"] = result.failed_t;
  }
  write_file_atomically(directory_ / "summary.json", summary.dump(2) + "\n");
}

}  // namespace vesicle
