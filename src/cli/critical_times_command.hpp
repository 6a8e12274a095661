#pragma once
#include <CLI/CLI.hpp>

namespace vesicle::cli {

/// `vesicle critical-times DIR... [--K0 -5,-10,-20] [--output FILE.csv]`: the critical time T of
/// each run (or each run of a sweep folder) for every threshold K0, from its diagnostics.csv, by
/// tools/python/critical_times.py. T(K0) is the first time min K < K0, `inf` if the run reached
/// equilibrium or t_max first; a run stopped at its own K0 answers every K0 at or above it.
/// Writes the CSV (columns Re,kappa,T,level,K0 of docs/results/critical_times_*.csv) and prints
/// a Markdown table, where open T (run not finished, failed) show as "> t".
void add_critical_times_command(CLI::App& app);

}  // namespace vesicle::cli
