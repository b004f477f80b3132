#pragma once
// Export of the behaviours to fuzzylite's FLL text, so fuzzylite users can open, plot and run
// them (fl::FllImporter().fromString(text) gives an Engine with the same outputs).

#include <string>

#include "psfc/cdb/behaviours.hpp"

namespace psfc::cdb {

// One behaviour as an FLL Engine: its InputVariables with Trapezoid/Triangle terms (shoulders as
// Trapezoids with infinite vertices), OutputVariables v and omega with one Constant term per
// rule, WeightedAverage TakagiSugeno defuzzifiers (default 0 when no rule fires, as libcdb), and
// one RuleBlock with the given conjunction (Minimum or AlgebraicProduct). Numbers are written
// in their shortest round-trip form, so the engine reproduces libcdb exactly.
std::string to_fll(const BehaviourParams& params, Behaviour behaviour, TNorm conjunction);
// The same with params.t_norm.
std::string to_fll(const BehaviourParams& params, Behaviour behaviour);

}  // namespace psfc::cdb
