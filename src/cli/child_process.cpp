#include "cli/child_process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "common/error.hpp"

extern char** environ;

namespace vesicle::cli {

namespace {

/// Our environment with `changes` applied, as "NAME=value" strings.
std::vector<std::string> child_environment(const std::map<std::string, std::string>& changes) {
  std::vector<std::string> result;
  for (char** entry = environ; *entry; ++entry) {
    const std::string text = *entry;
    if (!changes.contains(text.substr(0, text.find('=')))) result.push_back(text);
  }
  for (const auto& [name, value] : changes) result.push_back(name + "=" + value);
  return result;
}

std::vector<char*> c_strings(std::vector<std::string>& strings) {
  std::vector<char*> result;
  for (std::string& s : strings) result.push_back(s.data());
  result.push_back(nullptr);
  return result;
}

/// Waits for `pid`, retrying when a signal interrupts the wait.
int wait_for(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    VESICLE_CHECK(errno == EINTR, "waitpid failed: " << std::strerror(errno));
  }
  return status;
}

}  // namespace

pid_t spawn_process(const std::vector<std::string>& argv, int stdout_fd, int stderr_fd,
                    const std::map<std::string, std::string>& environment) {
  VESICLE_ASSERT(!argv.empty());
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (stdout_fd >= 0) posix_spawn_file_actions_adddup2(&actions, stdout_fd, STDOUT_FILENO);
  if (stderr_fd >= 0) posix_spawn_file_actions_adddup2(&actions, stderr_fd, STDERR_FILENO);
  std::vector<std::string> arguments = argv;
  std::vector<std::string> variables = child_environment(environment);
  pid_t pid = 0;
  const int error = posix_spawn(&pid, argv[0].c_str(), &actions, nullptr,
                                c_strings(arguments).data(), c_strings(variables).data());
  posix_spawn_file_actions_destroy(&actions);
  VESICLE_CHECK(error == 0, "cannot start '" << argv[0] << "': " << std::strerror(error));
  return pid;
}

std::string describe_exit_status(int status) {
  if (WIFEXITED(status)) return "exit status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) {
    return "killed by signal " + std::to_string(WTERMSIG(status)) + " (" +
           strsignal(WTERMSIG(status)) + ")";
  }
  return "stopped with wait status " + std::to_string(status);
}

std::string python_script_dir() {
  // An installed program (cmake --install) has the scripts beside it; a built one uses the
  // source tree's.
  std::error_code ec;
  const std::filesystem::path installed =
      std::filesystem::read_symlink("/proc/self/exe", ec).parent_path().parent_path() /
      VESICLE_INSTALLED_PYTHON_DIR;
  if (!ec && std::filesystem::exists(installed / "plot_diagnostics.py", ec)) {
    return installed.string();
  }
  return VESICLE_PYTHON_DIR;
}

void run_python_script(const std::string& script, const std::vector<std::string>& arguments) {
  const std::string python = "/usr/bin/python3";
  VESICLE_CHECK(std::filesystem::exists(python),
                python << " not found: install the Debian packages python3, python3-numpy, "
                          "python3-matplotlib and python3-vtk9 (scripts/setup.sh)");
  const std::string path = python_script_dir() + "/" + script;
  VESICLE_CHECK(std::filesystem::exists(path), "Python script '" << path << "' not found");
  int pipe_fds[2];
  VESICLE_CHECK(pipe2(pipe_fds, O_CLOEXEC) == 0, "cannot create a pipe: " << std::strerror(errno));
  std::vector<std::string> argv = {python, path};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  pid_t pid = 0;
  try {
    pid = spawn_process(argv, -1, pipe_fds[1], {{"MPLBACKEND", "Agg"}});
  } catch (...) {
    close(pipe_fds[0]);
    close(pipe_fds[1]);
    throw;
  }
  close(pipe_fds[1]);
  std::string err;
  char buffer[4096];
  while (true) {
    const ssize_t n = read(pipe_fds[0], buffer, sizeof buffer);
    if (n > 0) {
      err.append(buffer, static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  close(pipe_fds[0]);
  const int status = wait_for(pid);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    std::cerr << err;
    return;
  }
  while (!err.empty() && err.back() == '\n') err.pop_back();
  const std::size_t last_line = err.rfind('\n');
  if (last_line != std::string::npos) std::cerr << err.substr(0, last_line + 1);
  const std::string message = err.substr(last_line == std::string::npos ? 0 : last_line + 1);
  VESICLE_THROW((message.empty() ? script + " failed: " + describe_exit_status(status) : message));
}

}  // namespace vesicle::cli
