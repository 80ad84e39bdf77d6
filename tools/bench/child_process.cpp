// run_child: fork, exec, wait4.

#include "child_process.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <fstream>
#include <sstream>

#include "texgen/core/error.hpp"

namespace texgen::bench {

namespace {

std::string last_line(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::string last;
  for (std::string line; std::getline(file, line);) {
    if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
  }
  return last;
}

}  // namespace

std::filesystem::path self_executable() {
  std::error_code error;
  const std::filesystem::path path = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) throw core::Error("/proc/self/exe", "cannot find this executable: " + error.message());
  return path;
}

ChildRun run_child(const std::vector<std::string>& arguments, const std::filesystem::path& folder,
                   const std::filesystem::path& log) {
  std::vector<std::string> copy = arguments;
  std::vector<char*> argv;
  for (std::string& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string log_path = log.string();
  const std::string folder_path = folder.string();

  const auto start = std::chrono::steady_clock::now();
  const pid_t child = ::fork();
  if (child < 0) throw core::Error(arguments.front(), "cannot fork to run it");
  if (child == 0) {
    // Only async-signal-safe calls between fork and exec.
    if (::chdir(folder_path.c_str()) != 0) ::_exit(126);
    const int fd = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) ::_exit(126);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  int status = 0;
  rusage usage{};
  while (::wait4(child, &status, 0, &usage) < 0) {
    if (errno != EINTR) throw core::Error(arguments.front(), "lost track of its process");
  }
  ChildRun run;
  run.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.peak_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw core::Error(arguments.front(),
                      "exited with status " +
                          std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ": " +
                          last_line(log) + " (log: " + log_path + ")");
  }
  return run;
}

}  // namespace texgen::bench
