#pragma once
// The checks of Swarm's constructor on Options against the Problem: std::invalid_argument
// naming the bad field ("pso::Options: refresh_gap must be at least 1"). Reading options from
// JSON (options_json.cpp) checks the ranges of single fields already, at their JSON path; these
// also cover options built in code and what needs the problem.

#include "psfc/pso/options.hpp"
#include "psfc/pso/problem.hpp"

namespace psfc::pso::detail {

void check_options(const Problem& problem, const Options& options);

}  // namespace psfc::pso::detail
