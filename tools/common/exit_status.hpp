// How every psfc tool ends when something goes wrong: one line on stderr and an exit status,
// the same for every tool.
//   2  bad input or misuse: a file and JSON path to fix (io::InputError), a command-line value
//      that does not fit (CLI::ValidationError, followed by the usage line), a value a library
//      refused (std::invalid_argument), or memory running out (the input is too large for this
//      machine; the line names the input the tool was working on);
//   1  any other failure: an output that cannot be written, or an internal error to report.
//
//   int main(int argc, char** argv) {
//     ...parse...
//     return psfc::tools::run_tool("psfc-eval", kUsage, args.table, [&] { return run(args); });
//   }
#pragma once

#include <exception>
#include <iostream>
#include <new>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include <CLI/CLI.hpp>

#include "psfc/io/json_reader.hpp"

namespace psfc::tools {

/// What a failed body would have printed, and its status (text empty: the body's own status).
/// For the MPI runs, where every rank reads the inputs but only rank 0 may print.
struct Failure {
  int status = 0;
  std::string text;  ///< the lines run_tool prints on stderr, each ending in '\n'
};

template <class Body>
Failure capture_failure(std::string_view tool, std::string_view usage, std::string_view input, Body&& body) {
  const std::string name(tool);
  try {
    return {body(), ""};
  } catch (const CLI::ValidationError& e) {
    return {2, name + ": " + e.what() + "\n" + std::string(usage) + "\n"};
  } catch (const io::InputError& e) {
    return {2, name + ": " + e.what() + "\n"};
  } catch (const std::invalid_argument& e) {
    return {2, name + ": " + e.what() + "\n"};
  } catch (const std::bad_alloc&) {
    return {2, name + ": " + std::string(input) +
                   ": out of memory (the input is too large for this machine; see the simulator's limits in the README)\n"};
  } catch (const std::exception& e) {
    return {1, name + ": " + e.what() + "\n"};
  }
}

template <class Body>
int run_tool(std::string_view tool, std::string_view usage, std::string_view input, Body&& body) noexcept {
  try {
    const Failure failure = capture_failure(tool, usage, input, std::forward<Body>(body));
    std::cerr << failure.text;
    return failure.status;
  } catch (...) {  // writing the message itself failed
    return 1;
  }
}

}  // namespace psfc::tools
