#pragma once
#include <CLI/CLI.hpp>

namespace vesicle::cli {

/// `vesicle plot DIR... [--labels L...] [--output DIR] [--mark-times t,...] [--width W]
/// [--height H]`: the paper's figure 3 from each run's diagnostics.csv, by
/// tools/python/plot_diagnostics.py: energies.png (E_K, E_GL, E_H and E_total over t, one panel
/// per run) and curvature.png (the mean curvature of each phase over t, all runs); with
/// volume_constraint in a run, osmotic_pressure.png (lambda and V / V^0 - 1 over t). Written into
/// --output (default: the first DIR). A missing folder, file or column is a one-line
/// vesicle::Error.
void add_plot_command(CLI::App& app);

}  // namespace vesicle::cli
