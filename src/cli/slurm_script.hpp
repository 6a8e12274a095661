#pragma once
// The Slurm array job script of `vesicle sweep --scheduler slurm` (DIR/sweep.sbatch): one array
// task per run; each task runs `vesicle sweep --task DIR --task-index $SLURM_ARRAY_TASK_ID`,
// which starts that run afresh, continues it from its checkpoint, or skips it (SweepPlan).
// docs/slurm.md is the user's description.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace vesicle::cli {

/// The cluster options of `vesicle sweep --scheduler slurm`. Empty strings leave the choice
/// to the cluster's defaults.
struct SlurmOptions {
  std::string partition;        ///< --partition: sbatch --partition (a name or a list a,b)
  std::string time_limit;       ///< --time: per run, sbatch --time (minutes, h:m:s, d-h, ...)
  int cpus_per_task = 1;        ///< --cpus-per-task: cores per run, also its OpenMP threads
  std::optional<int> max_running;  ///< --max-running: array tasks at a time (sbatch --array %N)
  std::string job_name;         ///< --job-name; "" = vesicle-<sweep folder name>
  std::vector<std::string> sbatch_options;  ///< --sbatch-option: extra `#SBATCH <option>` lines
  std::string prologue_file;    ///< --prologue: shell lines run before each task's run
  std::string program;          ///< --vesicle: the vesicle executable the tasks run
};

/// Checks the options (not the prologue file, see read_prologue). Throws vesicle::Error naming
/// the option and what was expected: a malformed time limit, a partition or job name with
/// spaces, cpus per task or max running < 1, an sbatch option that does not start with '-' or
/// that vesicle sweep writes itself (--array, --output, --error, --chdir, --job-name,
/// --partition, --time, --cpus-per-task; their short forms too), a program that is not an
/// executable file.
void check_slurm_options(const SlurmOptions& options);

/// The contents of the prologue file `file` ("" = none): shell lines (for example `module load
/// ...`, `#SBATCH --account=...`) that the script runs before the task's run. Throws
/// vesicle::Error "<file>:<line>: ..." for an `#SBATCH` line after a command (sbatch would
/// ignore it) or for one with an option vesicle sweep writes itself, and if it cannot be read.
std::string read_prologue(const std::string& file);

/// The array ranges of sorted, distinct `indices`: {0, 1, 2, 5, 7, 8} -> "0-2,5,7-8".
std::string array_ranges(const std::vector<std::size_t>& indices);

/// What the script runs.
struct SlurmJob {
  std::filesystem::path sweep_dir;  ///< absolute: holds sweep.json; DIR/slurm/ gets the logs
  std::filesystem::path work_dir;   ///< absolute: the tasks' working folder (#SBATCH --chdir)
  std::vector<std::size_t> tasks;   ///< the runs to submit (array indices into sweep.json)
  std::string program;              ///< absolute path of the vesicle executable
};

/// The text of DIR/sweep.sbatch: `#!/bin/bash`, the #SBATCH lines (job name, array of `tasks`
/// with `%max_running`, output DIR/slurm/%A_%a.out, chdir, cpus per task, partition, time, the
/// extra options), the prologue, OMP_NUM_THREADS set to the task's cpus, and the exec of
/// `program sweep --task DIR --task-index $SLURM_ARRAY_TASK_ID`. Throws vesicle::Error if a
/// folder path cannot go into an #SBATCH line (whitespace, quotes, '%', '$', '`', '\').
std::string slurm_script(const SlurmOptions& options, const SlurmJob& job,
                         const std::string& prologue);

}  // namespace vesicle::cli
