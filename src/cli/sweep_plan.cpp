#include "cli/sweep_plan.hpp"

#include <fmt/core.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include "time/simulation_keys.hpp"
#include "common/error.hpp"
#include "io/atomic_file.hpp"
#include "io/config/config_reader.hpp"
#include "time/checkpoint.hpp"

namespace vesicle::cli {

namespace fs = std::filesystem;

namespace {

/// The keys of a grid axis: "k1+k2" -> {"k1", "k2"}.
std::vector<std::string> linked_keys(const std::string& key) {
  std::vector<std::string> keys;
  std::stringstream parts(key);
  for (std::string part; std::getline(parts, part, '+');) keys.push_back(part);
  if (key.ends_with('+')) keys.emplace_back();
  return keys;
}

std::string trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return std::string(text.substr(first, text.find_last_not_of(" \t") - first + 1));
}

GridAxis parse_grid_option(const std::string& option) {
  const std::size_t equals = option.find('=');
  GridAxis axis;
  if (equals != std::string::npos) {
    axis.key = trim(std::string_view(option).substr(0, equals));
    std::stringstream values(option.substr(equals + 1));
    for (std::string value; std::getline(values, value, ',');) axis.values.push_back(trim(value));
  }
  const bool empty_value = std::any_of(axis.values.begin(), axis.values.end(),
                                       [](const std::string& v) { return v.empty(); });
  VESICLE_CHECK(
      !axis.key.empty() && !axis.values.empty() && !empty_value,
      "--grid " << option << ": expected key=value1,value2,... (for example --grid Re=3,1,0.1)");
  return axis;
}

/// The text of a TOML grid value as `--set` reads it; `where` names it in messages.
std::string grid_value_text(const toml::node& node, const std::string& where) {
  if (const auto* s = node.as_string()) return s->get();
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  if (const auto* r = node.as_floating_point()) return fmt::format("{}", r->get());
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  VESICLE_THROW(where << ": expected numbers, strings or booleans in the array");
}

/// `key = [v1, v2, ...]` lines of a TOML grid file, in the order of the lines.
std::vector<GridAxis> read_grid_file(const fs::path& file) {
  std::ifstream stream(file, std::ios::binary);
  VESICLE_CHECK(stream.good() && !fs::is_directory(file),
                "cannot read grid file '"
                    << file.string()
                    << "': " << (fs::is_directory(file) ? "it is a folder" : std::strerror(errno)));
  std::ostringstream contents;
  contents << stream.rdbuf();
  toml::table table;
  try {
    table = toml::parse(contents.str(), file.string());
  } catch (const toml::parse_error& error) {
    VESICLE_THROW(file.string() << ":" << error.source().begin.line << ":"
                                << error.source().begin.column << ": " << error.description());
  }
  std::vector<std::pair<int, GridAxis>> axes;
  for (auto&& [key, node] : table) {
    const int line = static_cast<int>(key.source().begin.line);
    const std::string where = fmt::format("{}:{}: key '{}'", file.string(), line, key.str());
    const toml::array* array = node.as_array();
    VESICLE_CHECK(array && !array->empty(),
                  where << " must be a non-empty array of values (for example Re = [3, 1, 0.1])");
    GridAxis axis{std::string(key.str()), {}};
    for (const toml::node& value : *array) axis.values.push_back(grid_value_text(value, where));
    axes.emplace_back(line, std::move(axis));
  }
  VESICLE_CHECK(!axes.empty(), file.string() << ": no `key = [values]` line: nothing to sweep");
  std::sort(axes.begin(), axes.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<GridAxis> result;
  for (auto& [line, axis] : axes) result.push_back(std::move(axis));
  return result;
}

}  // namespace

std::vector<GridAxis> grid_axes(const std::string& grid_file, const std::vector<std::string>& grid,
                                const std::vector<std::string>& overrides) {
  std::vector<GridAxis> axes;
  if (!grid_file.empty()) axes = read_grid_file(grid_file);
  for (const std::string& option : grid) axes.push_back(parse_grid_option(option));
  VESICLE_CHECK(!axes.empty(), "nothing to sweep: give --grid key=v1,v2,... or --grid-file FILE");
  std::set<std::string> keys;
  for (const GridAxis& axis : axes) {
    for (const std::string& key : linked_keys(axis.key)) {
      VESICLE_CHECK(!key.empty(), "grid key '"
                                      << axis.key
                                      << "': an empty key name (linked keys are written k1+k2)");
      VESICLE_CHECK(keys.insert(key).second,
                    "grid key '" << key << "' is given twice (--grid / --grid-file)");
    }
  }
  for (const std::string& assignment : overrides) {
    const std::string key = trim(std::string_view(assignment).substr(0, assignment.find('=')));
    VESICLE_CHECK(!keys.contains(key), "--set " << assignment << ": key '" << key
                                                << "' is also a grid key; give it in one place");
  }
  return axes;
}

namespace {

/// A value as part of a folder name: characters other than letters, digits and ".+-" become '-'.
std::string name_part(const std::string& value) {
  std::string part = value;
  for (char& c : part) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '+' && c != '-') c = '-';
  }
  return part;
}

/// The Cartesian product, first axis outermost.
std::vector<SweepRun> expand(const std::vector<GridAxis>& axes, const fs::path& output) {
  std::vector<SweepRun> runs(1);
  for (const GridAxis& axis : axes) {
    std::vector<SweepRun> next;
    for (const SweepRun& run : runs) {
      for (const std::string& value : axis.values) {
        SweepRun r = run;
        r.name += (r.name.empty() ? "" : "_") + axis.key + "=" + name_part(value);
        r.values.push_back(value);
        next.push_back(std::move(r));
      }
    }
    runs = std::move(next);
  }
  std::set<std::string> names;
  for (SweepRun& run : runs) {
    VESICLE_CHECK(names.insert(run.name).second, "two grid points share the run folder name '"
                                                     << run.name << "'; make the values distinct");
    run.dir = output / run.name;
  }
  return runs;
}

}  // namespace

nlohmann::json read_run_summary(const fs::path& dir) {
  std::ifstream stream(dir / "summary.json");
  if (!stream) return nullptr;
  try {
    return nlohmann::json::parse(stream);
  } catch (const nlohmann::json::exception&) {
    return nullptr;  // a damaged summary counts as none: the run is redone
  }
}


SweepPlan::SweepPlan(SweepDefinition definition, fs::path output)
    : definition_(std::move(definition)),
      output_(std::move(output)),
      runs_(expand(definition_.axes, output_)) {}

std::vector<std::string> SweepPlan::overrides(std::size_t i) const {
  std::vector<std::string> overrides = definition_.overrides;
  for (std::size_t a = 0; a < definition_.axes.size(); ++a) {
    for (const std::string& key : linked_keys(definition_.axes[a].key))
      overrides.push_back(key + "=" + runs_[i].values[a]);
  }
  return overrides;
}

Config SweepPlan::config(std::size_t i) const {
  const std::optional<fs::path> file =
      definition_.config_file.empty() ? std::nullopt
                                      : std::optional<fs::path>(definition_.config_file);
  return read_config(simulation_schema(), file, overrides(i));
}

RunStart SweepPlan::next_start(std::size_t i, const Config& config) const {
  const SweepRun& run = runs_[i];
  const nlohmann::json summary = read_run_summary(run.dir);
  if (summary.is_object() && summary.contains("stop_reason")) {
    const nlohmann::json& reason = summary["stop_reason"];
    bool finished = reason != "interrupted";
    if (reason == "max_steps") {
      const std::int64_t max_steps = config.get_int("max_steps");
      finished = max_steps > 0 && summary.value("steps", std::int64_t{0}) >= max_steps;
    }
    if (finished) return RunStart::finished;
  }
  return list_checkpoints(run.dir).empty() ? RunStart::fresh : RunStart::restart;
}

std::vector<std::string> SweepPlan::run_arguments(std::size_t i, const std::string& program,
                                                  RunStart start) const {
  VESICLE_ASSERT(start != RunStart::finished);
  const std::string dir = runs_[i].dir.string();
  std::vector<std::string> argv = {program, "run"};
  if (start == RunStart::restart) {
    argv.insert(argv.end(), {"--restart", dir});
  } else if (!definition_.config_file.empty()) {
    argv.push_back(definition_.config_file);
  }
  for (const std::string& o : overrides(i)) argv.insert(argv.end(), {"--set", o});
  if (start == RunStart::fresh) argv.insert(argv.end(), {"--output", dir, "--overwrite"});
  argv.push_back("--quiet");
  return argv;
}

namespace {

constexpr const char* run_list_format = "vesicle sweep run list";
constexpr int run_list_version = 1;

}  // namespace

void SweepPlan::write_run_list() const {
  nlohmann::json list;
  list["format"] = run_list_format;
  list["version"] = run_list_version;
  list["config"] = definition_.config_file.empty()
                       ? nlohmann::json(nullptr)
                       : nlohmann::json(fs::absolute(definition_.config_file).string());
  list["set"] = definition_.overrides;
  list["grid"] = nlohmann::json::array();
  for (const GridAxis& axis : definition_.axes)
    list["grid"].push_back({{"key", axis.key}, {"values", axis.values}});
  list["runs"] = nlohmann::json::array();
  for (std::size_t i = 0; i < runs_.size(); ++i)
    list["runs"].push_back({{"index", i}, {"name", runs_[i].name}, {"set", overrides(i)}});
  write_file_atomically(output_ / "sweep.json", list.dump(2) + "\n");
}

SweepPlan SweepPlan::read_run_list(const fs::path& output) {
  const fs::path file = output / "sweep.json";
  std::ifstream stream(file);
  VESICLE_CHECK(stream.good() && !fs::is_directory(file),
                "cannot read the run list '" << file.string() << "': "
                                             << (fs::is_directory(file) ? "it is a folder"
                                                                        : std::strerror(errno))
                                             << " (is '" << output.string()
                                             << "' a folder written by vesicle sweep?)");
  try {
    const nlohmann::json list = nlohmann::json::parse(stream);
    VESICLE_CHECK(list.value("format", "") == run_list_format,
                  file.string() << ": not a vesicle sweep run list (no \"format\": \""
                                << run_list_format << "\")");
    VESICLE_CHECK(list.value("version", 0) == run_list_version,
                  file.string() << ": run list version " << list.value("version", 0)
                                << ", this vesicle reads version " << run_list_version);
    SweepDefinition definition;
    if (!list.at("config").is_null()) definition.config_file = list.at("config");
    definition.overrides = list.at("set").get<std::vector<std::string>>();
    for (const nlohmann::json& axis : list.at("grid")) {
      definition.axes.push_back(
          {axis.at("key").get<std::string>(), axis.at("values").get<std::vector<std::string>>()});
    }
    return SweepPlan(std::move(definition), output);
  } catch (const nlohmann::json::exception& error) {
    VESICLE_THROW(file.string() << ": not a valid run list: " << error.what());
  }
}

}  // namespace vesicle::cli
