#include "cli/child_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <sstream>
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

void exec_process(const std::vector<std::string>& argv, int output_fd) {
  VESICLE_ASSERT(!argv.empty());
  const int saved_out = fcntl(STDOUT_FILENO, F_DUPFD_CLOEXEC, 0);
  const int saved_err = fcntl(STDERR_FILENO, F_DUPFD_CLOEXEC, 0);
  std::vector<std::string> arguments = argv;
  int error = 0;
  if (dup2(output_fd, STDOUT_FILENO) < 0 || dup2(output_fd, STDERR_FILENO) < 0) {
    error = errno;
  } else {
    execv(argv[0].c_str(), c_strings(arguments).data());
    error = errno;
  }
  dup2(saved_out, STDOUT_FILENO);
  dup2(saved_err, STDERR_FILENO);
  VESICLE_THROW("cannot start '" << argv[0] << "': " << std::strerror(error));
}

std::string find_in_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream folders(path ? path : "");
  for (std::string folder; std::getline(folders, folder, ':');) {
    const std::string candidate = (folder.empty() ? std::string(".") : folder) + "/" + program;
    if (std::filesystem::is_regular_file(candidate) && access(candidate.c_str(), X_OK) == 0)
      return candidate;
  }
  return {};
}

CapturedOutput run_captured(const std::vector<std::string>& argv) {
  int out_pipe[2], err_pipe[2];
  VESICLE_CHECK(pipe2(out_pipe, O_CLOEXEC) == 0, "cannot create a pipe: " << std::strerror(errno));
  if (pipe2(err_pipe, O_CLOEXEC) != 0) {
    const int error = errno;
    close(out_pipe[0]);
    close(out_pipe[1]);
    VESICLE_THROW("cannot create a pipe: " << std::strerror(error));
  }
  pid_t pid = 0;
  try {
    pid = spawn_process(argv, out_pipe[1], err_pipe[1]);
  } catch (...) {
    for (int fd : {out_pipe[0], out_pipe[1], err_pipe[0], err_pipe[1]}) close(fd);
    throw;
  }
  close(out_pipe[1]);
  close(err_pipe[1]);
  CapturedOutput result;
  pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
  std::string* texts[2] = {&result.out, &result.err};
  char buffer[4096];
  for (int open_pipes = 2; open_pipes > 0;) {
    if (poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || fds[i].revents == 0) continue;
      const ssize_t n = read(fds[i].fd, buffer, sizeof buffer);
      if (n > 0) {
        texts[i]->append(buffer, static_cast<std::size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        close(fds[i].fd);
        fds[i].fd = -1;
        --open_pipes;
      }
    }
  }
  for (const pollfd& fd : fds) {
    if (fd.fd >= 0) close(fd.fd);
  }
  result.status = wait_for(pid);
  return result;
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
