#include "psfc/mpi/session.hpp"

#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iostream>

namespace psfc::mpi {
namespace {

using Clock = std::chrono::steady_clock;

// The environment of the launchers we know: Open MPI's mpirun, PMIx (srun, prterun), MPICH's
// hydra (PMI).
bool launched_by_mpi_launcher() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"}) {
    if (std::getenv(name) != nullptr) return true;
  }
  return false;
}

void check(int rc, const char* what) {
  if (rc == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(rc, text, &length);
  throw std::runtime_error(std::string("MPI: ") + what + ": " + std::string(text, static_cast<std::size_t>(length)));
}

std::string signal_name(int signal) {
  return signal == SIGTERM ? "SIGTERM" : signal == SIGINT ? "SIGINT" : "signal " + std::to_string(signal);
}

}  // namespace

Session::Session(int& argc, char**& argv) {
  if (!launched_by_mpi_launcher()) return;
  int provided = 0;
  check(MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  active_ = true;
  finalize_ = true;
  check(MPI_Comm_dup(MPI_COMM_WORLD, &comm_), "MPI_Comm_dup");
  check(MPI_Comm_set_errhandler(comm_, MPI_ERRORS_RETURN), "MPI_Comm_set_errhandler");
  check(MPI_Comm_rank(comm_, &rank_), "MPI_Comm_rank");
  check(MPI_Comm_size(comm_, &size_), "MPI_Comm_size");
}

Session::~Session() {
  if (!finalize_) return;
  MPI_Comm_free(&comm_);
  MPI_Finalize();
}

std::string Session::name() const { return "rank " + std::to_string(rank_) + " of " + std::to_string(size_); }

void Session::wait(std::vector<MPI_Request>& requests, const std::vector<int>& ranks, const char* what_text,
                   std::uint64_t batch) {
  auto what = [&] { return batch == 0 ? std::string(what_text) : std::string(what_text) + " " + std::to_string(batch); };
  const Clock::time_point deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  const Clock::time_point spin_until = Clock::now() + std::chrono::milliseconds(5);
  for (;;) {
    int first_pending = -2;
    for (std::size_t i = 0; i < requests.size(); ++i) {
      if (requests[i] == MPI_REQUEST_NULL) continue;
      int done = 0;
      const int rc = MPI_Test(&requests[i], &done, MPI_STATUS_IGNORE);
      if (rc != MPI_SUCCESS) {
        const std::string peer = ranks[i] < 0 ? std::string("a rank") : "rank " + std::to_string(ranks[i]);
        throw RankLost(ranks[i], "MPI reported an error talking to " + peer + " (" + what() + ")");
      }
      if (done == 0 && first_pending == -2) first_pending = ranks[i];
    }
    if (first_pending == -2) {
      waiting_for_.store(-1, std::memory_order_relaxed);
      return;
    }
    waiting_for_.store(first_pending < 0 ? -2 : first_pending, std::memory_order_relaxed);
    if (signal_flag != nullptr && *signal_flag != 0) {
      const int signal = *signal_flag;
      std::string pending;
      for (std::size_t i = 0; i < requests.size(); ++i) {
        if (requests[i] == MPI_REQUEST_NULL) continue;
        const std::string peer = ranks[i] < 0 ? std::string("a rank") : "rank " + std::to_string(ranks[i]);
        if (pending.find(peer) == std::string::npos) pending += (pending.empty() ? "" : ", ") + peer;
      }
      throw Interrupted(signal, "interrupted (" + signal_name(signal) + ") while waiting for " + pending + " (" + what() + ")");
    }
    if (Clock::now() > deadline) {
      const std::string peer = first_pending < 0 ? std::string("a rank") : "rank " + std::to_string(first_pending);
      char seconds[32];
      std::snprintf(seconds, sizeof seconds, "%g", timeout_s);
      throw RankLost(first_pending, peer + " did not answer within " + seconds + " s (" + what() +
                                        "; --mpi-timeout sets the limit)");
    }
    // Spinning for the first 5 ms (a reply is often microseconds away, and a large message
    // copied through shared-memory fragments advances only while both ranks poll), then polling
    // with pauses: the ranks' OpenMP threads may share these cores.
    if (Clock::now() > spin_until) {
      const timespec pause{0, 20'000};
      nanosleep(&pause, nullptr);
    }
  }
}

Session::Outcome Session::agree(int status, const std::string& message) {
  Outcome out;
  if (!active_) {
    if (status != 0) out = {status, 0, message};
    return out;
  }
  int mine = status != 0 ? rank_ : size_;
  int lowest = size_;
  std::vector<MPI_Request> request(1, MPI_REQUEST_NULL);
  check(MPI_Iallreduce(&mine, &lowest, 1, MPI_INT, MPI_MIN, comm_, request.data()), "MPI_Iallreduce");
  wait(request, {-1}, "agreeing on the inputs");
  if (lowest == size_) return out;
  long long head[2] = {status, static_cast<long long>(message.size())};
  check(MPI_Ibcast(head, 2, MPI_LONG_LONG, lowest, comm_, request.data()), "MPI_Ibcast");
  wait(request, {lowest}, "the failing rank's message");
  std::string text = rank_ == lowest ? message : std::string(static_cast<std::size_t>(head[1]), '\0');
  if (!text.empty()) {
    check(MPI_Ibcast(text.data(), static_cast<int>(text.size()), MPI_CHAR, lowest, comm_, request.data()), "MPI_Ibcast");
    wait(request, {lowest}, "the failing rank's message");
  }
  out.status = static_cast<int>(head[0]);
  out.rank = lowest;
  out.message = std::move(text);
  return out;
}

std::string Session::broadcast(const std::string& text) {
  if (!active_ || size_ == 1) return text;
  long long length = static_cast<long long>(text.size());
  std::vector<MPI_Request> request(1, MPI_REQUEST_NULL);
  check(MPI_Ibcast(&length, 1, MPI_LONG_LONG, 0, comm_, request.data()), "MPI_Ibcast");
  wait(request, {0}, "rank 0's broadcast");
  std::string out = rank_ == 0 ? text : std::string(static_cast<std::size_t>(length), '\0');
  if (!out.empty()) {
    check(MPI_Ibcast(out.data(), static_cast<int>(out.size()), MPI_CHAR, 0, comm_, request.data()), "MPI_Ibcast");
    wait(request, {0}, "rank 0's broadcast");
  }
  return out;
}

void Session::barrier() {
  if (!active_ || size_ == 1) return;
  std::vector<MPI_Request> request(1, MPI_REQUEST_NULL);
  check(MPI_Ibarrier(comm_, request.data()), "MPI_Ibarrier");
  wait(request, {-1}, "the other ranks");
}

void Session::abandon(int status) {
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  std::_Exit(status);
}

}  // namespace psfc::mpi
