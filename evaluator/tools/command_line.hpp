// How every psfc tool reads its command line: --help and --version print and end with status 0;
// misuse (an unknown option, a missing or invalid argument) prints one line with the reason and
// one usage line on stderr and ends with status 2, as bad input files do.
#pragma once

#include <iostream>
#include <optional>
#include <string_view>

#include <CLI/CLI.hpp>

namespace psfc::tools {

/// std::nullopt: go on and run; otherwise the status main() returns.
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv,
                                             std::string_view tool, std::string_view usage) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << tool << ": " << e.what() << "\n" << usage << "\n";
    return 2;
  }
  return std::nullopt;
}

}  // namespace psfc::tools
