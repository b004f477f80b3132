// psfc-baseline: benchmarks of the toolkit's optimiser against reference methods.
// Subcommands: `functions` (libpso vs NLopt on shifted test functions); later ones (`rules`)
// register here the same way.

#include <iostream>

#include <CLI/CLI.hpp>

#include "command_line.hpp"

#include "psfc_baseline_functions.hpp"

int main(int argc, char** argv) {
  CLI::App app{"psfc-baseline: libpso against reference optimisers"};
  app.require_subcommand(1);
  psfc::baseline::FunctionsOptions functions;
  CLI::App* functions_command = psfc::baseline::add_functions_command(app, functions);
  if (const auto status = psfc::tools::parse_command_line(
          app, argc, argv, "psfc-baseline",
          "usage: psfc-baseline functions [--budget N] [--swarm N] [--seeds N] [--json] "
          "[--functions NAME...] [--dims N...] [--methods NAME...] (see --help)"))
    return *status;
  try {
    if (functions_command->parsed()) return psfc::baseline::run_functions(functions);
  } catch (const std::exception& e) {
    std::cerr << "psfc-baseline: " << e.what() << "\n";
    return 1;
  }
  return 2;
}
