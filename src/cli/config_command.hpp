#pragma once
#include <CLI/CLI.hpp>

namespace vesicle::cli {

/// `vesicle config --list | --markdown | --check FILE [--set key=value ...]`: the declared
/// simulation keys as a table or as the Markdown reference, or the validation of a
/// configuration file, printing the resolved configuration as TOML. Configuration errors
/// (vesicle::Error naming file:line and key) propagate out of CLI::App::parse.
void add_config_command(CLI::App& app);

}  // namespace vesicle::cli
