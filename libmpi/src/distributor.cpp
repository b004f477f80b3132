#include "psfc/mpi/distributor.hpp"

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <stdexcept>
#include <string>

namespace psfc::mpi {
namespace {

using Clock = std::chrono::steady_clock;

constexpr int kTagControl = 1;  // rank 0 -> worker: a batch's codes, or stop
constexpr int kTagShare = 2;    // worker -> rank 0: its pairs' values
constexpr int kTagFull = 3;     // rank 0 -> worker: the whole batch's values

enum Field : std::size_t { kKind, kSequence, kRows, kDimension, kFields, kWantMissed, kHeaderWords };
constexpr std::int64_t kKindBatch = 1;
constexpr std::int64_t kKindStop = 2;
constexpr std::size_t kHeaderBytes = kHeaderWords * sizeof(std::int64_t);

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

std::int8_t code_byte(double code) { return static_cast<std::int8_t>(std::lround(code)); }

}  // namespace

BatchDistributor::BatchDistributor(Session& session, TestFault fault)
    : session_(session), fault_(fault), pairs_(static_cast<std::size_t>(session.size())),
      received_(static_cast<std::size_t>(session.size())) {}

void BatchDistributor::assign(std::size_t rows, std::size_t fields) {
  const auto ranks = static_cast<std::size_t>(session_.size());
  const auto me = static_cast<std::size_t>(session_.rank());
  for (auto& p : pairs_) p.clear();
  for (std::size_t p = 0; p < rows; ++p) {
    for (std::size_t f = 0; f < fields; ++f) {
      const std::size_t owner = (p + f) % ranks;
      if (me == 0 || owner == me) pairs_[owner].push_back(static_cast<std::uint32_t>(p * fields + f));
    }
  }
}

double BatchDistributor::roll_out(const eval::BatchEvaluator& evaluator, const Eigen::Ref<const Eigen::MatrixXd>& positions,
                                  const std::vector<std::uint32_t>& pairs, bool want_missed) {
  const Clock::time_point started = Clock::now();
  own_values_.resize(pairs.size());
  own_missed_.resize(want_missed ? pairs.size() : 0);
  evaluator.evaluate_pairs(positions, pairs, own_values_, own_missed_);
  return seconds_since(started);
}

void BatchDistributor::evaluate(const eval::BatchEvaluator& evaluator, const Eigen::Ref<const Eigen::MatrixXd>& positions,
                                std::span<double> values, std::span<int> missed) {
  const std::size_t work = static_cast<std::size_t>(positions.rows()) * evaluator.field_count();
  if (work > 0xffffffffULL) throw std::invalid_argument("BatchDistributor: a batch of more than 2^32 rollouts");
  ++sequence_;
  if (session_.rank() == 0) {
    lead(evaluator, positions, values, missed);
  } else {
    follow(evaluator, positions, values, missed);
  }
}

void BatchDistributor::lead(const eval::BatchEvaluator& evaluator, const Eigen::Ref<const Eigen::MatrixXd>& positions,
                            std::span<double> values, std::span<int> missed) {
  const Clock::time_point started = Clock::now();
  const auto rows = static_cast<std::size_t>(positions.rows());
  const auto dimension = static_cast<std::size_t>(positions.cols());
  const std::size_t fields = evaluator.field_count();
  const bool want_missed = !missed.empty();
  const int ranks = session_.size();
  MPI_Comm comm = session_.communicator();
  assign(rows, fields);

  // 1. The codes, to every worker; their answers' receives posted before rank 0 starts its own.
  control_.resize(kHeaderBytes + rows * dimension);
  const std::int64_t header[kHeaderWords] = {kKindBatch, static_cast<std::int64_t>(sequence_), static_cast<std::int64_t>(rows),
                                             static_cast<std::int64_t>(dimension), static_cast<std::int64_t>(fields),
                                             want_missed ? 1 : 0};
  std::memcpy(control_.data(), header, kHeaderBytes);
  for (std::size_t p = 0; p < rows; ++p) {
    for (std::size_t d = 0; d < dimension; ++d) {
      control_[kHeaderBytes + p * dimension + d] = static_cast<std::uint8_t>(code_byte(positions(static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(d))));
    }
  }
  requests_.assign(static_cast<std::size_t>(ranks - 1), MPI_REQUEST_NULL);
  sends_.assign(static_cast<std::size_t>(ranks - 1), MPI_REQUEST_NULL);
  peers_.clear();
  const std::size_t per_pair = want_missed ? 2 : 1;
  for (int w = 1; w < ranks; ++w) {
    auto& in = received_[static_cast<std::size_t>(w)];
    in.resize(1 + per_pair * pairs_[static_cast<std::size_t>(w)].size());
    check(MPI_Irecv(in.data(), static_cast<int>(in.size()), MPI_DOUBLE, w, kTagShare, comm, &requests_[static_cast<std::size_t>(w - 1)]),
          "MPI_Irecv");
    check(MPI_Isend(control_.data(), static_cast<int>(control_.size()), MPI_BYTE, w, kTagControl, comm,
                    &sends_[static_cast<std::size_t>(w - 1)]),
          "MPI_Isend");
    peers_.push_back(w);
    stats_.bytes_sent += control_.size();
    stats_.bytes_received += in.size() * sizeof(double);
  }
  // The codes must have left before rank 0 computes: a message beyond the eager size, copied
  // through shared-memory fragments (no cross-memory attach, as in some containers), advances
  // only while the sender polls, and the workers would otherwise start when rank 0 ends
  // (measured: general.json's batches took 1.9x as long).
  session_.wait(sends_, peers_, "the codes of batch", sequence_);

  // 2. Rank 0's own share, then 3. the workers' shares.
  const double own_s = roll_out(evaluator, positions, pairs_[0], want_missed);
  session_.wait(requests_, peers_, "its share of batch", sequence_);

  // 4. The whole batch, in pair order, to every worker.
  double slowest_s = own_s, sum_s = own_s;
  for (std::size_t i = 0; i < pairs_[0].size(); ++i) {
    values[pairs_[0][i]] = own_values_[i];
    if (want_missed) missed[pairs_[0][i]] = own_missed_[i];
  }
  for (int w = 1; w < ranks; ++w) {
    const auto& in = received_[static_cast<std::size_t>(w)];
    const auto& pairs = pairs_[static_cast<std::size_t>(w)];
    slowest_s = std::max(slowest_s, in[0]);
    sum_s += in[0];
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      values[pairs[i]] = in[1 + i];
      if (want_missed) missed[pairs[i]] = static_cast<int>(in[1 + pairs.size() + i]);
    }
  }
  if (ranks > 1) {
    const std::size_t work = rows * fields;
    full_.resize(per_pair * work);
    std::copy(values.begin(), values.end(), full_.begin());
    if (want_missed) {
      for (std::size_t k = 0; k < work; ++k) full_[work + k] = missed[k];
    }
    requests_.assign(static_cast<std::size_t>(ranks - 1), MPI_REQUEST_NULL);
    peers_.clear();
    for (int w = 1; w < ranks; ++w) {
      check(MPI_Isend(full_.data(), static_cast<int>(full_.size()), MPI_DOUBLE, w, kTagFull, comm,
                      &requests_[static_cast<std::size_t>(w - 1)]),
            "MPI_Isend");
      peers_.push_back(w);
      stats_.bytes_sent += full_.size() * sizeof(double);
    }
    session_.wait(requests_, peers_, "the results of batch", sequence_);
  }
  stats_.batches += 1;
  stats_.rollouts += rows * fields;
  stats_.batch_s += seconds_since(started);
  stats_.slowest_rollouts_s += slowest_s;
  stats_.mean_rollouts_s += sum_s / ranks;
}

void BatchDistributor::follow(const eval::BatchEvaluator& evaluator, const Eigen::Ref<const Eigen::MatrixXd>& positions,
                              std::span<double> values, std::span<int> missed) {
  const auto rows = static_cast<std::size_t>(positions.rows());
  const auto dimension = static_cast<std::size_t>(positions.cols());
  const std::size_t fields = evaluator.field_count();
  const bool want_missed = !missed.empty();
  MPI_Comm comm = session_.communicator();

  // 1. Rank 0's codes (or its stop), no larger than this rank's own batch.
  control_.assign(kHeaderBytes + rows * dimension, 0);
  requests_.assign(1, MPI_REQUEST_NULL);
  peers_.assign(1, 0);
  check(MPI_Irecv(control_.data(), static_cast<int>(control_.size()), MPI_BYTE, 0, kTagControl, comm, requests_.data()),
        "MPI_Irecv");
  session_.wait(requests_, peers_, "the codes of batch", sequence_);
  std::int64_t header[kHeaderWords];
  std::memcpy(header, control_.data(), kHeaderBytes);
  if (header[kKind] == kKindStop) throw Stopped(static_cast<int>(header[kSequence]));
  const bool same_shape = header[kKind] == kKindBatch && header[kSequence] == static_cast<std::int64_t>(sequence_) &&
                          header[kRows] == static_cast<std::int64_t>(rows) &&
                          header[kDimension] == static_cast<std::int64_t>(dimension) &&
                          header[kFields] == static_cast<std::int64_t>(fields) && header[kWantMissed] == (want_missed ? 1 : 0);
  bool same_codes = same_shape;
  for (std::size_t p = 0; same_codes && p < rows; ++p) {
    for (std::size_t d = 0; d < dimension; ++d) {
      same_codes = same_codes && static_cast<std::int8_t>(control_[kHeaderBytes + p * dimension + d]) ==
                                     code_byte(positions(static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(d)));
    }
  }
  if (!same_codes) {
    throw std::runtime_error(session_.name() + ": its batch " + std::to_string(sequence_) +
                             " differs from rank 0's (every rank needs the same binary, experiment and fields)");
  }
  if (fault_.kind != TestFault::Kind::none && fault_.rank == session_.rank() && fault_.batch == sequence_) {
    std::raise(fault_.kind == TestFault::Kind::kill ? SIGKILL : SIGSTOP);
  }

  // 2. This rank's share; 3. its values to rank 0, and 4. the whole batch back.
  assign(rows, fields);
  const auto& mine = pairs_[static_cast<std::size_t>(session_.rank())];
  const double own_s = roll_out(evaluator, positions, mine, want_missed);
  share_.resize(1 + (want_missed ? 2 : 1) * mine.size());
  share_[0] = own_s;
  std::copy(own_values_.begin(), own_values_.end(), share_.begin() + 1);
  for (std::size_t i = 0; i < own_missed_.size(); ++i) share_[1 + mine.size() + i] = own_missed_[i];
  const std::size_t work = rows * fields;
  full_.resize((want_missed ? 2 : 1) * work);
  requests_.assign(2, MPI_REQUEST_NULL);
  peers_.assign(2, 0);
  check(MPI_Isend(share_.data(), static_cast<int>(share_.size()), MPI_DOUBLE, 0, kTagShare, comm, &requests_[0]), "MPI_Isend");
  check(MPI_Irecv(full_.data(), static_cast<int>(full_.size()), MPI_DOUBLE, 0, kTagFull, comm, &requests_[1]), "MPI_Irecv");
  session_.wait(requests_, peers_, "the results of batch", sequence_);
  std::copy(full_.begin(), full_.begin() + static_cast<std::ptrdiff_t>(work), values.begin());
  if (want_missed) {
    for (std::size_t k = 0; k < work; ++k) missed[k] = static_cast<int>(full_[work + k]);
  }
}

void BatchDistributor::stop(int status) noexcept {
  if (session_.rank() != 0 || session_.size() == 1) return;
  try {
    std::int64_t header[kHeaderWords] = {kKindStop, status, 0, 0, 0, 0};
    control_.resize(kHeaderBytes);
    std::memcpy(control_.data(), header, kHeaderBytes);
    requests_.assign(static_cast<std::size_t>(session_.size() - 1), MPI_REQUEST_NULL);
    peers_.clear();
    for (int w = 1; w < session_.size(); ++w) {
      check(MPI_Isend(control_.data(), static_cast<int>(kHeaderBytes), MPI_BYTE, w, kTagControl, session_.communicator(),
                      &requests_[static_cast<std::size_t>(w - 1)]),
            "MPI_Isend");
      peers_.push_back(w);
    }
    session_.wait(requests_, peers_, "the end of the run");
  } catch (...) {
    // A worker that is gone needs no stop.
  }
}

}  // namespace psfc::mpi
