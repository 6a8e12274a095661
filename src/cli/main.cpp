// The vesicle command-line program: one subcommand per task, each in its own file.
#include <CLI/CLI.hpp>
#include <iostream>

#include "cli/bench_command.hpp"
#include "cli/config_command.hpp"
#include "cli/convergence_command.hpp"
#include "cli/critical_times_command.hpp"
#include "cli/mesh_command.hpp"
#include "cli/plot_command.hpp"
#include "cli/render_command.hpp"
#include "cli/run_command.hpp"
#include "cli/sweep_command.hpp"
#include "cli/verify_command.hpp"
#include "common/error.hpp"
#include "common/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"vesicle: two-phase fluid deformable surfaces by surface finite elements"};
  app.set_version_flag("--version", vesicle::version);
  app.require_subcommand(1);
  vesicle::cli::add_run_command(app);
  vesicle::cli::add_verify_command(app);
  vesicle::cli::add_mesh_command(app);
  vesicle::cli::add_config_command(app);
  vesicle::cli::add_sweep_command(app);
  vesicle::cli::add_plot_command(app);
  vesicle::cli::add_render_command(app);
  vesicle::cli::add_bench_command(app);
  vesicle::cli::add_convergence_command(app);
  vesicle::cli::add_critical_times_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const vesicle::cli::RunInterrupted&) {
    std::cerr << "vesicle: interrupted; results so far are written\n";
    return 130;
  } catch (const vesicle::Error& e) {
    std::cerr << "vesicle: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
