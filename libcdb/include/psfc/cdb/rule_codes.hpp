#pragma once
// Fuzzy context rules as -1/0/1 codes (SPEC §4.3, paper eqs. 2-4).

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "psfc/cdb/bbc.hpp"
#include "psfc/cdb/memberships.hpp"

namespace psfc::cdb {

// One behaviour's context rule over (d_front, d_left, d_right, d_goal, delta_goal):
// 1 = the input's term in conjunction, -1 = its negation (1 - mu), 0 = input not used.
using RuleCode = std::array<std::int8_t, kInputCount>;

// The context rules of one bbc, indexed by Behaviour. Behaviours the bbc does not activate hold
// all-zero codes (and get weight 0 whatever they hold).
struct BbcRules {
  std::array<RuleCode, kBehaviourCount> codes{};  // obs, lwall, rwall, goal
  friend bool operator==(const BbcRules&, const BbcRules&) = default;
};

// SPEC §4.3: a particle for bbc k holds 5 codes per active behaviour: 5 * (1 + popcount(k)).
int particle_length(int bbc);

// Splits a particle into the code vectors of the active behaviours, in the order obs, lwall,
// rwall, goal. Throws std::invalid_argument for a bbc outside 0..7, a wrong length or a code
// outside {-1, 0, 1}.
BbcRules bbc_rules_from_particle(int bbc, std::span<const int> codes);
// The inverse: the codes of the active behaviours, concatenated in particle order.
std::vector<int> particle_from_bbc_rules(int bbc, const BbcRules& rules);

// A person's reading of a rule: "IF d_front NEAR AND NOT d_goal NEAR THEN obs";
// an all-zero code reads "NEVER obs (all codes 0: weight 0)".
std::string describe_rule(Behaviour behaviour, const RuleCode& code);
// The rules of a bbc's active behaviours in words, in the order obs, lwall, rwall, goal.
std::vector<std::string> describe_bbc_rules(int bbc, const BbcRules& rules);

// SPEC §4.3 (paper eq. 4): BW = T over j with r_j != 0 of (mu_j if r_j = 1, else 1 - mu_j);
// an all-zero code gives 0.
inline double rule_weight(const RuleCode& code, const std::array<double, kInputCount>& mu,
                          TNorm t) noexcept {
  double w = 1.0;
  bool used = false;
  for (int j = 0; j < kInputCount; ++j) {
    if (code[j] == 0) continue;
    const double term = code[j] > 0 ? mu[j] : 1.0 - mu[j];
    w = used ? t_norm(t, w, term) : term;
    used = true;
  }
  return used ? w : 0.0;
}

}  // namespace psfc::cdb
