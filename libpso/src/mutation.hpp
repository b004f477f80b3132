#pragma once
// Mutation (turbulence) of integer coordinates after the move (Options::mutation_probability,
// Options::mutation_centre): a converged swarm keeps trying single-code changes of the vectors
// it holds, as an evolution strategy's mutation does.

#include "particles.hpp"
#include "psfc/pso/options.hpp"
#include "psfc/pso/problem.hpp"
#include "psfc/pso/random.hpp"
#include "search_box.hpp"

namespace psfc::pso::detail {

/// With `probability`, each integer coordinate of each particle jumps to another value of its
/// range (uniformly: the centre of that value's basin) and its velocity component is zeroed;
/// with MutationCentre::personal_best a particle with a selected coordinate first returns to its
/// personal best's codes. One uniform per integer coordinate, particle by particle, from
/// `random`, so the stream does not depend on how the batch is evaluated. The batch
/// (particles.decoded) is updated with the positions.
void mutate_integer_coordinates(Particles& particles, const Problem& problem, const SearchBox& box,
                                double probability, MutationCentre centre, Random& random) noexcept;

}  // namespace psfc::pso::detail
