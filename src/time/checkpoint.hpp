#pragma once
// Checkpoints: everything a run needs to continue bitwise where it stopped (docs/checkpoints.md).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "common/stopwatch.hpp"
#include "time/simulation.hpp"
#include "time/time_step_controller.hpp"

namespace vesicle {

struct Checkpoint {
  SimulationState state;
  TimeStepControllerState controller;
  std::string config;   ///< the resolved configuration of the run (TOML)
  std::string version;  ///< of the vesicle that wrote it
  std::vector<std::int64_t> triangles;  ///< vertex triangles, 3 per triangle (the mesh check)
  /// With mesh adaptation: the refinement history (NewestVertexBisection::history), whose leaf
  /// mesh the state lives on; empty otherwise.
  std::vector<std::int64_t> bisection_history;
  /// RunLoop::equilibrium_since() at the checkpoint (none in checkpoints before the window).
  std::optional<Real> equilibrium_since;
  /// Wall time of the run up to this checkpoint, summed over the processes that continued it
  /// (0 in checkpoints written before vesicle recorded it).
  Real wall_s = 0;
};

/// Reads and verifies a checkpoint file (format version, size, checksum, every record's size);
/// throws vesicle::Error naming the file and what is wrong.
Checkpoint read_checkpoint(const std::filesystem::path& path);
/// Throws unless the checkpoint was written on `mesh` (same P2 node count and triangles). For an
/// adapted run, `mesh` is the one restored from the bisection history.
void check_checkpoint_mesh(const Checkpoint& checkpoint, const TriangleMesh& mesh,
                           const std::filesystem::path& path);

/// The checkpoints of a run folder, `checkpoints/checkpoint_<step>.vckp`, newest first.
std::vector<std::filesystem::path> list_checkpoints(const std::filesystem::path& run_directory);

/// Writes checkpoints of a run into `run_directory/checkpoints/`, keeping the newest `keep`.
class CheckpointWriter {
 public:
  /// interval: write every that many steps (besides the stop); 0 = only at the stop.
  /// The recorded wall time is `wall_s_before` (of the processes before a restart) plus the
  /// time since `start`.
  CheckpointWriter(std::filesystem::path run_directory, std::string config, int interval,
                   Clock::time_point start = Clock::now(), Real wall_s_before = 0, int keep = 2);
  /// The run's wall time so far, as a checkpoint written now records it.
  Real wall_s() const { return wall_s_before_ + seconds_since(start_); }
  int interval() const { return interval_; }
  /// Writes the checkpoint of the simulation's current step (atomically: a kill leaves the
  /// previous checkpoints intact), then removes all but the newest `keep`.
  std::filesystem::path write(const Simulation& simulation, const TimeStepController& controller,
                              std::optional<Real> equilibrium_since = std::nullopt);

 private:
  std::filesystem::path directory_;
  std::string config_;
  int interval_;
  Clock::time_point start_;
  Real wall_s_before_;
  int keep_;
};

}  // namespace vesicle
