// Issue 7, bad input: every file of tests/bad-inputs/ through every tool that reads its kind,
// and command-line misuse of every tool. Each run must end with status 2 and one line on
// stderr naming the file and the JSON path of the fault, and must write nothing.
//
// A case is `<kind>/<name>.<ext>` beside `<kind>/<name>.expect`, whose first line is the JSON
// path the message must contain ("-": none applies, the file is not JSON) and whose optional
// second line is a fragment of the message. Cases are found by globbing the kind folders;
// sub-folders hold the helper files cases refer to and are not cases themselves.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "psfc/run/checkpoint.hpp"
#include "psfc/io/json_reader.hpp"
#include "psfc/cdb/rule_table.hpp"
#include "psfc/run/experiment.hpp"
#include "psfc/run/stage_summary.hpp"
#include "psfc/run/checkpoint.hpp"
#include "run_tool.hpp"

namespace fs = std::filesystem;
using psfc::test::fresh_dir;
using psfc::test::run_tool;
using psfc::test::slurp;
using psfc::test::write_text;

namespace {

const fs::path kSource = PSFC_SOURCE_DIR;
const fs::path kCorpus = kSource / "tests" / "bad-inputs";
const fs::path kFields = kSource / "experiments" / "fields";

std::string quoted(const fs::path& p) {
  std::string out(1, '\'');  // appended, not "'" + s: GCC 12 warns falsely (-Wrestrict) on that
  out.append(p.string());
  out.push_back('\'');
  return out;
}

struct Case {
  fs::path input;         // the bad file
  std::string json_path;  // "-": no JSON path applies
  std::string fragment;   // "" = none
};

// What one tool is given for one case, prepared in the run's empty folder.
struct Invocation {
  std::string exe;        // the tool
  std::string arguments;  // its command line (run from the folder)
  std::string names;      // the file name the message must contain
};

// One tool that reads one kind of file: how to hand it a case.
struct Reader {
  std::string kind;  // corpus folder
  std::string tool;  // shown in the section name
  std::function<Invocation(const fs::path& input, const fs::path& dir)> prepare;
};

// A single-bbc experiment in `dir` on `field`, with `base` as the base table.
void write_wrapper(const fs::path& dir, const fs::path& field, const std::string& base) {
  write_text(dir / "wrapper.json",
             R"({"format": "psfc-experiment", "version": 1, "name": "wrapper", "bbc": 7, "fields": [")" +
                 field.string() + R"("], "weights": {"c1": 1, "c2": 1, "c3": 1, "c4": 1}, "base": ")" + base +
                 R"(", "swarm": {"swarm_size": 4, "max_iterations": 2}, "output": {"table": "table.json", "log": "log.csv"}})");
}

// THE TABLE: every tool that reads each kind of file. Adding a reader is one line here.
const std::vector<Reader>& readers() {
  static const std::vector<Reader> table = {
      {"experiment", "psfc-optimize",
       [](const fs::path& in, const fs::path&) {  // outputs: the experiment's, relative to the folder
         return Invocation{PSFC_OPTIMIZE_EXE, quoted(in) + " --quiet", in.filename().string()};
       }},
      {"experiment", "psfc-eval --experiment",
       [](const fs::path& in, const fs::path&) {
         return Invocation{PSFC_EVAL_EXE, "sfcr --experiment " + quoted(in) + " --json --pictures pictures",
                           in.filename().string()};
       }},
      {"experiment", "psfc-baseline rules",
       [](const fs::path& in, const fs::path&) {
         return Invocation{PSFC_BASELINE_EXE, "rules " + quoted(in) + " --seeds 1 --budget 5", in.filename().string()};
       }},
      {"field", "psfc-eval",
       [](const fs::path& in, const fs::path&) {
         return Invocation{PSFC_EVAL_EXE, "sfcr " + quoted(in) + " --pictures pictures", in.filename().string()};
       }},
      {"field", "psfc-optimize (field of an experiment)",
       [](const fs::path& in, const fs::path& dir) {
         write_wrapper(dir, in, "sfcr");
         return Invocation{PSFC_OPTIMIZE_EXE, "wrapper.json --quiet", in.filename().string()};
       }},
      {"field", "psfc-bench --fields",
       [](const fs::path& in, const fs::path& dir) {  // the shipped fields with field01 replaced
         fs::create_directories(dir / "fields");
         for (int i = 1; i <= 15; ++i) {
           const std::string name = (i < 10 ? "field0" : "field") + std::to_string(i) + ".json";
           fs::copy_file(i == 1 ? in : kFields / name, dir / "fields" / name);
         }
         return Invocation{PSFC_BENCH_EXE, "--fields fields --seconds 0.01 --repeats 1 --batch-rows 1", "field01.json"};
       }},
      {"rule-table", "psfc-eval",
       [](const fs::path& in, const fs::path&) {
         return Invocation{PSFC_EVAL_EXE, quoted(in) + " " + quoted(kFields / "field02.json") + " --pictures pictures",
                           in.filename().string()};
       }},
      {"rule-table", "psfc-optimize (base of an experiment)",
       [](const fs::path& in, const fs::path& dir) {
         write_wrapper(dir, kFields / "field02.json", in.string());
         return Invocation{PSFC_OPTIMIZE_EXE, "wrapper.json --quiet", in.filename().string()};
       }},
      {"checkpoint", "psfc-optimize --resume",
       [](const fs::path& in, const fs::path&) {
         return Invocation{PSFC_OPTIMIZE_EXE,
                           quoted(kCorpus / "checkpoint" / "good" / "experiment.json") +
                               " --quiet --output out/table.json --log out/log.csv --resume " + quoted(in),
                           in.filename().string()};
       }},
  };
  return table;
}

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::vector<Case> cases(const std::string& kind) {
  std::vector<Case> out;
  for (const auto& entry : fs::directory_iterator(kCorpus / kind)) {
    if (entry.path().extension() != ".expect") continue;
    const std::vector<std::string> expect = lines_of(entry.path());
    Case c;
    c.json_path = expect.empty() ? "" : expect[0];
    c.fragment = expect.size() > 1 ? expect[1] : "";
    for (const auto& other : fs::directory_iterator(kCorpus / kind)) {
      if (other.is_regular_file() && other.path().stem() == entry.path().stem() && other.path().extension() != ".expect") {
        c.input = other.path();
      }
    }
    out.push_back(c);
  }
  std::sort(out.begin(), out.end(), [](const Case& a, const Case& b) { return a.input < b.input; });
  return out;
}

// Every file under `dir` with its contents (stderr is kept elsewhere).
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    out[fs::relative(entry.path(), dir).string()] = entry.is_regular_file() ? slurp(entry.path()) : "<dir>";
  }
  return out;
}

std::string names(const std::map<std::string, std::string>& files) {
  std::string out;
  for (const auto& [name, contents] : files) out += name + " ";
  return out;
}

void check_corpus_kind(const std::string& kind) {
  const std::vector<Case> all = cases(kind);
  REQUIRE(!all.empty());
  const auto corpus_before = snapshot(kCorpus);
  int runs = 0;
  for (const Case& c : all) {
    DYNAMIC_SECTION(kind << "/" << c.input.filename().string()) {
      REQUIRE(!c.input.empty());  // an .expect without its file
      REQUIRE(!c.json_path.empty());
      for (const Reader& reader : readers()) {
        if (reader.kind != kind) continue;
        INFO("tool: " << reader.tool);
        const fs::path dir = fresh_dir("bad-input-run");
        const fs::path log_dir = fresh_dir("bad-input-stderr");
        const Invocation run = reader.prepare(c.input, dir);
        const auto before = snapshot(dir);
        const auto r = run_tool("cd " + quoted(dir) + " && " + run.exe, run.arguments, log_dir);
        ++runs;
        INFO("command: " << run.exe << " " << run.arguments << "\nstderr: " << r.err);
        CHECK(r.status == 2);
        CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
        CHECK(!r.err.empty());
        CHECK(r.err.back() == '\n');
        const std::size_t named = r.err.find(run.names);
        CHECK(named != std::string::npos);
        // Path and fragment are looked for after the file's name, so that the name itself
        // ("field-is-directory.json") cannot satisfy them.
        const std::string after_name = named == std::string::npos ? "" : r.err.substr(named + run.names.size());
        if (c.json_path != "-") CHECK(after_name.find(c.json_path) != std::string::npos);
        if (!c.fragment.empty()) CHECK(after_name.find(c.fragment) != std::string::npos);
        const auto after = snapshot(dir);
        INFO("folder before: " << names(before) << "\nfolder after: " << names(after));
        CHECK(after == before);
        fs::remove_all(dir);
        fs::remove_all(log_dir);
      }
    }
  }
  // Nothing was written beside the corpus files either (an experiment's own outputs are
  // relative to the working folder, but a checkpoint or temporary file must not appear here).
  CHECK(snapshot(kCorpus) == corpus_before);
  (void)runs;
}

}  // namespace

TEST_CASE("the bad-input corpus holds at least 40 cases, each with its expectation", "[bad-input]") {
  std::size_t total = 0;
  for (const std::string kind : {"experiment", "field", "rule-table", "checkpoint"}) {
    const std::vector<Case> all = cases(kind);
    CHECK(all.size() >= 5);
    total += all.size();
    for (const Case& c : all) {
      INFO(c.input);
      CHECK(!c.input.empty());
    }
    // Every file directly in the kind folder is a case (or a note about the folder).
    for (const auto& entry : fs::directory_iterator(kCorpus / kind)) {
      if (!entry.is_regular_file() || entry.path().extension() == ".expect" || entry.path().extension() == ".md") continue;
      if (entry.path().extension() == ".sh") continue;
      fs::path expect = entry.path();
      expect.replace_extension(".expect");
      INFO(entry.path());
      CHECK(fs::exists(expect));
    }
    // Every kind has a reader.
    CHECK(std::any_of(readers().begin(), readers().end(), [&](const Reader& r) { return r.kind == kind; }));
  }
  CHECK(total >= 40);
}

TEST_CASE("bad experiments: every reader exits 2 with one line naming file and JSON path, writing nothing", "[bad-input]") {
  check_corpus_kind("experiment");
}

TEST_CASE("bad fields: every reader exits 2 with one line naming file and JSON path, writing nothing", "[bad-input]") {
  check_corpus_kind("field");
}

TEST_CASE("bad rule tables: every reader exits 2 with one line naming file and JSON path, writing nothing", "[bad-input]") {
  check_corpus_kind("rule-table");
}

TEST_CASE("bad checkpoints: psfc-optimize --resume exits 2 with one line naming file and JSON path, writing nothing", "[bad-input]") {
  check_corpus_kind("checkpoint");
}

TEST_CASE("the good checkpoint of the corpus resumes (the damaged copies fail for their damage only)", "[bad-input]") {
  const fs::path dir = fresh_dir("bad-input-good-checkpoint");
  const fs::path good = kCorpus / "checkpoint" / "good";
  const auto r = run_tool("cd " + quoted(dir) + " && " + PSFC_OPTIMIZE_EXE,
                          quoted(good / "experiment.json") + " --quiet --output table.json --log log.csv --resume " +
                              quoted(good / "checkpoint.json"),
                          dir);
  INFO(r.err);
  CHECK(r.status == 0);
  CHECK(fs::exists(dir / "table.json"));
  CHECK(fs::exists(dir / "log.csv"));
}

// ------------------------------------------------------------------ command-line misuse

namespace {

struct Misuse {
  std::string exe;
  std::string arguments;
  std::string reason = "";  // a fragment of the first line, "" = any
};

}  // namespace

TEST_CASE("command-line misuse of every tool exits 2 with a usage line and writes nothing", "[bad-input][cli]") {
  const std::string experiment = quoted(kCorpus / "checkpoint" / "good" / "experiment.json");
  const std::string field = quoted(kFields / "field02.json");
  const std::string optimize = PSFC_OPTIMIZE_EXE, eval = PSFC_EVAL_EXE, baseline = PSFC_BASELINE_EXE,
                    bench = PSFC_BENCH_EXE, plot = PSFC_SWEEP_PLOT_EXE;
  const std::vector<Misuse> misuses = {
      {optimize, ""},                                   // missing argument
      {optimize, experiment + " --bogus"},              // unknown option
      {optimize, experiment + " --threads 0", "--threads: expected a whole number >= 1, got \"0\""},
      {optimize, experiment + " --threads -2", "--threads: expected a whole number >= 1"},
      {optimize, experiment + " --threads many"},
      {optimize, experiment + " --threads"},            // missing value
      {optimize, experiment + " --seed abc", "--seed: expected a whole number >= 0, got \"abc\""},
      {optimize, experiment + " --seed -1", "--seed: expected a whole number >= 0"},
      {optimize, experiment + " --seed 1.5", "--seed: expected a whole number >= 0"},
      {optimize, experiment + " --output"},
      {optimize, experiment + " --resume no-such-checkpoint.json"},
      {optimize, "no-such-experiment.json"},
      {optimize, experiment + " " + experiment},        // one experiment only
      {eval, ""},
      {eval, "sfcr " + field + " --bogus --pictures pictures"},
      {eval, "sfcr " + field + " --threads 0 --pictures pictures", "--threads: expected a whole number >= 1"},
      {eval, "sfcr " + field + " --threads -1 --pictures pictures", "--threads: expected a whole number >= 1"},
      {eval, "sfcr " + field + " --threads x --pictures pictures"},
      {eval, "sfcr " + field + " --weights 1,2 --pictures pictures"},
      {eval, "sfcr " + field + " --weights -1,1,1,1 --pictures pictures"},
      {eval, "sfcr " + field + " --weights a,b,c,d --pictures pictures"},
      {eval, "sfcr " + field + " --pictures"},
      {eval, "sfcr --pictures pictures"},               // no fields and no experiment
      {eval, "sfcr " + field + " --experiment no-such-experiment.json --pictures pictures"},
      {baseline, ""},                                   // no subcommand
      {baseline, "bogus"},
      {baseline, "functions --bogus"},
      {baseline, "functions --budget 0"},
      {baseline, "functions --budget -5"},
      {baseline, "functions --seeds"},
      {baseline, "functions --first-seed abc"},
      {baseline, "functions --functions no-such-function"},
      {baseline, "rules " + experiment + " --threads 0", "--threads: expected a whole number >= 1, got \"0\""},
      {baseline, "rules " + experiment + " --budget 0"},
      {baseline, "rules " + experiment + " --methods no-such-method"},
      {baseline, "rules"},                              // no experiment
      {bench, "--bogus"},
      {bench, "--seconds -1"},
      {bench, "--seconds abc"},
      {bench, "--repeats 0", "--repeats: expected a whole number >= 1"},
      {bench, "--batch-rows -3", "--batch-rows: expected a whole number >= 1"},
      {bench, "--fields"},
      {bench, "extra-argument"},
      {plot, ""},
      {plot, "only-one.csv"},
      {plot, "no-such.csv out.png"},
      {plot, "sweep.csv out.png --bogus"},
      {plot, "sweep.csv out.png --title"},
  };
  for (const Misuse& m : misuses) {
    const std::string tool = fs::path(m.exe).filename().string();
    DYNAMIC_SECTION(tool << " " << m.arguments) {
      const fs::path dir = fresh_dir("misuse-run");
      const fs::path log_dir = fresh_dir("misuse-stderr");
      // A valid sweep CSV, so that only the misuse can stop psfc-sweep-plot from writing.
      write_text(dir / "sweep.csv", "c1,c2,c3,c4,time,way,coll,wall\n1,1,1,1,0.5,0.1,0,0.2\n2,1,1,1,0.4,0.1,0,0.3\n");
      const auto before = snapshot(dir);
      const auto r = run_tool("cd " + quoted(dir) + " && " + m.exe, m.arguments, log_dir);
      INFO("stderr: " << r.err);
      CHECK(r.status == 2);
      bool usage = false;
      for (std::size_t start = 0; start < r.err.size();) {
        const std::size_t end = r.err.find('\n', start);
        if (r.err.compare(start, 6, "usage:") == 0) usage = true;
        if (end == std::string::npos) break;
        start = end + 1;
      }
      CHECK(usage);
      if (!m.reason.empty()) CHECK(r.err.substr(0, r.err.find('\n')).find(m.reason) != std::string::npos);
      CHECK(r.out.empty());
      CHECK(snapshot(dir) == before);
      fs::remove_all(dir);
      fs::remove_all(log_dir);
    }
  }
}

// ------------------------------------------------------------------ faults outside the corpus

TEST_CASE("a directory or a missing file where a file is expected exits 2 naming it", "[bad-input]") {
  const fs::path dir = fresh_dir("bad-input-directories");
  const fs::path log_dir = fresh_dir("bad-input-directories-stderr");
  fs::create_directories(dir / "a-folder.json");
  fs::create_directories(dir / "empty-fields");
  const std::string field = quoted(kFields / "field02.json");
  struct Run {
    std::string exe, arguments, names, expected;
  };
  const std::vector<Run> runs = {
      {PSFC_EVAL_EXE, "a-folder.json " + field, "a-folder.json", "directory"},
      {PSFC_EVAL_EXE, "sfcr a-folder.json", "a-folder.json", "directory"},
      {PSFC_EVAL_EXE, "sfcr no-such-field.json", "no-such-field.json", "does not exist"},
      {PSFC_EVAL_EXE, "no-such-table.json " + field, "no-such-table.json", "no such rule-table file"},
      {PSFC_BENCH_EXE, "--fields empty-fields --seconds 0.01", "field01.json", "does not exist"},
      {PSFC_BENCH_EXE, "--fields a-folder.json/.. --seconds 0.01", "field01.json", "does not exist"},
  };
  const auto before = snapshot(dir);
  for (const Run& run : runs) {
    const auto r = run_tool("cd " + quoted(dir) + " && " + run.exe, run.arguments, log_dir);
    INFO(run.exe << " " << run.arguments << "\nstderr: " << r.err);
    CHECK(r.status == 2);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
    CHECK(r.err.find(run.names) != std::string::npos);
    CHECK(r.err.find(run.expected) != std::string::npos);
    CHECK(snapshot(dir) == before);
  }
}

TEST_CASE("a sweep CSV with a value that is not a finite number exits 2 naming the line and column", "[bad-input]") {
  // The plot's axes are sized from the values, so inf or nan has no place to be drawn.
  const fs::path dir = fresh_dir("bad-input-sweep-csv");
  const fs::path log_dir = fresh_dir("bad-input-sweep-csv-stderr");
  for (const char* value : {"inf", "nan", "-inf"}) {
    write_text(dir / "sweep.csv", std::string("c1,c2,c3,c4,time,way,coll,wall\n1,1,1,1,0.5,0.1,0,0.2\n2,1,1,1,0.4,") +
                                      value + ",0,0.3\n");
    const auto r = run_tool(std::string("cd ") + quoted(dir) + " && " + PSFC_SWEEP_PLOT_EXE, "sweep.csv out.png", log_dir);
    INFO("stderr: " << r.err);
    CHECK(r.status == 2);
    CHECK(r.err == std::string("psfc-sweep-plot: sweep.csv:3: way: expected a finite number, got ") + value + "\n");
    CHECK(!fs::exists(dir / "out.png"));
  }
}

TEST_CASE("a checkpoint's finished-stage summaries are checked when it is read", "[bad-input]") {
  // A resumed run adds up the summaries' evaluation counts; a summary without them used to end
  // psfc-optimize with status 1 (an uncaught JSON exception) instead of a bad-input message.
  const fs::path dir = fresh_dir("bad-input-stages-done");
  write_text(dir / "stage.json", R"({"format": "psfc-experiment", "version": 1, "name": "s", "bbc": 7, "fields": [")" +
                                     (kFields / "field02.json").string() +
                                     R"("], "weights": {"c1": 1, "c2": 1, "c3": 1, "c4": 1}, "swarm": {"swarm_size": 4, "max_iterations": 2}})");
  write_text(dir / "staged.json", R"({"format": "psfc-experiment", "version": 1, "name": "staged", "stages": ["stage.json", "stage.json"],
      "output": {"table": "t.json", "log": "l.csv"}})");
  const psfc::run::Experiment e = psfc::run::load_experiment(dir / "staged.json");
  REQUIRE(e.stages.size() == 2);
  nlohmann::json c = {{"format", "psfc-checkpoint"}, {"version", 1},  {"experiment", "staged.json"},
                      {"experiment_hash", e.hash},   {"stage", 1},     {"swarm", nullptr},
                      {"table", psfc::cdb::to_json(psfc::cdb::sfcr())}, {"log", "stage,bbc\n"}, {"elapsed_s", 1.5}};
  auto fault = [&](const nlohmann::json& stages_done) -> std::string {
    c["stages_done"] = stages_done;
    try {
      (void)psfc::run::checkpoint_from_json(c, "cp.json", e);
    } catch (const psfc::io::InputError& error) {
      CHECK(error.file() == "cp.json");
      return error.json_path() + ": " + error.message();
    }
    return "accepted";
  };
  // A summary as a finished stage writes it; every member is read back (the summaries are typed).
  psfc::run::StageSummary summary;
  summary.name = "s";
  summary.file = "stage.json";
  summary.coding = psfc::cdb::RuleCoding::single(7);
  summary.rules = {psfc::cdb::sfcr().bbcs[7]};
  summary.evaluations = 8;
  summary.stop_reason = psfc::pso::StopReason::max_iterations;
  const nlohmann::json good = psfc::run::to_json(summary);
  auto with = [&](const std::string& key, const nlohmann::json& value) {
    nlohmann::json s = good;
    if (value.is_discarded()) s.erase(key);
    else s[key] = value;
    return nlohmann::json::array({s});
  };
  const nlohmann::json erased = nlohmann::json::value_t::discarded;
  CHECK(fault(nlohmann::json::array({good})) == "accepted");
  CHECK(fault(with("evaluations", erased)) == "/stages_done/0: missing required key \"evaluations\"");
  CHECK(fault(with("evaluations", -3)).rfind("/stages_done/0/evaluations: ", 0) == 0);
  CHECK(fault(with("cache_hits", "none")).rfind("/stages_done/0/cache_hits: ", 0) == 0);
  CHECK(fault(with("stop_reason", "bored")).rfind("/stages_done/0/stop_reason: ", 0) == 0);
  CHECK(fault(with("surprise", 1)).rfind("/stages_done/0/surprise: unknown key", 0) == 0);
  CHECK(fault(nlohmann::json::array({7})).rfind("/stages_done/0: ", 0) == 0);
  CHECK(fault(nlohmann::json::array()).rfind("/stages_done: ", 0) == 0);
}
