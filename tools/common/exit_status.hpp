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

#include <CLI/CLI.hpp>

#include "psfc/io/json_reader.hpp"

namespace psfc::tools {

template <class Body>
int run_tool(std::string_view tool, std::string_view usage, std::string_view input, Body&& body) noexcept {
  try {
    try {
      return body();
    } catch (const CLI::ValidationError& e) {
      std::cerr << tool << ": " << e.what() << "\n" << usage << "\n";
      return 2;
    } catch (const io::InputError& e) {
      std::cerr << tool << ": " << e.what() << "\n";
      return 2;
    } catch (const std::invalid_argument& e) {
      std::cerr << tool << ": " << e.what() << "\n";
      return 2;
    } catch (const std::bad_alloc&) {
      std::cerr << tool << ": " << input
                << ": out of memory (the input is too large for this machine; see the simulator's limits in the README)\n";
      return 2;
    } catch (const std::exception& e) {
      std::cerr << tool << ": " << e.what() << "\n";
      return 1;
    }
  } catch (...) {  // writing the message itself failed
    return 1;
  }
}

}  // namespace psfc::tools
