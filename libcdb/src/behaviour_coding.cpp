#include "psfc/cdb/behaviour_coding.hpp"

#include <stdexcept>

namespace psfc::cdb {

namespace {

bool matches(const std::string& pattern, const std::string& name) {
  if (pattern == "all" || pattern == name) return true;
  if (pattern.find('.') == std::string::npos && pattern.find('*') == std::string::npos) {
    return name.rfind(pattern + ".", 0) == 0;  // a group
  }
  if (!pattern.empty() && pattern.back() == '*') {
    return name.rfind(pattern.substr(0, pattern.size() - 1), 0) == 0;
  }
  return false;
}

}  // namespace

BehaviourCoding BehaviourCoding::all() { return select({"all"}); }

BehaviourCoding BehaviourCoding::select(const std::vector<std::string>& patterns) {
  if (patterns.empty()) throw std::invalid_argument("behaviour parameters: no pattern given (\"all\", a group, a name or a prefix*)");
  const std::vector<std::string> names = BehaviourParams::parameter_names();
  BehaviourCoding out;
  for (const std::string& pattern : patterns) {
    bool any = false;
    for (const std::string& name : names) any = any || matches(pattern, name);
    if (!any) {
      throw std::invalid_argument("behaviour parameters: \"" + pattern +
                                  "\" matches no parameter (expected \"all\", goal, wall, obs, a name such as "
                                  "goal.near_full_m or a prefix such as goal.v_*)");
    }
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    for (const std::string& pattern : patterns) {
      if (matches(pattern, names[i])) {
        out.indices_.push_back(i);
        break;
      }
    }
  }
  return out;
}

std::vector<std::string> BehaviourCoding::names() const {
  const std::vector<std::string> all_names = BehaviourParams::parameter_names();
  std::vector<std::string> out;
  for (std::size_t i : indices_) out.push_back(all_names[i]);
  return out;
}

std::vector<std::pair<double, double>> BehaviourCoding::bounds() const {
  const auto all_bounds = BehaviourParams::parameter_bounds();
  std::vector<std::pair<double, double>> out;
  for (std::size_t i : indices_) out.push_back(all_bounds[i]);
  return out;
}

BehaviourParams BehaviourCoding::decode(const BehaviourParams& base, std::span<const double> values) const {
  if (values.size() != indices_.size()) {
    throw std::invalid_argument("behaviour parameters: expected " + std::to_string(indices_.size()) +
                                " numbers, got " + std::to_string(values.size()));
  }
  std::vector<double> full = base.to_vector();
  for (std::size_t k = 0; k < indices_.size(); ++k) full[indices_[k]] = values[k];
  return BehaviourParams::repaired(full, base.t_norm);
}

std::vector<double> BehaviourCoding::encode(const BehaviourParams& params) const {
  const std::vector<double> full = params.to_vector();
  std::vector<double> out;
  for (std::size_t i : indices_) out.push_back(full[i]);
  return out;
}

}  // namespace psfc::cdb
