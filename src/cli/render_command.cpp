#include "cli/render_command.hpp"

#include <fmt/format.h>

#include <memory>

#include "cli/child_process.hpp"

namespace vesicle::cli {

namespace {

struct RenderOptions {
  std::string run_dir;
  std::string steps = "first,last";
  std::string output;
  int width = 800;
  int height = 800;
  double elevation = 20;
  double azimuth = -60;
  double pu_max = 0;
};

void render(const RenderOptions& options) {
  std::vector<std::string> arguments = {options.run_dir,
                                        "--steps",
                                        options.steps,
                                        "--width",
                                        std::to_string(options.width),
                                        "--height",
                                        std::to_string(options.height),
                                        "--elevation",
                                        fmt::format("{}", options.elevation),
                                        "--azimuth",
                                        fmt::format("{}", options.azimuth)};
  if (!options.output.empty()) arguments.insert(arguments.end(), {"--output", options.output});
  if (options.pu_max > 0)
    arguments.insert(arguments.end(), {"--pu-max", fmt::format("{}", options.pu_max)});
  run_python_script("render_surface.py", arguments);
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "PNG snapshots of a run's surface coloured by phi and by |P u| (phi_NNNNNN.png, "
      "abs_Pu_NNNNNN.png), same camera and colour range for every step");
  cmd->add_option("dir", options->run_dir, "run output folder (with fields.pvd)")->required();
  cmd->add_option("--steps", options->steps,
                  "output steps to draw: 'first', 'last', 'all' or step numbers, comma-separated")
      ->capture_default_str();
  cmd->add_option("--output,-o", options->output, "folder for the PNGs (default: the run folder)");
  cmd->add_option("--width", options->width, "image width in pixels")
      ->capture_default_str()
      ->check(CLI::Range(100, 10000));
  cmd->add_option("--height", options->height, "image height in pixels")
      ->capture_default_str()
      ->check(CLI::Range(100, 10000));
  cmd->add_option("--elevation", options->elevation,
                  "camera elevation above the x-y plane, degrees")
      ->capture_default_str();
  cmd->add_option("--azimuth", options->azimuth, "camera azimuth about the z axis, degrees")
      ->capture_default_str();
  cmd->add_option(
         "--pu-max", options->pu_max,
         "upper end of the |P u| colour range (default: the largest value of the drawn steps)")
      ->check(CLI::PositiveNumber);
  cmd->callback([options] { render(*options); });
}

}  // namespace vesicle::cli
