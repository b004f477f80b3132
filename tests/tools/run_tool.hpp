// Runs a tool through the shell for the tool tests: exit status, stdout, stderr.
#pragma once

#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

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
