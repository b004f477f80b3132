#include "psfc/run/experiment.hpp"

#include <openssl/evp.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <stdexcept>

#include "psfc/io/json_reader.hpp"
#include "psfc/cdb/rule_codes.hpp"
#include "psfc/eval/field.hpp"

namespace psfc::run {
namespace {

using eval::field_from_json;

namespace fs = std::filesystem;
using io::InputError;
using io::JsonObjectReader;

const std::vector<std::string> kVelocityNames = {"inertia", "constriction", "spso2011"};
const std::vector<std::string> kInertiaNames = {"constant", "linear", "sigmoid"};
const std::vector<std::string> kTopologyNames = {"global_best", "ring", "von_neumann",
                                                 "adaptive_random"};
const std::vector<std::string> kBoundNames = {"absorb", "reflect", "random"};
const std::vector<std::string> kMutationCentreNames = {"position", "personal_best"};

template <class Enum>
Enum enum_at(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return static_cast<Enum>(it - names.begin());
}

fs::path relative_to(const fs::path& file, const std::string& entry) {
  const fs::path p(entry);
  return p.is_absolute() ? p : (file.parent_path() / p).lexically_normal();
}

// Runs `read` on a file the experiment refers to (a field, stage or base table) and reports its
// faults at the referring entry too: "exp.json: /fields/0: in f.json: /start: ...", so the
// message names the file the user gave to the tool as well as the one at fault.
template <class Read>
auto referred(const std::string& file, const std::string& at, Read&& read) {
  try {
    return read();
  } catch (const InputError& e) {
    throw InputError(file, at, "in " + e.file() + ": " + (e.json_path().empty() ? "(root)" : e.json_path()) + ": " + e.message());
  }
}

std::size_t count_or(JsonObjectReader& r, std::string_view key, std::size_t fallback, int min) {
  return static_cast<std::size_t>(r.integer_or(key, static_cast<int>(fallback), min));
}

// "format" and "version" are optional, as in a field file: absent, the file is read as the
// current version; present, they must name it.
void check_format(JsonObjectReader& root) {
  if (root.has("format")) {
    const std::string format = root.string("format");
    if (format != kExperimentFormat) {
      root.fail("format", std::string("expected \"") + kExperimentFormat + "\", got \"" + format + "\"");
    }
  }
  if (root.has("version")) root.integer("version", kExperimentVersion, kExperimentVersion);
}

Weights read_weights(JsonObjectReader r) {
  Weights w;
  w.c1 = r.number("c1", io::kNonNegative);
  w.c2 = r.number("c2", io::kNonNegative);
  w.c3 = r.number("c3", io::kNonNegative);
  w.c4 = r.number("c4", io::kNonNegative);
  r.finish();
  return w;
}

nlohmann::json weights_json(const Weights& w) {
  return {{"c1", w.c1}, {"c2", w.c2}, {"c3", w.c3}, {"c4", w.c4}};
}

SwarmSettings read_swarm(JsonObjectReader r) {
  SwarmSettings s;
  s.size = count_or(r, "size", s.size, 1);
  s.iterations = count_or(r, "iterations", s.iterations, 1);
  s.evaluation_budget = count_or(r, "evaluation_budget", s.evaluation_budget, 0);
  s.stall_iterations = count_or(r, "stall_iterations", s.stall_iterations, 0);
  s.velocity = enum_at<pso::VelocityRule>(kVelocityNames, r.choice_or("velocity", "inertia", kVelocityNames));
  s.inertia = enum_at<pso::InertiaSchedule>(kInertiaNames, r.choice_or("inertia", "sigmoid", kInertiaNames));
  s.inertia_start = r.number_or("inertia_start", s.inertia_start, io::kNonNegative);
  s.inertia_end = r.number_or("inertia_end", s.inertia_end, io::kNonNegative);
  s.sigmoid_n = r.number_or("sigmoid_n", s.sigmoid_n, {.min = 0.0, .max = 1.0});
  if (r.has("cognitive")) s.cognitive = r.number("cognitive", io::kNonNegative);
  if (r.has("social")) s.social = r.number("social", io::kNonNegative);
  s.topology = enum_at<pso::Topology>(kTopologyNames, r.choice_or("topology", "global_best", kTopologyNames));
  s.informants = count_or(r, "informants", s.informants, 1);
  s.velocity_clamp = r.number_or("velocity_clamp", s.velocity_clamp);
  s.bounds = enum_at<pso::BoundHandling>(kBoundNames, r.choice_or("bounds", "absorb", kBoundNames));
  s.mutation_probability = r.number_or("mutation_probability", s.mutation_probability, {.min = 0.0, .max = 1.0});
  s.mutation_centre = enum_at<pso::MutationCentre>(
      kMutationCentreNames, r.choice_or("mutation_centre", "position", kMutationCentreNames));
  s.local_search_stall = count_or(r, "local_search_stall", s.local_search_stall, 0);
  s.seed_base = r.boolean_or("seed_base", s.seed_base);
  s.cache = r.boolean_or("cache", s.cache);
  r.finish();
  return s;
}

nlohmann::json swarm_json(const SwarmSettings& s) {
  nlohmann::json j = {{"size", s.size},
                      {"iterations", s.iterations},
                      {"evaluation_budget", s.evaluation_budget},
                      {"stall_iterations", s.stall_iterations},
                      {"velocity", pso::to_string(s.velocity)},
                      {"inertia", pso::to_string(s.inertia)},
                      {"inertia_start", s.inertia_start},
                      {"inertia_end", s.inertia_end},
                      {"sigmoid_n", s.sigmoid_n},
                      {"topology", pso::to_string(s.topology)},
                      {"informants", s.informants},
                      {"velocity_clamp", s.velocity_clamp},
                      {"bounds", pso::to_string(s.bounds)},
                      {"seed_base", s.seed_base},
                      {"cache", s.cache}};
  j["cognitive"] = s.cognitive ? nlohmann::json(*s.cognitive) : nlohmann::json(nullptr);
  j["social"] = s.social ? nlohmann::json(*s.social) : nlohmann::json(nullptr);
  // Added after results were committed under these hashes: absent while off keeps them valid.
  if (s.mutation_probability != 0.0) j["mutation_probability"] = s.mutation_probability;
  if (s.mutation_centre != pso::MutationCentre::position) j["mutation_centre"] = pso::to_string(s.mutation_centre);
  if (s.local_search_stall != 0) j["local_search_stall"] = s.local_search_stall;
  return j;
}

// Reads the list of field files; each is loaded (and so validated) once here, so a bad field
// is reported before any optimisation starts. Returns the fields' JSON for the hash.
std::vector<fs::path> read_fields(JsonObjectReader& r, const fs::path& file,
                                  nlohmann::json& contents) {
  const nlohmann::json& list = r.array("fields");
  if (list.empty()) r.fail("fields", "expected at least one field file");
  std::vector<fs::path> out;
  contents = nlohmann::json::array();
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = io::json_pointer_append(r.pointer("fields"), i);
    if (!list[i].is_string()) {
      throw InputError(r.file(), at, "expected a field file name (a string), got " + io::json_type_name(list[i]));
    }
    const fs::path p = relative_to(file, list[i].get<std::string>());
    if (fs::is_directory(p)) throw InputError(r.file(), at, "expected a field file, got a directory: " + p.string());
    if (!fs::is_regular_file(p)) throw InputError(r.file(), at, "no such field file: " + p.string());
    contents.push_back(referred(r.file(), at, [&] {
      nlohmann::json doc = io::read_json_file(p);
      (void)field_from_json(doc, p.string());  // validates
      return doc;
    }));
    out.push_back(p);
  }
  return out;
}

cdb::RuleTable read_base(const std::string& base, const fs::path& file, JsonObjectReader& r) {
  const auto names = cdb::named_table_names();
  if (std::find(names.begin(), names.end(), base) != names.end()) return cdb::named_table(base);
  const fs::path p = relative_to(file, base);
  if (fs::is_directory(p)) r.fail("base", "expected \"sfcr\" or a rule-table file, got a directory: " + p.string());
  if (!fs::is_regular_file(p)) {
    r.fail("base", "expected \"sfcr\" or a rule-table file, no such file: " + p.string());
  }
  return referred(r.file(), r.pointer("base"), [&] { return cdb::load_rule_table(p); });
}

nlohmann::json table_identity(const cdb::RuleTable& table) {
  nlohmann::json j = cdb::to_json(table);
  j.erase("provenance");
  j.erase("name");
  return j;
}

struct StageRead {
  Stage stage;
  nlohmann::json canonical;
};

// A single-bbc experiment's stage part. `root` has had format/version checked.
StageRead read_stage(JsonObjectReader& root, const fs::path& file) {
  StageRead out;
  Stage& s = out.stage;
  s.file = file;
  s.name = root.string("name");
  s.description = root.string_or("description", "");
  s.bbc = root.integer("bbc", 0, cdb::kBbcCount - 1);
  nlohmann::json field_contents;
  s.field_files = read_fields(root, file, field_contents);
  s.weights = read_weights(root.object("weights"));
  if (root.has("swarm")) s.swarm = read_swarm(root.object("swarm"));
  if (root.has("protect")) {
    JsonObjectReader p = root.object("protect");
    s.protect.penalty = p.number_or("penalty", s.protect.penalty, io::kNonNegative);
    p.finish();
  }
  const double seed = root.number_or("seed", 1.0, {.min = 0.0, .max = 9007199254740992.0});
  if (seed != static_cast<double>(static_cast<std::uint64_t>(seed))) root.fail("seed", "expected a whole number");
  s.seed = static_cast<std::uint64_t>(seed);
  s.sonar_noise_std_m = root.number_or("sonar_noise_std_m", 0.0, io::kNonNegative);
  out.canonical = {{"bbc", s.bbc},           {"fields", field_contents},
                   {"weights", weights_json(s.weights)}, {"swarm", swarm_json(s.swarm)},
                   {"protect", {{"penalty", s.protect.penalty}}},
                   {"sonar_noise_std_m", s.sonar_noise_std_m}};
  return out;
}

OutputPaths read_output(JsonObjectReader r) {
  OutputPaths o;
  o.table = r.string("table");
  o.log = r.string("log");
  if (o.table.empty()) r.fail("table", "expected a non-empty path");
  if (o.log.empty()) r.fail("log", "expected a non-empty path");
  r.finish();
  return o;
}

}  // namespace

std::string content_hash(const std::string& bytes) {
  std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
  unsigned int length = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), digest.data(), &length, EVP_sha256(), nullptr) != 1) {
    throw std::runtime_error("content_hash: SHA-256 failed");
  }
  std::string hex = "sha256:";
  char byte[3];
  for (unsigned int i = 0; i < length; ++i) {
    std::snprintf(byte, sizeof byte, "%02x", digest[i]);
    hex += byte;
  }
  return hex;
}

Experiment load_experiment(const fs::path& path, const ExperimentOverrides& overrides) {
  const nlohmann::json doc = io::read_json_file(path);
  const std::string file = path.string();
  JsonObjectReader root(doc, file);
  check_format(root);

  Experiment e;
  e.file = path;
  e.staged = root.has("stages");
  e.base = root.string_or("base", "sfcr");
  e.base_table = read_base(e.base, path, root);
  e.threads = overrides.threads ? *overrides.threads : root.integer_or("threads", 0, 1);
  if (overrides.threads && root.has("threads")) (void)root.integer("threads", 1);
  e.output = read_output(root.object("output"));

  nlohmann::json stages_canonical = nlohmann::json::array();
  if (!e.staged) {
    StageRead s = read_stage(root, path);
    e.name = s.stage.name;
    e.description = s.stage.description;
    if (overrides.seed) s.stage.seed = *overrides.seed;
    s.canonical["seed"] = s.stage.seed;
    stages_canonical.push_back(s.canonical);
    e.stages.push_back(std::move(s.stage));
  } else {
    e.name = root.string("name");
    e.description = root.string_or("description", "");
    std::optional<std::uint64_t> seed = overrides.seed;
    if (root.has("seed")) {
      const int given = root.integer("seed", 0);
      if (!seed) seed = static_cast<std::uint64_t>(given);
    }
    const nlohmann::json& list = root.array("stages");
    if (list.empty()) root.fail("stages", "expected at least one stage file");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string at = io::json_pointer_append(root.pointer("stages"), i);
      if (!list[i].is_string()) {
        throw InputError(file, at, "expected a stage experiment file (a string), got " + io::json_type_name(list[i]));
      }
      const fs::path stage_path = relative_to(path, list[i].get<std::string>());
      if (fs::is_directory(stage_path)) throw InputError(file, at, "expected a stage experiment file, got a directory: " + stage_path.string());
      if (!fs::is_regular_file(stage_path)) throw InputError(file, at, "no such stage file: " + stage_path.string());
      StageRead s = referred(file, at, [&] {
        const nlohmann::json stage_doc = io::read_json_file(stage_path);
        JsonObjectReader stage_root(stage_doc, stage_path.string());
        check_format(stage_root);
        if (stage_root.has("stages")) stage_root.fail("stages", "a stage may not itself have stages");
        // The stage's own base, threads and output are replaced by the staged run's.
        (void)stage_root.optional_value("base");
        (void)stage_root.optional_value("threads");
        (void)stage_root.optional_value("output");
        StageRead read = read_stage(stage_root, stage_path);
        stage_root.finish();
        return read;
      });
      if (seed) s.stage.seed = *seed + i;
      s.canonical["seed"] = s.stage.seed;
      stages_canonical.push_back(s.canonical);
      e.stages.push_back(std::move(s.stage));
    }
    if (root.has("evaluation")) {
      JsonObjectReader ev = root.object("evaluation");
      Evaluation evaluation;
      nlohmann::json contents;
      evaluation.field_files = read_fields(ev, path, contents);
      evaluation.weights = read_weights(ev.object("weights"));
      ev.finish();
      e.evaluation = evaluation;
      e.canonical["evaluation"] = {{"fields", contents}, {"weights", weights_json(evaluation.weights)}};
    }
  }
  root.finish();

  e.canonical["format"] = kExperimentFormat;
  e.canonical["version"] = kExperimentVersion;
  e.canonical["base"] = table_identity(e.base_table);
  e.canonical["stages"] = stages_canonical;
  if (!e.canonical.contains("evaluation")) e.canonical["evaluation"] = nullptr;
  e.hash = content_hash(e.canonical.dump());
  return e;
}

pso::Options swarm_options(const Stage& stage, const cdb::RuleTable& base) {
  const SwarmSettings& s = stage.swarm;
  pso::Options o;
  o.swarm_size = s.size;
  o.velocity = s.velocity;
  o.inertia = s.inertia;
  o.inertia_start = s.inertia_start;
  o.inertia_end = s.inertia_end;
  o.sigmoid_n = s.sigmoid_n;
  o.cognitive = s.cognitive;
  o.social = s.social;
  o.topology = s.topology;
  o.informants = s.informants;
  o.velocity_clamp = s.velocity_clamp;
  o.bounds = s.bounds;
  o.mutation_probability = s.mutation_probability;
  o.mutation_centre = s.mutation_centre;
  o.local_search_stall = s.local_search_stall;
  o.stopping.max_iterations = s.iterations;
  o.stopping.max_evaluations = s.evaluation_budget;
  o.stopping.stall_iterations = s.stall_iterations;
  o.seed = stage.seed;
  o.cache = s.cache;
  if (s.seed_base) {
    const std::vector<int> codes = cdb::particle_from_bbc_rules(stage.bbc, base.bbcs[static_cast<std::size_t>(stage.bbc)]);
    o.initial_positions.push_back(std::vector<double>(codes.begin(), codes.end()));
  }
  return o;
}

std::vector<fs::path> evaluation_fields(const Experiment& e) {
  if (e.evaluation) return e.evaluation->field_files;
  std::vector<fs::path> out;
  for (const Stage& s : e.stages) {
    for (const fs::path& f : s.field_files) {
      if (std::find(out.begin(), out.end(), f) == out.end()) out.push_back(f);
    }
  }
  return out;
}

Weights evaluation_weights(const Experiment& e) {
  if (e.evaluation) return e.evaluation->weights;
  if (e.stages.size() == 1) return e.stages.front().weights;
  throw std::invalid_argument(e.file.string() + ": a staged experiment without \"evaluation\" has no single set of weights; give --weights");
}

}  // namespace psfc::run
