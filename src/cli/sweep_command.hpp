#pragma once
#include <CLI/CLI.hpp>

namespace vesicle::cli {

/// `vesicle sweep [config.toml] --grid key=v1,v2,... (repeatable) [--grid-file FILE]
/// [--set key=value ...] [--jobs N] [--output DIR]`: runs the Cartesian product of the grid
/// values, each as a child process `vesicle run [config] --set ... --output DIR/<run name>
/// --quiet` (the program's own executable, /proc/self/exe), N at a time, and collects every
/// run's summary.json into DIR/sweep.csv and DIR/sweep.md.
///
/// The run name is `key=value` per grid key, joined by '_' (first grid key first). A run folder
/// that already holds a summary.json whose stop_reason is not "interrupted" is skipped, so a
/// sweep invoked again continues where it stopped. A run that fails (stop_reason failure, or
/// no summary.json: its last line of DIR/<run name>/run.log is the message) is a table row and
/// does not stop the others; after the tables are written, failures make the command end with a
/// one-line vesicle::Error "k of n runs failed". Every combination is checked as a configuration
/// before anything runs. SIGINT/SIGTERM: no new run starts, the running ones are asked to stop
/// (they write their results), the tables are written and RunInterrupted is thrown.
void add_sweep_command(CLI::App& app);

}  // namespace vesicle::cli
