#pragma once
// Child processes of the vesicle program: the runs of `vesicle sweep` and the Python scripts
// behind `vesicle plot` and `vesicle render`.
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
