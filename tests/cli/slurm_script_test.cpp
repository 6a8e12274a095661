// The Slurm array job script of `vesicle sweep --scheduler slurm` and the checks of its options.
#include "cli/slurm_script.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/error.hpp"

namespace vesicle::cli {
namespace {

namespace fs = std::filesystem;

/// The message of the vesicle::Error that `f` throws ("" if it throws none).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return {};
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::stringstream stream(text);
  for (std::string line; std::getline(stream, line);) lines.push_back(line);
  return lines;
}

/// Options that pass the checks: the test program itself stands for the vesicle executable.
SlurmOptions valid_options() {
  SlurmOptions options;
  options.program = fs::read_symlink("/proc/self/exe").string();
  return options;
}

SlurmJob job_of(std::vector<std::size_t> tasks) {
  return {"/scratch/sweeps/phi0", "/home/user/project", std::move(tasks), "/opt/vesicle/bin/vesicle"};
}

TEST(SlurmScript, ArrayRangesJoinConsecutiveIndices) {
  EXPECT_EQ(array_ranges({0}), "0");
  EXPECT_EQ(array_ranges({0, 1, 2, 3}), "0-3");
  EXPECT_EQ(array_ranges({0, 1, 2, 5, 7, 8}), "0-2,5,7-8");
  EXPECT_EQ(array_ranges({1, 3, 5}), "1,3,5");
}

TEST(SlurmScript, DefaultScriptRunsOneTaskPerRunAndExecsTheTask) {
  const std::vector<std::string> lines =
      lines_of(slurm_script(valid_options(), job_of({0, 1, 2, 3}), ""));
  ASSERT_GE(lines.size(), 8u);
  EXPECT_EQ(lines.front(), "#!/bin/bash");
  const std::vector<std::string> sbatch = {
      "#SBATCH --job-name=vesicle-phi0", "#SBATCH --array=0-3",
      "#SBATCH --output=/scratch/sweeps/phi0/slurm/%A_%a.out",
      "#SBATCH --chdir=/home/user/project", "#SBATCH --cpus-per-task=1"};
  std::vector<std::string> found;
  for (const std::string& line : lines) {
    if (line.starts_with("#SBATCH")) found.push_back(line);
  }
  EXPECT_EQ(found, sbatch);  // no partition, time or other line unless asked for
  EXPECT_EQ(lines[lines.size() - 2], "export OMP_NUM_THREADS=\"$SLURM_CPUS_PER_TASK\"");
  EXPECT_EQ(lines.back(),
            "exec '/opt/vesicle/bin/vesicle' sweep --task '/scratch/sweeps/phi0' --task-index "
            "\"$SLURM_ARRAY_TASK_ID\"");
}

TEST(SlurmScript, OptionsBecomeSbatchLinesBeforeThePrologueAndTheRun) {
  SlurmOptions options = valid_options();
  options.partition = "short,long";
  options.time_limit = "1-12:00:00";
  options.cpus_per_task = 4;
  options.max_running = 2;
  options.job_name = "Re-scan";
  options.sbatch_options = {"--account=membranes", "--mem-per-cpu=2G"};
  const std::string prologue = "#SBATCH --qos=normal\nmodule load gcc\n";
  const std::vector<std::string> lines =
      lines_of(slurm_script(options, job_of({1, 2, 4}), prologue));
  auto position = [&](const std::string& line) {
    const auto it = std::find(lines.begin(), lines.end(), line);
    EXPECT_NE(it, lines.end()) << "no line '" << line << "'";
    return it - lines.begin();
  };
  const auto array = position("#SBATCH --array=1-2,4%2");
  const auto account = position("#SBATCH --account=membranes");
  EXPECT_LT(position("#SBATCH --job-name=Re-scan"), array);
  EXPECT_LT(array, position("#SBATCH --cpus-per-task=4"));
  EXPECT_LT(position("#SBATCH --partition=short,long"), account);
  EXPECT_LT(position("#SBATCH --time=1-12:00:00"), account);
  EXPECT_LT(account, position("#SBATCH --mem-per-cpu=2G"));
  // The prologue comes after every generated #SBATCH line (its own #SBATCH lines still count:
  // no command before them) and before the run.
  const auto qos = position("#SBATCH --qos=normal");
  EXPECT_LT(position("#SBATCH --mem-per-cpu=2G"), qos);
  EXPECT_LT(qos, position("module load gcc"));
  EXPECT_LT(position("module load gcc"),
            position("export OMP_NUM_THREADS=\"$SLURM_CPUS_PER_TASK\""));
}

TEST(SlurmScript, ProgramPathIsQuotedAsOneShellWord) {
  SlurmJob job = job_of({0});
  job.program = "/opt/it's here/vesicle";
  EXPECT_NE(slurm_script(valid_options(), job, "").find("exec '/opt/it'\\''s here/vesicle' "),
            std::string::npos);
}

TEST(SlurmScript, FolderThatCannotGoIntoAnSbatchLineIsAnError) {
  SlurmJob job = job_of({0});
  job.sweep_dir = "/scratch/my sweep";
  EXPECT_EQ(error_of([&] { slurm_script(valid_options(), job, ""); }),
            "the sweep folder '/scratch/my sweep' cannot go into an #SBATCH line: use a path "
            "without whitespace, quotes, '%', '$', '`' or '\\'");
  job = job_of({0});
  job.work_dir = "/home/100%";
  EXPECT_NE(error_of([&] { slurm_script(valid_options(), job, ""); })
                .find("the working folder '/home/100%' cannot go into an #SBATCH line"),
            std::string::npos);
}

TEST(SlurmOptionsCheck, ValidOptionsPass) {
  SlurmOptions options = valid_options();
  EXPECT_EQ(error_of([&] { check_slurm_options(options); }), "");
  for (const char* time : {"30", "30:00", "4:00:00", "2-0", "2-12:30", "1-00:00:00", "INFINITE"}) {
    options.time_limit = time;
    EXPECT_EQ(error_of([&] { check_slurm_options(options); }), "") << time;
  }
  options.partition = "gpu_a100,cpu-long";
  options.max_running = 1;
  options.sbatch_options = {"--account=x", "-A x", "--mail-type=END"};
  EXPECT_EQ(error_of([&] { check_slurm_options(options); }), "");
}

TEST(SlurmOptionsCheck, BadValuesNameTheOptionAndWhatWasExpected) {
  auto error_with = [](auto change) {
    SlurmOptions options = valid_options();
    change(options);
    return error_of([&] { check_slurm_options(options); });
  };
  EXPECT_EQ(error_with([](SlurmOptions& o) { o.time_limit = "4h"; }),
            "--time '4h': expected minutes, minutes:seconds, hours:minutes:seconds, days-hours, "
            "days-hours:minutes or days-hours:minutes:seconds (for example --time 4:00:00)");
  EXPECT_EQ(error_with([](SlurmOptions& o) { o.partition = "my partition"; }),
            "--partition 'my partition': expected a partition name or a comma-separated list of "
            "them (letters, digits, '_', '.', '-')");
  EXPECT_EQ(error_with([](SlurmOptions& o) { o.cpus_per_task = 0; }),
            "--cpus-per-task 0: expected at least 1");
  EXPECT_EQ(error_with([](SlurmOptions& o) { o.max_running = 0; }),
            "--max-running 0: expected at least 1");
  EXPECT_EQ(error_with([](SlurmOptions& o) { o.job_name = "a b"; }),
            "--job-name 'a b': expected a name without whitespace, quotes, '%', '$', '`' or '\\'");
  EXPECT_EQ(error_with([](SlurmOptions& o) { o.sbatch_options = {"account=x"}; }),
            "--sbatch-option=account=x: expected an sbatch option starting with '-' (for example "
            "--sbatch-option=--account=myproject)");
  EXPECT_EQ(error_with([](SlurmOptions& o) { o.program = "/no/such/vesicle"; }),
            "--vesicle '/no/such/vesicle': not an executable file (the vesicle program the array "
            "tasks run, at a path the compute nodes see)");
}

TEST(SlurmOptionsCheck, OptionsTheScriptWritesItselfAreRefusedInBothForms) {
  auto error_for = [](const std::string& option) {
    SlurmOptions options = valid_options();
    options.sbatch_options = {option};
    return error_of([&] { check_slurm_options(options); });
  };
  EXPECT_EQ(error_for("--array=0-9"),
            "--sbatch-option=--array=0-9: vesicle sweep writes #SBATCH --array itself: it holds "
            "one task per unfinished run; --max-running limits them");
  EXPECT_EQ(error_for("-t 10"),
            "--sbatch-option=-t 10: vesicle sweep writes #SBATCH --time itself: give it as --time");
  EXPECT_EQ(error_for("--partition gpu"),
            "--sbatch-option=--partition gpu: vesicle sweep writes #SBATCH --partition itself: "
            "give it as --partition");
  for (const char* option : {"--output=x", "-o x", "--error=x", "--chdir=/", "-D /",
                             "--job-name=x", "-J x", "-c 2", "--cpus-per-task=2", "-a 1"}) {
    EXPECT_NE(error_for(option).find("vesicle sweep writes #SBATCH --"), std::string::npos)
        << option;
  }
  // A longer option that merely starts like a written one is not refused.
  EXPECT_EQ(error_for("--time-min=10"), "");
}

class Prologue : public ::testing::Test {
 protected:
  std::string write(const std::string& text) {
    const fs::path file = fs::temp_directory_path() /
                          ("vesicle_prologue_" + std::to_string(getpid()) + "_" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::ofstream(file) << text;
    files_.push_back(file);
    return file.string();
  }
  void TearDown() override {
    for (const fs::path& file : files_) fs::remove(file);
  }

 private:
  std::vector<fs::path> files_;
};

TEST_F(Prologue, IsReadAsItIs) {
  const std::string text = "# site set-up\n#SBATCH --account=x\n\nmodule load openmpi\n";
  EXPECT_EQ(read_prologue(write(text)), text);
  EXPECT_EQ(read_prologue(""), "");
}

TEST_F(Prologue, SbatchLineAfterACommandIsAnErrorWithFileAndLine) {
  const std::string file = write("#SBATCH --account=x\nmodule load gcc\n# note\n#SBATCH --qos=y\n");
  EXPECT_EQ(error_of([&] { read_prologue(file); }),
            file + ":4: #SBATCH line after a command: sbatch reads #SBATCH lines only before the "
                   "first command; move it up");
}

TEST_F(Prologue, SbatchLineWithAWrittenOptionIsAnError) {
  const std::string file = write("#SBATCH --account=x\n#SBATCH --time=10\n");
  EXPECT_EQ(error_of([&] { read_prologue(file); }),
            file + ":2: vesicle sweep writes #SBATCH --time itself: give it as --time");
}

TEST_F(Prologue, MissingFileIsAnError) {
  EXPECT_EQ(error_of([] { read_prologue("/no/such/prologue.sh"); }),
            "--prologue '/no/such/prologue.sh': cannot read it: No such file or directory");
}

}  // namespace
}  // namespace vesicle::cli
