#include "cli/plot_command.hpp"

#include <fmt/format.h>

#include <memory>

#include "cli/child_process.hpp"

namespace vesicle::cli {

namespace {

struct PlotOptions {
  std::vector<std::string> run_dirs;
  std::vector<std::string> labels;
  std::string output;
  std::vector<double> mark_times;
  int width = 1200;
  int height = 800;
};

void plot(const PlotOptions& options) {
  std::vector<std::string> arguments = options.run_dirs;
  if (!options.labels.empty()) {
    arguments.push_back("--labels");
    arguments.insert(arguments.end(), options.labels.begin(), options.labels.end());
  }
  if (!options.output.empty()) arguments.insert(arguments.end(), {"--output", options.output});
  if (!options.mark_times.empty()) {
    arguments.insert(arguments.end(),
                     {"--mark-times", fmt::format("{}", fmt::join(options.mark_times, ","))});
  }
  arguments.insert(arguments.end(), {"--width", std::to_string(options.width), "--height",
                                     std::to_string(options.height)});
  run_python_script("plot_diagnostics.py", arguments);
}

}  // namespace

void add_plot_command(CLI::App& app) {
  auto options = std::make_shared<PlotOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plot",
      "plot energies and per-phase mean curvature over time from runs' diagnostics.csv "
      "(energies.png, curvature.png; osmotic_pressure.png for runs with volume_constraint)");
  cmd->add_option("dirs", options->run_dirs, "run output folders (several: compared)")->required();
  cmd->add_option("--labels", options->labels, "legend label of each run (default: folder names)");
  cmd->add_option("--output,-o", options->output,
                  "folder for the PNGs (default: the first run folder)");
  cmd->add_option("--mark-times", options->mark_times, "times to highlight by vertical lines")
      ->delimiter(',');
  cmd->add_option("--width", options->width, "width of each PNG in pixels")
      ->capture_default_str()
      ->check(CLI::Range(200, 10000));
  cmd->add_option("--height", options->height, "height of each PNG in pixels")
      ->capture_default_str()
      ->check(CLI::Range(200, 10000));
  cmd->callback([options] { plot(*options); });
}

}  // namespace vesicle::cli
