#include "psfc/cdb/controller.hpp"

#include <stdexcept>
#include <utility>

#include "psfc/cdb/memberships.hpp"
#include "psfc/cdb/rule_codes.hpp"

namespace psfc::cdb {

Controller::Controller(RuleTable table) : Controller(table, table.behaviours.value_or(BehaviourParams{})) {}

Controller::Controller(RuleTable table, BehaviourParams behaviours)
    : table_(std::move(table)), behaviours_(behaviours) {
  validate(table_);
  behaviours_.validate();
}

void Controller::set_bbc_rules(int bbc, const BbcRules& rules) {
  if (bbc < 0 || bbc >= kBbcCount) {
    throw std::invalid_argument("set_bbc_rules: bbc " + std::to_string(bbc) + " is outside 0..7");
  }
  for (const RuleCode& code : rules.codes) {
    for (std::int8_t c : code) {
      if (c < -1 || c > 1) {
        throw std::invalid_argument("set_bbc_rules: code " + std::to_string(c) + " is outside {-1, 0, 1}");
      }
    }
  }
  table_.bbcs[bbc] = rules;
}

namespace {

// One step; kTrace also evaluates the behaviours that do not take part, for the diagnostics.
// The fused command depends only on the positive-weight behaviours, so both paths agree bit for bit.
template <bool kTrace>
Command run_step(const RuleTable& table, const BehaviourParams& params, const Percept& percept,
                 StepTrace* trace, StepSummary* summary = nullptr) noexcept {
  const ContextInputs x = context_inputs(percept);
  const std::array<double, kInputCount> mu = context_memberships(x, table.memberships);
  const int bbc = bbc_of(mu, table.bbc_threshold);                  // SPEC §4.2
  const BbcRules& rules = table.bbcs[bbc];
  std::array<double, kBehaviourCount> weights{};
  for (int b = 0; b < kBehaviourCount; ++b) {                       // SPEC §4.3, eq. 4
    weights[b] = is_active(bbc, static_cast<Behaviour>(b)) ? rule_weight(rules.codes[b], mu, table.t_norm) : 0.0;
  }
  const BehaviourInputs bx = behaviour_inputs(percept, x);
  std::array<Command, kBehaviourCount> commands{};
  for (int b = 0; b < kBehaviourCount; ++b) {
    if (kTrace || weights[b] > 0.0) commands[b] = behaviour_command(params, static_cast<Behaviour>(b), bx);
  }
  const Fused fused = fuse(weights, commands);                      // SPEC §4.4, eq. 6
  if constexpr (kTrace) {
    trace->command = fused.command;
    trace->inputs = x;
    trace->memberships = mu;
    trace->bbc = bbc;
    trace->weights = weights;
    trace->behaviour_commands = commands;
    trace->zero_weight = fused.zero_weight;
  }
  if (summary != nullptr) *summary = {fused.command, x, bbc, fused.zero_weight};
  return fused.command;
}

}  // namespace

Command Controller::command(const Percept& percept) const noexcept {
  return run_step<false>(table_, behaviours_, percept, nullptr);
}

StepSummary Controller::summary(const Percept& percept) const noexcept {
  StepSummary out{};
  run_step<false>(table_, behaviours_, percept, nullptr, &out);
  return out;
}

StepTrace Controller::step(const Percept& percept) const noexcept {
  StepTrace trace{};
  run_step<true>(table_, behaviours_, percept, &trace);
  return trace;
}

}  // namespace psfc::cdb
