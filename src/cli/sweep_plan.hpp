#pragma once
// What a sweep runs: the grid of `vesicle sweep`, its runs and their folders, each run's
// configuration, how each run starts next (fresh, from its checkpoint, or not at all), and the
// run list DIR/sweep.json that `vesicle sweep --task` and `--collect` read back. Shared by the
// local sweep (`--jobs`) and the Slurm array tasks, so both decide alike.
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/config/config.hpp"

namespace vesicle::cli {

/// One swept key (or keys linked by '+', e.g. "k1+k2": all set to the same value) and its
/// values, as text for `--set key=value`.
struct GridAxis {
  std::string key;
  std::vector<std::string> values;
};

/// The axes of `--grid-file FILE` (its `key = [v1, v2]` lines in order; "" = none) followed by
/// those of the `--grid key=v1,v2` options. Throws vesicle::Error (one line) for a malformed
/// option or file, no axis at all, a key given twice, or a grid key also given in `overrides`.
std::vector<GridAxis> grid_axes(const std::string& grid_file, const std::vector<std::string>& grid,
                                const std::vector<std::string>& overrides);

/// What `vesicle sweep` was asked to run.
struct SweepDefinition {
  std::string config_file;             ///< shared by every run; "" = the defaults
  std::vector<std::string> overrides;  ///< `--set key=value` of every run
  std::vector<GridAxis> axes;
};

/// One point of the grid.
struct SweepRun {
  std::string name;                 ///< folder name: key=value per axis, joined by '_'
  std::vector<std::string> values;  ///< one per axis
  std::filesystem::path dir;        ///< output / name
};

/// The summary.json of the run in `dir`; null if it has none or a damaged one.
nlohmann::json read_run_summary(const std::filesystem::path& dir);

/// How a run starts next.
enum class RunStart {
  finished,  ///< nothing to do: it stopped, and not at a step limit the sweep has raised
  fresh,     ///< no checkpoint: `vesicle run [config] --output DIR --overwrite`
  restart,   ///< continues from its newest checkpoint: `vesicle run --restart DIR`
};

/// A sweep's runs in folder `output` (first grid axis outermost).
class SweepPlan {
 public:
  /// Expands the grid; throws vesicle::Error if two grid points share a folder name.
  SweepPlan(SweepDefinition definition, std::filesystem::path output);

  /// The plan written by write_run_list() into `output`/sweep.json. Throws vesicle::Error
  /// naming the file if it is missing or not a run list.
  static SweepPlan read_run_list(const std::filesystem::path& output);

  /// Writes `output`/sweep.json: the configuration file (as an absolute path), the overrides,
  /// the axes and, for the reader, every run's index (its Slurm array task), name and `--set`
  /// list.
  void write_run_list() const;

  const std::vector<SweepRun>& runs() const { return runs_; }
  const std::vector<GridAxis>& axes() const { return definition_.axes; }
  const std::filesystem::path& output() const { return output_; }

  /// The `--set` assignments of run `i`: the sweep's overrides, then its grid values.
  std::vector<std::string> overrides(std::size_t i) const;

  /// The resolved configuration of run `i` (throws vesicle::Error for a bad key or value).
  Config config(std::size_t i) const;

  /// How run `i` starts next, from its folder (summary.json, checkpoints/) and its
  /// configuration `config` (= config(i)): a run is finished if its summary.json's stop_reason
  /// is neither "interrupted" nor a "max_steps" below config's max_steps (0 = no limit).
  RunStart next_start(std::size_t i, const Config& config) const;

  /// The command line of run `i` (`start` fresh or restart) as a child of `program` (the
  /// vesicle executable): `program run [config] --set ... --output DIR --overwrite --quiet` or
  /// `program run --restart DIR --set ... --quiet` (a restart may change the stopping and
  /// output keys, and refuses a changed physics key).
  std::vector<std::string> run_arguments(std::size_t i, const std::string& program,
                                         RunStart start) const;

 private:
  SweepDefinition definition_;
  std::filesystem::path output_;
  std::vector<SweepRun> runs_;
};

}  // namespace vesicle::cli
