#pragma once
// The swarm as a steppable value: construct, step() one synchronous iteration (move, then one
// batch evaluation), or run() to the end; save the whole state as JSON and resume it bit for bit.

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "psfc/io/input_error.hpp"
#include "psfc/pso/options.hpp"
#include "psfc/pso/problem.hpp"
#include "psfc/pso/random.hpp"
#include "psfc/pso/record.hpp"

namespace psfc::pso {

/// The best point found so far.
struct Best {
  Eigen::VectorXd position;  ///< decoded position (problem units, integers exact)
  double fitness = 0.0;      ///< its fitness (+inf before the first evaluation)
};

class Swarm {
 public:
  /// Validates both (std::invalid_argument naming the bad field) and places the particles:
  /// `initial_positions` first, the rest uniform in the box, all drawn from `options.seed`.
  Swarm(Problem problem, Options options);

  /// Rebuilds a swarm saved by state_json(); it continues bit-identically when `problem` and
  /// `options` are the ones it was saved with. Throws io::InputError at the first malformed or
  /// inconsistent value: `file` names the source, and the error's JSON path is `pointer` (where
  /// the state sits in that file, e.g. "/swarm" in a checkpoint) followed by the value's path
  /// in the state ("ck.json: /swarm/velocities/3/7: expected a number ...").
  static Swarm from_state(Problem problem, Options options, const nlohmann::json& state,
                          const std::string& file = "swarm state", const std::string& pointer = "");

  /// One iteration: move every particle (except in the first iteration), evaluate the batch,
  /// update the bests and the links, append a record, and check the stopping criteria.
  /// Throws std::logic_error when done().
  const IterationRecord& step();

  /// Steps until a stopping criterion or `observer` ends the run. Throws std::invalid_argument
  /// if nothing could end it (no criterion and no observer, or a cached integer problem with
  /// only an evaluation budget or target, which a converged swarm may never reach).
  Result run(const Observer& observer = {});

  bool done() const noexcept { return stop_reason_ != StopReason::running; }
  StopReason stop_reason() const noexcept { return stop_reason_; }
  const Best& best() const noexcept { return best_; }
  Result result() const;
  const std::vector<IterationRecord>& records() const noexcept { return records_; }
  std::size_t iteration() const noexcept { return iteration_; }
  std::size_t evaluations() const noexcept { return evaluations_; }
  std::size_t cache_hits() const noexcept { return cache_hits_; }
  const Problem& problem() const noexcept { return problem_; }
  const Options& options() const noexcept { return options_; }

  /// Everything needed to continue: positions, velocities, personal bests and their fitness,
  /// the best, the informant links (`links[j]`: the particles j informs), both generators'
  /// states (`random`, `coefficient_random`), counters, the stall counter, the cache, the record
  /// history and the inertia horizon K; for comprehensive_learning also the exemplars
  /// (`exemplars[i][d]`: the particle whose personal best dimension d of i learns from) and each
  /// particle's learning stall counter; with local search its two flags (`local_search`:
  /// `descending`, `best_polished`). Non-finite numbers are written as the strings "inf",
  /// "-inf", "nan".
  nlohmann::json state_json() const;

 private:
  void move_particles();
  template <VelocityRule kRule, BoundHandling kBounds, bool kWide = false>
  void move_with(double w);
  template <VelocityRule kRule, BoundHandling kBounds>
  void move_with_avx2(double w);  // x86-64 only: move_with compiled for AVX2
  template <VelocityRule kRule, BoundHandling kBounds>
  void dispatch_move(double w);
  void mutate_integer_coordinates() noexcept;
  bool local_search_due() const noexcept;
  void local_search_step();
  std::size_t evaluate_rows(const Eigen::MatrixXd& candidates, std::size_t count, Eigen::VectorXd& fitness,
                            std::vector<char>& evaluated, std::vector<std::ptrdiff_t>& batch_row);
  std::size_t evaluate_cached(const Eigen::MatrixXd& candidates, std::size_t count, Eigen::VectorXd& fitness,
                              std::vector<char>& evaluated, std::vector<std::ptrdiff_t>& batch_row);
  void evaluate_batch();
  void update_bests();
  void draw_adaptive_links();
  void draw_exemplars(std::size_t particle, Random& random) noexcept;
  void update_exemplar_offsets() noexcept;
  void add_link(std::size_t from, std::size_t to) noexcept;
  void compute_local_bests();
  double inertia_weight(std::size_t k) const noexcept;
  void check_stopping();
  double elapsed_s() const;
  double diversity() noexcept;

  Problem problem_;
  Options options_;
  std::size_t size_ = 0;       // particles
  std::size_t dimension_ = 0;  // columns
  bool use_cache_ = false;

  // Internal box: integer dimensions span [lower − 0.5, upper + 0.5] (SPEC §5).
  Eigen::VectorXd lower_, upper_, range_, velocity_limit_;
  double range_norm_ = 0.0;  // |range_|, the diversity's scale
  std::vector<char> is_integer_;

  // Particle-major (one contiguous row per particle), size_ × dimension_, internal coordinates.
  using ParticleMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  ParticleMatrix positions_, velocities_, personal_best_;
  Eigen::VectorXd personal_best_fitness_;
  Eigen::MatrixXd decoded_;   // this iteration's decoded positions
  Eigen::VectorXd fitness_;   // this iteration's fitness per particle
  std::vector<char> evaluated_;
  Eigen::MatrixXd batch_;        // distinct uncached rows (cache only)
  Eigen::VectorXd batch_fitness_;
  std::vector<std::ptrdiff_t> batch_row_;  // particle -> row of batch_, -1 cache hit, -2 cut
  std::vector<std::int64_t> key_;
  std::map<std::vector<std::int64_t>, double> cache_;
  double space_size_ = 0.0;  // points of an all-integer space (inf when huge)

  // Local search (Options::local_search_stall): the best's one-coordinate neighbours and their
  // fitness; `descending_`: the last iteration was a local search that improved the best;
  // `best_polished_`: no neighbour of the current best is better.
  Eigen::MatrixXd neighbours_;
  Eigen::VectorXd neighbour_fitness_;
  std::vector<char> neighbour_evaluated_;
  std::vector<std::ptrdiff_t> neighbour_row_;
  bool descending_ = false, best_polished_ = false;

  std::size_t link_capacity_ = 0;       // most particles one particle informs
  std::vector<std::size_t> links_;      // j informs links_[j * capacity + k], k < link_count_[j]
  std::vector<std::size_t> link_count_;
  std::vector<std::size_t> local_best_;
  Eigen::VectorXd centroid_, direction_;  // scratch

  // comprehensive_learning (CLPSO): exemplar_[i * dimension_ + d] is the particle whose personal
  // best dimension d of particle i learns from; learning_stall_[i] counts iterations without a
  // better personal best of i; learning_probability_[i] is Pc_i.
  std::vector<std::uint32_t> exemplar_;
  std::vector<std::size_t> exemplar_offset_;  // exemplar_[k] · dimension_ + k mod dimension_
  std::vector<std::size_t> learning_stall_;
  std::vector<double> learning_probability_;

  double cognitive_ = 0.0, social_ = 0.0;
  std::size_t inertia_horizon_ = 0;  // K of the linear and sigmoid schedules
  double last_inertia_ = 0.0;

  Random random_;  // positions, links, exemplars, normals, bound redraws
  // Two xoshiro256** lanes for the velocity rules' random coefficients (src/lane_random.hpp):
  // lane k's words are [4k, 4k + 4).
  std::array<std::uint64_t, 8> coefficient_words_{};
  Best best_;
  Eigen::VectorXd best_internal_;
  std::size_t iteration_ = 0, evaluations_ = 0, cache_hits_ = 0, stall_ = 0;
  std::vector<IterationRecord> records_;
  StopReason stop_reason_ = StopReason::running;
  double elapsed_before_s_ = 0.0;
  std::chrono::steady_clock::time_point started_;
};

}  // namespace psfc::pso
