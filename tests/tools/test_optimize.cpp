// psfc-optimize, run small through its command line: outputs, determinism, interruption and
// resume, bad input, command-line misuse.
#include <catch2/catch.hpp>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <thread>
#include <memory>
#include <sstream>
#include <algorithm>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "psfc/cdb/controller.hpp"
#include "psfc/cdb/rule_table.hpp"
#include "psfc/eval/batch.hpp"
#include "psfc/eval/field.hpp"
#include "psfc/run/experiment.hpp"
#include "run_tool.hpp"

namespace fs = std::filesystem;
using psfc::test::fresh_dir;
using psfc::test::run_tool;
using psfc::test::slurp;
using psfc::test::write_text;

namespace {

const fs::path kFields = fs::path(PSFC_SOURCE_DIR) / "experiments" / "fields";

std::string field(const std::string& name) {
  std::string quoted(1, '"');
  quoted.append((kFields / name).replace_extension(".json").string());
  quoted.push_back('"');
  return quoted;
}

// A tiny single-bbc experiment: bbc7 on two fields, few particles and iterations.
std::string tiny_experiment(int iterations = 6, const std::string& extra = "") {
  std::string text = R"({"format": "psfc-experiment", "version": 1, "name": "tiny", "bbc": 7, "fields": [)";
  text.append(field("field04")).append(", ").append(field("field10"));
  text.append(R"(], "weights": {"c1": 1, "c2": 1, "c3": 2, "c4": 2}, "swarm": {"swarm_size": 8, "max_iterations": )");
  text.append(std::to_string(iterations)).append(R"(}, "seed": 3, )").append(extra);
  text.append(R"( "output": {"table": "tiny-table.json", "log": "tiny-log.csv"}})");
  return text;
}

// Two stages (bbc4 then bbc7), judged on three fields.
void write_staged(const fs::path& dir) {
  write_text(dir / "s4.json", R"({"format": "psfc-experiment", "version": 1, "name": "s4", "bbc": 4,
      "fields": [)" + field("field07") + R"(], "weights": {"c1": 1, "c2": 1, "c3": 5, "c4": 0},
      "swarm": {"swarm_size": 6, "max_iterations": 4}, "seed": 1,
      "output": {"table": "unused.json", "log": "unused.csv"}})");
  write_text(dir / "s7.json", tiny_experiment(4));
  write_text(dir / "staged.json", R"({"format": "psfc-experiment", "version": 1, "name": "staged",
      "stages": ["s4.json", "s7.json"], "seed": 11,
      "evaluation": {"fields": [)" + field("field04") + ", " + field("field07") + ", " + field("field10") +
                                        R"(], "weights": {"c1": 1, "c2": 1, "c3": 1, "c4": 1}},
      "output": {"table": "staged-table.json", "log": "staged-log.csv"}})");
}

std::string optimize(const fs::path& dir, const std::string& arguments) {
  return "cd " + dir.string() + " && " + std::string(PSFC_OPTIMIZE_EXE) + " " + arguments;
}


double field_total(const psfc::cdb::RuleTable& table, const std::vector<std::string>& names,
                   const psfc::eval::Weights& w) {
  std::vector<std::shared_ptr<const psfc::eval::World>> worlds;
  for (const auto& n : names) worlds.push_back(std::make_shared<const psfc::eval::World>(psfc::eval::load_world(kFields / (n + ".json"))));
  const auto scores = psfc::eval::evaluate_table(worlds, psfc::cdb::Controller(table), w);
  double total = 0.0;
  for (const auto& s : scores) total += s.terms.total;
  return total;
}

// Resumes part.json.checkpoint.json in dir (the run of EXPERIMENT with --output part.json
// --log part.csv) and checks that it ends with the bytes of the uninterrupted full.json/full.csv.
void check_resume_matches(const fs::path& dir, const std::string& experiment) {
  const auto resumed = run_tool(
      optimize(dir, experiment + " -q --output part.json --log part.csv --resume part.json.checkpoint.json"), "", dir);
  INFO(resumed.err);
  REQUIRE(resumed.status == 0);
  CHECK(slurp(dir / "part.csv") == slurp(dir / "full.csv"));
  CHECK(slurp(dir / "part.json") == slurp(dir / "full.json"));
}

}  // namespace

TEST_CASE("a tiny run writes a rule table and a log that parse and agree with a re-evaluation") {
  const fs::path dir = fresh_dir("optimize-tiny");
  write_text(dir / "tiny.json", tiny_experiment());
  const auto r = run_tool(optimize(dir, "tiny.json --threads 2"), "", dir);
  INFO(r.out << r.err);
  REQUIRE(r.status == 0);
  // The summary names the rules as a person reads them.
  CHECK(r.out.find("THEN obs") != std::string::npos);
  CHECK(r.out.find("THEN goal") != std::string::npos);

  const psfc::cdb::RuleTable table = psfc::cdb::load_rule_table(dir / "tiny-table.json");
  const auto& p = table.provenance;
  REQUIRE(p.contains("fitness"));
  CHECK(p["tool"] == "psfc-optimize");
  CHECK(p["seed"] == 3);
  CHECK(p["experiment_hash"].get<std::string>().rfind("sha256:", 0) == 0);
  CHECK(p["evaluations"].get<int>() > 0);
  CHECK(p["evaluations"].get<int>() <= 8 * 6);
  // The recorded fitness is what the table scores on the experiment's fields.
  const psfc::eval::Weights w{1, 1, 2, 2};
  CHECK(field_total(table, {"field04", "field10"}, w) == p["fitness"].get<double>());
  // SFCR seeds the swarm, so the result is never worse than SFCR on the training fields.
  CHECK(p["fitness"].get<double>() <= field_total(psfc::cdb::sfcr(), {"field04", "field10"}, w));
  // Only bbc7 changed.
  for (int b = 0; b < 7; ++b) CHECK(table.bbcs[static_cast<std::size_t>(b)] == psfc::cdb::sfcr().bbcs[static_cast<std::size_t>(b)]);

  const std::string log = slurp(dir / "tiny-log.csv");
  std::vector<std::string> lines;
  for (std::size_t start = 0, end; (end = log.find('\n', start)) != std::string::npos; start = end + 1) {
    lines.push_back(log.substr(start, end - start));
  }
  REQUIRE(lines.size() == 7);  // header + 6 iterations
  CHECK(lines[0] == "stage,bbc,iteration,evaluations,cache_hits,best,mean,diversity,inertia");
  CHECK(lines[6].rfind("0,7,6,", 0) == 0);
  // The log's last best is the table's objective (no penalty: the result is never worse).
  std::vector<std::string> cells;
  std::stringstream row(lines[6]);
  for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
  REQUIRE(cells.size() == 9);
  CHECK(std::stod(cells[5]) == p["stages"][0]["objective"].get<double>());
}

TEST_CASE("the same seed gives the same table and log with 1 and 2 threads") {
  const fs::path dir = fresh_dir("optimize-threads");
  write_text(dir / "tiny.json", tiny_experiment());
  REQUIRE(run_tool(optimize(dir, "tiny.json -q --threads 1 --output t1.json --log l1.csv"), "", dir).status == 0);
  REQUIRE(run_tool(optimize(dir, "tiny.json -q --threads 2 --output t2.json --log l2.csv"), "", dir).status == 0);
  CHECK(slurp(dir / "l1.csv") == slurp(dir / "l2.csv"));
  CHECK(slurp(dir / "t1.json") == slurp(dir / "t2.json"));
  // A different seed searches differently (the log differs).
  REQUIRE(run_tool(optimize(dir, "tiny.json -q --seed 99 --output t3.json --log l3.csv"), "", dir).status == 0);
  CHECK(slurp(dir / "l1.csv") != slurp(dir / "l3.csv"));
}

TEST_CASE("stopping after N iterations (--stop-after) writes a checkpoint and resuming ends with the same bytes as an uninterrupted run") {
  const fs::path dir = fresh_dir("optimize-resume");
  write_text(dir / "tiny.json", tiny_experiment(10));
  REQUIRE(run_tool(optimize(dir, "tiny.json -q --output full.json --log full.csv"), "", dir).status == 0);

  const auto stopped = run_tool(optimize(dir, "tiny.json -q --output part.json --log part.csv --stop-after 4"), "", dir);
  INFO(stopped.err);
  CHECK(stopped.status == 130);
  CHECK(stopped.err.find("--resume") != std::string::npos);
  REQUIRE(fs::exists(dir / "part.json.checkpoint.json"));
  CHECK_FALSE(fs::exists(dir / "part.json"));
  CHECK_FALSE(fs::exists(dir / "part.csv"));
  check_resume_matches(dir, "tiny.json");
}

TEST_CASE("a real SIGINT or SIGTERM mid-run writes a checkpoint that resumes to the same bytes") {
  // Wherever the signal lands, the resumed run must end as the uninterrupted one: the moment is
  // not chosen, only that it comes once the run has started (its first line is out).
  const fs::path dir = fresh_dir("optimize-signal");
  write_text(dir / "long.json", tiny_experiment(400));
  REQUIRE(run_tool(optimize(dir, "long.json -q --output full.json --log full.csv"), "", dir).status == 0);
  for (const int signal : {SIGINT, SIGTERM}) {
    INFO("signal " << signal);
    fs::remove(dir / "part.json.checkpoint.json");
    psfc::test::Spawned child = psfc::test::spawn_tool(PSFC_OPTIMIZE_EXE, {"long.json", "--output", "part.json", "--log", "part.csv"}, dir);
    const std::string banner = child.read_line();
    REQUIRE(banner.rfind("psfc-optimize: ", 0) == 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    kill(child.pid, signal);
    const int status = child.wait();
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == (signal == SIGINT ? 130 : 143));
    REQUIRE(fs::exists(dir / "part.json.checkpoint.json"));
    CHECK_FALSE(fs::exists(dir / "part.json"));
    check_resume_matches(dir, "long.json");
    fs::remove(dir / "part.json");
    fs::remove(dir / "part.csv");
  }
}

TEST_CASE("the checkpoint kept by --checkpoint-every survives SIGKILL and resumes to the same bytes, and a finished run removes it") {
  const fs::path dir = fresh_dir("optimize-checkpoint-every");
  write_text(dir / "long.json", tiny_experiment(400));
  REQUIRE(run_tool(optimize(dir, "long.json -q --output full.json --log full.csv"), "", dir).status == 0);
  const fs::path checkpoint = dir / "part.json.checkpoint.json";
  psfc::test::Spawned child = psfc::test::spawn_tool(
      PSFC_OPTIMIZE_EXE, {"long.json", "--output", "part.json", "--log", "part.csv", "--checkpoint-every", "0.02"}, dir);
  REQUIRE(child.read_line().rfind("psfc-optimize: ", 0) == 0);
  for (int i = 0; i < 500 && !fs::exists(checkpoint); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  REQUIRE(fs::exists(checkpoint));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  kill(child.pid, SIGKILL);  // no handler runs: only the kept checkpoint is left
  const int status = child.wait();
  REQUIRE(WIFSIGNALED(status));
  REQUIRE(fs::exists(checkpoint));
  CHECK_FALSE(fs::exists(dir / "part.json"));
  check_resume_matches(dir, "long.json");

  // Written after every iteration (0 s apart): the same bytes, and no checkpoint left behind.
  const auto every = run_tool(optimize(dir, "long.json -q --output every.json --log every.csv --checkpoint-every 0.000001"), "", dir);
  INFO(every.err);
  REQUIRE(every.status == 0);
  CHECK(slurp(dir / "every.csv") == slurp(dir / "full.csv"));
  CHECK(slurp(dir / "every.json") == slurp(dir / "full.json"));
  CHECK_FALSE(fs::exists(dir / "every.json.checkpoint.json"));
  CHECK(run_tool(optimize(dir, "long.json -q --checkpoint-every -1"), "", dir).status == 2);
}

TEST_CASE("a staged experiment resumes mid-stage and between stages to the same bytes") {
  const fs::path dir = fresh_dir("optimize-staged");
  write_staged(dir);
  const auto full = run_tool(optimize(dir, "staged.json -q --output full.json --log full.csv"), "", dir);
  INFO(full.err);
  REQUIRE(full.status == 0);
  const psfc::cdb::RuleTable table = psfc::cdb::load_rule_table(dir / "full.json");
  REQUIRE(table.provenance["stages"].size() == 2);
  CHECK(table.provenance["stages"][0]["bbc"] == 4);
  CHECK(table.provenance["stages"][0]["seed"] == 11);
  CHECK(table.provenance["stages"][1]["seed"] == 12);
  // The recorded fitness is the table on the evaluation fields with the evaluation weights.
  CHECK(field_total(table, {"field04", "field07", "field10"}, {1, 1, 1, 1}) == table.provenance["fitness"].get<double>());

  for (const int after : {2, 4, 6}) {  // in stage 1, at its end, in stage 2
    INFO("interrupted after " << after << " iterations");
    const std::string part = "part" + std::to_string(after);
    const auto stopped = run_tool(optimize(dir, "staged.json -q --output " + part + ".json --log " + part +
                                                    ".csv --stop-after " + std::to_string(after)),
                                  "", dir);
    CHECK(stopped.status == 130);
    const auto resumed = run_tool(optimize(dir, "staged.json -q --output " + part + ".json --log " + part +
                                                    ".csv --resume " + part + ".json.checkpoint.json"),
                                  "", dir);
    INFO(resumed.err);
    REQUIRE(resumed.status == 0);
    CHECK(slurp(dir / (part + ".csv")) == slurp(dir / "full.csv"));
    CHECK(slurp(dir / (part + ".json")) == slurp(dir / "full.json"));
  }
}

TEST_CASE("a checkpoint of another experiment or seed is refused") {
  const fs::path dir = fresh_dir("optimize-mismatch");
  write_text(dir / "tiny.json", tiny_experiment());
  const auto stopped = run_tool(optimize(dir, "tiny.json -q --stop-after 2"), "", dir);
  REQUIRE(stopped.status == 130);
  const auto other = run_tool(optimize(dir, "tiny.json -q --seed 5 --resume tiny-table.json.checkpoint.json"), "", dir);
  CHECK(other.status == 2);
  CHECK(other.err.find("another experiment") != std::string::npos);
  CHECK(other.err.find("/experiment_hash") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "tiny-table.json"));
}

TEST_CASE("a checkpoint is refused once the experiment file or one of its fields has changed, and accepted again when restored") {
  // Issue 7: the same file names with changed contents, not another file.
  const fs::path dir = fresh_dir("optimize-changed");
  fs::copy_file(kFields / "field04.json", dir / "f.json");
  const std::string experiment = R"({"format": "psfc-experiment", "version": 1, "name": "changed", "bbc": 7,
      "fields": ["f.json"], "weights": {"c1": 1, "c2": 1, "c3": 2, "c4": 2}, "swarm": {"swarm_size": 6, "max_iterations": 6},
      "seed": 4, "output": {"table": "t.json", "log": "l.csv"}})";
  write_text(dir / "e.json", experiment);
  REQUIRE(run_tool(optimize(dir, "e.json -q --stop-after 2"), "", dir).status == 130);
  REQUIRE(fs::exists(dir / "t.json.checkpoint.json"));
  const std::string field_text = slurp(dir / "f.json");
  auto changed_field = nlohmann::json::parse(field_text);
  changed_field["time_limit_s"] = changed_field["time_limit_s"].get<double>() + 1.0;

  struct Change {
    std::string what, experiment_text, field_text;
  };
  std::string weights_changed = experiment;
  weights_changed.replace(weights_changed.find("\"c4\": 2"), 7, "\"c4\": 3");
  std::string swarm_changed = experiment;
  swarm_changed.replace(swarm_changed.find("\"max_iterations\": 6"), 19, "\"max_iterations\": 7");
  const std::vector<Change> changes = {
      {"a weight of the experiment", weights_changed, field_text},
      {"the swarm settings", swarm_changed, field_text},
      {"the field's time limit (the experiment file unchanged)", experiment, changed_field.dump(2)},
  };
  for (const Change& change : changes) {
    INFO("changed: " << change.what);
    write_text(dir / "e.json", change.experiment_text);
    write_text(dir / "f.json", change.field_text);
    const auto r = run_tool(optimize(dir, "e.json -q --resume t.json.checkpoint.json"), "", dir);
    INFO(r.err);
    CHECK(r.status == 2);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(r.err.find("t.json.checkpoint.json: /experiment_hash: this checkpoint belongs to another experiment") != std::string::npos);
    CHECK(r.err.find("e.json") != std::string::npos);  // names the experiment it was checked against
    CHECK_FALSE(fs::exists(dir / "t.json"));
    CHECK_FALSE(fs::exists(dir / "l.csv"));
  }
  // Restored: the same checkpoint resumes.
  write_text(dir / "e.json", experiment);
  write_text(dir / "f.json", field_text);
  const auto resumed = run_tool(optimize(dir, "e.json -q --resume t.json.checkpoint.json"), "", dir);
  INFO(resumed.err);
  CHECK(resumed.status == 0);
  CHECK(fs::exists(dir / "t.json"));
}

TEST_CASE("a bad experiment exits with status 2 and one line naming file and JSON path and writes nothing") {
  const fs::path dir = fresh_dir("optimize-bad");
  struct Case {
    std::string text;
    std::string path;  // expected JSON path in the message
  };
  const std::vector<Case> cases = {
      {tiny_experiment(6, R"("sonar_noise": 0.1,)"), "sonar_noise"},
      {tiny_experiment(0), "/swarm/max_iterations"},
      {R"({"format": "psfc-experiment", "version": 1, "name": "x", "bbc": 9, "fields": [], "weights": {}, "output": {"table": "a.json", "log": "a.csv"}})", "/bbc"},
      {R"({"format": "psfc-experiment", "version": 1, "name": "x", "bbc": 7, "fields": ["nosuch.json"], "weights": {"c1": 1, "c2": 1, "c3": 1, "c4": 1}, "output": {"table": "a.json", "log": "a.csv"}})", "/fields/0"},
      {R"({"format": "psfc-experiment", "version": 1, "name": "x", "bbc": 7, "fields": [)" + field("field04") + R"(], "weights": {"c1": 1, "c2": 1, "c3": -1, "c4": 1}, "output": {"table": "a.json", "log": "a.csv"}})", "/weights/c3"},
      {R"({"format": "psfc-experiment", "version": 1, "name": "x", "bbc": 7, "fields": [)" + field("field04") + R"(], "weights": {"c1": 1, "c2": 1, "c3": 1, "c4": 1}, "swarm": {"topology": "star"}, "output": {"table": "a.json", "log": "a.csv"}})", "/swarm/topology"},
      {"{\"format\": \"psfc-experiment\", ", "bad.json"},
  };
  for (const auto& c : cases) {
    write_text(dir / "bad.json", c.text);
    const auto r = run_tool(optimize(dir, "bad.json --output out.json --log out.csv"), "", dir);
    INFO(c.text << "\n-> " << r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find("bad.json") != std::string::npos);
    CHECK(r.err.find(c.path) != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK_FALSE(fs::exists(dir / "out.json"));
    CHECK_FALSE(fs::exists(dir / "out.csv"));
    CHECK_FALSE(fs::exists(dir / "a.json"));
  }
}

TEST_CASE("command-line misuse exits with status 2 and a usage line while --help and --version exit 0") {
  const fs::path dir = fresh_dir("optimize-cli");
  write_text(dir / "tiny.json", tiny_experiment());
  for (const std::string bad : {"", "tiny.json --threads many", "tiny.json --threads 0", "tiny.json --bogus", "nosuch.json",
                                "tiny.json --seed -1"}) {
    const auto r = run_tool(optimize(dir, bad), "", dir);
    INFO("'" << bad << "': " << r.err);
    CHECK(r.status == 2);
    CHECK(r.err.find("usage: psfc-optimize") != std::string::npos);
  }
  const auto help = run_tool(optimize(dir, "--help"), "", dir);
  CHECK(help.status == 0);
  CHECK(help.out.find("--resume") != std::string::npos);
  const auto version = run_tool(optimize(dir, "--version"), "", dir);
  CHECK(version.status == 0);
  CHECK(version.out.find("psfc-optimize") != std::string::npos);
}

TEST_CASE("the experiment hash covers the fields' contents and the seed but not layout or threads") {
  const fs::path dir = fresh_dir("optimize-hash");
  fs::copy_file(kFields / "field04.json", dir / "f.json");
  const std::string text = R"({"format": "psfc-experiment", "version": 1, "name": "h", "bbc": 3, "fields": ["f.json"],
      "weights": {"c1": 1, "c2": 1, "c3": 1, "c4": 5}, "output": {"table": "t.json", "log": "l.csv"}})";
  write_text(dir / "a.json", text);
  const std::string a = psfc::run::load_experiment(dir / "a.json").hash;
  // The same content laid out differently, with another thread count: the same hash.
  const auto reformatted = nlohmann::json::parse(text);
  auto with_threads = reformatted;
  with_threads["threads"] = 1;
  write_text(dir / "b.json", with_threads.dump(4));
  CHECK(psfc::run::load_experiment(dir / "b.json").hash == a);
  // Another seed: another hash, also through the override.
  CHECK(psfc::run::load_experiment(dir / "a.json", {.seed = 5, .threads = {}}).hash != a);
  // A field moved by a centimetre: another hash, though the experiment file is unchanged.
  auto field_json = nlohmann::json::parse(slurp(dir / "f.json"));
  field_json["targets"][0][0] = field_json["targets"][0][0].get<double>() + 0.01;
  write_text(dir / "f.json", field_json.dump(2));
  CHECK(psfc::run::load_experiment(dir / "a.json").hash != a);
}

namespace {
// A one-field bbc3 experiment whose swarm block is {"size": 8<extra>} (extra: ", key: value...").
std::string experiment_with_swarm(const std::string& extra) {
  return R"({"format": "psfc-experiment", "version": 1, "name": "m", "bbc": 3, "fields": ["f.json"],
      "weights": {"c1": 1, "c2": 1, "c3": 1, "c4": 5}, "swarm": {"swarm_size": 8)" + extra +
         R"(}, "output": {"table": "t.json", "log": "l.csv"}})";
}
}  // namespace

TEST_CASE("swarm.mutation_probability and mutation_centre reach the swarm options, off keeps the hash") {
  const fs::path dir = fresh_dir("optimize-mutation");
  fs::copy_file(kFields / "field04.json", dir / "f.json");
  write_text(dir / "plain.json", experiment_with_swarm(""));
  write_text(dir / "off.json", experiment_with_swarm(R"(, "mutation_probability": 0, "mutation_centre": "position")"));
  write_text(dir / "on.json", experiment_with_swarm(R"(, "mutation_probability": 0.05, "mutation_centre": "personal_best")"));
  const auto plain = psfc::run::load_experiment(dir / "plain.json");
  const auto off = psfc::run::load_experiment(dir / "off.json");
  const auto on = psfc::run::load_experiment(dir / "on.json");
  // Written out at their defaults the keys change nothing, so the committed results keep their
  // hashes; set, they are part of it.
  CHECK(off.hash == plain.hash);
  CHECK(on.hash != plain.hash);
  const auto plain_options = psfc::run::swarm_options(plain.stages.at(0), plain.base_table);
  const auto on_options = psfc::run::swarm_options(on.stages.at(0), on.base_table);
  CHECK(plain_options.mutation_probability == 0.0);
  CHECK(plain_options.mutation_centre == psfc::pso::MutationCentre::position);
  CHECK(on_options.mutation_probability == 0.05);
  CHECK(on_options.mutation_centre == psfc::pso::MutationCentre::personal_best);
}

TEST_CASE("swarm.local_search_stall reaches the swarm options, 0 keeps the hash") {
  const fs::path dir = fresh_dir("optimize-local-search");
  fs::copy_file(kFields / "field04.json", dir / "f.json");
  write_text(dir / "plain.json", experiment_with_swarm(""));
  write_text(dir / "off.json", experiment_with_swarm(R"(, "local_search_stall": 0)"));
  write_text(dir / "on.json", experiment_with_swarm(R"(, "local_search_stall": 3)"));
  const auto plain = psfc::run::load_experiment(dir / "plain.json");
  const auto off = psfc::run::load_experiment(dir / "off.json");
  const auto on = psfc::run::load_experiment(dir / "on.json");
  CHECK(off.hash == plain.hash);
  CHECK(on.hash != plain.hash);
  CHECK(psfc::run::swarm_options(plain.stages.at(0), plain.base_table).local_search_stall == 0);
  CHECK(psfc::run::swarm_options(on.stages.at(0), on.base_table).local_search_stall == 3);
  write_text(dir / "bad.json", experiment_with_swarm(R"(, "local_search_stall": -1)"));
  CHECK_THROWS_WITH(psfc::run::load_experiment(dir / "bad.json"), Catch::Contains("/swarm/local_search_stall"));
}
