#pragma once
#include <CLI/CLI.hpp>

namespace vesicle::cli {

/// `vesicle convergence [config.toml] [--levels 2-3] [--reference-level 4] [--t-end T]
/// [--coarse-steps N] [--set key=value ...] --output DIR`: the paper's convergence study
/// (section 4.2, MODEL.md 5) on nested icosphere levels with tau ~ h^3.
void add_convergence_command(CLI::App& app);

}  // namespace vesicle::cli
