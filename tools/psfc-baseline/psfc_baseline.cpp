// psfc-baseline: benchmarks of the toolkit's optimiser against reference methods.
// Subcommands: `functions` (libpso vs NLopt on shifted test functions), `rules` (exhaustive
// optima and the rule-search methods on an experiment's own objective, issue 6) and
// `behaviours` (libpso vs NLopt on an experiment's continuous behaviour objective, issue 16).

#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "command_line.hpp"
#include "exit_status.hpp"
#include "psfc/io/json_reader.hpp"

#include "psfc_baseline_behaviours.hpp"
#include "psfc_baseline_functions.hpp"
#include "psfc_baseline_rules.hpp"

namespace {
constexpr const char* kUsage =
    "usage: psfc-baseline functions [--budget N] [--swarm N] [--seeds N] [--json] "
    "[--functions NAME...] [--dims N...] [--methods NAME...] | psfc-baseline rules EXPERIMENT.json "
    "[--exhaustive] [--optimum FILE] [--budget N] [--seeds N] [--methods NAME...] [--threads N] [--json] | "
    "psfc-baseline behaviours EXPERIMENT.json [--budget N] [--seeds N] [--methods NAME...] [--threads N] [--json] "
    "(see --help)";
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"psfc-baseline: libpso against reference optimisers"};
  app.require_subcommand(1);
  psfc::baseline::FunctionsOptions functions;
  CLI::App* functions_command = psfc::baseline::add_functions_command(app, functions);
  psfc::baseline::RulesOptions rules;
  CLI::App* rules_command = psfc::baseline::add_rules_command(app, rules);
  psfc::baseline::BehavioursOptions behaviours;
  CLI::App* behaviours_command = psfc::baseline::add_behaviours_command(app, behaviours);
  for (int i = 0; i < argc; ++i) rules.command_line += (i ? " " : "") + std::string(i ? argv[i] : "psfc-baseline");
  if (const auto status = psfc::tools::parse_command_line(app, argc, argv, "psfc-baseline", kUsage)) return *status;
  const std::string& input = behaviours_command->parsed() ? behaviours.experiment : rules.experiment;
  return psfc::tools::run_tool("psfc-baseline", kUsage, input, [&] {
    if (functions_command->parsed()) return psfc::baseline::run_functions(functions);
    if (rules_command->parsed()) return psfc::baseline::run_rules(rules);
    if (behaviours_command->parsed()) return psfc::baseline::run_behaviours(behaviours);
    throw CLI::ValidationError("give a command: functions, rules or behaviours");
  });
}
