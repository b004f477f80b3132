// Pictures of one rollout (psfc-eval --pictures), drawn with cairo: the field with its walls,
// obstacles, start, targets and the trajectory coloured by bbc; and the behaviour weights over
// time (the paper's Fig. 6).
#pragma once

#include <filesystem>
#include <string>

#include "psfc/eval/field.hpp"
#include "psfc/eval/fitness.hpp"
#include "psfc/eval/rollout.hpp"

namespace psfc::tools {

/// Pixel sizes of the two pictures (tests check them).
inline constexpr int kFieldPictureWidth = 860;
inline constexpr int kFieldPictureHeight = 700;
inline constexpr int kWeightsPictureWidth = 960;
inline constexpr int kWeightsPictureHeight = 590;

/// The field, the trajectory coloured by bbc, and a legend; `title` on top. Throws
/// std::runtime_error naming the file when cairo cannot write it.
void draw_field_picture(const eval::Field& field, const eval::Recording& recording,
                        const eval::FitnessTerms& terms, const std::string& title,
                        const std::filesystem::path& png);

/// The four behaviour weights over time, one lane each, over a strip coloured by bbc.
void draw_weights_picture(const eval::Field& field, const eval::Recording& recording,
                          const std::string& title, const std::filesystem::path& png);

}  // namespace psfc::tools
