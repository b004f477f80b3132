// One process's place in an MPI run of a psfc tool, and the few collective steps the tools need
// beyond the batch (distributor.hpp): agreeing on an outcome, and leaving when a peer is gone.
//
//   psfc::mpi::Session session(argc, argv);        // MPI only when started by mpirun
//   auto outcome = session.agree(status, message);  // every rank: the first failing rank's
//   if (outcome.status != 0) { if (session.rank() == 0) print(outcome.message); return outcome.status; }
//
// Why MPI is initialised only under a launcher (mpirun sets OMPI_COMM_WORLD_SIZE, PMIx
// PMIX_RANK): a binary started by hand must behave exactly as one built without MPI, with no
// singleton start-up and no MPI messages.
//
// Why nothing here blocks: every wait polls non-blocking requests (MPI_Test) against a deadline
// (timeout_s) and a signal flag, on a communicator with MPI_ERRORS_RETURN, so a dead or stopped
// rank ends the run with a line naming it instead of a hang. A rank that met a fault leaves with
// abandon() (no MPI_Finalize, which would wait for the dead); mpirun then ends the others.
#pragma once

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <mpi.h>

namespace psfc::mpi {

/// A rank did not answer within the timeout (or MPI reported an error talking to it).
struct RankLost : std::runtime_error {
  RankLost(int rank, const std::string& what) : std::runtime_error(what), rank(rank) {}
  int rank;  ///< the rank that did not answer
};
/// A signal arrived while this rank waited for others.
struct Interrupted : std::runtime_error {
  Interrupted(int signal, const std::string& what) : std::runtime_error(what), signal(signal) {}
  int signal;
};
/// A worker: rank 0 ended the run between two batches (its --stop-after, a signal, or the end).
struct Stopped : std::runtime_error {
  explicit Stopped(int status) : std::runtime_error("rank 0 ended the run"), status(status) {}
  int status;  ///< rank 0's exit status
};

class Session {
 public:
  /// Initialises MPI (MPI_THREAD_FUNNELED: only the main thread talks, OpenMP threads compute)
  /// when started by an MPI launcher; otherwise a session of one rank without MPI.
  Session(int& argc, char**& argv);
  ~Session();  ///< MPI_Finalize, unless abandon() was called
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  /// True when running under an MPI launcher (even with one rank).
  [[nodiscard]] bool active() const noexcept { return active_; }
  [[nodiscard]] int rank() const noexcept { return rank_; }
  [[nodiscard]] int size() const noexcept { return size_; }

  /// How long a rank waits for another before naming it lost [s].
  double timeout_s = 120.0;
  /// Checked while waiting: a nonzero value ends the wait with Interrupted.
  const volatile std::sig_atomic_t* signal_flag = nullptr;

  struct Outcome {
    int status = 0;        ///< the first failing rank's status (0: every rank succeeded)
    int rank = -1;         ///< that rank (-1: none)
    std::string message;   ///< its one-line message
  };
  /// Collective: every rank gives its status and message and gets back the lowest failing
  /// rank's, so a bad file that only one rank can read ends every rank with the same status
  /// and rank 0 prints the line once.
  Outcome agree(int status, const std::string& message);
  /// Collective: rank 0's `text` on every rank (e.g. the experiment's hash, to compare).
  std::string broadcast(const std::string& text);
  /// Collective: every rank waits for the others (after rank 0 printed, so that a worker's
  /// exit does not make mpirun end rank 0 before its line is out).
  void barrier();

  /// Waits for `requests`, polling; `ranks[i]` is the peer of request i, named in the error
  /// ("what" says what was awaited). Throws RankLost after timeout_s, Interrupted on a signal.
  /// `batch` (when not 0) is appended to `what` ("its share of batch 6"), only when a message is
  /// made: waiting allocates nothing.
  void wait(std::vector<MPI_Request>& requests, const std::vector<int>& ranks, const char* what,
            std::uint64_t batch = 0);

  /// The first rank the current wait() still waits for (-1: none, -2: a collective): readable
  /// from another thread, so a signal watcher can name the rank that a dead peer left waiting.
  [[nodiscard]] int waiting_for() const noexcept { return waiting_for_.load(std::memory_order_relaxed); }

  /// Leaves without MPI_Finalize (a peer may be dead): flushes stdout and stderr and ends the
  /// process with `status`.
  [[noreturn]] void abandon(int status);

  /// "rank 1 of 3" (for messages).
  [[nodiscard]] std::string name() const;
  /// The communicator (a duplicate of MPI_COMM_WORLD with MPI_ERRORS_RETURN).
  [[nodiscard]] MPI_Comm communicator() const noexcept { return comm_; }

 private:
  bool active_ = false;
  bool finalize_ = false;
  int rank_ = 0;
  int size_ = 1;
  MPI_Comm comm_ = MPI_COMM_NULL;
  std::atomic<int> waiting_for_{-1};
};

}  // namespace psfc::mpi
