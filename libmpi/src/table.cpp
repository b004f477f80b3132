#include "psfc/mpi/table.hpp"

#include <cstring>
#include <stdexcept>
#include <type_traits>

namespace psfc::mpi {
namespace {

constexpr int kTagOutcomes = 4;  // worker -> rank 0: its fields' rollout outcomes

static_assert(std::is_trivially_copyable_v<eval::RolloutOutcome>, "outcomes travel as bytes");

std::vector<std::size_t> share(std::size_t fields, int rank, int ranks) {
  std::vector<std::size_t> out;
  for (std::size_t f = static_cast<std::size_t>(rank); f < fields; f += static_cast<std::size_t>(ranks)) out.push_back(f);
  return out;
}

}  // namespace

std::vector<eval::FieldScore> evaluate_table(Session& session, const std::vector<std::shared_ptr<const eval::World>>& worlds,
                                             const cdb::Controller& controller, const eval::Weights& weights,
                                             const eval::BatchOptions& options) {
  const int ranks = session.size();
  if (ranks == 1) return eval::evaluate_table(worlds, controller, weights, options);
  const std::vector<std::size_t> mine = share(worlds.size(), session.rank(), ranks);
  std::vector<eval::FieldScore> scores = eval::evaluate_table(worlds, controller, weights, options, mine);
  std::vector<MPI_Request> requests;
  std::vector<int> peers;
  if (session.rank() != 0) {
    std::vector<eval::RolloutOutcome> outcomes;
    for (const std::size_t f : mine) outcomes.push_back(scores[f].outcome);
    requests.assign(1, MPI_REQUEST_NULL);
    peers.assign(1, 0);
    if (MPI_Isend(outcomes.data(), static_cast<int>(outcomes.size() * sizeof(eval::RolloutOutcome)), MPI_BYTE, 0,
                  kTagOutcomes, session.communicator(), requests.data()) != MPI_SUCCESS) {
      throw std::runtime_error("MPI: MPI_Isend failed");
    }
    session.wait(requests, peers, "sending its fields' outcomes");
    return {};
  }
  std::vector<std::vector<eval::RolloutOutcome>> received(static_cast<std::size_t>(ranks));
  requests.assign(static_cast<std::size_t>(ranks - 1), MPI_REQUEST_NULL);
  for (int w = 1; w < ranks; ++w) {
    auto& in = received[static_cast<std::size_t>(w)];
    in.resize(share(worlds.size(), w, ranks).size());
    if (MPI_Irecv(in.data(), static_cast<int>(in.size() * sizeof(eval::RolloutOutcome)), MPI_BYTE, w, kTagOutcomes,
                  session.communicator(), &requests[static_cast<std::size_t>(w - 1)]) != MPI_SUCCESS) {
      throw std::runtime_error("MPI: MPI_Irecv failed");
    }
    peers.push_back(w);
  }
  session.wait(requests, peers, "its fields' outcomes");
  for (int w = 1; w < ranks; ++w) {
    const std::vector<std::size_t> theirs = share(worlds.size(), w, ranks);
    for (std::size_t i = 0; i < theirs.size(); ++i) {
      scores[theirs[i]] = eval::field_score(*worlds[theirs[i]], received[static_cast<std::size_t>(w)][i], weights);
    }
  }
  return scores;
}

}  // namespace psfc::mpi
