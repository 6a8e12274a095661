#pragma once
#include <CLI/CLI.hpp>

namespace vesicle::cli {

/// `vesicle sweep [config.toml] --grid key=v1,v2,... (repeatable) [--grid-file FILE]
/// [--set key=value ...] [--jobs N] [--output DIR]`: runs the Cartesian product of the grid
/// values, each as a child process `vesicle run [config] --set ... --output DIR/<run name>
/// --quiet` (the program's own executable, /proc/self/exe), N at a time, and collects every
/// run's summary.json into DIR/sweep.csv and DIR/sweep.md. DIR/sweep.json is the run list
/// (SweepPlan).
///
/// The run name is `key=value` per grid key, joined by '_' (first grid key first). A run
/// folder whose summary.json says it has finished is skipped, an interrupted one continues from
/// its checkpoint (SweepPlan::next_start), so a sweep invoked again continues where it stopped.
/// A run that fails (stop_reason failure, or no summary.json: its last line of
/// DIR/<run name>/run.log is the message) is a table row and does not stop the others; after
/// the tables are written, failures make the command end with a one-line vesicle::Error "k of
/// n runs failed". Every combination is checked as a configuration before anything runs.
/// SIGINT/SIGTERM: no new run starts, the running ones are asked to stop (they write their
/// results), the tables are written and RunInterrupted is thrown.
///
/// `--scheduler slurm [--partition P --time T --cpus-per-task C --max-running M --job-name J
/// --sbatch-option=OPT ... --prologue FILE --vesicle PATH --dry-run]`: writes the run list and
/// DIR/sweep.sbatch, an array job of the unfinished runs (slurm_script), and submits it with
/// `sbatch` (or prints it). Each array task is `vesicle sweep --task DIR --task-index I`, which
/// decides like the local sweep and then becomes that run's `vesicle run` (exec, output appended
/// to its run.log). `vesicle sweep --collect DIR` writes the tables from the run folders as
/// they are (stop_reason "unfinished" for a run that started but has no summary.json yet).
void add_sweep_command(CLI::App& app);

}  // namespace vesicle::cli
