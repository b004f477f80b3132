#include "psfc/run/build_info.hpp"

#include <cstdio>

#ifndef PSFC_VERSION
#define PSFC_VERSION "0.0.0"
#endif
#ifndef PSFC_SOURCE_DIR
#define PSFC_SOURCE_DIR "."
#endif

namespace psfc::run {

std::string tool_version() { return PSFC_VERSION; }

std::string git_commit() {
  const std::string dir = PSFC_SOURCE_DIR;
  auto run = [](const std::string& command) {
    std::string out;
    if (FILE* pipe = popen(command.c_str(), "r")) {
      char buffer[256];
      while (std::fgets(buffer, sizeof buffer, pipe)) out += buffer;
      if (pclose(pipe) != 0) return std::string();
    }
    while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
    return out;
  };
  std::string commit = run("git -C '" + dir + "' rev-parse HEAD 2>/dev/null");
  if (commit.empty()) return commit;
  if (!run("git -C '" + dir + "' status --porcelain --untracked-files=no 2>/dev/null").empty()) commit += "-dirty";
  return commit;
}

}  // namespace psfc::run
