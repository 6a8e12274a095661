#include "cli/sweep_command.hpp"

#include <fcntl.h>
#include <fmt/core.h>
#include <sys/wait.h>
#include <toml++/toml.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "cli/child_process.hpp"
#include "cli/run_command.hpp"
#include "time/simulation_keys.hpp"
#include "common/error.hpp"
#include "io/atomic_file.hpp"
#include "io/config/config_reader.hpp"
#include "io/csv_writer.hpp"
#include "time/checkpoint.hpp"

namespace vesicle::cli {

namespace {

namespace fs = std::filesystem;

struct SweepOptions {
  std::string config_file;
  std::vector<std::string> grid;
  std::string grid_file;
  std::vector<std::string> overrides;
  int jobs = 1;
  std::string output = "sweep-output";
};

/// One swept key (or keys linked by '+', e.g. "k1+k2": all set to the same value) and its
/// values, as text for `--set key=value`.
struct GridAxis {
  std::string key;
  std::vector<std::string> values;
};

/// The keys of a grid axis: "k1+k2" -> {"k1", "k2"}.
std::vector<std::string> linked_keys(const std::string& key) {
  std::vector<std::string> keys;
  std::stringstream parts(key);
  for (std::string part; std::getline(parts, part, '+');) keys.push_back(part);
  if (key.ends_with('+')) keys.emplace_back();
  return keys;
}

/// One point of the grid.
struct SweepRun {
  std::string name;                 ///< folder name: key=value per axis, joined by '_'
  std::vector<std::string> values;  ///< one per axis
  fs::path dir;
};

/// What the table shows of one run.
struct RunRow {
  std::string stop_reason;
  std::string T;           ///< number, "inf" (equilibrium or t_max without critical time) or ""
  nlohmann::json summary;  ///< null when the run wrote no summary.json
  std::string message;
};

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

std::vector<GridAxis> grid_axes(const SweepOptions& options) {
  std::vector<GridAxis> axes;
  if (!options.grid_file.empty()) axes = read_grid_file(options.grid_file);
  for (const std::string& option : options.grid) axes.push_back(parse_grid_option(option));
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
  for (const std::string& assignment : options.overrides) {
    const std::string key = trim(std::string_view(assignment).substr(0, assignment.find('=')));
    VESICLE_CHECK(!keys.contains(key), "--set " << assignment << ": key '" << key
                                                << "' is also a grid key; give it in one place");
  }
  return axes;
}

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

std::vector<std::string> run_overrides(const SweepOptions& options,
                                       const std::vector<GridAxis>& axes, const SweepRun& run) {
  std::vector<std::string> overrides = options.overrides;
  for (std::size_t i = 0; i < axes.size(); ++i) {
    for (const std::string& key : linked_keys(axes[i].key))
      overrides.push_back(key + "=" + run.values[i]);
  }
  return overrides;
}

std::optional<fs::path> config_path(const SweepOptions& options) {
  return options.config_file.empty() ? std::nullopt : std::optional<fs::path>(options.config_file);
}

nlohmann::json read_summary(const fs::path& dir) {
  std::ifstream stream(dir / "summary.json");
  if (!stream) return nullptr;
  try {
    return nlohmann::json::parse(stream);
  } catch (const nlohmann::json::exception&) {
    return nullptr;  // a damaged summary counts as none: the run is redone
  }
}

/// Whether a run needs no more work: it stopped, and not because it was interrupted or because
/// of a step limit that its configuration `config` (the sweep's, now) has raised or removed.
bool is_finished(const nlohmann::json& summary, const Config& config) {
  if (!summary.is_object() || !summary.contains("stop_reason")) return false;
  const nlohmann::json& reason = summary["stop_reason"];
  if (reason == "interrupted") return false;
  if (reason == "max_steps") {
    const std::int64_t max_steps = config.get_int("max_steps");
    return max_steps > 0 && summary.value("steps", std::int64_t{0}) >= max_steps;
  }
  return true;
}

/// The last non-empty line of a run's log, without the "vesicle: error: " prefix.
std::string last_log_line(const fs::path& log) {
  std::ifstream stream(log);
  std::string line, last;
  while (std::getline(stream, line)) {
    if (!trim(line).empty()) last = line;
  }
  const std::string prefix = "vesicle: error: ";
  if (last.starts_with(prefix)) last.erase(0, prefix.size());
  return last;
}

std::atomic<bool> interrupted{false};
extern "C" void on_sweep_signal(int) { interrupted.store(true); }

/// SIGINT/SIGTERM set `interrupted` and interrupt waitpid (no SA_RESTART) while alive.
class InterruptHandler {
 public:
  InterruptHandler() {
    struct sigaction action {};
    action.sa_handler = on_sweep_signal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
  }
  ~InterruptHandler() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  InterruptHandler(const InterruptHandler&) = delete;
  InterruptHandler& operator=(const InterruptHandler&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

RunRow make_row(const SweepRun& run, const std::map<std::string, int>& exit_statuses) {
  RunRow row;
  row.summary = read_summary(run.dir);
  if (!row.summary.is_object() || !row.summary.contains("stop_reason")) {
    row.summary = nullptr;
    const auto status = exit_statuses.find(run.name);
    if (status == exit_statuses.end()) {
      row.stop_reason = "not_run";
    } else {
      row.stop_reason = "failure";
      row.message = last_log_line(run.dir / "run.log");
      if (row.message.empty()) row.message = describe_exit_status(status->second);
    }
    return row;
  }
  const nlohmann::json& s = row.summary;
  row.stop_reason = s["stop_reason"].get<std::string>();
  row.message = s.value("message", "");
  if (s.contains("T") && s["T"].is_number()) {
    std::string text;
    CsvValue(s["T"].get<double>()).append_to(text);
    row.T = text;
  } else {
    const bool to_t_max = row.stop_reason == "end_time" && s.contains("parameters") &&
                          s["parameters"].value("t_end", 1.0) == 0.0;
    if (row.stop_reason == "equilibrium" || to_t_max) row.T = "inf";
  }
  return row;
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

/// A CSV line: fields with ',', '"' or a line break quoted (RFC 4180).
std::string csv_row(const std::vector<std::string>& cells) {
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i > 0) line += ',';
    line += csv_field(cells[i]);
  }
  line += '\n';
  return line;
}

/// A Markdown table line "| a | b |", '|' in a cell escaped.
std::string markdown_row(const std::vector<std::string>& cells) {
  std::string line = "|";
  for (const std::string& cell : cells) {
    line += ' ';
    for (char c : cell) {
      if (c == '|') line += '\\';
      line += c;
    }
    line += " |";
  }
  line += '\n';
  return line;
}

/// The numbers of the table from a summary: t, steps, wall_s, E_K, E_GL, E_H, E_total.
std::vector<std::string> summary_numbers(const nlohmann::json& summary, bool full_precision) {
  std::vector<std::string> cells;
  auto add = [&](const nlohmann::json& value) {
    std::string text;
    if (value.is_number_integer()) {
      text = std::to_string(value.get<long long>());
    } else if (value.is_number()) {
      if (full_precision) {
        CsvValue(value.get<double>()).append_to(text);
      } else {
        text = fmt::format("{:.6g}", value.get<double>());
      }
    }
    cells.push_back(text);
  };
  const nlohmann::json none = nullptr;
  auto get = [&](const nlohmann::json& object, const char* key) -> const nlohmann::json& {
    return object.is_object() && object.contains(key) ? object[key] : none;
  };
  for (const char* key : {"t", "steps", "wall_s"}) add(get(summary, key));
  const nlohmann::json& energies = get(summary, "energies");
  for (const char* key : {"E_K", "E_GL", "E_H", "E_total"}) add(get(energies, key));
  return cells;
}

void write_tables(const fs::path& output, const std::vector<GridAxis>& axes,
                  const std::vector<SweepRun>& runs, const std::vector<RunRow>& rows) {
  std::vector<std::string> header = {"run"};
  for (const GridAxis& axis : axes) header.push_back(axis.key);
  for (const char* c :
       {"stop_reason", "T", "t", "steps", "wall_s", "E_K", "E_GL", "E_H", "E_total", "message"}) {
    header.push_back(c);
  }
  auto cells = [&](std::size_t i, bool csv) {
    std::vector<std::string> c = {runs[i].name};
    c.insert(c.end(), runs[i].values.begin(), runs[i].values.end());
    c.push_back(rows[i].stop_reason);
    c.push_back(rows[i].T);
    for (std::string& n : summary_numbers(rows[i].summary, csv)) c.push_back(n);
    c.push_back(rows[i].message);
    return c;
  };

  std::string csv = csv_row(header);
  for (std::size_t i = 0; i < runs.size(); ++i) csv += csv_row(cells(i, true));
  write_file_atomically(output / "sweep.csv", csv);

  std::string md = "# vesicle sweep: " + output.string() + "\n\n" +
                   "One row per run (folder `<run>` here, its summary.json). T: the critical time "
                   "(first t with min K < K0); inf: equilibrium, or t_max reached without it; "
                   "empty: stopped before either. t: time reached; wall_s: run time in seconds; "
                   "energies at the end.\n\n" +
                   markdown_row(header) +
                   markdown_row(std::vector<std::string>(header.size(), "---"));
  for (std::size_t i = 0; i < runs.size(); ++i) md += markdown_row(cells(i, false));
  write_file_atomically(output / "sweep.md", md);
}

void sweep(const SweepOptions& options) {
  const std::vector<GridAxis> axes = grid_axes(options);
  const fs::path output = options.output;
  const std::vector<SweepRun> runs = expand(axes, output);
  std::vector<Config> configs;  // resolved up front: a bad key fails before any run starts
  for (const SweepRun& run : runs) {
    configs.push_back(
        read_config(simulation_schema(), config_path(options), run_overrides(options, axes, run)));
  }
  std::error_code ec;
  fs::create_directories(output, ec);
  VESICLE_CHECK(!ec, "cannot create output folder '" << output.string() << "': " << ec.message());

  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (!is_finished(read_summary(runs[i].dir), configs[i])) pending.push_back(i);
  }
  fmt::print("vesicle sweep: {} runs ({} already finished), {} at a time, in {}\n", runs.size(),
             runs.size() - pending.size(), options.jobs, output.string());
  std::fflush(stdout);

  // Each child gets an equal share of the cores unless the user chose OMP_NUM_THREADS.
  std::map<std::string, std::string> environment;
  if (options.jobs > 1 && !std::getenv("OMP_NUM_THREADS")) {
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    environment["OMP_NUM_THREADS"] = std::to_string(std::max(1u, cores / options.jobs));
  }
  const std::string self = fs::read_symlink("/proc/self/exe").string();

  std::map<pid_t, std::size_t> running;
  std::map<std::string, int> exit_statuses;
  std::size_t next = 0, done = 0;
  bool stop_requested = false;
  {
    InterruptHandler handler;
    while (true) {
      while (!interrupted.load() && running.size() < static_cast<std::size_t>(options.jobs) &&
             next < pending.size()) {
        const SweepRun& run = runs[pending[next++]];
        fs::create_directories(run.dir, ec);
        VESICLE_CHECK(!ec,
                      "cannot create run folder '" << run.dir.string() << "': " << ec.message());
        const fs::path log = run.dir / "run.log";
        const int log_fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
        VESICLE_CHECK(log_fd >= 0,
                      "cannot create '" << log.string() << "': " << std::strerror(errno));
        // An interrupted or killed run continues from its checkpoint, with the sweep's
        // overrides (a restart may change its stopping and output keys, no others); others
        // start afresh.
        std::vector<std::string> argv = {self, "run"};
        const bool restart = !list_checkpoints(run.dir).empty();
        if (restart) {
          argv.insert(argv.end(), {"--restart", run.dir.string()});
        } else if (!options.config_file.empty()) {
          argv.push_back(options.config_file);
        }
        for (const std::string& o : run_overrides(options, axes, run))
          argv.insert(argv.end(), {"--set", o});
        if (!restart) argv.insert(argv.end(), {"--output", run.dir.string(), "--overwrite"});
        argv.push_back("--quiet");
        pid_t pid = 0;
        try {
          pid = spawn_process(argv, log_fd, log_fd, environment);
        } catch (...) {
          close(log_fd);
          throw;
        }
        close(log_fd);
        running[pid] = pending[next - 1];
      }
      if (running.empty()) break;
      if (interrupted.load() && !stop_requested) {
        for (const auto& [pid, index] : running) kill(pid, SIGTERM);
        stop_requested = true;
      }
      int status = 0;
      const pid_t pid = waitpid(-1, &status, 0);
      if (pid < 0) {
        VESICLE_CHECK(errno == EINTR, "waitpid failed: " << std::strerror(errno));
        continue;
      }
      const auto it = running.find(pid);
      if (it == running.end()) continue;
      const SweepRun& run = runs[it->second];
      running.erase(it);
      exit_statuses[run.name] = status;
      const RunRow row = make_row(run, exit_statuses);
      std::string what = row.stop_reason;
      if (row.summary.is_object()) {
        what += fmt::format(" at t = {:.6g} after {} steps ({:.1f} s)", row.summary.value("t", 0.0),
                            row.summary.value("steps", 0), row.summary.value("wall_s", 0.0));
      }
      if (!row.message.empty()) what += ": " + row.message;
      fmt::print("[{}/{}] {}: {}\n", ++done, pending.size(), run.name, what);
      std::fflush(stdout);
    }
  }

  std::vector<RunRow> rows;
  for (const SweepRun& run : runs) rows.push_back(make_row(run, exit_statuses));
  write_tables(output, axes, runs, rows);
  const auto failed = std::count_if(rows.begin(), rows.end(),
                                    [](const RunRow& r) { return r.stop_reason == "failure"; });
  fmt::print("tables in {} and {}\n", (output / "sweep.csv").string(),
             (output / "sweep.md").string());
  if (interrupted.load()) throw RunInterrupted{};
  VESICLE_CHECK(failed == 0, failed << " of " << runs.size() << " runs failed (see "
                                    << (output / "sweep.md").string() << ")");
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto options = std::make_shared<SweepOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "run a grid of configurations (child `vesicle run`s, --jobs at a time) and collect their "
      "summary.json into sweep.csv and sweep.md; finished runs are skipped when invoked again, "
      "runs stopped at max_steps continue if it is raised");
  cmd->add_option("config", options->config_file, "TOML configuration shared by every run")
      ->check(CLI::ExistingFile);
  cmd->add_option("--grid", options->grid,
                  "swept key and its values: --grid key=v1,v2,... (repeatable; Cartesian product)");
  cmd->add_option("--grid-file", options->grid_file,
                  "TOML file of swept keys: one `key = [v1, v2, ...]` line each");
  cmd->add_option("--set", options->overrides,
                  "override a key in every run: --set key=value (repeatable)");
  cmd->add_option("--jobs,-j", options->jobs,
                  "runs at a time (each gets cores/jobs OpenMP threads)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--output,-o", options->output, "sweep folder (one sub-folder per run)")
      ->capture_default_str();
  cmd->callback([options] { sweep(*options); });
}

}  // namespace vesicle::cli
