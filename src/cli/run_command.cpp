#include "cli/run_command.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <memory>
#include <optional>

#include "common/error.hpp"
#include "io/config/config_reader.hpp"
#include "time/simulation_keys.hpp"
#include "time/simulation_run.hpp"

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

std::atomic<bool> interrupted{false};
extern "C" void on_signal(int) { interrupted.store(true); }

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

// A run that reached t_end or max_steps with the flow at rest but the energy still changing: say
// why the equilibrium stop did not fire. The energy rate of the last step is r^n - D^n.
void note_rest_without_stop(const RunResult& result, const SimulationRun& run) {
  if (result.reason != StopReason::end_time && result.reason != StopReason::max_steps) return;
  const StopCriteria& stop = run.stop_criteria();
  const StepDiagnostics& d = run.simulation().diagnostics();
  const Real rate = std::abs(d.energy_residual - d.dissipation);
  if (d.E_K >= stop.kinetic_tolerance || stop.at_rest(d.E_K, rate)) return;
  fmt::print("note: the flow is at rest (E_K = {:.2g} < equilibrium_kinetic_tol) but E_total "
             "changes by {:.2g} per unit time (equilibrium_energy_rate_tol = {:.2g}){}\n",
             d.E_K, rate, stop.energy_rate_tolerance,
             run.simulation().settings().model.redistribution == MeshRedistribution::balance
                 ? ": with redistribution = \"balance\" the nodes keep moving at rest and the "
                   "discrete energy with them; \"incremental\" keeps them, and such a run "
                   "stops at equilibrium (docs/results/equilibrium.md)"
                 : "");
}

void run_command(const RunOptions& options) {
  const auto notice = [](const std::string& text) { fmt::print(stderr, "vesicle: {}\n", text); };
  std::unique_ptr<SimulationRun> run;
  if (!options.restart.empty()) {
    VESICLE_CHECK(options.config_file.empty() && !options.overwrite,
                  "--restart continues the run in its folder with its own configuration: give "
                  "no config file and no --overwrite");
    run = SimulationRun::restart(options.restart, options.overrides, std::nullopt, notice);
    if (!options.quiet) {
      fmt::print("vesicle run: restarting from {}\n", run->restarted_from()->string());
    }
  } else {
    const std::optional<fs::path> file =
        options.config_file.empty() ? std::nullopt : std::optional<fs::path>(options.config_file);
    run = SimulationRun::start(read_config(simulation_schema(), file, options.overrides),
                               std::nullopt, options.output, options.overwrite, notice);
  }
  const Simulation& simulation = run->simulation();
  const Real t_end = run->stop_criteria().t_end;
  if (!options.quiet) {
    fmt::print("vesicle run: {} triangles, {} P2 nodes, tau = {}{}, to t = {} (output in {})\n",
               simulation.surface().mesh().n_triangles(), simulation.surface().mesh().n_p2_nodes(),
               simulation.settings().tau,
               run->config().get_bool("adaptive_tau") ? " (adaptive)" : "", t_end,
               run->directory().string());
    if (run->restarted_from()) {
      fmt::print("continuing at step {}, t = {}\n", simulation.step_count(), simulation.time());
    } else {
      fmt::print("initial mesh relaxed in {} solves", simulation.relaxation_iterations());
      if (simulation.n_gaussians() > 0) {
        fmt::print("; phi1 uses {} Gaussians", simulation.n_gaussians());
      }
      fmt::print("\n");
    }
  }

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  Progress progress(!options.quiet, t_end);
  RunHooks hooks;
  hooks.interrupt = &interrupted;
  hooks.on_step = [&](const Simulation& s) { progress.update(s); };
  hooks.on_notice = [&](const std::string& text) {
    progress.finish();
    fmt::print(stderr, "vesicle: {}\n", text);
  };
  const RunResult result = run->run(hooks);
  progress.finish();
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);

  if (!options.quiet) {
    fmt::print("stopped: {} at t = {} after {} steps ({:.1f} s)\n", to_string(result.reason),
               simulation.time(), simulation.step_count(), run->wall_s());
    note_rest_without_stop(result, *run);
    fmt::print("results in {}: diagnostics.csv (one row per step), summary.json, config.toml,\n"
               "  fields.pvd (open in ParaView: phi, mu, u, Pu, p, H, K per node), "
               "checkpoints/ (vesicle run --restart {})\n",
               run->directory().string(), run->directory().string());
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
  cmd->callback([options] { run_command(*options); });
}

}  // namespace vesicle::cli
