#include "cli/bench_command.hpp"

#include <fmt/core.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "time/simulation_keys.hpp"
#include "time/simulation_setup.hpp"
#include "common/error.hpp"
#include "common/stopwatch.hpp"
#include "io/atomic_file.hpp"
#include "io/config/config_reader.hpp"
#include "linalg/linear_solver.hpp"
#include "time/simulation_output.hpp"

namespace vesicle::cli {

namespace {

namespace fs = std::filesystem;

/// The baseline of every comparison: a fresh numeric MUMPS factorization of both systems every
/// step (the symbolic analysis is reused, the pattern never changes).
constexpr const char* kBaselineSolver = "mumps";

struct BenchOptions {
  int level = -1;
  std::string levels;
  int steps = 20;
  bool json = false;
  std::string csv;
  std::vector<std::string> overrides;
};

/// The phases of one step that are reported, in table order: name and where the value is.
struct Phase {
  const char* name;
  Real StepDiagnostics::*member;
};
constexpr Phase kPhases[] = {
    {"geometry_s", &StepDiagnostics::geometry_s},
    {"ch_assembly_s", &StepDiagnostics::ch_assembly_s},
    {"ch_solve_s", &StepDiagnostics::ch_solve_s},
    {"flow_assembly_s", &StepDiagnostics::flow_assembly_s},
    {"flow_solve_s", &StepDiagnostics::flow_solve_s},
    {"diagnostics_s", &StepDiagnostics::measure_s},
};

/// Diagnostics compared between the configured solver and the baseline.
struct Compared {
  const char* name;
  Real StepDiagnostics::*member;
};
constexpr Compared kCompared[] = {
    {"E_total", &StepDiagnostics::E_total}, {"E_K", &StepDiagnostics::E_K},
    {"K_min", &StepDiagnostics::K_min},     {"area", &StepDiagnostics::area},
    {"volume", &StepDiagnostics::volume},   {"H_max", &StepDiagnostics::H_max},
};

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
  const double upper = v[mid];
  if (v.size() % 2 == 1) return upper;
  return 0.5 * (upper + *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid)));
}

double mean(const std::vector<double>& v) {
  double sum = 0.0;
  for (double x : v) sum += x;
  return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
}

/// Peak resident memory of the process (getrusage: the high-water mark, in MiB). Reset before
/// each variant through /proc/self/clear_refs where the kernel allows it, so each variant
/// reports its own peak; otherwise it is the peak of the process so far.
double peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

/// User + system CPU seconds of the process so far (all threads): on a loaded machine the
/// step's CPU time is the load-independent companion of its wall time.
double cpu_seconds() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto seconds = [](const timeval& t) { return t.tv_sec + 1e-6 * t.tv_usec; };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

bool reset_peak_rss() {
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
  clear.flush();
  return static_cast<bool>(clear);
}

/// One whole run of `steps` steps with one linear solver.
struct VariantRun {
  std::string linear_solver;
  std::vector<StepDiagnostics> steps;
  std::vector<double> output_s;  ///< per step: the diagnostics row and, on output steps, a VTU
  std::vector<double> step_cpu_s;  ///< per step: CPU time of Simulation::step()
  double initialize_s = 0;  ///< initialize() (pre-relaxation), or restoring its state
  FactorizationCount flow_factorizations, ch_factorizations;  ///< during the steps only
  double peak_rss_mib = 0;
  bool peak_is_own = false;  ///< the peak was reset before this run
};

/// Runs from `initial` (the state after Simulation::initialize(), which is then skipped) or,
/// when it is empty, initializes and stores that state there.
VariantRun run_variant(const SimulationSetup& setup, const std::string& linear_solver, int steps,
                       const fs::path& output_dir, Index flow_rows, Index ch_rows,
                       std::optional<SimulationState>& initial) {
  VariantRun run;
  run.linear_solver = linear_solver;
  run.peak_is_own = reset_peak_rss();
  SimulationSettings settings = setup.settings;
  settings.linear_solver = linear_solver;
  Simulation simulation(SurfaceMeshData{setup.surface.mesh, setup.surface.nodes}, settings);
  auto start = Clock::now();
  if (initial) {
    simulation.restore(*initial);
  } else {
    simulation.initialize();
    initial = simulation.state();
  }
  run.initialize_s = seconds_since(start);
  SimulationOutput output(output_dir, setup.output_interval);
  output.record(simulation);
  const FactorizationCount flow_before = factorization_count(flow_rows);
  const FactorizationCount ch_before = factorization_count(ch_rows);
  for (int i = 0; i < steps; ++i) {
    const double cpu_start = cpu_seconds();
    run.steps.push_back(simulation.step());
    run.step_cpu_s.push_back(cpu_seconds() - cpu_start);
    start = Clock::now();
    output.record(simulation);
    run.output_s.push_back(seconds_since(start));
  }
  const FactorizationCount flow_after = factorization_count(flow_rows);
  const FactorizationCount ch_after = factorization_count(ch_rows);
  run.flow_factorizations = {flow_after.count - flow_before.count,
                             flow_after.seconds - flow_before.seconds};
  run.ch_factorizations = {ch_after.count - ch_before.count, ch_after.seconds - ch_before.seconds};
  run.peak_rss_mib = peak_rss_mib();
  return run;
}

std::vector<double> column(const VariantRun& run, Real StepDiagnostics::*member) {
  std::vector<double> v;
  for (const StepDiagnostics& d : run.steps) v.push_back(d.*member);
  return v;
}

std::vector<double> iterations(const VariantRun& run, int StepDiagnostics::*member) {
  std::vector<double> v;
  for (const StepDiagnostics& d : run.steps) v.push_back(d.*member);
  return v;
}

nlohmann::json variant_json(const VariantRun& run, Index unknowns_flow) {
  nlohmann::json j;
  j["linear_solver"] = run.linear_solver;
  for (const Phase& p : kPhases) j[p.name] = median(column(run, p.member));
  j["output_s"] = median(run.output_s);
  j["output_mean_s"] = mean(run.output_s);
  const auto step_s = column(run, &StepDiagnostics::step_s);
  j["step_s"] = median(step_s);
  j["step_mean_s"] = mean(step_s);
  j["step_max_s"] = *std::max_element(step_s.begin(), step_s.end());
  j["step_cpu_s"] = median(run.step_cpu_s);
  j["initialize_s"] = run.initialize_s;
  const auto ch_it = iterations(run, &StepDiagnostics::ch_iterations);
  const auto flow_it = iterations(run, &StepDiagnostics::flow_iterations);
  j["ch_iterations_median"] = median(ch_it);
  j["ch_iterations_max"] = *std::max_element(ch_it.begin(), ch_it.end());
  j["flow_iterations_median"] = median(flow_it);
  j["flow_iterations_max"] = *std::max_element(flow_it.begin(), flow_it.end());
  j["flow_factorizations"] = run.flow_factorizations.count;
  j["flow_factorization_s"] = run.flow_factorizations.seconds;
  j["ch_factorizations"] = run.ch_factorizations.count;
  j["ch_factorization_s"] = run.ch_factorizations.seconds;
  j["peak_rss_mib"] = run.peak_rss_mib;
  j["peak_rss_of_this_run"] = run.peak_is_own;
  j["peak_rss_bytes_per_flow_unknown"] =
      run.peak_rss_mib * 1024.0 * 1024.0 / static_cast<double>(unknowns_flow);
  return j;
}

/// max_n |a_n - b_n| / max_n |b_n| of one diagnostic over the steps of two runs.
double max_relative_difference(const VariantRun& a, const VariantRun& b,
                               Real StepDiagnostics::*member) {
  double diff = 0.0, scale = 0.0;
  for (std::size_t n = 0; n < a.steps.size(); ++n) {
    diff = std::max(diff, std::abs(a.steps[n].*member - b.steps[n].*member));
    scale = std::max(scale, std::abs(b.steps[n].*member));
  }
  return scale > 0 ? diff / scale : diff;
}

std::pair<int, int> parse_levels(const BenchOptions& options) {
  if (options.level >= 0) return {options.level, options.level};
  if (options.levels.empty()) {  // the configured level (4 unless --set level=...)
    const int l = static_cast<int>(
        read_config(simulation_schema(), std::nullopt, options.overrides).get_int("level"));
    return {l, l};
  }
  const auto dash = options.levels.find('-');
  try {
    std::size_t used = 0;
    if (dash == std::string::npos) {
      const int l = std::stoi(options.levels, &used);
      if (used == options.levels.size()) return {l, l};
    } else {
      const std::string first = options.levels.substr(0, dash);
      const std::string last = options.levels.substr(dash + 1);
      std::size_t used_last = 0;
      const int a = std::stoi(first, &used), b = std::stoi(last, &used_last);
      if (used == first.size() && used_last == last.size() && a <= b) return {a, b};
    }
  } catch (const std::exception&) {
  }
  VESICLE_THROW("bench: --levels must be a level or a range A-B with A <= B, got '"
                << options.levels << "'");
}

/// Least-squares slope of log y against log x.
double fitted_exponent(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += std::log(x[i]) / static_cast<double>(n);
    my += std::log(y[i]) / static_cast<double>(n);
  }
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sxy += (std::log(x[i]) - mx) * (std::log(y[i]) - my);
    sxx += (std::log(x[i]) - mx) * (std::log(x[i]) - mx);
  }
  return sxx > 0 ? sxy / sxx : std::nan("");
}

/// Deletes the scratch output folder however the benchmark ends.
struct ScratchFolder {
  fs::path path;
  ~ScratchFolder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

nlohmann::json bench_level(const BenchOptions& options, int level, const fs::path& scratch) {
  std::vector<std::string> overrides = options.overrides;
  overrides.push_back(fmt::format("level={}", level));
  const Config config = read_config(simulation_schema(), std::nullopt, overrides);
  const SimulationSetup setup = make_simulation_setup(config);
  const TriangleMesh& mesh = setup.surface.mesh;
  const Index unknowns_flow = SurfaceFlowStep::system_size(mesh, setup.settings.model);
  const ModelParameters& model = setup.settings.model;
  // The overdamped limit solves Cahn-Hilliard inside the flow system.
  const Index unknowns_ch =
      model.has_phase_field() && !SurfaceFlowStep::solves_phase_field(model)
          ? CahnHilliardStep::system_size(mesh)
          : 0;
  if (!options.json) {
    fmt::print("level {}: {} triangles, flow system {} unknowns, Cahn-Hilliard {}; {} steps of "
               "tau = {}\n",
               level, mesh.n_triangles(), unknowns_flow, unknowns_ch, options.steps,
               setup.settings.tau);
  }
  // Both runs start from the same initial state (one pre-relaxation). The direct solvers
  // factorize the flow matrix without the constraint rows they eliminate.
  std::optional<SimulationState> initial;
  const Index factorized_flow =
      unknowns_flow - SurfaceFlowStep::eliminable_constraints(setup.settings.model);
  const VariantRun fast = run_variant(setup, setup.settings.linear_solver, options.steps,
                                      scratch / fmt::format("L{}-default", level),
                                      factorized_flow, unknowns_ch, initial);
  const VariantRun baseline = run_variant(setup, kBaselineSolver, options.steps,
                                          scratch / fmt::format("L{}-baseline", level),
                                          factorized_flow, unknowns_ch, initial);
  nlohmann::json j;
  j["level"] = level;
  j["triangles"] = mesh.n_triangles();
  j["unknowns_flow"] = unknowns_flow;
  j["unknowns_ch"] = unknowns_ch;
  j["steps"] = options.steps;
  j["tau"] = setup.settings.tau;
  j["median_step_s"] = median(column(fast, &StepDiagnostics::step_s));
  j["baseline_median_step_s"] = median(column(baseline, &StepDiagnostics::step_s));
  j["speedup"] = j["baseline_median_step_s"].get<double>() / j["median_step_s"].get<double>();
  j["median_step_cpu_s"] = median(fast.step_cpu_s);
  j["baseline_median_step_cpu_s"] = median(baseline.step_cpu_s);
  j["cpu_speedup"] =
      j["baseline_median_step_cpu_s"].get<double>() / j["median_step_cpu_s"].get<double>();
  j["default"] = variant_json(fast, unknowns_flow);
  j["baseline"] = variant_json(baseline, unknowns_flow);
  nlohmann::json& diff = j["diagnostics_max_rel_diff"];
  for (const Compared& c : kCompared) {
    diff[c.name] = max_relative_difference(fast, baseline, c.member);
  }
  return j;
}

void print_level(const nlohmann::json& j) {
  fmt::print("{:<9} {:<13}", "variant", "solver");
  for (const Phase& p : kPhases) fmt::print(" {:>9.9}", std::string(p.name).substr(0, 9));
  fmt::print(" {:>9} {:>9} {:>7} {:>7} {:>9} {:>9}\n", "output_s", "step_s", "ch_it",
             "flow_it", "fact f/ch", "peak MiB");
  for (const char* variant : {"default", "baseline"}) {
    const nlohmann::json& v = j[variant];
    fmt::print("{:<9} {:<13}", variant, v["linear_solver"].get<std::string>());
    for (const Phase& p : kPhases) fmt::print(" {:>9.4f}", v[p.name].get<double>());
    fmt::print(" {:>9.4f} {:>9.4f} {:>7} {:>7} {:>9} {:>9.0f}\n", v["output_s"].get<double>(),
               v["step_s"].get<double>(), v["ch_iterations_median"].get<double>(),
               v["flow_iterations_median"].get<double>(),
               fmt::format("{}/{}", v["flow_factorizations"].get<long>(),
                           v["ch_factorizations"].get<long>()),
               v["peak_rss_mib"].get<double>());
  }
  fmt::print("median step: {:.4f} s against {:.4f} s for a fresh factorization every step: "
             "{:.1f}x\n",
             j["median_step_s"].get<double>(), j["baseline_median_step_s"].get<double>(),
             j["speedup"].get<double>());
  fmt::print("median CPU time of a step: {:.4f} s against {:.4f} s: {:.1f}x\n",
             j["median_step_cpu_s"].get<double>(), j["baseline_median_step_cpu_s"].get<double>(),
             j["cpu_speedup"].get<double>());
  fmt::print("diagnostics, max |default - baseline| / max |baseline| over the steps:");
  for (const auto& [name, value] : j["diagnostics_max_rel_diff"].items()) {
    fmt::print(" {} {:.1e}", name, value.get<double>());
  }
  fmt::print("\n\n");
}

std::string csv_table(const std::vector<nlohmann::json>& levels) {
  std::string out = "level,triangles,unknowns_flow,unknowns_ch,steps,variant,linear_solver";
  for (const Phase& p : kPhases) out += fmt::format(",{}", p.name);
  out += ",output_s,output_mean_s,step_s,step_mean_s,step_max_s,step_cpu_s,initialize_s,"
         "ch_iterations_median,ch_iterations_max,flow_iterations_median,flow_iterations_max,"
         "flow_factorizations,flow_factorization_s,ch_factorizations,ch_factorization_s,"
         "peak_rss_mib,peak_rss_bytes_per_flow_unknown\n";
  const char* numeric[] = {"output_s",
                           "output_mean_s",
                           "step_s",
                           "step_mean_s",
                           "step_max_s",
                           "step_cpu_s",
                           "initialize_s",
                           "ch_iterations_median",
                           "ch_iterations_max",
                           "flow_iterations_median",
                           "flow_iterations_max",
                           "flow_factorizations",
                           "flow_factorization_s",
                           "ch_factorizations",
                           "ch_factorization_s",
                           "peak_rss_mib",
                           "peak_rss_bytes_per_flow_unknown"};
  for (const nlohmann::json& j : levels) {
    for (const char* variant : {"default", "baseline"}) {
      const nlohmann::json& v = j[variant];
      out += fmt::format("{},{},{},{},{},{},{}", j["level"].get<int>(), j["triangles"].get<Index>(),
                         j["unknowns_flow"].get<Index>(), j["unknowns_ch"].get<Index>(),
                         j["steps"].get<int>(), variant, v["linear_solver"].get<std::string>());
      for (const Phase& p : kPhases) out += fmt::format(",{}", v[p.name].get<double>());
      for (const char* key : numeric) out += fmt::format(",{}", v[key].get<double>());
      out += "\n";
    }
  }
  return out;
}

void run(const BenchOptions& options) {
  VESICLE_CHECK(options.steps >= 1, "bench: --steps must be at least 1, got " << options.steps);
  const auto [first, last] = parse_levels(options);
  const ScratchFolder scratch{fs::temp_directory_path() /
                              fmt::format("vesicle-bench-{}", static_cast<long>(getpid()))};
  std::vector<nlohmann::json> levels;
  for (int level = first; level <= last; ++level) {
    levels.push_back(bench_level(options, level, scratch.path));
    if (!options.json) print_level(levels.back());
  }
  nlohmann::json out;
  if (levels.size() == 1) {
    out = levels.front();
  } else {
    std::vector<double> n, fast, baseline;
    for (const nlohmann::json& j : levels) {
      n.push_back(j["unknowns_flow"].get<double>());
      fast.push_back(j["median_step_s"].get<double>());
      baseline.push_back(j["baseline_median_step_s"].get<double>());
    }
    out["levels"] = levels;
    out["step_time_exponent"] = fitted_exponent(n, fast);
    out["baseline_step_time_exponent"] = fitted_exponent(n, baseline);
    if (!options.json) {
      fmt::print("median step time ~ N^{:.2f} (baseline N^{:.2f}), N = flow unknowns, levels "
                 "{} to {}\n",
                 out["step_time_exponent"].get<double>(),
                 out["baseline_step_time_exponent"].get<double>(), first, last);
    }
  }
  if (!options.csv.empty()) write_file_atomically(options.csv, csv_table(levels));
  if (options.json) fmt::print("{}\n", out.dump(2));
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto options = std::make_shared<BenchOptions>();
  CLI::App* cmd = app.add_subcommand(
      "bench",
      "time whole steps of the default example (or of --set overrides) per level, with the "
      "configured linear solver and with a fresh MUMPS factorization every step");
  auto* level = cmd->add_option("--level", options->level, "icosphere level")
                    ->check(CLI::Range(0, 8));
  cmd->add_option("--levels", options->levels, "levels A-B (e.g. 2-5) or one level")
      ->excludes(level);
  cmd->add_option("--steps", options->steps, "time steps per level and solver")
      ->capture_default_str();
  cmd->add_flag("--json", options->json,
                "print one JSON object (one level) or {\"levels\": [...], exponents}");
  cmd->add_option("--csv", options->csv, "write one CSV row per level and solver to FILE");
  cmd->add_option("--set", options->overrides, "override a key: --set key=value (repeatable)");
  cmd->callback([options] { run(*options); });
}

}  // namespace vesicle::cli
