// One rule table on many fields over MPI ranks (psfc-eval under mpirun): rank r rolls out the
// fields f with f mod N = r on its own OpenMP threads (the noise keyed by f, as in the single
// process), and sends rank 0 the outcomes only; rank 0 scores them, so it prints and writes
// exactly what one process would.
//
//   std::vector<eval::FieldScore> scores = mpi::evaluate_table(session, worlds, controller, weights, options);
//   if (session.rank() != 0) return 0;   // workers hold no scores
#pragma once

#include <memory>
#include <vector>

#include "psfc/eval/batch.hpp"
#include "psfc/mpi/session.hpp"

namespace psfc::mpi {

/// Every field's score on rank 0 (eval::evaluate_table's, bit for bit); empty on the workers.
[[nodiscard]] std::vector<eval::FieldScore> evaluate_table(Session& session,
                                                           const std::vector<std::shared_ptr<const eval::World>>& worlds,
                                                           const cdb::Controller& controller, const eval::Weights& weights,
                                                           const eval::BatchOptions& options);

}  // namespace psfc::mpi
