#pragma once
#include <CLI/CLI.hpp>

namespace vesicle::cli {

/// `vesicle mesh <icosphere|ellipsoid|torus|load>`: generates or reads a closed P2 surface mesh,
/// prints its quality report (text, or one JSON object with --json) and, with --output, writes
/// it as a .vtu of quadratic triangles with the per-triangle minimum angle as cell data.
/// Errors of the generators and readers (vesicle::Error) propagate out of CLI::App::parse.
void add_mesh_command(CLI::App& app);

}  // namespace vesicle::cli
