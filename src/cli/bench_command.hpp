#pragma once
#include <CLI/CLI.hpp>

namespace vesicle::cli {

/// `vesicle bench [--level L | --levels A-B] [--steps N] [--json] [--csv FILE] [--set k=v ...]`:
/// whole time steps of the full model, per level twice on the same mesh (the configured
/// linear solver, and the baseline: a fresh MUMPS factorization every step), with per-phase
/// median wall times, solver iterations, factorization counts, peak memory and the difference
/// of the two runs' diagnostics (docs/benchmarks.md, "Whole time steps").
void add_bench_command(CLI::App& app);

}  // namespace vesicle::cli
