// Which of the behaviours' parameters (BehaviourParams::parameter_names()) a vector of numbers
// sets: the continuous part of a candidate that tunes the behaviours, as RuleCoding is the
// integer part that sets rule codes.
//
//   const cdb::BehaviourCoding goal = cdb::BehaviourCoding::select({"goal.*"});  // 12 numbers
//   std::vector<double> x = goal.encode(cdb::BehaviourParams{});                 // the defaults
//   x[0] = 0.6;                                                                  // goal.near_full_m
//   cdb::BehaviourParams p = goal.decode(cdb::BehaviourParams{}, x);             // repaired, valid
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "psfc/cdb/behaviours.hpp"

namespace psfc::cdb {

class BehaviourCoding {
 public:
  /// No parameter: a candidate of rule codes only.
  BehaviourCoding() = default;
  /// Every parameter, in the order of parameter_names().
  static BehaviourCoding all();
  /// The parameters matching any of `patterns`, in the order of parameter_names(). A pattern is
  /// "all", a full name ("goal.near_full_m", "wall.v_mps[4]"), a group ("goal", "wall", "obs"),
  /// or a prefix ending in '*' ("goal.v_*", "wall.omega_radps[*"). Throws std::invalid_argument
  /// naming a pattern that matches nothing, or for no pattern at all.
  static BehaviourCoding select(const std::vector<std::string>& patterns);

  [[nodiscard]] bool empty() const noexcept { return indices_.empty(); }
  [[nodiscard]] std::size_t dimension() const noexcept { return indices_.size(); }
  /// Positions in parameter_names() of the numbers, in order.
  [[nodiscard]] const std::vector<std::size_t>& indices() const noexcept { return indices_; }
  [[nodiscard]] std::vector<std::string> names() const;
  /// parameter_bounds() of the selected numbers: the search box.
  [[nodiscard]] std::vector<std::pair<double, double>> bounds() const;

  /// `base` with the selected numbers taken from `values`, then made valid by
  /// BehaviourParams::repaired (keeps base.t_norm). std::invalid_argument for a wrong length.
  [[nodiscard]] BehaviourParams decode(const BehaviourParams& base, std::span<const double> values) const;
  /// The selected numbers of `params`.
  [[nodiscard]] std::vector<double> encode(const BehaviourParams& params) const;

  friend bool operator==(const BehaviourCoding&, const BehaviourCoding&) = default;

 private:
  std::vector<std::size_t> indices_;
};

}  // namespace psfc::cdb
