// Runs a tool through the shell for the tool tests: exit status, stdout, stderr.
#pragma once

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace psfc::test {

struct Run {
  int status = -1;
  std::string out;
  std::string err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// `environment` ("VAR=1 VAR2=x") is exported for the whole command line.
inline Run run_tool(const std::string& exe, const std::string& arguments, const std::filesystem::path& dir,
                    const std::string& environment = "") {
  const std::filesystem::path err = dir / "stderr.txt";
  const std::string command = (environment.empty() ? std::string() : "export " + environment + "; ") + exe + " " + arguments + " 2>" + err.string();
  Run r;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) r.out.append(buffer, n);
  const int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.err = slurp(err);
  return r;
}

/// A tool started in the background in `dir`, its stdout on a pipe (stderr discarded): for tests
/// that signal a running process.
struct Spawned {
  pid_t pid = -1;
  int out = -1;  // read end of the child's stdout
  /// The next line of its stdout ("" at the end).
  std::string read_line() {
    std::string line;
    char ch = 0;
    while (::read(out, &ch, 1) == 1 && ch != '\n') line += ch;
    return line;
  }
  /// Waits for it to end; the raw waitpid status.
  int wait() {
    int status = 0;
    ::close(out);
    ::waitpid(pid, &status, 0);
    return status;
  }
};

inline Spawned spawn_tool(const std::string& exe, std::vector<std::string> arguments, const std::filesystem::path& dir) {
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) return {};
  std::vector<std::string> args = {exe};
  args.insert(args.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  Spawned s;
  if (posix_spawn(&s.pid, exe.c_str(), &actions, nullptr, argv.data(), environ) != 0) s.pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipe_fds[1]);
  s.out = pipe_fds[0];
  return s;
}

/// A fresh, empty folder under the system's temporary folder.
inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("psfc-" + name + "-" + std::to_string(stamp));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

}  // namespace psfc::test
