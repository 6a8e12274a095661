#include "cli/critical_times_command.hpp"

#include <fmt/format.h>

#include <memory>

#include "cli/child_process.hpp"

namespace vesicle::cli {

namespace {

struct CriticalTimesOptions {
  std::vector<std::string> dirs;
  std::vector<double> K0 = {-10};
  std::string output;
};

void critical_times(const CriticalTimesOptions& options) {
  std::vector<std::string> arguments = options.dirs;
  // "--K0=..." keeps argparse from reading the negative values as options.
  arguments.push_back(fmt::format("--K0={}", fmt::join(options.K0, ",")));
  if (!options.output.empty()) arguments.insert(arguments.end(), {"--output", options.output});
  run_python_script("critical_times.py", arguments);
}

}  // namespace

void add_critical_times_command(CLI::App& app) {
  auto options = std::make_shared<CriticalTimesOptions>();
  CLI::App* cmd = app.add_subcommand(
      "critical-times",
      "critical times T(K0) of runs or sweep folders from their diagnostics.csv (CSV and a "
      "Markdown table)");
  cmd->add_option("dirs", options->dirs, "run folders or sweep folders")->required();
  cmd->add_option("--K0", options->K0, "thresholds of min K, comma-separated")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--output,-o", options->output,
                  "CSV file (columns Re,kappa,T,level,K0,h_over_eps,T_coarser)");
  cmd->callback([options] { critical_times(*options); });
}

}  // namespace vesicle::cli
