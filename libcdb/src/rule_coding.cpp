#include "psfc/cdb/rule_coding.hpp"

#include <stdexcept>

#include "psfc/cdb/rule_codes.hpp"

namespace psfc::cdb {

RuleCoding::RuleCoding(std::vector<int> bbcs) : bbcs_(std::move(bbcs)) {
  if (bbcs_.empty()) throw std::invalid_argument("RuleCoding: at least one bbc");
  bool seen[kBbcCount] = {};
  for (const int bbc : bbcs_) {
    if (bbc < 0 || bbc >= kBbcCount) throw std::invalid_argument("RuleCoding: bbc " + std::to_string(bbc) + " is outside 0..7");
    if (seen[bbc]) throw std::invalid_argument("RuleCoding: bbc " + std::to_string(bbc) + " is listed twice");
    seen[bbc] = true;
    dimension_ += static_cast<std::size_t>(particle_length(bbc));
  }
}

RuleCoding RuleCoding::all() { return RuleCoding({0, 1, 2, 3, 4, 5, 6, 7}); }

RuleCoding RuleCoding::none() { return RuleCoding(); }

std::string RuleCoding::label() const {
  if (bbcs_.empty()) return "none";
  if (*this == all()) return "all";
  std::string out;
  for (const int bbc : bbcs_) {
    if (!out.empty()) out.push_back('+');
    out.append(std::to_string(bbc));
  }
  return out;
}

RuleTable RuleCoding::decode(const RuleTable& base, std::span<const int> codes) const {
  if (codes.size() != dimension_) {
    throw std::invalid_argument("RuleCoding: " + std::to_string(dimension_) + " codes expected for bbcs " + label() +
                                ", got " + std::to_string(codes.size()));
  }
  RuleTable table = base;
  std::size_t next = 0;
  for (const int bbc : bbcs_) {
    const auto length = static_cast<std::size_t>(particle_length(bbc));
    table.bbcs[static_cast<std::size_t>(bbc)] = bbc_rules_from_particle(bbc, codes.subspan(next, length));
    table.from_file[static_cast<std::size_t>(bbc)] = false;
    next += length;
  }
  return table;
}

std::vector<int> RuleCoding::encode(const RuleTable& table) const {
  std::vector<int> codes;
  codes.reserve(dimension_);
  for (const int bbc : bbcs_) {
    const std::vector<int> part = particle_from_bbc_rules(bbc, table.bbcs[static_cast<std::size_t>(bbc)]);
    codes.insert(codes.end(), part.begin(), part.end());
  }
  return codes;
}

}  // namespace psfc::cdb
