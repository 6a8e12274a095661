// The vesicle command-line program.
#include <CLI/CLI.hpp>
#include <iostream>

#include "common/error.hpp"
#include "common/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"vesicle: two-phase fluid deformable surfaces by surface finite elements"};
  app.set_version_flag("--version", vesicle::version);
  app.require_subcommand(1);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return 0;
}
