// Which rules of a table a vector of codes sets: the particle of one bbc (SPEC §4.3) or several
// bbcs' particles one after the other, e.g. all eight (100 codes) for a search over the whole
// table at once.
//
//   const cdb::RuleCoding all = cdb::RuleCoding::all();     // 5 + 10 + 10 + 15 + 10 + 15 + 15 + 20
//   std::vector<int> codes = all.encode(cdb::sfcr());       // 100 codes
//   cdb::RuleTable table = all.decode(cdb::sfcr(), codes);  // the same table back
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "psfc/cdb/rule_table.hpp"

namespace psfc::cdb {

class RuleCoding {
 public:
  /// The bbcs in the order their particles follow each other; distinct, each 0..7, at least one
  /// (std::invalid_argument otherwise).
  explicit RuleCoding(std::vector<int> bbcs);
  static RuleCoding single(int bbc) { return RuleCoding({bbc}); }
  static RuleCoding all();  ///< bbc0 ... bbc7
  /// No bbc, no code: a stage that tunes only the behaviours (BehaviourCoding).
  static RuleCoding none();

  [[nodiscard]] const std::vector<int>& bbcs() const noexcept { return bbcs_; }
  [[nodiscard]] bool is_single() const noexcept { return bbcs_.size() == 1; }
  /// Codes in all: the sum of the bbcs' particle lengths.
  [[nodiscard]] std::size_t dimension() const noexcept { return dimension_; }
  [[nodiscard]] bool is_none() const noexcept { return bbcs_.empty(); }
  /// "7" for one bbc, "all" for the eight in order, "none" for none, else the bbcs joined by
  /// "+" ("3+7").
  [[nodiscard]] std::string label() const;

  /// `base` with these bbcs' rules taken from `codes` (each −1, 0 or 1; std::invalid_argument
  /// for a wrong length or code). Those bbcs are marked as not read from a file.
  [[nodiscard]] RuleTable decode(const RuleTable& base, std::span<const int> codes) const;
  /// The codes of these bbcs in `table`.
  [[nodiscard]] std::vector<int> encode(const RuleTable& table) const;

  friend bool operator==(const RuleCoding&, const RuleCoding&) = default;

 private:
  RuleCoding() = default;
  std::vector<int> bbcs_;
  std::size_t dimension_ = 0;
};

}  // namespace psfc::cdb
