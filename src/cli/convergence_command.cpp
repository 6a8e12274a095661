#include "cli/convergence_command.hpp"

#include <fmt/core.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "analysis/convergence_study.hpp"
#include "cli/child_process.hpp"
#include "time/simulation_keys.hpp"
#include "time/simulation_setup.hpp"
#include "common/error.hpp"
#include "common/observed_order.hpp"
#include "io/atomic_file.hpp"
#include "io/config/config_reader.hpp"
#include "io/config/config_writer.hpp"
#include "io/csv_writer.hpp"

namespace vesicle::cli {

namespace {

namespace fs = std::filesystem;

struct ConvergenceOptions {
  std::string config_file;
  std::vector<std::string> overrides;
  std::string levels = "2-3";
  int reference_level = 4;
  double t_end = 0.004;
  int coarse_steps = 1;
  int tau_ratio = 8;
  int checkpoint_interval = 50;
  std::string output;
  bool overwrite = false;
  std::string restart;  ///< folder of a study to continue
};

/// "2-4" -> {2, 3, 4}; "3" -> {3}.
std::vector<int> parse_levels(const std::string& text) {
  int first = 0, last = 0;
  char dash = 0, extra = 0;
  const int n = std::sscanf(text.c_str(), "%d%c%d%c", &first, &dash, &last, &extra);
  if (n == 1) last = first;
  VESICLE_CHECK((n == 1 || (n == 3 && dash == '-')) && 0 <= first && first <= last && last <= 8,
                "--levels '" << text << "': expected FIRST-LAST or LEVEL, 0 <= FIRST <= LAST <= 8");
  std::vector<int> levels;
  for (int l = first; l <= last; ++l) levels.push_back(l);
  return levels;
}

/// The study's own options, `study.json` in its folder: what --restart continues with.
void write_study_options(const fs::path& dir, const ConvergenceOptions& o) {
  const nlohmann::json j = {{"levels", o.levels},           {"reference_level", o.reference_level},
                            {"t_end", o.t_end},             {"coarse_steps", o.coarse_steps},
                            {"tau_ratio", o.tau_ratio},     {"checkpoint_interval", o.checkpoint_interval}};
  write_file_atomically(dir / "study.json", j.dump(2) + "\n");
}

void read_study_options(const fs::path& dir, ConvergenceOptions& o) {
  const fs::path path = dir / "study.json";
  std::ifstream stream(path);
  VESICLE_CHECK(stream, "cannot continue the study in '" << dir.string() << "': cannot read '"
                                                         << path.string() << "'");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(stream);
  } catch (const nlohmann::json::exception& e) {
    VESICLE_THROW("'" << path.string() << "' is not valid JSON: " << e.what());
  }
  const auto get = [&](const char* key, auto& value) {
    try {
      j.at(key).get_to(value);
    } catch (const nlohmann::json::exception&) {
      VESICLE_THROW("'" << path.string() << "': key '" << key << "' is missing or not a "
                        << (std::is_same_v<std::decay_t<decltype(value)>, std::string> ? "string"
                                                                                         : "number"));
    }
  };
  get("levels", o.levels);
  get("reference_level", o.reference_level);
  get("t_end", o.t_end);
  get("coarse_steps", o.coarse_steps);
  get("tau_ratio", o.tau_ratio);
  get("checkpoint_interval", o.checkpoint_interval);
}

/// The study's defaults (phi1, Re = 1; k1 = k2 = 0.02 are the schema's; eps = 0.1, resolved on
/// level 2, and beta = 4, Gaussians of width 5 eps as the paper's 0.1 at eps = 0.02), then the
/// file, then the --set overrides.
Config read_study_config(const ConvergenceOptions& options) {
  Config config(simulation_schema());
  config.set("initial_phase", std::string("phi1"), ConfigOrigin::from_default());
  config.set("Re", 1.0, ConfigOrigin::from_default());
  config.set("eps", 0.1, ConfigOrigin::from_default());
  config.set("beta", 4.0, ConfigOrigin::from_default());
  if (!options.config_file.empty()) apply_toml_file(config, options.config_file);
  for (const std::string& assignment : options.overrides) apply_override(config, assignment);
  config.check_constraints();
  VESICLE_CHECK(config.get_string("surface") == "icosphere",
                "convergence study runs on nested icospheres: " << config.describe("surface"));
  return config;
}

void write_results(const fs::path& dir, const ConvergenceStudyResult& r) {
  std::vector<std::vector<CsvValue>> rows;
  std::vector<Real> h, X, u, phi, A, div, E;
  for (const LevelErrors& e : r.levels) {
    rows.push_back({e.level, e.h, e.tau, e.e_X, e.e_u, e.e_phi, e.e_A, e.e_div, e.e_E});
    h.push_back(e.h), X.push_back(e.e_X), u.push_back(e.e_u), phi.push_back(e.e_phi);
    A.push_back(e.e_A), div.push_back(e.e_div), E.push_back(e.e_E);
  }
  write_csv_table(dir / "convergence.csv",
                  {"level", "h", "tau", "e_X", "e_u", "e_phi", "e_A", "e_div", "e_E"}, rows);

  std::vector<std::vector<CsvValue>> order_rows;
  if (r.levels.size() >= 2) {
    const auto oX = observed_orders(h, X), ou = observed_orders(h, u),
               ophi = observed_orders(h, phi), oA = observed_orders(h, A),
               odiv = observed_orders(h, div), oE = observed_orders(h, E);
    for (std::size_t i = 0; i + 1 < r.levels.size(); ++i) {
      order_rows.push_back({r.levels[i].level, r.levels[i + 1].level, oX[i], ou[i], ophi[i],
                            oA[i], odiv[i], oE[i]});
    }
  }
  write_csv_table(dir / "convergence_orders.csv",
                  {"level", "next_level", "order_X", "order_u", "order_phi", "order_A",
                   "order_div", "order_E"},
                  order_rows);

  std::vector<std::vector<CsvValue>> run_rows;
  for (const LevelErrors& e : r.levels) {
    run_rows.push_back({e.level, e.h, e.tau, e.steps, e.p2_nodes, e.wall_s, e.e_A, e.e_div});
  }
  const LevelErrors& f = r.reference;
  run_rows.push_back({f.level, f.h, f.tau, f.steps, f.p2_nodes, f.wall_s, f.e_A, f.e_div});
  std::vector<std::vector<CsvValue>> history_rows;
  for (const LevelErrors& e : r.levels) {
    for (const ErrorsAtTime& a : e.history) {
      history_rows.push_back({e.level, a.t, a.e_X, a.e_u, a.e_phi, a.e_E});
    }
  }
  write_csv_table(dir / "convergence_history.csv", {"level", "t", "e_X", "e_u", "e_phi", "e_E"},
                  history_rows);
  write_csv_table(dir / "convergence_runs.csv",
                  {"level", "h", "tau", "steps", "p2_nodes", "wall_s", "e_A", "e_div"}, run_rows);
}

void print_table(const ConvergenceStudyResult& r) {
  fmt::print("{:>5} {:>10} {:>10} {:>10} {:>10} {:>10} {:>10} {:>10} {:>10}\n", "level", "h",
             "tau", "e_X", "e_u", "e_phi", "e_A", "e_div", "e_E");
  for (const LevelErrors& e : r.levels) {
    fmt::print("{:>5} {:>10.4e} {:>10.4e} {:>10.4e} {:>10.4e} {:>10.4e} {:>10.4e} {:>10.4e} "
               "{:>10.4e}\n",
               e.level, e.h, e.tau, e.e_X, e.e_u, e.e_phi, e.e_A, e.e_div, e.e_E);
  }
  const LevelErrors& f = r.reference;
  fmt::print("reference level {}: h = {:.4e}, tau = {:.4e}, e_A = {:.4e}, e_div = {:.4e}\n",
             f.level, f.h, f.tau, f.e_A, f.e_div);
}

void run(ConvergenceOptions options, bool study_options_given) {
  const bool restarting = !options.restart.empty();
  const fs::path dir = restarting ? options.restart : options.output;
  std::string config_text;
  std::optional<Config> resolved;
  if (restarting) {
    VESICLE_CHECK(options.config_file.empty() && options.overrides.empty() &&
                      options.output.empty() && !options.overwrite && !study_options_given,
                  "--restart continues the study in its folder with its own settings (config.toml, "
                  "study.json): give no config file, --set, --output, --overwrite, --levels, "
                  "--reference-level, --t-end, --coarse-steps, --tau-ratio or "
                  "--checkpoint-interval");
    read_study_options(dir, options);
    // The text itself is kept: the reference's checkpoint must have been written with it.
    const fs::path file = dir / "config.toml";
    config_text = read_config_file(file);
    resolved.emplace(simulation_schema());
    apply_toml_text(*resolved, config_text, file.string());
    resolved->check_constraints();
  } else {
    VESICLE_CHECK(!options.output.empty(), "give the output folder (--output) or a study to "
                                           "continue (--restart)");
    resolved.emplace(read_study_config(options));
    config_text = to_toml(*resolved);
  }
  const Config& config = *resolved;

  ConvergenceStudySettings study;
  study.simulation = make_simulation_setup(config).settings;
  study.radius = config.get_real("radius");
  study.levels = parse_levels(options.levels);
  study.reference_level = options.reference_level;
  study.t_end = options.t_end;
  study.coarse_steps = options.coarse_steps;
  study.tau_ratio = options.tau_ratio;
  study.directory = dir;
  study.checkpoint_interval = options.checkpoint_interval;
  study.config = config_text;
  study.restart = restarting;
  check_convergence_study_settings(study);

  if (!restarting) {
    VESICLE_CHECK(options.overwrite ||
                      (!fs::exists(dir / "convergence.csv") && !fs::exists(dir / "study.json")),
                  "output folder '" << dir.string()
                                    << "' already holds a study; continue it with --restart "
                                    << dir.string() << ", or choose another --output or pass "
                                                       "--overwrite");
    std::error_code ec;
    fs::create_directories(dir, ec);
    VESICLE_CHECK(!ec, "cannot create output folder '" << dir.string() << "': " << ec.message());
    fs::remove_all(dir / "checkpoints", ec);  // a replaced study's must not be continued
    write_file_atomically(dir / "config.toml", config_text);
    write_study_options(dir, options);
  }
  fmt::print("vesicle convergence: levels {}-{} against level {}, t in [0, {}], {} step(s) of "
             "tau = {:.4e} on level {}, tau / {} per level\n",
             study.levels.front(), study.levels.back(), study.reference_level, study.t_end,
             study.coarse_steps, study.t_end / study.coarse_steps, study.levels.front(),
             study.tau_ratio);
  std::fflush(stdout);
  const ConvergenceStudyResult result = run_convergence_study(study, [](const std::string& line) {
    fmt::print("{}\n", line);
    std::fflush(stdout);
  });
  if (result.n_gaussians > 0) fmt::print("phi1 uses {} Gaussians on every level\n", result.n_gaussians);
  print_table(result);
  write_results(dir, result);
  run_python_script("plot_convergence.py",
                    {(dir / "convergence.csv").string(), (dir / "convergence.png").string()});
  fmt::print("results in {}: convergence.csv, convergence_orders.csv, convergence_runs.csv, "
             "convergence_history.csv, convergence.png, config.toml\n",
             dir.string());
}

}  // namespace

void add_convergence_command(CLI::App& app) {
  auto options = std::make_shared<ConvergenceOptions>();
  CLI::App* cmd = app.add_subcommand(
      "convergence",
      "convergence study of the paper's section 4.2: phi1, Re = 1, k = 0.02 (eps = 0.1, "
      "beta = 4 by default) on nested icosphere levels with tau ~ h^3 (tau / 8 per level), errors against a finer reference level "
      "(docs/validation.md); the keys level, tau, t_end and the stopping rules of the "
      "configuration are not used; --restart DIR continues an interrupted study from the "
      "checkpoint of its reference run");
  cmd->add_option("config", options->config_file, "TOML configuration (see `vesicle config --list`)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--levels", options->levels, "compared icosphere levels FIRST-LAST")
      ->capture_default_str();
  cmd->add_option("--reference-level", options->reference_level,
                  "level of the reference solution (finer than the compared levels)")
      ->check(CLI::Range(1, 8))
      ->capture_default_str();
  cmd->add_option("--t-end", options->t_end, "end of the time interval [0, T]")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--coarse-steps", options->coarse_steps,
                  "time steps of the coarsest level (tau = T / this on the coarsest level)")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_option("--tau-ratio", options->tau_ratio,
                  "each level divides tau by this: 8 = tau ~ h^3; 1 = the same tau on every "
                  "level (the spatial error alone)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_option("--checkpoint-interval", options->checkpoint_interval,
                  "checkpoint the reference run every this many of its steps (0 = never), so "
                  "that --restart can continue it")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--set", options->overrides, "override a key: --set key=value (repeatable)");
  cmd->add_option("--output,-o", options->output, "output folder");
  cmd->add_flag("--overwrite", options->overwrite, "replace a study already in the output folder");
  cmd->add_option("--restart", options->restart,
                  "continue the study in this folder from its newest valid checkpoint, with its "
                  "own settings (the compared levels run again)");
  cmd->callback([options, cmd] {
    bool study_options_given = false;
    for (const char* name : {"--levels", "--reference-level", "--t-end", "--coarse-steps",
                             "--tau-ratio", "--checkpoint-interval"}) {
      study_options_given = study_options_given || cmd->count(name) > 0;
    }
    run(*options, study_options_given);
  });
}

}  // namespace vesicle::cli
