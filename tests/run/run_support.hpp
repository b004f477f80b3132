// What the librun tests share: the shipped fields' folder, a fresh scratch folder, a text file,
// a quoted path.
#pragma once

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

namespace psfc::test {

inline const std::filesystem::path kFields = PSFC_FIELDS_DIR;

/// A new empty folder under the system's temporary folder, unique per call.
inline std::filesystem::path fresh_dir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("psfc-run-" + name + "-" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
  std::filesystem::create_directories(dir);
  return dir;
}

inline void write_text(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

/// A path as a JSON string, for experiment files written by a test. Appended piecewise: GCC 12's
/// -Wrestrict misfires on "\"" + std::string + "\"".
inline std::string quoted(const std::filesystem::path& p) {
  std::string out(1, '"');
  out.append(p.string()).push_back('"');
  return out;
}

}  // namespace psfc::test
