#pragma once
// Child processes of the vesicle program: the runs of `vesicle sweep`, `sbatch`, and the Python
// scripts behind `vesicle plot` and `vesicle render`.
#include <sys/types.h>

#include <map>
#include <string>
#include <vector>

namespace vesicle::cli {

/// Starts `argv[0]` (a path, not searched in PATH) with arguments `argv` and returns its pid.
/// `stdout_fd` / `stderr_fd`: descriptors that become the child's standard output / error
/// (-1 = inherit ours). `environment`: variables set (or replaced) in the child's copy of our
/// environment. Throws vesicle::Error "cannot start '<program>': <reason>".
pid_t spawn_process(const std::vector<std::string>& argv, int stdout_fd, int stderr_fd,
                    const std::map<std::string, std::string>& environment = {});

/// Replaces this process by `argv[0]` (a path) with arguments `argv`, its standard output and
/// error going to descriptor `output_fd`. Returns only by throwing vesicle::Error "cannot start
/// '<program>': <reason>" (with our standard output and error restored).
[[noreturn]] void exec_process(const std::vector<std::string>& argv, int output_fd);

/// The path of `program` in the folders of PATH (the first executable file), or "" if none.
std::string find_in_path(const std::string& program);

/// What a finished child printed.
struct CapturedOutput {
  int status = 0;  ///< waitpid status
  std::string out, err;
};

/// Runs `argv` (argv[0] a path), collects its standard output and error, and waits for it.
CapturedOutput run_captured(const std::vector<std::string>& argv);

/// "exit status 3", "killed by signal 9 (Killed)": a waitpid status in words.
std::string describe_exit_status(int status);

/// The folder of the Python scripts: PREFIX/share/vesicle/python of an installed program
/// (cmake --install), else tools/python of the source tree this program was built from.
std::string python_script_dir();

/// Runs `/usr/bin/python3 <python_script_dir()>/<script> <arguments>` (Debian's Python, where
/// python3-numpy, python3-matplotlib and python3-vtk9 are installed; scripts/setup.sh) and waits
/// for it. Its standard output passes through; its standard error is collected. On success the
/// collected text is copied to our standard error (warnings). On failure the scripts' own
/// one-line error message (their last line of standard error) is thrown as vesicle::Error, after
/// any earlier lines (a Python traceback) are copied to our standard error.
void run_python_script(const std::string& script, const std::vector<std::string>& arguments);

}  // namespace vesicle::cli
