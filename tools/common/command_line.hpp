// How every psfc tool reads its command line: --help and --version print and end with status 0;
// misuse (an unknown option, a missing or invalid argument) prints one line with the reason and
// one usage line on stderr and ends with status 2, as bad input files do.
#pragma once

#include <charconv>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>

#include <CLI/CLI.hpp>

namespace psfc::tools {

/// Checks a whole-number option against a lower bound with a message a user can act on
/// ("--threads: expected a whole number >= 1, got \"0\""); CLI11's own NonNegativeNumber
/// answers "Value abc not in range 0.000000 to 1797693134862315708...".
inline CLI::Validator whole_number_at_least(long long min) {
  const std::string expected = "expected a whole number >= " + std::to_string(min);
  return CLI::Validator(
      [min, expected](std::string& text) -> std::string {
        long long value = 0;
        const char* end = text.data() + text.size();
        const auto [stop, error] = std::from_chars(text.data(), end, value);
        if (error != std::errc() || stop != end || value < min) return expected + ", got \"" + text + "\"";
        return {};
      },
      "INT>=" + std::to_string(min));
}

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
