#pragma once
// The CDB controller (SPEC §4): context inputs -> memberships -> bbc -> behaviour weights from
// the bbc's -1/0/1 context rules -> the active behaviours' commands -> fusion (eq. 6).

#include <array>

#include "psfc/cdb/behaviours.hpp"
#include "psfc/cdb/context.hpp"
#include "psfc/cdb/fusion.hpp"
#include "psfc/cdb/percept.hpp"
#include "psfc/cdb/rule_table.hpp"

namespace psfc::cdb {

// Everything one step computed, for plots and tests.
struct StepTrace {
  Command command;                                          // fused (eq. 6)
  ContextInputs inputs;                                     // x of SPEC §2
  std::array<double, kInputCount> memberships;              // mu_j(x_j) of SPEC §4.1
  int bbc;                                                  // 0..7 (SPEC §4.2)
  std::array<double, kBehaviourCount> weights;              // BW per behaviour, 0 when not active
  std::array<Command, kBehaviourCount> behaviour_commands;  // each behaviour's own command
  bool zero_weight;                                         // every weight 0: command (0, 0)
};

// What a rollout needs per step besides the command (SPEC §6 fitness: d_left/d_right for the
// wall term, d_goal for reaching, the zero-weight count), at the cost of command().
struct StepSummary {
  Command command;       // fused (eq. 6), identical to command()
  ContextInputs inputs;  // x of SPEC §2
  int bbc;               // 0..7
  bool zero_weight;      // every weight 0: command (0, 0) (SPEC §4.3)
};

class Controller {
 public:
  // The table's own behaviours (RuleTable::behaviours), else the defaults. Throws
  // std::invalid_argument when the table fails validate(const RuleTable&) or the behaviour
  // parameters fail BehaviourParams::validate().
  explicit Controller(RuleTable table);
  // These behaviours, whatever the table carries.
  Controller(RuleTable table, BehaviourParams behaviours);

  // Hot path: no allocation, no I/O. Only behaviours with a positive weight are evaluated.
  Command command(const Percept& percept) const noexcept;
  // The same command plus what the fitness needs; no allocation, no I/O.
  StepSummary summary(const Percept& percept) const noexcept;
  // The same command (bit for bit) plus diagnostics; every behaviour's command is evaluated.
  StepTrace step(const Percept& percept) const noexcept;

  const RuleTable& rules() const noexcept { return table_; }
  const BehaviourParams& behaviours() const noexcept { return behaviours_; }
  // The optimiser swaps one bbc's codes; throws std::invalid_argument for a bbc outside 0..7
  // or a code outside {-1, 0, 1}.
  // Codes of behaviours the bbc does not activate are ignored (they get weight 0).
  void set_bbc_rules(int bbc, const BbcRules& rules);

 private:
  RuleTable table_;
  BehaviourParams behaviours_;
};

}  // namespace psfc::cdb
