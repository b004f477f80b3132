#pragma once
// The error a malformed swarm state raises: it names the JSON path and what was expected, so a
// tool can print "<file>: /velocities/3/7: expected a number" and exit with status 2.

#include <stdexcept>
#include <string>

namespace psfc::pso {

class StateError : public std::runtime_error {
 public:
  /// `path` is a JSON pointer into the state ("/velocities/3/7"), `expected` what should be there.
  StateError(std::string path, const std::string& expected)
      : std::runtime_error((path.empty() ? std::string("/") : path) + ": " + expected),
        path_(std::move(path)) {}
  /// The JSON pointer of the offending value ("" for the document itself).
  const std::string& path() const noexcept { return path_; }

 private:
  std::string path_;
};

}  // namespace psfc::pso
