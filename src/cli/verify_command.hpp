#pragma once
#include <CLI/CLI.hpp>

namespace vesicle::cli {

/// `vesicle verify`: the Laplace-Beltrami convergence study on the sphere and the ellipsoid.
void add_verify_command(CLI::App& app);

}  // namespace vesicle::cli
