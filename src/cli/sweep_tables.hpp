#pragma once
// The tables of a sweep, DIR/sweep.csv and DIR/sweep.md: one row per run from its folder
// (summary.json, run.log). Written by the local sweep after its runs and by
// `vesicle sweep --collect DIR` from whatever finished on a cluster.
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli/sweep_plan.hpp"

namespace vesicle::cli {

/// What the table shows of one run.
struct RunRow {
  /// The summary's stop_reason; without a summary: "failure" (its process failed, or run.log
  /// ends in a vesicle error), "unfinished" (it started, no summary yet: still running or
  /// killed) or "not_run".
  std::string stop_reason;
  std::string T;           ///< number, "inf" (equilibrium or t_max without critical time) or ""
  nlohmann::json summary;  ///< null when the run wrote no summary.json
  std::string message;
};

/// The row of `run` from its folder. `exit_statuses`: waitpid statuses of the run processes
/// this program waited for, by run name (a run without one was run elsewhere or not at all).
RunRow make_row(const SweepRun& run, const std::map<std::string, int>& exit_statuses);

/// The rows of every run of `plan`, written to plan.output()/sweep.csv (full precision) and
/// sweep.md (6 digits): run, the grid keys, stop_reason, T, t, steps, wall_s, E_K, E_GL, E_H,
/// E_total, message.
std::vector<RunRow> write_tables(const SweepPlan& plan,
                                 const std::map<std::string, int>& exit_statuses);

}  // namespace vesicle::cli
