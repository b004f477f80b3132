// The swarm's batches spread over MPI ranks: psfc::eval::PairDistributor over a Session.
//
//   mpi::Session session(argc, argv);
//   auto distributor = std::make_shared<mpi::BatchDistributor>(session);
//   run::RunOptions options;  options.distributor = distributor;
//   run::StagedRun staged(experiment, options);      // on every rank, the same experiment
//   while (!staged.done()) staged.step();            // every rank, in lockstep
//
// The protocol. Every rank builds the same StagedRun from the same experiment (its fields read
// from a shared filesystem or generated from their seeds) and steps it in lockstep; the swarm is
// deterministic, so every rank's swarm asks for the same batch at the same moment. Per batch
// (one call of a stage evaluator, one or two per swarm iteration):
//   1. rank 0 -> each worker, tag 1: a 48-byte header {kind = batch, sequence number, rows,
//      dimension, fields, unreached wanted} and the rows' codes as one byte each (-1/0/1): only
//      the particle codes travel. A worker checks them against its own swarm's batch (a
//      difference is a different binary or experiment, reported, never evaluated). The
//      continuous columns of a stage that tunes behaviour parameters travel rounded the same
//      way, so for them the check is coarse; the workers evaluate their own swarm's exact
//      values, which the lockstep makes equal to rank 0's (tested: same bytes at np 1 and 2). Rank 0
//      waits for these sends to complete before its own rollouts: without cross-memory attach a
//      message beyond the eager size advances only while its sender polls.
//   2. every rank rolls out its share: pair k = row * fields + field goes to rank
//      (row + field) mod N. Over the rows each rank thus gets every field about rows / N times,
//      so a costly field is spread evenly without a cost model, and the split is a function of
//      the batch shape alone: nothing about it travels. Each rank uses its own OpenMP threads
//      (BatchEvaluator::evaluate_pairs, the bits of the local loop).
//   3. each worker -> rank 0, tag 2: its rollout seconds and its pairs' fitness (and unreached
//      counts when wanted) as doubles: only fitness values come back.
//   4. rank 0 assembles the full rows x fields matrix in field order (so every sum downstream
//      is the single-process sum, bit for bit, for any N) and sends it to every worker, tag 3,
//      so that every rank's swarm takes the same step.
// Between batches rank 0 may instead send {kind = stop, status} (its --stop-after, a signal, a
// fault elsewhere): the worker's step() throws Stopped. At the end of the run no message is
// needed: every rank's run is done() after the same step.
//
// Faults: every wait is bounded (Session::wait): a worker that dies or stops answering makes
// rank 0 throw RankLost naming it, or Interrupted when mpirun, noticing a dead rank, sends
// SIGTERM first. The caller then writes the checkpoint it took before the step.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "psfc/eval/batch.hpp"
#include "psfc/mpi/session.hpp"

namespace psfc::mpi {

/// For the fault tests only (psfc-optimize's hidden --mpi-test-fault): `rank` kills itself
/// (SIGKILL) or stops (SIGSTOP, a hang) on receiving batch number `batch` (1-based).
struct TestFault {
  enum class Kind { none, kill, hang };
  Kind kind = Kind::none;
  int rank = -1;
  std::uint64_t batch = 0;
};

/// Rank 0's account of the communication, summed over batches.
struct Stats {
  std::uint64_t batches = 0;         ///< distributor calls
  std::uint64_t rollouts = 0;        ///< (row, field) pairs rolled out, all ranks
  std::uint64_t bytes_sent = 0;      ///< by rank 0 (codes, then results)
  std::uint64_t bytes_received = 0;  ///< by rank 0 (the workers' fitness values)
  double batch_s = 0.0;              ///< rank 0's wall time in the batches [s]
  double slowest_rollouts_s = 0.0;   ///< per batch the slowest rank's rollout time, summed [s]
  double mean_rollouts_s = 0.0;      ///< per batch the ranks' mean rollout time, summed [s]
  /// What distribution costs beyond the slowest rank's rollouts: messages, latency, assembly [s].
  [[nodiscard]] double communication_s() const noexcept { return batch_s - slowest_rollouts_s; }
  /// What the uneven split costs: the slowest rank's rollout time beyond the mean [s].
  [[nodiscard]] double imbalance_s() const noexcept { return slowest_rollouts_s - mean_rollouts_s; }
};

class BatchDistributor final : public eval::PairDistributor {
 public:
  explicit BatchDistributor(Session& session, TestFault fault = {});

  void evaluate(const eval::BatchEvaluator& evaluator, const Eigen::Ref<const Eigen::MatrixXd>& positions,
                std::span<double> values, std::span<int> missed) override;

  /// Rank 0: tells every worker that the run ended with `status`; bounded by the session's
  /// timeout and its signal flag, and never throws (a worker may be gone).
  void stop(int status) noexcept;

  [[nodiscard]] const Stats& stats() const noexcept { return stats_; }

 private:
  void lead(const eval::BatchEvaluator& evaluator, const Eigen::Ref<const Eigen::MatrixXd>& positions,
            std::span<double> values, std::span<int> missed);
  void follow(const eval::BatchEvaluator& evaluator, const Eigen::Ref<const Eigen::MatrixXd>& positions,
              std::span<double> values, std::span<int> missed);
  void assign(std::size_t rows, std::size_t fields);
  double roll_out(const eval::BatchEvaluator& evaluator, const Eigen::Ref<const Eigen::MatrixXd>& positions,
                  const std::vector<std::uint32_t>& pairs, bool want_missed);

  Session& session_;
  TestFault fault_;
  std::uint64_t sequence_ = 0;
  Stats stats_;
  // Buffers kept across batches: a batch allocates only when it is larger than any before.
  std::vector<std::vector<std::uint32_t>> pairs_;  // per rank (a worker fills only its own)
  std::vector<std::uint8_t> control_;              // header + codes
  std::vector<std::vector<double>> received_;      // rank 0: per worker
  std::vector<double> full_;                       // the assembled batch (values, then unreached)
  std::vector<double> share_;                      // a worker's answer
  std::vector<double> own_values_;
  std::vector<int> own_missed_;
  std::vector<MPI_Request> requests_, sends_;
  std::vector<int> peers_;
};

}  // namespace psfc::mpi
