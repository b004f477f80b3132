// Issue 7, nothing lost: psfc-optimize killed with SIGKILL at random moments leaves every output
// either the old complete file or the new complete one (outputs are replaced atomically), also
// while it writes the checkpoint of a SIGINT. The only other files allowed are the atomic
// writer's temporaries, "<output>.tmp.<pid>.<n>" (psfc::io::write_file_atomically, psfc/io/atomic_file.hpp).
//
// The kill delays come from a seeded generator and are spread over the whole run, final
// writes included (up to 1.2 times the duration of an uninterrupted run, measured first).
// Nothing here asserts a duration.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <poll.h>
#include <sys/inotify.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "run_tool.hpp"

extern char** environ;

namespace fs = std::filesystem;
using psfc::test::fresh_dir;
using psfc::test::slurp;
using psfc::test::write_text;
using Clock = std::chrono::steady_clock;

namespace {

const fs::path kFields = fs::path(PSFC_SOURCE_DIR) / "experiments" / "fields";
constexpr int kKills = 24;

// bbc7 on two fields, about a second of work on one thread (0.75 s for 70 iterations here).
void write_experiment(const fs::path& dir) {
  write_text(dir / "experiment.json",
             R"({"format": "psfc-experiment", "version": 1, "name": "kill", "bbc": 7, "fields": [")" +
                 (kFields / "field04.json").string() + R"(", ")" + (kFields / "field10.json").string() +
                 R"("], "weights": {"c1": 1, "c2": 1, "c3": 2, "c4": 2}, "swarm": {"swarm_size": 10, "max_iterations": 110, "cache": false},
                 "seed": 3, "output": {"table": "unused.json", "log": "unused.csv"}})");
}

// Starts psfc-optimize with `arguments`, output to /dev/null.
pid_t start(const std::vector<std::string>& arguments) {
  std::vector<std::string> args = {PSFC_OPTIMIZE_EXE};
  args.insert(args.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, args[0].c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  REQUIRE(rc == 0);
  return pid;
}

int wait_for(pid_t pid) {
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  return status;
}

// Runs to the end; returns its duration (to spread the kills over, not to assert).
double run_complete(const std::vector<std::string>& arguments, int expected_exit) {
  const Clock::time_point t0 = Clock::now();
  const int status = wait_for(start(arguments));
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == expected_exit);
  return std::chrono::duration<double>(Clock::now() - t0).count();
}


// A checkpoint without its elapsed times (the swarm's and the run's), which differ between runs.
nlohmann::json without_elapsed(nlohmann::json j) {
  if (j.is_object()) {
    j.erase("elapsed_s");
    for (auto& item : j.items()) item.value() = without_elapsed(item.value());
  } else if (j.is_array()) {
    for (auto& e : j) e = without_elapsed(e);
  }
  return j;
}

bool parses(const std::string& text) { return nlohmann::json::accept(text); }

enum class State { old_file, new_file, absent };

struct Tally {
  int old_file = 0, new_file = 0, absent = 0, temporaries = 0;
  void add(State s) { (s == State::old_file ? old_file : s == State::new_file ? new_file : absent)++; }
};

// True when `name` is `output` + ".tmp.<digits>.<digits>", the atomic writer's temporary name.
bool is_temporary_of(const std::string& name, const std::string& output) {
  const std::string prefix = output + ".tmp.";
  if (name.rfind(prefix, 0) != 0) return false;
  const std::string rest = name.substr(prefix.size());
  const std::size_t dot = rest.find('.');
  const auto digits = [](const std::string& t) {
    return !t.empty() && std::all_of(t.begin(), t.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
  };
  return dot != std::string::npos && digits(rest.substr(0, dot)) && digits(rest.substr(dot + 1));
}

// Every file in `dir` other than `outputs` must be one of their atomic-write temporaries;
// removes them and returns the outputs that had one (the writes the kill interrupted).
std::set<std::string> temporaries(const fs::path& dir, const std::vector<std::string>& outputs) {
  std::set<std::string> interrupted;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (std::find(outputs.begin(), outputs.end(), name) != outputs.end()) continue;
    bool temporary = false;
    for (const std::string& o : outputs) {
      if (is_temporary_of(name, o)) {
        temporary = true;
        interrupted.insert(o);
      }
    }
    INFO("stray file " << name);
    CHECK(temporary);
    fs::remove(entry.path());
  }
  return interrupted;
}

void reset(const fs::path& dir, const std::vector<std::pair<fs::path, std::string>>& files) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& [path, text] : files) write_text(path, text);
}

}  // namespace

TEST_CASE("SIGKILL at random moments leaves every output old-complete or new-complete", "[kill]") {
  const fs::path dir = fresh_dir("kill-outputs");
  write_experiment(dir);
  const std::string experiment = (dir / "experiment.json").string();
  // The old complete outputs (another seed) and the new complete ones (an uninterrupted run).
  (void)run_complete({experiment, "-q", "--threads", "1", "--seed", "99", "--output", (dir / "old" / "table.json").string(),
                      "--log", (dir / "old" / "log.csv").string()}, 0);
  const double run_s = run_complete({experiment, "-q", "--threads", "1", "--output", (dir / "new" / "table.json").string(),
                                     "--log", (dir / "new" / "log.csv").string()}, 0);
  const std::string old_table = slurp(dir / "old" / "table.json"), old_log = slurp(dir / "old" / "log.csv");
  const std::string new_table = slurp(dir / "new" / "table.json"), new_log = slurp(dir / "new" / "log.csv");
  REQUIRE(old_table != new_table);
  REQUIRE(old_log != new_log);

  const fs::path out = dir / "out";
  std::mt19937_64 random(20261212);
  std::uniform_real_distribution<double> delay_s(0.0, 1.2 * run_s);
  Tally table, log;
  int finished = 0, temps = 0;
  for (int k = 0; k < kKills; ++k) {
    reset(out, {{out / "table.json", old_table}, {out / "log.csv", old_log}});
    const double delay = delay_s(random);
    INFO("kill " << k << " after " << delay << " s (an uninterrupted run took " << run_s << " s)");
    const pid_t pid = start({experiment, "-q", "--threads", "1", "--output", (out / "table.json").string(), "--log",
                             (out / "log.csv").string()});
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    kill(pid, SIGKILL);
    const int status = wait_for(pid);
    if (WIFEXITED(status)) {
      CHECK(WEXITSTATUS(status) == 0);
      ++finished;
    }

    const std::string t = slurp(out / "table.json");
    const bool table_old = t == old_table;
    const bool table_new = !table_old && parses(t) && t == new_table;
    CHECK((table_old || table_new));
    table.add(table_old ? State::old_file : State::new_file);
    const std::string l = slurp(out / "log.csv");
    CHECK((l == old_log || l == new_log));
    log.add(l == old_log ? State::old_file : State::new_file);
    // The table is written before the log: a new log implies a new table.
    if (l == new_log) CHECK(table_new);
    temps += static_cast<int>(temporaries(out, {"table.json", "log.csv"}).size());
  }
  std::printf("SIGKILL x%d over %.2f s runs: table old %d / new %d, log old %d / new %d, %d runs finished first, %d temporaries left\n",
              kKills, run_s, table.old_file, table.new_file, log.old_file, log.new_file, finished, temps);
}

TEST_CASE("SIGKILL while a SIGINT checkpoint is written leaves the old or the new complete checkpoint", "[kill]") {
  const fs::path dir = fresh_dir("kill-checkpoint");
  write_experiment(dir);
  const std::string experiment = (dir / "experiment.json").string();
  const fs::path out = dir / "out";
  const fs::path checkpoint = out / "table.json.checkpoint.json";
  const std::vector<std::string> interrupt = {"--stop-after", "90"};
  auto arguments = [&](const std::vector<std::string>& extra) {
    std::vector<std::string> a = {experiment, "-q", "--threads", "1", "--output", (out / "table.json").string(), "--log",
                                  (out / "log.csv").string()};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  // The old checkpoint (another seed) and the new one (the same run, not killed).
  fs::create_directories(out);
  auto with = [](std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };
  (void)run_complete(arguments(with({"--seed", "99"}, interrupt)), 130);
  const std::string old_checkpoint = slurp(checkpoint);
  fs::remove(checkpoint);
  const double run_s = run_complete(arguments(interrupt), 130);
  const std::string new_text = slurp(checkpoint);
  REQUIRE(parses(old_checkpoint));
  REQUIRE(parses(new_text));
  const nlohmann::json new_checkpoint = without_elapsed(nlohmann::json::parse(new_text));
  REQUIRE(without_elapsed(nlohmann::json::parse(old_checkpoint)) != new_checkpoint);

  std::mt19937_64 random(1207);
  // Late kills are the interesting ones here: the checkpoint is written at the run's very end.
  std::uniform_real_distribution<double> delay_s(0.5 * run_s, 1.2 * run_s);
  Tally tally;
  int finished = 0, temps = 0;
  for (int k = 0; k < kKills; ++k) {
    reset(out, {{checkpoint, old_checkpoint}});
    const double delay = delay_s(random);
    INFO("kill " << k << " after " << delay << " s (an interrupted run took " << run_s << " s)");
    const pid_t pid = start(arguments(interrupt));
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    kill(pid, SIGKILL);
    const int status = wait_for(pid);
    if (WIFEXITED(status)) {
      CHECK(WEXITSTATUS(status) == 130);
      ++finished;
    }
    const std::string c = slurp(checkpoint);
    const bool is_old = c == old_checkpoint;
    const bool is_new = !is_old && parses(c) && without_elapsed(nlohmann::json::parse(c)) == new_checkpoint;
    CHECK((is_old || is_new));
    tally.add(is_old ? State::old_file : State::new_file);
    // An interrupted run writes no table and no log.
    CHECK_FALSE(fs::exists(out / "table.json"));
    CHECK_FALSE(fs::exists(out / "log.csv"));
    temps += static_cast<int>(temporaries(out, {"table.json.checkpoint.json"}).size());
  }
  std::printf("SIGKILL x%d around a SIGINT checkpoint (%.2f s runs): checkpoint old %d / new %d, %d runs finished first, %d temporaries left\n",
              kKills, run_s, tally.old_file, tally.new_file, finished, temps);
}

namespace {

// Watches `dir` and kills `pid` with SIGKILL the moment a file whose name contains ".tmp." is
// created there, i.e. while an atomic write has begun and has not been renamed into place.
// Returns true when it killed, false when the process ended first.
bool kill_at_first_temporary(pid_t pid, int inotify) {
  alignas(inotify_event) char buffer[4096];
  for (;;) {
    pollfd p{inotify, POLLIN, 0};
    if (poll(&p, 1, 5) > 0) {
      const ssize_t n = read(inotify, buffer, sizeof buffer);
      for (ssize_t at = 0; at < n;) {
        const auto* event = reinterpret_cast<const inotify_event*>(buffer + at);
        if (event->len > 0 && std::string(event->name).find(".tmp.") != std::string::npos) {
          kill(pid, SIGKILL);
          return true;
        }
        at += static_cast<ssize_t>(sizeof(inotify_event) + event->len);
      }
    }
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) {
      // Reaped here: report it as ended (the caller must not wait again).
      return false;
    }
  }
}

}  // namespace

TEST_CASE("SIGKILL in the middle of an atomic write (its temporary file exists) leaves the old file", "[kill]") {
  const fs::path dir = fresh_dir("kill-mid-write");
  write_experiment(dir);
  const std::string experiment = (dir / "experiment.json").string();
  const fs::path out = dir / "out";
  const std::vector<std::string> interrupt = {"--stop-after", "20"};
  auto arguments = [&](const fs::path& to, const std::vector<std::string>& extra) {
    std::vector<std::string> a = {experiment, "-q", "--threads", "1", "--output", (to / "table.json").string(), "--log",
                                  (to / "log.csv").string()};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  // Old complete files (another seed) and the new complete ones (uninterrupted runs).
  (void)run_complete(arguments(dir / "old", {"--seed", "99"}), 0);
  (void)run_complete(arguments(dir / "old", {"--seed", "99", "--stop-after", "20"}), 130);
  (void)run_complete(arguments(dir / "new", {}), 0);
  (void)run_complete(arguments(dir / "new", interrupt), 130);
  const std::vector<std::string> names = {"table.json", "log.csv", "table.json.checkpoint.json"};
  std::map<std::string, std::string> old_text, new_text;
  for (const auto& n : names) {
    old_text[n] = slurp(dir / "old" / n);
    new_text[n] = slurp(dir / "new" / n);
  }
  // The parts of a file that do not change between runs of the same seed.
  auto comparable = [](const std::string& name, const std::string& text) -> std::string {
    if (name == "table.json.checkpoint.json") return parses(text) ? without_elapsed(nlohmann::json::parse(text)).dump() : "torn";
    return text;
  };

  // The kill lands before the rename (the temporary is left, the old file stays) or, when the
  // write wins the race, after it (the new complete file); up to kAttempts tries each until one
  // lands mid-write. Either way every file is old-complete or new-complete.
  constexpr int kAttempts = 8;
  for (const bool checkpoint : {false, true}) {
    INFO((checkpoint ? "the SIGINT checkpoint" : "the table and log"));
    int attempts = 0, mid_write = 0;
    while (attempts < kAttempts && mid_write == 0) {
      ++attempts;
      reset(out, {});
      for (const auto& n : names) write_text(out / n, old_text[n]);
      const int inotify = inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
      REQUIRE(inotify >= 0);
      REQUIRE(inotify_add_watch(inotify, out.c_str(), IN_CREATE) >= 0);
      const pid_t pid = start(arguments(out, checkpoint ? interrupt : std::vector<std::string>{}));
      const bool killed = kill_at_first_temporary(pid, inotify);
      close(inotify);
      if (killed) (void)wait_for(pid);
      const std::set<std::string> interrupted = temporaries(out, names);
      mid_write += static_cast<int>(interrupted.size());
      for (const auto& n : names) {
        INFO(n);
        const std::string text = slurp(out / n);
        const bool is_old = text == old_text[n];
        CHECK((is_old || comparable(n, text) == comparable(n, new_text[n])));
        if (interrupted.count(n) != 0) CHECK(is_old);  // its write had not reached the rename
      }
    }
    std::printf("SIGKILL at the first temporary file of %s: %s after %d attempt(s)\n",
                checkpoint ? "the checkpoint" : "the table", mid_write > 0 ? "landed mid-write (temporary left, old file intact)" : "never landed mid-write", attempts);
  }
}
