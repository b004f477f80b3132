#include "psfc/cdb/rule_codes.hpp"

#include <stdexcept>

namespace psfc::cdb {

namespace {
void check_bbc(int bbc) {
  if (bbc < 0 || bbc >= kBbcCount) {
    throw std::invalid_argument("bbc " + std::to_string(bbc) + " is outside 0..7");
  }
}
}  // namespace

int particle_length(int bbc) {
  check_bbc(bbc);
  return kInputCount * active_count(bbc);
}

BbcRules bbc_rules_from_particle(int bbc, std::span<const int> codes) {
  const int length = particle_length(bbc);
  if (static_cast<int>(codes.size()) != length) {
    throw std::invalid_argument("a particle for bbc " + std::to_string(bbc) + " has " +
                                std::to_string(length) + " codes, got " +
                                std::to_string(codes.size()));
  }
  BbcRules rules;
  std::size_t next = 0;
  for (int b = 0; b < kBehaviourCount; ++b) {
    if (!is_active(bbc, static_cast<Behaviour>(b))) continue;
    for (int j = 0; j < kInputCount; ++j, ++next) {
      const int c = codes[next];
      if (c < -1 || c > 1) {
        throw std::invalid_argument("rule code " + std::to_string(c) + " at position " +
                                    std::to_string(next) + " is outside {-1, 0, 1}");
      }
      rules.codes[b][j] = static_cast<std::int8_t>(c);
    }
  }
  return rules;
}

std::vector<int> particle_from_bbc_rules(int bbc, const BbcRules& rules) {
  std::vector<int> out;
  out.reserve(static_cast<std::size_t>(particle_length(bbc)));
  for (int b = 0; b < kBehaviourCount; ++b) {
    if (!is_active(bbc, static_cast<Behaviour>(b))) continue;
    for (int j = 0; j < kInputCount; ++j) out.push_back(rules.codes[b][j]);
  }
  return out;
}

std::string describe_rule(Behaviour behaviour, const RuleCode& code) {
  std::string out;
  for (int j = 0; j < kInputCount; ++j) {
    if (code[j] == 0) continue;
    out += out.empty() ? "IF " : " AND ";
    if (code[j] < 0) out += "NOT ";
    out += kInputNames[j];
    out += j == static_cast<int>(Input::delta_goal) ? " ALIGNED" : " NEAR";
  }
  if (out.empty()) return "NEVER " + std::string(behaviour_name(behaviour)) + " (all codes 0: weight 0)";
  return out + " THEN " + std::string(behaviour_name(behaviour));
}

std::vector<std::string> describe_bbc_rules(int bbc, const BbcRules& rules) {
  std::vector<std::string> words;
  for (int b = 0; b < kBehaviourCount; ++b) {
    const auto behaviour = static_cast<Behaviour>(b);
    if (is_active(bbc, behaviour)) words.push_back(describe_rule(behaviour, rules.codes[static_cast<std::size_t>(b)]));
  }
  return words;
}

}  // namespace psfc::cdb
