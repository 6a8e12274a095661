#include "cli/slurm_script.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <regex>
#include <sstream>

#include "common/error.hpp"

namespace vesicle::cli {

namespace {

namespace fs = std::filesystem;

/// An sbatch option that the script writes itself, and what to do instead.
struct WrittenOption {
  const char* name;  ///< long form, without "--"
  char letter;       ///< short form
  const char* instead;
};

constexpr WrittenOption written_options[] = {
    {"array", 'a', "it holds one task per unfinished run; --max-running limits them"},
    {"output", 'o', "the tasks write to DIR/slurm/%A_%a.out"},
    {"error", 'e', "the tasks write to DIR/slurm/%A_%a.out"},
    {"chdir", 'D', "the tasks run in the folder vesicle sweep was started in"},
    {"job-name", 'J', "give it as --job-name"},
    {"partition", 'p', "give it as --partition"},
    {"time", 't', "give it as --time"},
    {"cpus-per-task", 'c', "give it as --cpus-per-task"},
};

/// Checks one option of an #SBATCH line; `where` names it in messages.
void check_sbatch_option(const std::string& option, const std::string& where) {
  VESICLE_CHECK(option.size() >= 2 && option[0] == '-' && option.find('\n') == std::string::npos,
                where << ": expected an sbatch option starting with '-' (for example "
                         "--sbatch-option=--account=myproject)");
  const bool long_form = option.starts_with("--");
  const std::string name =
      long_form ? option.substr(2, option.find_first_of("= \t") - 2) : std::string();
  for (const WrittenOption& written : written_options) {
    const bool same = long_form ? name == written.name : option[1] == written.letter;
    VESICLE_CHECK(!same, where << ": vesicle sweep writes #SBATCH --" << written.name
                               << " itself: " << written.instead);
  }
}

/// Checks that `path` can go into an #SBATCH line and a shell word unquoted.
void check_script_path(const fs::path& path, const std::string& what) {
  const std::string text = path.string();
  VESICLE_CHECK(text.find_first_of(" \t\n'\"%$`\\") == std::string::npos,
                what << " '" << text
                     << "' cannot go into an #SBATCH line: use a path without whitespace, "
                        "quotes, '%', '$', '`' or '\\'");
}

/// `text` as one single-quoted shell word.
std::string shell_quote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace

void check_slurm_options(const SlurmOptions& options) {
  static const std::regex time_format(
      R"(\d+|\d+:\d+|\d+:\d+:\d+|\d+-\d+|\d+-\d+:\d+|\d+-\d+:\d+:\d+|infinite|unlimited)",
      std::regex::icase);
  VESICLE_CHECK(options.time_limit.empty() || std::regex_match(options.time_limit, time_format),
                "--time '" << options.time_limit
                           << "': expected minutes, minutes:seconds, hours:minutes:seconds, "
                              "days-hours, days-hours:minutes or days-hours:minutes:seconds "
                              "(for example --time 4:00:00)");
  static const std::regex partition_format(R"([A-Za-z0-9_.-]+(,[A-Za-z0-9_.-]+)*)");
  VESICLE_CHECK(options.partition.empty() || std::regex_match(options.partition, partition_format),
                "--partition '" << options.partition
                                << "': expected a partition name or a comma-separated list of "
                                   "them (letters, digits, '_', '.', '-')");
  VESICLE_CHECK(options.job_name.find_first_of(" \t\n'\"%$`\\") == std::string::npos,
                "--job-name '" << options.job_name
                               << "': expected a name without whitespace, quotes, '%', '$', '`' "
                                  "or '\\'");
  VESICLE_CHECK(options.cpus_per_task >= 1, "--cpus-per-task " << options.cpus_per_task
                                                               << ": expected at least 1");
  VESICLE_CHECK(!options.max_running || *options.max_running >= 1,
                "--max-running " << *options.max_running << ": expected at least 1");
  for (const std::string& option : options.sbatch_options)
    check_sbatch_option(option, "--sbatch-option=" + option);
  VESICLE_CHECK(fs::is_regular_file(options.program) && access(options.program.c_str(), X_OK) == 0,
                "--vesicle '" << options.program
                              << "': not an executable file (the vesicle program the array "
                                 "tasks run, at a path the compute nodes see)");
}

std::string read_prologue(const std::string& file) {
  if (file.empty()) return {};
  std::ifstream stream(file);
  VESICLE_CHECK(stream.good() && !fs::is_directory(file),
                "--prologue '" << file << "': cannot read it: "
                               << (fs::is_directory(file) ? "it is a folder"
                                                          : std::strerror(errno)));
  std::string text, line;
  bool after_command = false;
  for (int number = 1; std::getline(stream, line); ++number) {
    const std::string where = fmt::format("{}:{}", file, number);
    if (line.starts_with("#SBATCH")) {
      VESICLE_CHECK(!after_command, where << ": #SBATCH line after a command: sbatch reads "
                                             "#SBATCH lines only before the first command; "
                                             "move it up");
      std::string option = line.substr(7);
      option.erase(0, option.find_first_not_of(" \t"));
      check_sbatch_option(option, where);
    } else if (line.find_first_not_of(" \t\r") != std::string::npos &&
               line[line.find_first_not_of(" \t")] != '#') {
      after_command = true;
    }
    text += line + "\n";
  }
  return text;
}

std::string array_ranges(const std::vector<std::size_t>& indices) {
  std::string ranges;
  for (std::size_t i = 0; i < indices.size();) {
    std::size_t j = i;
    while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
    if (!ranges.empty()) ranges += ',';
    ranges += std::to_string(indices[i]);
    if (j > i) ranges += fmt::format("-{}", indices[j]);
    i = j + 1;
  }
  return ranges;
}

std::string slurm_script(const SlurmOptions& options, const SlurmJob& job,
                         const std::string& prologue) {
  VESICLE_ASSERT(!job.tasks.empty());
  check_script_path(job.sweep_dir, "the sweep folder");
  check_script_path(job.work_dir, "the working folder");
  const std::string dir = job.sweep_dir.string();
  const std::string name = options.job_name.empty()
                               ? fmt::format("vesicle-{}", job.sweep_dir.filename().string())
                               : options.job_name;
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# vesicle sweep on Slurm: one array task per run of the sweep folder's sweep.json (its\n"
    << "# \"runs\" give each index's folder). A task starts its run, continues it from its\n"
    << "# checkpoint, or skips it if it has finished; submit again to continue unfinished runs.\n"
    << "# Written by `vesicle sweep --scheduler slurm` (docs/slurm.md).\n";
  s << "#SBATCH --job-name=" << name << "\n"
    << "#SBATCH --array=" << array_ranges(job.tasks)
    << (options.max_running ? fmt::format("%{}", *options.max_running) : "") << "\n"
    << "#SBATCH --output=" << dir << "/slurm/%A_%a.out\n"
    << "#SBATCH --chdir=" << job.work_dir.string() << "\n"
    << "#SBATCH --cpus-per-task=" << options.cpus_per_task << "\n";
  if (!options.partition.empty()) s << "#SBATCH --partition=" << options.partition << "\n";
  if (!options.time_limit.empty()) s << "#SBATCH --time=" << options.time_limit << "\n";
  for (const std::string& option : options.sbatch_options) s << "#SBATCH " << option << "\n";
  s << prologue;
  s << "export OMP_NUM_THREADS=\"$SLURM_CPUS_PER_TASK\"\n"
    << "exec " << shell_quote(job.program) << " sweep --task " << shell_quote(dir)
    << " --task-index \"$SLURM_ARRAY_TASK_ID\"\n";
  return s.str();
}

}  // namespace vesicle::cli
