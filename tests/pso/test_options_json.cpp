// Options <-> JSON and the enums' names: every field round-trips (non-finite doubles included),
// absent keys keep the defaults, and bad input is an io::InputError naming the file, the JSON
// pointer and what was expected.
#include <catch2/catch.hpp>

#include <array>
#include <limits>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <psfc/pso/pso.hpp>

using namespace psfc::pso;
using nlohmann::json;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The JSON keys in the order of Options' fields (Stopping's in its place).
constexpr std::array<std::string_view, 26> kKeys = {
    "swarm_size",       "velocity",         "inertia",           "inertia_start",
    "inertia_end",      "sigmoid_n",        "cognitive",         "social",
    "refresh_gap",      "learning_probability_min",              "learning_probability_max",
    "topology",         "informants",       "velocity_clamp",    "bounds",
    "max_iterations",   "max_evaluations",  "target_fitness",    "stall_iterations",
    "wall_time_s",      "seed",             "initial_positions", "mutation_probability",
    "mutation_centre",  "local_search_stall", "cache"};

// Every field of Options as references, Stopping's flattened, in the order of kKeys. The
// structured bindings stop compiling when Options or Stopping gains or loses a field: the new
// field then needs its key in src/options_json.cpp and in kKeys.
auto fields(const Options& o) {
  const auto& [swarm_size, velocity, inertia, inertia_start, inertia_end, sigmoid_n, cognitive, social, refresh_gap,
               learning_probability_min, learning_probability_max, topology, informants, velocity_clamp, bounds,
               stopping, seed, initial_positions, mutation_probability, mutation_centre, local_search_stall, cache] = o;
  const auto& [max_iterations, max_evaluations, target_fitness, stall_iterations, wall_time_s] = stopping;
  return std::tie(swarm_size, velocity, inertia, inertia_start, inertia_end, sigmoid_n, cognitive, social, refresh_gap,
                  learning_probability_min, learning_probability_max, topology, informants, velocity_clamp, bounds,
                  max_iterations, max_evaluations, target_fitness, stall_iterations, wall_time_s, seed,
                  initial_positions, mutation_probability, mutation_centre, local_search_stall, cache);
}
static_assert(std::tuple_size_v<decltype(fields(Options{}))> == kKeys.size());

// The keys of the fields whose values differ between a and b.
template <std::size_t... K>
std::vector<std::string> differing(const Options& a, const Options& b, std::index_sequence<K...>) {
  const auto fa = fields(a), fb = fields(b);
  std::vector<std::string> out;
  ((std::get<K>(fa) == std::get<K>(fb) ? void() : void(out.emplace_back(kKeys[K]))), ...);
  return out;
}
std::vector<std::string> differing(const Options& a, const Options& b) {
  return differing(a, b, std::make_index_sequence<kKeys.size()>());
}

// Every field away from its default.
Options changed() {
  Options o;
  o.swarm_size = 17;
  o.velocity = VelocityRule::spso2011;
  o.inertia = InertiaSchedule::sigmoid;
  o.inertia_start = 0.8125;
  o.inertia_end = 0.3;
  o.sigmoid_n = 0.4;
  o.cognitive = 1.75;
  o.social = 0.0;
  o.refresh_gap = 3;
  o.learning_probability_min = 0.1;
  o.learning_probability_max = 0.9;
  o.topology = Topology::adaptive_random;
  o.informants = 5;
  o.velocity_clamp = kInf;
  o.bounds = BoundHandling::reflect;
  o.stopping.max_iterations = 123;
  o.stopping.max_evaluations = 4567;
  o.stopping.target_fitness = 1e-9;
  o.stopping.stall_iterations = 30;
  o.stopping.wall_time_s = 2.5;
  o.seed = 18446744073709551557ULL;  // above 2^63: JSON's unsigned integers carry it exactly
  o.initial_positions = {{1.0, -1.0, 0.0}, {0.1, 0.2, 0.30000000000000004}};
  o.mutation_probability = 0.05;
  o.mutation_centre = MutationCentre::personal_best;
  o.local_search_stall = 3;
  o.cache = false;
  return o;
}

std::vector<std::string> all_keys() { return {kKeys.begin(), kKeys.end()}; }

// The error of reading `options` as the block "/swarm" of run.json.
psfc::io::InputError read_error(const json& options) {
  try {
    (void)options_from_json(options, "run.json", "/swarm");
  } catch (const psfc::io::InputError& e) {
    return e;
  }
  return psfc::io::InputError("(none)", "(none)", "no error");
}

}  // namespace

TEST_CASE("options JSON: the keys are the field names, one per field") {
  const std::vector<std::string_view> keys(option_keys().begin(), option_keys().end());
  CHECK(keys == std::vector<std::string_view>(kKeys.begin(), kKeys.end()));
  const json j = to_json(changed());
  CHECK(j.size() == kKeys.size());
  for (std::string_view key : kKeys) CHECK(j.contains(std::string(key)));
}

TEST_CASE("options JSON: every field round-trips, through text") {
  const Options o = changed();
  REQUIRE(differing(Options{}, o) == all_keys());  // each field really is away from its default
  const Options back = options_from_json(json::parse(to_json(o).dump()), "run.json");
  CHECK(differing(o, back).empty());
}

TEST_CASE("options JSON: the defaults round-trip, unset coefficients as null and -inf as a string") {
  const json j = to_json(Options{});
  CHECK(j["target_fitness"] == "-inf");
  CHECK(j["cognitive"].is_null());
  CHECK(j["social"].is_null());
  CHECK(j["velocity"] == "comprehensive_learning");
  CHECK(j["initial_positions"] == json::array());
  CHECK(differing(Options{}, options_from_json(json::parse(j.dump()), "run.json")).empty());
}

TEST_CASE("options JSON: absent keys keep the given defaults, null unsets a coefficient") {
  const Options base = changed();
  const Options o = options_from_json(json{{"swarm_size", 9}, {"social", nullptr}}, "run.json", "", base);
  CHECK(differing(base, o) == std::vector<std::string>{"swarm_size", "social"});
  CHECK(o.swarm_size == 9);
  CHECK_FALSE(o.social.has_value());
  CHECK(differing(base, options_from_json(json::object(), "run.json", "", base)).empty());
}

TEST_CASE("options JSON: infinite values where a field allows them") {
  const Options o = options_from_json(
      json{{"target_fitness", "inf"}, {"velocity_clamp", "-inf"}, {"wall_time_s", "inf"}}, "run.json");
  CHECK(o.stopping.target_fitness == kInf);
  CHECK(o.velocity_clamp == -kInf);
  CHECK(o.stopping.wall_time_s == kInf);
  CHECK(read_error(json{{"target_fitness", "nan"}}).json_path() == "/swarm/target_fitness");
  CHECK(read_error(json{{"wall_time_s", "-inf"}}).json_path() == "/swarm/wall_time_s");
  const auto finite_only = read_error(json{{"inertia_start", "inf"}});
  CHECK(finite_only.json_path() == "/swarm/inertia_start");
  CHECK(finite_only.message() == "expected a finite number >= 0, got \"inf\"");
}

TEST_CASE("options JSON: an unknown key is refused, the known keys listed") {
  const auto e = read_error(json{{"swarm_size", 10}, {"swarm_sise", 10}});
  CHECK(e.file() == "run.json");
  CHECK(e.json_path() == "/swarm/swarm_sise");
  CHECK_THAT(e.message(), Catch::StartsWith("unknown key \"swarm_sise\" (known keys here: \"swarm_size\", "));
  for (std::string_view key : kKeys) {
    std::string quoted(1, '"');  // appended, not "\"" + key: GCC 12 warns falsely (-Wrestrict) on that
    quoted.append(key).push_back('"');
    CHECK_THAT(e.message(), Catch::Contains(quoted));
  }
}

TEST_CASE("options JSON: wrong types name the path and what was expected") {
  CHECK(std::string(read_error(json{{"swarm_size", "ten"}}).what()) ==
        "run.json: /swarm/swarm_size: expected an integer in [1, 4294967295], got a string");
  CHECK(read_error(json{{"max_iterations", 2.5}}).message() == "expected a non-negative integer, got a number");
  CHECK(read_error(json{{"cache", "yes"}}).message() == "expected true or false, got a string");
  CHECK(read_error(json{{"cognitive", "x"}}).message() == "expected a finite number >= 0 or null, got \"x\"");
  CHECK(read_error(json{{"mutation_probability", true}}).message() == "expected a number in [0, 1], got a boolean");
  CHECK(read_error(json{{"target_fitness", "low"}}).message() ==
        "expected a number or \"inf\", \"-inf\", got \"low\"");
  CHECK(read_error(json{{"initial_positions", 1}}).json_path() == "/swarm/initial_positions");
  CHECK(read_error(json{{"initial_positions", {{1, 2, "x"}}}}).json_path() == "/swarm/initial_positions/0/2");
  CHECK(read_error(json{{"initial_positions", {{1, 2}, 3}}}).json_path() == "/swarm/initial_positions/1");
  CHECK(read_error(json::array()).json_path() == "/swarm");
}

TEST_CASE("options JSON: values out of range name the path and the range") {
  const auto check = [](const json& bad, const std::string& path, const std::string& message) {
    const auto e = read_error(bad);
    CHECK(e.json_path() == path);
    CHECK(e.message() == message);
  };
  check(json{{"swarm_size", 0}}, "/swarm/swarm_size", "expected an integer in [1, 4294967295], got 0");
  check(json{{"swarm_size", 4294967296ULL}}, "/swarm/swarm_size", "expected an integer in [1, 4294967295], got 4294967296");
  check(json{{"refresh_gap", 0}}, "/swarm/refresh_gap", "expected an integer >= 1, got 0");
  check(json{{"informants", 0}}, "/swarm/informants", "expected an integer >= 1, got 0");
  check(json{{"seed", -1}}, "/swarm/seed", "expected a non-negative integer, got -1");
  check(json{{"learning_probability_max", 1.5}}, "/swarm/learning_probability_max", "expected a number in [0, 1], got 1.5");
  check(json{{"learning_probability_min", -0.5}}, "/swarm/learning_probability_min", "expected a number in [0, 1], got -0.5");
  check(json{{"mutation_probability", 2}}, "/swarm/mutation_probability", "expected a number in [0, 1], got 2");
  check(json{{"wall_time_s", -1}}, "/swarm/wall_time_s", "expected a number >= 0 or \"inf\", got -1");
  check(json{{"initial_positions", {{1, 2}, {1, 2, 3}}}}, "/swarm/initial_positions/1",
        "expected 2 numbers (as position 0), got 3");
}

TEST_CASE("options JSON: a bad enum name lists the choices") {
  const auto e = read_error(json{{"topology", "star"}});
  CHECK(e.json_path() == "/swarm/topology");
  CHECK(e.message() ==
        "expected one of \"global_best\", \"ring\", \"von_neumann\", \"adaptive_random\", got \"star\"");
  CHECK(read_error(json{{"velocity", 3}}).message() ==
        "expected one of \"inertia\", \"constriction\", \"spso2011\", \"comprehensive_learning\", got an integer");
  CHECK(read_error(json{{"bounds", "Absorb"}}).message() == "expected one of \"absorb\", \"reflect\", \"random\", got \"Absorb\"");
}

TEST_CASE("options JSON inside a larger object: the caller's keys, finish() and refused keys") {
  const json block = {{"swarm_size", 12}, {"threads", 4}, {"seed", 7}};
  const std::array<RefusedKey, 1> refused = {RefusedKey{"seed", "set by the experiment's \"seed\", not per stage"}};
  {
    psfc::io::JsonObjectReader r(block, "exp.json", "/stages/0/swarm");
    Options o;
    try {
      read_options(r, o, refused);
      FAIL("the refused key was read");
    } catch (const psfc::io::InputError& e) {
      CHECK(std::string(e.what()) == "exp.json: /stages/0/swarm/seed: set by the experiment's \"seed\", not per stage");
    }
  }
  json without_seed = block;
  without_seed.erase("seed");
  psfc::io::JsonObjectReader r(without_seed, "exp.json", "/stages/0/swarm");
  Options o;
  o.seed = 99;
  read_options(r, o, refused);
  CHECK(o.swarm_size == 12);
  CHECK(o.seed == 99);
  CHECK(r.integer("threads") == 4);
  CHECK_NOTHROW(r.finish());

  psfc::io::JsonObjectReader unread(block, "exp.json", "/swarm");
  Options p;
  read_options(unread, p);
  CHECK(p.seed == 7);
  CHECK_THROWS_WITH(unread.finish(), Catch::Contains("/swarm/threads") && Catch::Contains("unknown key"));

  const std::array<RefusedKey, 1> not_an_option = {RefusedKey{"threads", "no"}};
  psfc::io::JsonObjectReader any(block, "exp.json");
  CHECK_THROWS_AS(read_options(any, p, not_an_option), std::invalid_argument);
  CHECK_THROWS_WITH(options_from_json(block, "exp.json", "/swarm", Options{}, refused),
                    Catch::Contains("/swarm/seed"));
}

TEST_CASE("enum names: to_string and from_string are inverse, unknown names are nullopt") {
  const auto round_trip = []<class Enum>(Enum) {
    const auto all = names<Enum>();
    REQUIRE_FALSE(all.empty());
    for (std::size_t k = 0; k < all.size(); ++k) {
      const auto value = static_cast<Enum>(k);
      CHECK(to_string(value) == all[k]);
      CHECK(from_string<Enum>(all[k]) == value);
    }
    CHECK_FALSE(from_string<Enum>("no such name").has_value());
    CHECK_FALSE(from_string<Enum>("").has_value());
    CHECK(to_string(static_cast<Enum>(all.size())) == "?");
    CHECK(name_list<Enum>().size() == all.size());
  };
  round_trip(VariableKind{});
  round_trip(VelocityRule{});
  round_trip(InertiaSchedule{});
  round_trip(Topology{});
  round_trip(BoundHandling{});
  round_trip(MutationCentre{});
  round_trip(StopReason{});
}

TEST_CASE("enum names: the names options files and states have always used") {
  CHECK(to_string(VelocityRule::comprehensive_learning) == "comprehensive_learning");
  CHECK(to_string(Topology::von_neumann) == "von_neumann");
  CHECK(to_string(MutationCentre::personal_best) == "personal_best");
  CHECK(to_string(StopReason::space_exhausted) == "space_exhausted");
  CHECK(to_string(InertiaSchedule::sigmoid) == "sigmoid");
  CHECK(to_string(BoundHandling::random) == "random");
  CHECK(from_string<VelocityRule>("inertia") == VelocityRule::inertia);
  CHECK(quoted_names<MutationCentre>() == "\"position\", \"personal_best\"");
  CHECK(name_list<StopReason>() == std::vector<std::string>{"running", "max_iterations", "max_evaluations",
                                                           "target_fitness", "stall", "wall_time", "callback",
                                                           "space_exhausted"});
}
