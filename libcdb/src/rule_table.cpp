#include "psfc/cdb/rule_table.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "psfc/io/atomic_file.hpp"
#include "psfc/io/json_reader.hpp"

namespace psfc::cdb {

namespace {

std::string in_quotes(std::string_view s) {
  std::string out(1, '"');
  out.append(s);
  out.push_back('"');
  return out;
}

std::string active_list(int bbc) {
  std::string out;
  for (int b = 0; b < kBehaviourCount; ++b) {
    if (is_active(bbc, static_cast<Behaviour>(b))) {
      out += (out.empty() ? "" : ", ") + std::string(kBehaviourNames[b]);
    }
  }
  return out;
}

const char* t_norm_name(TNorm t) { return t == TNorm::min ? "min" : "product"; }

nlohmann::ordered_json ordered(const RuleTable& table) {
  nlohmann::ordered_json out;
  out["format"] = kRuleTableFormat;
  out["version"] = kRuleTableVersion;
  out["name"] = table.name;
  out["inputs"] = kInputNames;
  out["behaviours"] = kBehaviourNames;
  const Memberships& m = table.memberships;
  auto near_json = [](const NearTerm& t) { return nlohmann::ordered_json{{"a", t.a_m}, {"b", t.b_m}}; };
  out["memberships"] = {{"d_front", near_json(m.d_front)},
                        {"d_left", near_json(m.d_left)},
                        {"d_right", near_json(m.d_right)},
                        {"d_goal", near_json(m.d_goal)},
                        {"delta_goal", {{"c", m.aligned_c_rad}}}};
  out["t_norm"] = t_norm_name(table.t_norm);
  out["bbc_threshold"] = table.bbc_threshold;
  out["base"] = table.base;
  nlohmann::ordered_json bbcs = nlohmann::ordered_json::array();
  for (int k = 0; k < kBbcCount; ++k) {
    nlohmann::ordered_json codes = nlohmann::ordered_json::object();
    for (int b = 0; b < kBehaviourCount; ++b) {
      if (!is_active(k, static_cast<Behaviour>(b))) continue;
      nlohmann::ordered_json code = nlohmann::ordered_json::array();
      for (std::int8_t c : table.bbcs[k].codes[b]) code.push_back(static_cast<int>(c));
      codes[std::string(kBehaviourNames[b])] = code;
    }
    bbcs.push_back({{"bbc", k}, {"codes", codes}});
  }
  out["bbcs"] = bbcs;
  if (table.behaviours) out["behaviour_parameters"] = nlohmann::ordered_json(to_json(*table.behaviours));
  out["provenance"] = nlohmann::ordered_json(table.provenance);
  return out;
}

// Pretty printer: like dump(2), but arrays of plain values stay on one line, so each code
// vector reads as one row.
void print(const nlohmann::ordered_json& j, int indent, std::string& out) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  const std::string inner(static_cast<std::size_t>(indent + 2), ' ');
  const auto all_plain = [](const auto& container) {
    return std::none_of(container.begin(), container.end(), [](const auto& e) { return e.is_structured(); });
  };
  if (j.is_object() && !j.empty() && j.size() <= 3 && all_plain(j)) {  // {"a": 0.8, "b": 1.2}
    out += "{";
    bool first = true;
    for (const auto& item : j.items()) {
      out += (first ? "" : ", ") + nlohmann::ordered_json(item.key()).dump() + ": " + item.value().dump();
      first = false;
    }
    out += "}";
  } else if (j.is_object() && !j.empty()) {
    out += "{\n";
    bool first = true;
    for (const auto& item : j.items()) {
      if (!first) out += ",\n";
      first = false;
      out += inner + nlohmann::ordered_json(item.key()).dump() + ": ";
      print(item.value(), indent + 2, out);
    }
    out += "\n" + pad + "}";
  } else if (j.is_array() && !j.empty()) {
    if (all_plain(j)) {
      out += "[";
      for (std::size_t i = 0; i < j.size(); ++i) out += (i ? ", " : "") + j[i].dump();
      out += "]";
      return;
    }
    out += "[\n";
    for (std::size_t i = 0; i < j.size(); ++i) {
      out += (i ? ",\n" : "") + inner;
      print(j[i], indent + 2, out);
    }
    out += "\n" + pad + "]";
  } else {
    out += j.dump();
  }
}

NearTerm read_near(io::JsonObjectReader& memberships, std::string_view key, NearTerm fallback) {
  if (!memberships.has(key)) {
    (void)memberships.optional_value(key);
    return fallback;
  }
  io::JsonObjectReader term = memberships.object(key);
  NearTerm t{};
  t.a_m = term.number("a", io::kNonNegative);
  t.b_m = term.number("b", io::kNonNegative);
  if (!(t.a_m < t.b_m)) {
    term.fail("b", "NEAR needs a < b, got a = " + term.value("a").dump() + " and b = " +
                       term.value("b").dump());
  }
  term.finish();
  return t;
}

void check_names(io::JsonObjectReader& root, std::string_view key, const auto& names) {
  const nlohmann::json* v = root.optional_value(key);
  if (v == nullptr) return;
  nlohmann::json expected = nlohmann::json::array();
  for (auto n : names) expected.push_back(std::string(n));
  if (*v != expected) {
    root.fail(key, "this version uses the fixed order " + expected.dump() + ", got " + v->dump());
  }
}

RuleCode read_code(const nlohmann::json& v, const std::string& file, const std::string& pointer) {
  if (!v.is_array() || v.size() != kInputCount) {
    throw io::InputError(file, pointer,
                     "expected an array of 5 codes (d_front, d_left, d_right, d_goal, delta_goal), got " +
                         (v.is_array() ? "an array of " + std::to_string(v.size()) : io::json_type_name(v)));
  }
  RuleCode code{};
  for (std::size_t j = 0; j < kInputCount; ++j) {
    const nlohmann::json& c = v[j];
    const bool ok = c.is_number_integer() && c.get<std::int64_t>() >= -1 && c.get<std::int64_t>() <= 1;
    if (!ok) {
      throw io::InputError(file, io::json_pointer_append(pointer, j),
                       "expected a rule code -1, 0 or 1, got " + c.dump());
    }
    code[j] = static_cast<std::int8_t>(c.get<int>());
  }
  return code;
}

}  // namespace

RuleTable sfcr() {
  RuleTable t;
  t.name = "sfcr";
  t.base = "sfcr";
  const RuleCode obs = {1, 0, 0, 0, 0};
  const RuleCode lwall = {0, 1, 0, 0, 0};
  const RuleCode rwall = {0, 0, 1, 0, 0};
  const RuleCode goal = {-1, -1, -1, 0, 0};  // the paper's example particle
  for (int k = 0; k < kBbcCount; ++k) {
    BbcRules& r = t.bbcs[k];
    if (is_active(k, Behaviour::obs)) r.codes[static_cast<int>(Behaviour::obs)] = obs;
    if (is_active(k, Behaviour::lwall)) r.codes[static_cast<int>(Behaviour::lwall)] = lwall;
    if (is_active(k, Behaviour::rwall)) r.codes[static_cast<int>(Behaviour::rwall)] = rwall;
    r.codes[static_cast<int>(Behaviour::goal)] = goal;
  }
  t.provenance = {{"source", "built-in SFCR baseline (SPEC 4.5)"}};
  return t;
}

std::vector<std::string> named_table_names() { return {"sfcr"}; }

RuleTable named_table(std::string_view name) {
  if (name == "sfcr") return sfcr();
  std::string known;
  for (const auto& n : named_table_names()) known += (known.empty() ? "" : ", ") + in_quotes(n);
  throw std::invalid_argument("unknown rule table " + in_quotes(name) + " (known: " + known + ")");
}

void validate(const RuleTable& table) {
  auto fail = [&](const std::string& what) {
    throw std::invalid_argument("rule table \"" + table.name + "\": " + what);
  };
  const Memberships& m = table.memberships;
  const std::pair<const char*, NearTerm> terms[] = {
      {"d_front", m.d_front}, {"d_left", m.d_left}, {"d_right", m.d_right}, {"d_goal", m.d_goal}};
  for (const auto& [name, t] : terms) {
    if (!(std::isfinite(t.a_m) && std::isfinite(t.b_m) && t.a_m >= 0.0 && t.a_m < t.b_m)) {
      fail(std::string("NEAR of ") + name + " needs 0 <= a < b, got a = " + std::to_string(t.a_m) +
           ", b = " + std::to_string(t.b_m));
    }
  }
  if (!(std::isfinite(m.aligned_c_rad) && m.aligned_c_rad > 0.0)) fail("ALIGNED needs c > 0");
  if (!(table.bbc_threshold >= 0.0 && table.bbc_threshold < 1.0)) fail("bbc_threshold must be in [0, 1)");
  for (int k = 0; k < kBbcCount; ++k) {
    for (int b = 0; b < kBehaviourCount; ++b) {
      for (std::int8_t c : table.bbcs[k].codes[b]) {
        if (c < -1 || c > 1) {
          fail("bbc " + std::to_string(k) + " " + std::string(kBehaviourNames[b]) + ": code " +
               std::to_string(c) + " is outside {-1, 0, 1}");
        }
      }
    }
  }
}

nlohmann::json to_json(const RuleTable& table) { return nlohmann::json(ordered(table)); }

std::string rule_table_text(const RuleTable& table) {
  std::string out;
  print(ordered(table), 0, out);
  out += "\n";
  return out;
}

void save_rule_table(const RuleTable& table, const std::filesystem::path& path) {
  io::write_file_atomically(path, rule_table_text(table));
}

RuleTable load_rule_table(const std::filesystem::path& path) {
  return rule_table_from_json(io::read_json_file(path), path.string());
}

RuleTable rule_table_from_json(const nlohmann::json& json, const std::string& file) {
  io::JsonObjectReader root(json, file);
  const std::string format = root.string("format");
  if (format != kRuleTableFormat) {
    root.fail("format", "expected " + in_quotes(kRuleTableFormat) + ", got " + in_quotes(format));
  }
  const int version = root.integer("version");
  if (version != kRuleTableVersion) {
    root.fail("version", "unsupported version " + std::to_string(version) + " (this build reads version " +
                             std::to_string(kRuleTableVersion) + ")");
  }
  RuleTable table;
  table.name = root.string_or("name", "");
  check_names(root, "inputs", kInputNames);
  check_names(root, "behaviours", kBehaviourNames);

  if (root.has("memberships")) {
    io::JsonObjectReader m = root.object("memberships");
    Memberships& out = table.memberships;
    out.d_front = read_near(m, "d_front", out.d_front);
    out.d_left = read_near(m, "d_left", out.d_left);
    out.d_right = read_near(m, "d_right", out.d_right);
    out.d_goal = read_near(m, "d_goal", out.d_goal);
    if (m.has("delta_goal")) {
      io::JsonObjectReader d = m.object("delta_goal");
      out.aligned_c_rad = d.number("c", {.min = 0.0, .max = std::numbers::pi, .min_exclusive = true});
      d.finish();
    } else {
      (void)m.optional_value("delta_goal");
    }
    m.finish();
  } else {
    (void)root.optional_value("memberships");
  }

  table.t_norm = root.choice_or("t_norm", "min", {"min", "product"}) == "min" ? TNorm::min : TNorm::product;
  table.bbc_threshold = root.number_or("bbc_threshold", 0.0, {.min = 0.0, .max = 1.0, .max_exclusive = true});

  table.base = root.string_or("base", "sfcr");
  try {
    table.bbcs = named_table(table.base).bbcs;
  } catch (const std::invalid_argument& e) {
    root.fail("base", e.what());
  }

  const nlohmann::json& bbcs = root.array("bbcs");
  std::array<std::string, kBbcCount> first_at{};
  for (std::size_t i = 0; i < bbcs.size(); ++i) {
    io::JsonObjectReader entry(bbcs[i], file, io::json_pointer_append(root.pointer("bbcs"), i));
    const int k = entry.integer("bbc", 0, kBbcCount - 1);
    if (table.from_file[k]) {
      entry.fail("bbc", "bbc " + std::to_string(k) + " is given twice (first at " + first_at[k] + ")");
    }
    table.from_file[k] = true;
    first_at[k] = entry.pointer();
    io::JsonObjectReader codes = entry.object("codes");
    BbcRules rules;
    for (int b = 0; b < kBehaviourCount; ++b) {
      const std::string_view name = kBehaviourNames[b];
      if (!is_active(k, static_cast<Behaviour>(b))) {
        if (codes.has(name)) {
          codes.fail(name, "bbc " + std::to_string(k) + " does not activate " + std::string(name) +
                               " (it activates " + active_list(k) + ")");
        }
        continue;
      }
      if (!codes.has(name)) {
        codes.fail_here("missing the codes of " + std::string(name) + ": bbc " + std::to_string(k) +
                        " activates " + active_list(k));
      }
      rules.codes[b] = read_code(codes.value(name), file, codes.pointer(name));
    }
    codes.finish();
    entry.finish();
    table.bbcs[k] = rules;
  }

  if (const nlohmann::json* b = root.optional_value("behaviour_parameters")) {
    table.behaviours = behaviour_params_from_json(*b, file, root.pointer("behaviour_parameters"));
  }
  if (const nlohmann::json* p = root.optional_value("provenance")) {
    if (!p->is_object()) root.fail("provenance", "expected an object, got " + io::json_type_name(*p));
    table.provenance = *p;
  }
  root.finish();
  return table;
}

}  // namespace psfc::cdb
