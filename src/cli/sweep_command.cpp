#include "cli/sweep_command.hpp"

#include <fcntl.h>
#include <fmt/core.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>

#include "cli/child_process.hpp"
#include "cli/run_command.hpp"
#include "cli/slurm_script.hpp"
#include "cli/sweep_plan.hpp"
#include "cli/sweep_tables.hpp"
#include "common/error.hpp"
#include "io/atomic_file.hpp"
#include "time/simulation_keys.hpp"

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
  std::string scheduler = "local";
  bool dry_run = false;
  SlurmOptions slurm;
  std::string collect;  ///< --collect DIR
  std::string task;     ///< --task DIR (with --task-index)
  long task_index = -1;
};

/// The options of each mode, as the user writes them (for the combination checks).
const std::vector<std::string> grid_options = {"config", "--grid", "--grid-file", "--set",
                                               "--jobs", "--output", "--scheduler"};
const std::vector<std::string> slurm_options = {
    "--partition", "--time",       "--cpus-per-task", "--max-running", "--job-name",
    "--sbatch-option", "--prologue", "--vesicle",      "--dry-run"};

/// The first of `names` given on the command line of `cmd`, or "".
std::string first_given(const CLI::App& cmd, const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    if (cmd.count(name) > 0) return name;
  }
  return {};
}

/// Rejects options that do not belong to the chosen mode, with one line naming them.
void check_option_combinations(const CLI::App& cmd, const SweepOptions& options) {
  const bool collect = cmd.count("--collect") > 0, task = cmd.count("--task") > 0;
  VESICLE_CHECK(!(collect && task), "--collect and --task: give one of them");
  VESICLE_CHECK(task == (cmd.count("--task-index") > 0),
                "--task DIR and --task-index N go together (the array task of a Slurm sweep)");
  if (collect || task) {
    const char* mode = collect ? "--collect" : "--task";
    std::string other = first_given(cmd, grid_options);
    if (other.empty()) other = first_given(cmd, slurm_options);
    VESICLE_CHECK(other.empty(), mode << " reads the sweep from DIR/sweep.json: "
                                      << (other == "config" ? "a config file" : other)
                                      << " cannot be given with it");
    return;
  }
  VESICLE_CHECK(options.scheduler == "local" || options.scheduler == "slurm",
                "--scheduler '" << options.scheduler << "': expected local or slurm");
  if (options.scheduler == "local") {
    const std::string other = first_given(cmd, slurm_options);
    VESICLE_CHECK(other.empty(), other << " is an option of --scheduler slurm");
  } else {
    VESICLE_CHECK(cmd.count("--jobs") == 0,
                  "--jobs runs that many runs at a time on this machine; with --scheduler slurm "
                  "every run is an array task (--max-running limits how many run at a time)");
  }
}

/// The sweep's plan with every run's configuration resolved (a bad key fails before any run
/// starts) and the indices of the runs that are not finished.
struct CheckedPlan {
  SweepPlan plan;
  std::vector<Config> configs;
  std::vector<std::size_t> pending;
};

CheckedPlan check_plan(const SweepOptions& options, const fs::path& output) {
  SweepDefinition definition{options.config_file, options.overrides,
                             grid_axes(options.grid_file, options.grid, options.overrides)};
  CheckedPlan checked{SweepPlan(std::move(definition), output), {}, {}};
  for (std::size_t i = 0; i < checked.plan.runs().size(); ++i)
    checked.configs.push_back(checked.plan.config(i));
  for (std::size_t i = 0; i < checked.plan.runs().size(); ++i) {
    if (checked.plan.next_start(i, checked.configs[i]) != RunStart::finished)
      checked.pending.push_back(i);
  }
  return checked;
}

void create_folder(const fs::path& dir, const char* what) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  VESICLE_CHECK(!ec, "cannot create " << what << " '" << dir.string() << "': " << ec.message());
}

/// Opens `dir`/run.log for appending (creating `dir`) and locks it (flock). The run's process
/// gets the log as its standard output and error, so the lock lasts as long as the run: a
/// second sweep or array task that reaches the run meanwhile finds it locked. -1: locked by
/// another process. Where the file system has no locks, a note on stderr and no lock.
int open_locked_run_log(const fs::path& dir) {
  create_folder(dir, "run folder");
  const fs::path log = dir / "run.log";
  const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  VESICLE_CHECK(fd >= 0, "cannot create '" << log.string() << "': " << std::strerror(errno));
  if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    if (errno == EWOULDBLOCK) {
      close(fd);
      return -1;
    }
    // A file system without locks (some cluster mounts): the run goes ahead unguarded.
    fmt::print(stderr, "vesicle: note: cannot lock '{}' ({}): the run is not guarded against a "
               "second process\n", log.string(), std::strerror(errno));
  }
  return fd;
}

constexpr const char* locked_note = "another process is running it (its run.log is locked)";

std::string own_executable() { return fs::read_symlink("/proc/self/exe").string(); }

/// Throws "k of n runs failed (see DIR/sweep.md)" if a row is a failure.
void check_no_failures(const std::vector<RunRow>& rows, const fs::path& output) {
  const auto failed = std::count_if(rows.begin(), rows.end(),
                                    [](const RunRow& r) { return r.stop_reason == "failure"; });
  VESICLE_CHECK(failed == 0, failed << " of " << rows.size() << " runs failed (see "
                                    << (output / "sweep.md").string() << ")");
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

/// The local sweep: the pending runs as child processes, `jobs` at a time.
void sweep_locally(const SweepOptions& options) {
  const fs::path output = options.output;
  const CheckedPlan checked = check_plan(options, output);
  const SweepPlan& plan = checked.plan;
  const std::vector<std::size_t>& pending = checked.pending;
  create_folder(output, "output folder");
  plan.write_run_list();
  fmt::print("vesicle sweep: {} runs ({} already finished), {} at a time, in {}\n",
             plan.runs().size(), plan.runs().size() - pending.size(), options.jobs,
             output.string());
  std::fflush(stdout);

  // Each child gets an equal share of the cores unless the user chose OMP_NUM_THREADS.
  std::map<std::string, std::string> environment;
  if (options.jobs > 1 && !std::getenv("OMP_NUM_THREADS")) {
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    environment["OMP_NUM_THREADS"] = std::to_string(std::max(1u, cores / options.jobs));
  }
  const std::string self = own_executable();

  std::map<pid_t, std::size_t> running;
  std::map<std::string, int> exit_statuses;
  std::size_t next = 0, done = 0;
  bool stop_requested = false;
  {
    InterruptHandler handler;
    while (true) {
      while (!interrupted.load() && running.size() < static_cast<std::size_t>(options.jobs) &&
             next < pending.size()) {
        const std::size_t i = pending[next++];
        const int log_fd = open_locked_run_log(plan.runs()[i].dir);
        // Decided again under the lock: another process may have run it meanwhile.
        const RunStart start =
            log_fd < 0 ? RunStart::finished : plan.next_start(i, checked.configs[i]);
        if (start == RunStart::finished) {
          if (log_fd >= 0) close(log_fd);
          fmt::print("[{}/{}] {}: skipped: {}\n", ++done, pending.size(), plan.runs()[i].name,
                     log_fd < 0 ? locked_note : "finished meanwhile");
          continue;
        }
        pid_t pid = 0;
        try {
          pid = spawn_process(plan.run_arguments(i, self, start), log_fd, log_fd, environment);
        } catch (...) {
          close(log_fd);
          throw;
        }
        close(log_fd);
        running[pid] = i;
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
      const SweepRun& run = plan.runs()[it->second];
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

  const std::vector<RunRow> rows = write_tables(plan, exit_statuses);
  fmt::print("tables in {} and {}\n", (output / "sweep.csv").string(),
             (output / "sweep.md").string());
  if (interrupted.load()) throw RunInterrupted{};
  check_no_failures(rows, output);
}

/// `--scheduler slurm`: writes the run list and DIR/sweep.sbatch for the unfinished runs, then
/// submits it with sbatch (or prints it with --dry-run).
void sweep_on_slurm(const SweepOptions& options) {
  SlurmOptions slurm = options.slurm;
  if (slurm.program.empty()) slurm.program = own_executable();
  check_slurm_options(slurm);
  slurm.program = fs::absolute(slurm.program).lexically_normal().string();
  const std::string prologue = read_prologue(slurm.prologue_file);
  const std::string sbatch = options.dry_run ? std::string() : find_in_path("sbatch");
  VESICLE_CHECK(options.dry_run || !sbatch.empty(),
                "sbatch not found in PATH: run vesicle sweep --scheduler slurm where Slurm's "
                "commands are installed, or give --dry-run and submit DIR/sweep.sbatch yourself");
  fs::path output = fs::absolute(options.output).lexically_normal();
  if (!output.has_filename()) output = output.parent_path();  // "DIR/" -> "DIR"
  const CheckedPlan checked = check_plan(options, output);
  const std::size_t n = checked.plan.runs().size();
  if (checked.pending.empty()) {
    fmt::print("vesicle sweep: all {} runs in {} have finished; nothing to submit (tables: "
               "vesicle sweep --collect {})\n",
               n, options.output, options.output);
    return;
  }
  const fs::path script_path = output / "sweep.sbatch";
  const std::string script = slurm_script(
      slurm, {output, fs::current_path(), checked.pending, slurm.program}, prologue);
  create_folder(output / "slurm", "folder");
  checked.plan.write_run_list();
  write_file_atomically(script_path, script);
  const std::string runs = fmt::format("{} of {} runs ({} already finished)",
                                       checked.pending.size(), n, n - checked.pending.size());
  if (options.dry_run) {
    fmt::print("{}", script);
    fmt::print("vesicle sweep: wrote {} for {}; submit it with: sbatch {}\n", script_path.string(),
               runs, script_path.string());
    return;
  }
  const CapturedOutput submitted = run_captured({sbatch, "--parsable", script_path.string()});
  // sbatch's reasons (usually "sbatch: error: ..." lines), joined into the one line.
  std::string reasons;
  std::stringstream lines(submitted.err);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty()) continue;
    if (!reasons.empty()) reasons += "; ";
    reasons += line;
  }
  const bool ok = WIFEXITED(submitted.status) && WEXITSTATUS(submitted.status) == 0;
  VESICLE_CHECK(ok, "sbatch " << script_path.string() << " failed ("
                              << describe_exit_status(submitted.status) << "): " << reasons);
  std::cerr << submitted.err;
  const std::string job = submitted.out.substr(0, submitted.out.find_first_of(";\n"));
  fmt::print("vesicle sweep: submitted {} as Slurm array job {} ({}); when it has run: vesicle "
             "sweep --collect {}\n",
             runs, job, script_path.string(), options.output);
}

/// `--task DIR --task-index I`: one array task; becomes run I's `vesicle run` (output to its
/// run.log) unless the run has finished.
void run_task(const SweepOptions& options) {
  const SweepPlan plan = SweepPlan::read_run_list(options.task);
  const std::size_t n = plan.runs().size();
  VESICLE_CHECK(options.task_index >= 0 && static_cast<std::size_t>(options.task_index) < n,
                "--task-index " << options.task_index << ": the sweep in '" << options.task
                                << "' has " << n << " runs (indices 0 to " << n - 1 << ")");
  const auto i = static_cast<std::size_t>(options.task_index);
  const SweepRun& run = plan.runs()[i];
  const int log_fd = open_locked_run_log(run.dir);
  const RunStart start = log_fd < 0 ? RunStart::finished : plan.next_start(i, plan.config(i));
  const std::string log = (run.dir / "run.log").string();
  fmt::print("vesicle sweep task {}: run {}: {}\n", i, run.name,
             log_fd < 0                        ? std::string(locked_note) + "; nothing to do"
             : start == RunStart::finished     ? std::string("finished, nothing to do")
             : start == RunStart::restart ? "continues from its checkpoint (output in " + log + ")"
                                          : "starts (output in " + log + ")");
  std::fflush(stdout);
  if (start == RunStart::finished) {
    if (log_fd >= 0) close(log_fd);
    return;
  }
  exec_process(plan.run_arguments(i, own_executable(), start), log_fd);
}

/// `--collect DIR`: the tables from the run folders as they are.
void collect(const SweepOptions& options) {
  const SweepPlan plan = SweepPlan::read_run_list(options.collect);
  const std::vector<RunRow> rows = write_tables(plan, {});
  std::map<std::string, int> counts;
  for (const RunRow& row : rows) {
    const bool done = row.stop_reason != "not_run" && row.stop_reason != "unfinished" &&
                      row.stop_reason != "failure";
    ++counts[done ? "stopped" : row.stop_reason];
  }
  fmt::print("vesicle sweep: {} runs in {}: {} stopped, {} unfinished, {} not run, {} failed\n",
             rows.size(), options.collect, counts["stopped"], counts["unfinished"],
             counts["not_run"], counts["failure"]);
  fmt::print("tables in {} and {}\n", (plan.output() / "sweep.csv").string(),
             (plan.output() / "sweep.md").string());
  check_no_failures(rows, plan.output());
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto options = std::make_shared<SweepOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sweep",
      "run a grid of configurations (child `vesicle run`s, --jobs at a time, or a Slurm array "
      "job with --scheduler slurm) and collect their summary.json into sweep.csv and sweep.md; "
      "finished runs are skipped when invoked again, interrupted ones continue from their "
      "checkpoints, runs stopped at max_steps continue if it is raised");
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
  cmd->add_option("--scheduler", options->scheduler,
                  "local (child processes here) or slurm (an sbatch array job, docs/slurm.md)")
      ->capture_default_str();

  const char* slurm = "Slurm (--scheduler slurm)";
  cmd->add_option("--partition", options->slurm.partition, "partition(s) of the array job")
      ->group(slurm);
  cmd->add_option("--time", options->slurm.time_limit,
                  "time limit of each run (sbatch --time: minutes, h:m:s, days-h:m:s); a run "
                  "stopped by it continues from its checkpoint when submitted again")
      ->group(slurm);
  cmd->add_option("--cpus-per-task", options->slurm.cpus_per_task,
                  "cores of each run (its OpenMP threads)")
      ->capture_default_str()
      ->group(slurm);
  cmd->add_option("--max-running", options->slurm.max_running,
                  "array tasks running at a time (sbatch --array=...%N; default: no limit)")
      ->group(slurm);
  cmd->add_option("--job-name", options->slurm.job_name,
                  "job name (default vesicle-<sweep folder name>)")
      ->group(slurm);
  cmd->add_option("--sbatch-option", options->slurm.sbatch_options,
                  "extra #SBATCH line, written with '=': --sbatch-option=--account=myproject "
                  "(repeatable)")
      ->group(slurm);
  cmd->add_option("--prologue", options->slurm.prologue_file,
                  "file of shell lines put into the script before the run (#SBATCH lines, "
                  "module load ...)")
      ->group(slurm);
  cmd->add_option("--vesicle", options->slurm.program,
                  "the vesicle program the tasks run (default: this one)")
      ->group(slurm);
  cmd->add_flag("--dry-run", options->dry_run,
                "write DIR/sweep.sbatch and print it instead of submitting it")
      ->group(slurm);
  cmd->add_option("--collect", options->collect,
                  "write DIR/sweep.csv and sweep.md from the runs of sweep folder DIR as they "
                  "are (after a Slurm sweep)");
  cmd->add_option("--task", options->task,
                  "run one run of sweep folder DIR (the array task of DIR/sweep.sbatch)")
      ->group(slurm);
  cmd->add_option("--task-index", options->task_index, "the run of --task: its array index")
      ->group(slurm);
  cmd->callback([options, cmd] {
    check_option_combinations(*cmd, *options);
    if (cmd->count("--collect") > 0) {
      collect(*options);
    } else if (cmd->count("--task") > 0) {
      run_task(*options);
    } else if (options->scheduler == "slurm") {
      sweep_on_slurm(*options);
    } else {
      sweep_locally(*options);
    }
  });
}

}  // namespace vesicle::cli
