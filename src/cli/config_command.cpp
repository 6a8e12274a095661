#include "cli/config_command.hpp"

#include <fmt/core.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "time/simulation_keys.hpp"
#include "io/config/config_reader.hpp"
#include "io/config/config_reference.hpp"
#include "io/config/config_writer.hpp"

namespace vesicle::cli {

namespace {

struct ConfigOptions {
  bool list = false;
  bool markdown = false;
  std::string check;  ///< configuration file to validate; empty: none
  std::vector<std::string> overrides;
};

void run(const ConfigOptions& options) {
  if (options.list) {
    fmt::print("{}", list_keys(simulation_schema()));
  } else if (options.markdown) {
    fmt::print("{}", markdown_reference(simulation_schema()));
  } else {
    const Config config =
        read_config(simulation_schema(), std::filesystem::path(options.check), options.overrides);
    fmt::print("{}", to_toml(config));
  }
}

}  // namespace

void add_config_command(CLI::App& app) {
  auto options = std::make_shared<ConfigOptions>();
  CLI::App* cmd = app.add_subcommand(
      "config",
      "The simulation configuration: list the declared keys, print their Markdown reference, or "
      "check a configuration file and print the resolved configuration as TOML");
  cmd->footer(
      "Examples:\n"
      "  vesicle config --list\n"
      "  vesicle config --markdown > docs/configuration.md\n"
      "  vesicle config --check run.toml --set eps=0.03 --set t_end=1\n"
      "A configuration is a flat TOML file of `key = value` lines; an unknown key, a wrong type "
      "or a value out of range is an error naming the file, line and key.");
  CLI::Option* list =
      cmd->add_flag("--list", options->list,
                    "print every key with its type, default, allowed values, unit and description");
  CLI::Option* markdown =
      cmd->add_flag("--markdown", options->markdown,
                    "print the Markdown reference of the keys (the text of docs/configuration.md)");
  CLI::Option* check = cmd->add_option(
      "--check", options->check,
      "read and validate this TOML configuration file, then print the resolved configuration "
      "(every key, its value and where the value came from) as TOML");
  CLI::Option* set =
      cmd->add_option("--set", options->overrides,
                      "override a key after the file: key=value (repeatable; a later one wins)");
  list->excludes(markdown)->excludes(check);
  markdown->excludes(check);
  set->needs(check)->allow_extra_args(false);
  cmd->callback([options, list, markdown, check] {
    if (list->count() + markdown->count() + check->count() == 0) {
      throw CLI::RequiredError("one of --list, --markdown or --check FILE");
    }
    run(*options);
  });
}

}  // namespace vesicle::cli
