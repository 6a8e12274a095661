#pragma once
// One run as `vesicle run` makes it, for the program and the Python module alike: the
// resolved configuration, the simulation and its step controller, and (when it has an output
// folder) config.toml, diagnostics.csv, fields.pvd, checkpoints/ and summary.json there.
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "io/config/config.hpp"
#include "time/run_loop.hpp"
#include "time/simulation_setup.hpp"

namespace vesicle {

class SimulationRun {
 public:
  /// Receives one-line notes and warnings ("note: ...", "warning: ..."), e.g. an
  /// under-resolved interface or a corrupt newest checkpoint.
  using Notice = std::function<void(const std::string&)>;

  /// A new run of `config` (checked: read_config), on `surface` if given, else on the surface
  /// its keys describe. With a non-empty `directory` it writes there; the folder must not hold
  /// a run already (summary.json or diagnostics.csv) unless `overwrite`, which also removes its
  /// checkpoints and snapshots. Initializes the simulation and records step 0.
  static std::unique_ptr<SimulationRun> start(Config config,
                                              std::optional<SurfaceMeshData> surface,
                                              const std::filesystem::path& directory,
                                              bool overwrite, const Notice& notice = {});
  /// Continues the run in `directory` from its newest checkpoint that reads back intact, with
  /// its own configuration and the `overrides` ("key=value"), which may change only
  /// restart_keys() (an override repeating the checkpoint's value is accepted). `surface` is
  /// the run's surface when it did not come from its keys (checked against the checkpoint).
  static std::unique_ptr<SimulationRun> restart(const std::filesystem::path& directory,
                                                const std::vector<std::string>& overrides,
                                                std::optional<SurfaceMeshData> surface,
                                                const Notice& notice = {});
  /// The keys a restart may change: when the run stops and what it writes.
  static const std::vector<std::string>& restart_keys();

  SimulationRun(const SimulationRun&) = delete;
  SimulationRun& operator=(const SimulationRun&) = delete;

  /// One step as run() takes it (RunLoop::step: retries, output, interval checkpoints).
  /// Returns the rule that stops the run after it (critical_time, equilibrium), if any. Throws
  /// vesicle::Error if a stopping rule holds already (end_time, max_steps) or if the step
  /// fails for good (the state is then that of the last good step).
  std::optional<StopReason> step();
  /// Runs until a stopping rule fires (RunLoop), then writes the final snapshot, the
  /// checkpoint and summary.json. `hooks.interrupt`, `on_step` and `on_notice` are used (the
  /// checkpoints are the run's own). After a failure, with everything written, throws
  /// vesicle::Error "run failed: <message>...". Can be called again to go on (with a later
  /// end time or more steps); the solvers then start afresh, as in `vesicle run --restart`.
  const RunResult& run(const RunHooks& hooks = {});
  /// Sets the end time of later steps (a restart's `t_end`).
  void set_end_time(Real t_end) { loop_->criteria().t_end = t_end; }

  const Config& config() const { return config_; }
  Simulation& simulation() { return *simulation_; }
  const Simulation& simulation() const { return *simulation_; }
  const StopCriteria& stop_criteria() const { return loop_->criteria(); }
  /// The output folder; empty when the run writes nothing.
  const std::filesystem::path& directory() const { return directory_; }
  /// The checkpoint the run was restarted from (restart()), if it was.
  const std::optional<std::filesystem::path>& restarted_from() const { return restarted_from_; }
  /// The wall time of the run so far, summed over the processes that continued it.
  Real wall_s() const;

 private:
  SimulationRun(Config config, std::optional<SurfaceMeshData> surface,
                std::filesystem::path directory);
  void write_summary(const RunResult& result) const;

  Config config_;
  std::string config_text_;
  SimulationSetup setup_;
  std::filesystem::path directory_;
  Clock::time_point wall_start_;
  Real wall_s_before_ = 0;
  std::optional<std::filesystem::path> restarted_from_;
  std::optional<Index> restarted_at_step_;
  std::unique_ptr<Simulation> simulation_;
  std::unique_ptr<TimeStepController> controller_;
  std::unique_ptr<SimulationOutput> output_;
  std::unique_ptr<CheckpointWriter> checkpoints_;
  std::unique_ptr<RunLoop> loop_;
  bool stopped_ = false;  // run() ended; the next step starts with fresh solvers
};

/// The note on stderr when the P2 node spacing h/2 where the interface is (the largest over the
/// triangles with a P2 node where |phi| < 0.9; the whole mesh if there is none) exceeds 1.25 eps:
/// the interface is under-resolved, which slows the flow. Or nothing.
std::optional<std::string> interface_resolution_note(const Simulation& simulation);

}  // namespace vesicle
