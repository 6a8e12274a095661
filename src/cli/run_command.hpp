#pragma once
#include <CLI/CLI.hpp>

#include <exception>

namespace vesicle::cli {

/// Thrown after an interrupted run has written its results: main exits with status 130.
struct RunInterrupted : std::exception {
  const char* what() const noexcept override { return "interrupted"; }
};

/// `vesicle run [config.toml] [--output DIR] [--set key=value ...] [--overwrite]`.
void add_run_command(CLI::App& app);

}  // namespace vesicle::cli
