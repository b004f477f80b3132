// The picture psfc-fields draw makes of a field: the field as psfc-eval draws it, the planner's
// path leg by leg with the band the robot's body sweeps along it, and the plan's numbers.
#pragma once

#include <filesystem>

#include "psfc/eval/field.hpp"
#include "psfc/eval/planner.hpp"

namespace psfc::tools {

/// Pixel size of the picture (the size of psfc-eval's field picture).
inline constexpr int kPlanPictureWidth = 860;
inline constexpr int kPlanPictureHeight = 700;

/// `plan` made with keep_paths. Throws std::runtime_error naming the file when cairo cannot write it.
void draw_plan_picture(const eval::Field& field, const eval::PlanResult& plan, const std::filesystem::path& png);

}  // namespace psfc::tools
