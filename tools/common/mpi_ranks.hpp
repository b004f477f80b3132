// What psfc-optimize and psfc-eval share when started by mpirun (built with PSFC_MPI): reading
// the inputs on every rank and agreeing on the outcome, the hidden test hooks, and the
// communication report. See libmpi's headers for the protocol.
#pragma once

#include <charconv>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "exit_status.hpp"
#include "psfc/mpi/distributor.hpp"
#include "psfc/mpi/session.hpp"

namespace psfc::tools {

/// Runs `body` (reading and checking every input) on every rank, then agrees: std::nullopt when
/// every rank succeeded, else the status every rank returns. Rank 0 alone prints the first
/// failing rank's line, once, even when only that rank could not read a file.
inline std::optional<int> agree_on(mpi::Session& session, const Failure& failure) {
  const mpi::Session::Outcome outcome = session.agree(failure.status, failure.text);
  if (outcome.status == 0) return std::nullopt;
  if (session.rank() == 0) std::cerr << outcome.message << std::flush;
  session.barrier();
  return outcome.status;
}

template <class Body>
std::optional<int> read_on_every_rank(mpi::Session& session, std::string_view tool, std::string_view usage,
                                      std::string_view input, Body&& body) {
  return agree_on(session, capture_failure(tool, usage, input, std::forward<Body>(body)));
}

/// Every rank must run the same experiment: rank 0's hash against this rank's (a rank that read
/// other field files would otherwise diverge silently). Status 2 and a line naming the rank when
/// they differ.
inline Failure same_as_rank_0(mpi::Session& session, std::string_view tool, const std::string& what,
                              const std::string& hash) {
  const std::string rank_0 = session.broadcast(hash);
  if (rank_0 == hash) return {};
  std::string line(tool);
  line += ": ";
  line += session.name() + " read " + what + " as " + hash + ", rank 0 as " + rank_0 + " (every rank needs the same files)\n";
  return {2, line};
}

/// The hidden --mpi-test-input RANK:PATH: that rank reads PATH instead (tests of a bad file seen
/// by one rank only).
inline void apply_test_input(const std::string& option, const mpi::Session& session, std::string& path) {
  if (option.empty()) return;
  const auto colon = option.find(':');
  int rank = -1;
  if (colon == std::string::npos || std::from_chars(option.data(), option.data() + colon, rank).ec != std::errc()) {
    throw CLI::ValidationError("--mpi-test-input: expected RANK:PATH, got \"" + option + "\"");
  }
  if (rank == session.rank()) path = option.substr(colon + 1);
}

/// The hidden --mpi-test-fault RANK:BATCH:kill|hang.
inline mpi::TestFault parse_test_fault(const std::string& option) {
  mpi::TestFault fault;
  if (option.empty()) return fault;
  const auto a = option.find(':');
  const auto b = a == std::string::npos ? a : option.find(':', a + 1);
  const std::string kind = b == std::string::npos ? "" : option.substr(b + 1);
  const bool parsed = b != std::string::npos &&
                      std::from_chars(option.data(), option.data() + a, fault.rank).ec == std::errc() &&
                      std::from_chars(option.data() + a + 1, option.data() + b, fault.batch).ec == std::errc() &&
                      (kind == "kill" || kind == "hang");
  if (!parsed) throw CLI::ValidationError("--mpi-test-fault: expected RANK:BATCH:kill|hang, got \"" + option + "\"");
  fault.kind = kind == "kill" ? mpi::TestFault::Kind::kill : mpi::TestFault::Kind::hang;
  return fault;
}

/// The communication per iteration, as --mpi-stats writes it.
inline nlohmann::json stats_json(const mpi::Stats& s, std::size_t iterations, int ranks, int threads) {
  const double n = iterations > 0 ? static_cast<double>(iterations) : 1.0;
  return {{"ranks", ranks},
          {"threads_per_rank", threads},  // 0: all cores
          {"iterations", iterations},
          {"batches", s.batches},
          {"rollouts", s.rollouts},
          {"batch_s", s.batch_s},
          {"rollouts_per_s", s.batch_s > 0 ? static_cast<double>(s.rollouts) / s.batch_s : 0.0},
          {"slowest_rollouts_s", s.slowest_rollouts_s},
          {"mean_rollouts_s", s.mean_rollouts_s},
          {"communication_s", s.communication_s()},
          {"imbalance_s", s.imbalance_s()},
          {"per_iteration",
           {{"bytes_sent", static_cast<double>(s.bytes_sent) / n},
            {"bytes_received", static_cast<double>(s.bytes_received) / n},
            {"batch_us", 1e6 * s.batch_s / n},
            {"communication_us", 1e6 * s.communication_s() / n},
            {"imbalance_us", 1e6 * s.imbalance_s() / n}}}};
}

/// One line for the summary.
inline std::string stats_line(const mpi::Stats& s, std::size_t iterations, int ranks) {
  const double n = iterations > 0 ? static_cast<double>(iterations) : 1.0;
  char text[320];
  std::snprintf(text, sizeof text,
                "mpi: %d ranks; per iteration %.0f bytes sent and %.0f received by rank 0, communication %.0f us of "
                "%.0f us batch time (%.2f %%), imbalance %.0f us",
                ranks, static_cast<double>(s.bytes_sent) / n, static_cast<double>(s.bytes_received) / n,
                1e6 * s.communication_s() / n, 1e6 * s.batch_s / n,
                s.batch_s > 0 ? 100.0 * s.communication_s() / s.batch_s : 0.0, 1e6 * s.imbalance_s() / n);
  return text;
}

}  // namespace psfc::tools
