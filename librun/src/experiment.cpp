#include "psfc/run/experiment.hpp"

#include <openssl/evp.h>

#include <algorithm>
#include <iterator>
#include <type_traits>
#include <utility>
#include <array>
#include <cstdio>
#include <stdexcept>

#include "psfc/io/json_reader.hpp"
#include "psfc/cdb/rule_codes.hpp"
#include "psfc/eval/field.hpp"
#include "psfc/eval/generator.hpp"
#include "psfc/pso/options_json.hpp"

namespace psfc::run {
namespace {

using eval::field_from_json;

namespace fs = std::filesystem;
using io::InputError;
using io::JsonObjectReader;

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

// Set by the stage itself, never by its swarm block.
constexpr pso::RefusedKey kSetByTheStage[] = {
    {"seed", "not a swarm setting here: the experiment's \"seed\" sets it (stage k of a staged run gets seed + k)"},
    {"initial_positions", "not a swarm setting here: \"seed_base\" puts the base table's codes in the swarm"}};
// The names the block used before it took libpso's: refused with the new name, never guessed.
constexpr std::pair<std::string_view, std::string_view> kRenamed[] = {
    {"size", "swarm_size"}, {"iterations", "max_iterations"}, {"evaluation_budget", "max_evaluations"}};

void read_swarm(JsonObjectReader r, Stage& s) {
  for (const auto& [old_name, new_name] : kRenamed) {
    if (r.has(old_name)) r.fail(old_name, "renamed \"" + std::string(new_name) + "\" (libpso's option names)");
  }
  pso::read_options(r, s.swarm, kSetByTheStage);
  s.seed_base = r.boolean_or("seed_base", s.seed_base);
  if (s.swarm.stopping.max_iterations < 1) r.fail("max_iterations", "expected at least 1 iteration in a stage");
  r.finish();
}

// The swarm's part of the experiment hash. Its form is frozen so that every published hash
// (committed results, checkpoints) stays valid: three keys keep the names they had when the
// first hashes were written, and every key added since enters only when it differs from the
// stage default.
nlohmann::json canonical_swarm(const pso::Options& o, bool seed_base) {
  static constexpr std::pair<std::string_view, std::string_view> kFrozenNames[] = {
      {"swarm_size", "size"}, {"max_iterations", "iterations"}, {"max_evaluations", "evaluation_budget"}};
  static constexpr std::string_view kAlways[] = {"stall_iterations", "velocity",     "inertia",  "inertia_start",
                                                 "inertia_end",      "sigmoid_n",    "topology", "informants",
                                                 "velocity_clamp",   "bounds",       "cache",    "cognitive",
                                                 "social"};
  static constexpr std::string_view kNotHashed[] = {"seed", "initial_positions"};  // the stage's own
  const nlohmann::json all = pso::to_json(o);
  const nlohmann::json defaults = pso::to_json(stage_swarm_defaults());
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, frozen] : kFrozenNames) j[std::string(frozen)] = all.at(std::string(name));
  for (const std::string_view key : kAlways) j[std::string(key)] = all.at(std::string(key));
  j["seed_base"] = seed_base;
  auto listed = [](std::string_view key, auto&& list) {
    return std::any_of(std::begin(list), std::end(list), [&](const auto& entry) {
      if constexpr (std::is_same_v<std::decay_t<decltype(entry)>, std::string_view>) return entry == key;
      else return entry.first == key;
    });
  };
  for (const auto& [key, value] : all.items()) {
    if (listed(key, kFrozenNames) || listed(key, kAlways) || listed(key, kNotHashed)) continue;
    if (value != defaults.at(key)) j[key] = value;
  }
  return j;
}

// One generated set: {"generate": {...generator options...}, "seed": S, "count": N, "first": F}.
// Its fields are drawn here, so an impossible set is reported before anything runs; the hash
// holds the options (with the generator's version), not the fields.
std::vector<FieldSource> read_generated(const nlohmann::json& entry, const std::string& file, const std::string& at,
                                        nlohmann::json& canonical) {
  JsonObjectReader r(entry, file, at);
  const eval::GeneratorOptions options = eval::generator_options_from_json(r.value("generate"), file, r.pointer("generate"));
  const double seed = r.number("seed", {.min = 0.0, .max = 9007199254740992.0});
  if (seed != static_cast<double>(static_cast<std::uint64_t>(seed))) r.fail("seed", "expected a whole number");
  const int count = r.integer("count", 1, 100000);
  const int first = r.integer_or("first", 0, 0, 10000000);
  r.finish();
  std::vector<eval::Field> drawn;
  try {
    drawn = eval::generate_fields(options, static_cast<std::uint64_t>(seed), static_cast<std::size_t>(count),
                                  static_cast<std::size_t>(first));
  } catch (const std::invalid_argument& e) {
    r.fail("generate", e.what());
  }
  canonical = {{"generate", eval::to_json(options)}, {"seed", static_cast<std::uint64_t>(seed)}, {"count", count}, {"first", first}};
  std::vector<FieldSource> out;
  for (eval::Field& f : drawn) out.push_back({{}, std::make_shared<const eval::Field>(std::move(f))});
  return out;
}

// Reads a "fields" list: field files (each loaded, and so validated, once here, so a bad field
// is reported before any optimisation starts) and generated sets. Returns the fields' JSON for
// the hash.

// What a named path is, without throwing: a name the system refuses (too long, a loop of links)
// is reported as missing, with the system's reason in `reason` (found by fuzz-experiment: a
// 4,000-character field name threw std::filesystem::filesystem_error).
enum class PathKind { file, directory, missing };
PathKind path_kind(const fs::path& p, std::string& reason) {
  std::error_code ec;
  const fs::file_status status = fs::status(p, ec);
  reason = ec && ec != std::errc::no_such_file_or_directory ? " (" + ec.message() + ")" : "";
  if (fs::is_directory(status)) return PathKind::directory;
  return fs::is_regular_file(status) ? PathKind::file : PathKind::missing;
}

std::vector<FieldSource> read_fields(JsonObjectReader& r, const fs::path& file, nlohmann::json& contents) {
  const nlohmann::json& list = r.array("fields");
  if (list.empty()) r.fail("fields", "expected at least one field file or generated set");
  std::vector<FieldSource> out;
  contents = nlohmann::json::array();
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string at = io::json_pointer_append(r.pointer("fields"), i);
    if (list[i].is_object()) {
      nlohmann::json canonical;
      std::vector<FieldSource> set = read_generated(list[i], r.file(), at, canonical);
      for (const FieldSource& f : set) {
        for (const FieldSource& earlier : out) {
          if (earlier.generated && earlier.generated->name == f.generated->name) {
            throw InputError(r.file(), at, "field " + f.generated->name + " is drawn twice (by another set of the same family and seed): give the sets other seeds or disjoint first..count ranges");
          }
        }
      }
      out.insert(out.end(), set.begin(), set.end());
      contents.push_back(canonical);
      continue;
    }
    if (!list[i].is_string()) {
      throw InputError(r.file(), at, "expected a field file name (a string) or a generated set (an object), got " + io::json_type_name(list[i]));
    }
    const fs::path p = relative_to(file, list[i].get<std::string>());
    std::string reason;
    const PathKind kind = path_kind(p, reason);
    if (kind == PathKind::directory) throw InputError(r.file(), at, "expected a field file, got a directory: " + p.string());
    if (kind != PathKind::file) throw InputError(r.file(), at, "no such field file: " + p.string() + reason);
    contents.push_back(referred(r.file(), at, [&] {
      nlohmann::json doc = io::read_json_file(p);
      (void)field_from_json(doc, p.string());  // validates
      return doc;
    }));
    out.push_back({p, nullptr});
  }
  return out;
}

// A named table ("sfcr") or a rule-table file relative to `file`, read from r's `key`.
cdb::RuleTable read_table_reference(const std::string& name, const fs::path& file, JsonObjectReader& r,
                                    const char* key) {
  const auto names = cdb::named_table_names();
  if (std::find(names.begin(), names.end(), name) != names.end()) return cdb::named_table(name);
  const fs::path p = relative_to(file, name);
  std::string reason;
  const PathKind kind = path_kind(p, reason);
  if (kind == PathKind::directory) r.fail(key, "expected \"sfcr\" or a rule-table file, got a directory: " + p.string());
  if (kind != PathKind::file) r.fail(key, "expected \"sfcr\" or a rule-table file, no such file: " + p.string() + reason);
  return referred(r.file(), r.pointer(key), [&] { return cdb::load_rule_table(p); });
}

cdb::RuleTable read_base(const std::string& base, const fs::path& file, JsonObjectReader& r) {
  return read_table_reference(base, file, r, "base");
}

nlohmann::json table_identity(const cdb::RuleTable& table) {
  nlohmann::json j = cdb::to_json(table);
  j.erase("provenance");
  j.erase("name");
  return j;
}

// "bbc": N, or "bbcs": [N, ...], "all" or "none"; and "behaviours": [patterns].
void read_behaviours(JsonObjectReader& root, Stage& s) {
  if (!root.has("behaviours")) return;
  const nlohmann::json& v = root.value("behaviours");
  std::vector<std::string> patterns;
  if (v.is_string()) patterns.push_back(v.get<std::string>());
  if (v.is_array()) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!v[i].is_string()) {
        throw InputError(root.file(), io::json_pointer_append(root.pointer("behaviours"), i),
                         "expected a parameter name or pattern (a string), got " + io::json_type_name(v[i]));
      }
      patterns.push_back(v[i].get<std::string>());
    }
  }
  if (patterns.empty()) {
    root.fail("behaviours", "expected \"all\" or a non-empty array of behaviour parameter names or patterns "
                            "(\"goal\", \"wall.v_mps[*\", \"obs.very_near_full_m\"), got " + v.dump());
  }
  try {
    s.behaviours = cdb::BehaviourCoding::select(patterns);
  } catch (const std::invalid_argument& e) {
    root.fail("behaviours", e.what());
  }
}

void read_coding(JsonObjectReader& root, Stage& s) {
  if (!root.has("bbcs")) {
    s.bbc = root.integer("bbc", 0, cdb::kBbcCount - 1);
    s.coding = cdb::RuleCoding::single(s.bbc);
    return;
  }
  if (root.has("bbc")) root.fail("bbcs", "give \"bbc\" (one) or \"bbcs\" (several), not both");
  const nlohmann::json& v = root.value("bbcs");
  if (v == "none") {
    if (!root.has("behaviours")) root.fail("bbcs", "\"none\" searches no code: give \"behaviours\" to tune");
    s.coding = cdb::RuleCoding::none();
    s.bbc = -1;
    return;
  }
  std::vector<int> bbcs;
  if (v.is_string() && v.get<std::string>() == "all") {
    bbcs = cdb::RuleCoding::all().bbcs();
  } else if (v.is_array() && !v.empty()) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      const std::string at = io::json_pointer_append(root.pointer("bbcs"), i);
      if (!v[i].is_number_integer() || v[i].get<std::int64_t>() < 0 || v[i].get<std::int64_t>() >= cdb::kBbcCount) {
        throw InputError(root.file(), at, "expected a bbc 0..7, got " + v[i].dump());
      }
      const int bbc = v[i].get<int>();
      if (std::find(bbcs.begin(), bbcs.end(), bbc) != bbcs.end()) throw InputError(root.file(), at, "bbc " + std::to_string(bbc) + " is listed twice");
      bbcs.push_back(bbc);
    }
  } else {
    root.fail("bbcs", "expected \"all\", \"none\" or a non-empty array of bbcs 0..7, got " + v.dump());
  }
  s.coding = cdb::RuleCoding(bbcs);
  s.bbc = s.coding.is_single() ? bbcs.front() : -1;
}

Objective read_objective(JsonObjectReader r) {
  Objective o;
  const std::string aggregate = r.choice_or("aggregate", "sum", {"sum", "tail"});
  o.aggregate = aggregate == "tail" ? Objective::Aggregate::tail : Objective::Aggregate::sum;
  o.tail_fraction = r.number_or("tail_fraction", o.tail_fraction, {.min = 0.0, .max = 1.0, .min_exclusive = true});
  o.tail_weight = r.number_or("tail_weight", o.tail_weight, io::kNonNegative);
  o.unreached_penalty = r.number_or("unreached_penalty", o.unreached_penalty, io::kNonNegative);
  o.code_penalty = r.number_or("code_penalty", o.code_penalty, io::kNonNegative);
  r.finish();
  return o;
}

nlohmann::json objective_json(const Objective& o) {
  nlohmann::json j = {{"aggregate", o.aggregate == Objective::Aggregate::tail ? "tail" : "sum"},
                      {"unreached_penalty", o.unreached_penalty},
                      {"code_penalty", o.code_penalty}};
  if (o.aggregate == Objective::Aggregate::tail) {
    j["tail_fraction"] = o.tail_fraction;
    j["tail_weight"] = o.tail_weight;
  }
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
  read_coding(root, s);
  read_behaviours(root, s);
  nlohmann::json field_contents;
  s.fields = read_fields(root, file, field_contents);
  s.weights = read_weights(root.object("weights"));
  if (root.has("swarm")) read_swarm(root.object("swarm"), s);
  nlohmann::json protected_contents;
  if (root.has("protect")) {
    JsonObjectReader p = root.object("protect");
    s.protect.penalty = p.number_or("penalty", s.protect.penalty, io::kNonNegative);
    if (p.has("fields")) s.protect.fields = read_fields(p, file, protected_contents);
    if (p.has("against")) {
      if (!s.protect.fields) p.fail("against", "compares the protected \"fields\" with a table: give \"fields\" too");
      s.protect.against = read_table_reference(p.string("against"), file, p, "against");
    }
    p.finish();
  }
  if (root.has("objective")) s.objective = read_objective(root.object("objective"));
  const double seed = root.number_or("seed", 1.0, {.min = 0.0, .max = 9007199254740992.0});
  if (seed != static_cast<double>(static_cast<std::uint64_t>(seed))) root.fail("seed", "expected a whole number");
  s.seed = static_cast<std::uint64_t>(seed);
  s.sonar_noise_std_m = root.number_or("sonar_noise_std_m", 0.0, io::kNonNegative);
  s.noise_repeats = static_cast<std::size_t>(root.integer_or("noise_repeats", 1, 1, 1000));
  if (s.noise_repeats > 1 && s.sonar_noise_std_m == 0.0) {
    root.fail("noise_repeats", "repeats of a field differ only by their sonar noise: give sonar_noise_std_m > 0");
  }
  out.canonical = {{"fields", field_contents},
                   {"weights", weights_json(s.weights)}, {"swarm", canonical_swarm(s.swarm, s.seed_base)},
                   {"protect", {{"penalty", s.protect.penalty}}},
                   {"sonar_noise_std_m", s.sonar_noise_std_m}};
  // Keys added after hashes were published enter the hash only when they are used.
  if (s.coding.is_single()) out.canonical["bbc"] = s.bbc;
  else out.canonical["bbcs"] = s.coding.bbcs();
  if (s.protect.fields) out.canonical["protect"]["fields"] = protected_contents;
  if (s.protect.against) out.canonical["protect"]["against"] = table_identity(*s.protect.against);
  if (!s.objective.is_default()) out.canonical["objective"] = objective_json(s.objective);
  if (s.noise_repeats != 1) out.canonical["noise_repeats"] = s.noise_repeats;
  if (!s.behaviours.empty()) out.canonical["behaviours"] = s.behaviours.names();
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
      std::string reason;
      const PathKind kind = path_kind(stage_path, reason);
      if (kind == PathKind::directory) throw InputError(file, at, "expected a stage experiment file, got a directory: " + stage_path.string());
      if (kind != PathKind::file) throw InputError(file, at, "no such stage file: " + stage_path.string() + reason);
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
      evaluation.fields = read_fields(ev, path, contents);
      evaluation.weights = read_weights(ev.object("weights"));
      ev.finish();
      e.evaluation = evaluation;
      e.canonical["evaluation"] = {{"fields", contents}, {"weights", weights_json(evaluation.weights)}};
    }
  }
  if (root.has("sets")) {
    JsonObjectReader sets = root.object("sets");
    for (const auto& [name, value] : root.value("sets").items()) {
      JsonObjectReader set = sets.object(name);
      Evaluation evaluation;
      nlohmann::json contents;  // not hashed: a set does not change what the run finds
      evaluation.fields = read_fields(set, path, contents);
      evaluation.weights = read_weights(set.object("weights"));
      set.finish();
      e.sets.emplace(name, std::move(evaluation));
    }
    sets.finish();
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

pso::Options stage_swarm_defaults() {
  pso::Options o;
  o.swarm_size = 20;
  o.velocity = pso::VelocityRule::inertia;
  o.inertia = pso::InertiaSchedule::sigmoid;
  o.topology = pso::Topology::global_best;
  o.stopping.max_iterations = 15;
  return o;
}

pso::Options swarm_options(const Stage& stage, const cdb::RuleTable& base) {
  pso::Options o = stage.swarm;
  o.seed = stage.seed;
  o.initial_positions.clear();
  if (stage.seed_base) o.initial_positions.push_back(base_position(stage, base));
  return o;
}

std::vector<double> base_position(const Stage& stage, const cdb::RuleTable& base) {
  const std::vector<int> codes = stage.coding.encode(base);
  std::vector<double> out(codes.begin(), codes.end());
  const std::vector<double> values = stage.behaviours.encode(base.behaviours.value_or(cdb::BehaviourParams{}));
  const auto bounds = stage.behaviours.bounds();
  for (std::size_t k = 0; k < values.size(); ++k) out.push_back(std::clamp(values[k], bounds[k].first, bounds[k].second));
  return out;
}

std::vector<FieldSource> evaluation_fields(const Experiment& e) {
  if (e.evaluation) return e.evaluation->fields;
  std::vector<FieldSource> out;
  for (const Stage& s : e.stages) {
    for (const FieldSource& f : s.fields) {
      if (std::none_of(out.begin(), out.end(), [&](const FieldSource& o) { return o.label() == f.label(); })) out.push_back(f);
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
