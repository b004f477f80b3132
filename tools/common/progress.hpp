// The progress display of psfc-optimize: a one-line bar redrawn in place on a terminal, plain
// lines (at most one a second, and the last of each stage) when stderr is a file or a pipe.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string>

namespace psfc::tools {

struct ProgressState {
  std::size_t stage = 0;             ///< 0-based stage index
  std::size_t stage_count = 1;       ///< stages in the run
  std::string bbcs;                  ///< bbcs being optimised ("7", "all")
  std::size_t iteration = 0;         ///< iterations done in this stage
  std::size_t iterations = 0;        ///< iteration limit of this stage
  double best = 0.0;                 ///< best objective so far
  double evaluations_per_s = 0.0;    ///< distinct evaluations per second in this stage
  double seconds_left = 0.0;         ///< estimate for the whole run [s]
};

class Progress {
 public:
  /// `enabled` false: prints nothing. `terminal` true: the redrawn bar.
  Progress(bool enabled, bool terminal) : enabled_(enabled), terminal_(terminal) {}

  void update(const ProgressState& s, bool last_of_stage) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    if (!terminal_ && !last_of_stage && s.iteration != 1 && now - last_line_ < std::chrono::seconds(1)) return;
    last_line_ = now;
    char line[256];
    std::snprintf(line, sizeof line, "stage %zu/%zu bbc%s %4zu/%-4zu best %.6f  %7.0f eval/s  left %s",
                  s.stage + 1, s.stage_count, s.bbcs.c_str(), s.iteration, s.iterations, s.best,
                  s.evaluations_per_s, clock(s.seconds_left).c_str());
    if (terminal_) {
      const int width = 24;
      const int filled = s.iterations ? static_cast<int>(width * s.iteration / s.iterations) : width;
      std::string bar(static_cast<std::size_t>(filled), '#');
      bar.resize(width, '.');
      std::fprintf(stderr, "\r[%s] %s\033[K", bar.c_str(), line);
      if (last_of_stage) std::fputc('\n', stderr);
    } else {
      std::fprintf(stderr, "psfc-optimize: %s\n", line);
    }
    std::fflush(stderr);
  }
  /// Ends a half-drawn bar (on interruption).
  void break_line() {
    if (enabled_ && terminal_) std::fputc('\n', stderr);
  }

  static std::string clock(double seconds) {
    if (!(seconds >= 0.0) || seconds > 359999.0) return "--:--";
    const long s = static_cast<long>(seconds + 0.5);
    char text[32];
    if (s >= 3600) std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
    else std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
    return text;
  }

 private:
  bool enabled_;
  bool terminal_;
  std::chrono::steady_clock::time_point last_line_{};
};

}  // namespace psfc::tools
