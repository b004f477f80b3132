// Rule tables and the CDB controller: psfc.load_table, psfc.sfcr, psfc.RuleTable,
// psfc.Percept and psfc.Controller(table).command(percept) -> (v, omega).
#include <array>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "psfc/cdb/controller.hpp"
#include "psfc/io/input_error.hpp"

namespace psfc::python {
namespace {

namespace fs = std::filesystem;

/// What psfc-eval accepts as TABLE: a named table or a rule-table file.
cdb::RuleTable load_table(const std::string& name) {
  for (const auto& n : cdb::named_table_names()) {
    if (n == name) return cdb::named_table(name);
  }
  if (fs::is_directory(name)) throw io::InputError(name, "", "expected a rule-table file, got a directory");
  if (!fs::is_regular_file(name)) throw io::InputError(name, "", "no such rule-table file (and not a named table: sfcr)");
  return cdb::load_rule_table(name);
}

std::array<double, cdb::kSonarCount> sonar_argument(const std::vector<double>& sonar) {
  if (sonar.size() != cdb::kSonarCount) {
    throw std::invalid_argument("psfc.Percept: expected " + std::to_string(cdb::kSonarCount) +
                                " sonar ranges (sonar k at k * 22.5 deg CCW from the heading), got " +
                                std::to_string(sonar.size()));
  }
  std::array<double, cdb::kSonarCount> out{};
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = sonar[k];
  return out;
}

/// A robot at the origin facing +x with its target at (distance, angle): the context inputs
/// are then the given d_goal and delta_goal (up to rounding of cos and sin).
cdb::Percept percept_from_goal(const std::vector<double>& sonar, double distance_m, double angle_rad) {
  return cdb::Percept{sonar_argument(sonar), 0.0, 0.0, 0.0, distance_m * std::cos(angle_rad), distance_m * std::sin(angle_rad)};
}

py::dict inputs_dict(const cdb::ContextInputs& x) {
  py::dict d;
  d["d_front_m"] = x.d_front_m;
  d["d_left_m"] = x.d_left_m;
  d["d_right_m"] = x.d_right_m;
  d["d_goal_m"] = x.d_goal_m;
  d["delta_goal_rad"] = x.delta_goal_rad;
  return d;
}

}  // namespace

cdb::RuleTable table_argument(const py::handle& table) {
  if (py::isinstance<cdb::RuleTable>(table)) return table.cast<cdb::RuleTable>();
  if (py::isinstance<py::str>(table) || py::hasattr(table, "__fspath__")) {
    return load_table(table.cast<fs::path>().string());
  }
  throw py::type_error("expected a psfc.RuleTable, a named table (\"sfcr\") or the path of a rule-table file");
}

void bind_controller(py::module_& m) {
  py::class_<cdb::RuleTable>(m, "RuleTable", "A full set of fuzzy context rules (SPEC §7 rule-table file)")
      .def_readonly("name", &cdb::RuleTable::name)
      .def_readonly("base", &cdb::RuleTable::base)
      .def_readonly("bbc_threshold", &cdb::RuleTable::bbc_threshold)
      .def_property_readonly("provenance", [](const cdb::RuleTable& t) { return from_json_value(t.provenance); })
      .def_property_readonly(
          "behaviour_parameters",
          [](const cdb::RuleTable& t) -> py::object {
            if (!t.behaviours) return py::none();
            return from_json_value(cdb::to_json(*t.behaviours));
          },
          "the behaviours the table was tuned with (its file's \"behaviour_parameters\"), or None: the defaults")
      .def(
          "codes",
          [](const cdb::RuleTable& t, int bbc) {
            if (bbc < 0 || bbc >= cdb::kBbcCount) throw std::invalid_argument("bbc outside 0..7: " + std::to_string(bbc));
            py::array_t<int> out({py::ssize_t{cdb::kBehaviourCount}, py::ssize_t{cdb::kInputCount}});
            auto a = out.mutable_unchecked<2>();
            for (py::ssize_t b = 0; b < cdb::kBehaviourCount; ++b)
              for (py::ssize_t i = 0; i < cdb::kInputCount; ++i)
                a(b, i) = t.bbcs[static_cast<std::size_t>(bbc)].codes[static_cast<std::size_t>(b)][static_cast<std::size_t>(i)];
            return out;
          },
          py::arg("bbc"),
          "4 x 5 array of a bbc's -1/0/1 codes: rows obs, lwall, rwall, goal; columns d_front, d_left, "
          "d_right, d_goal, delta_goal")
      .def("to_json", [](const cdb::RuleTable& t) { return from_json_value(cdb::to_json(t)); })
      .def("text", &cdb::rule_table_text, "the file's text as save() writes it")
      .def("save", [](const cdb::RuleTable& t, const fs::path& path) { cdb::save_rule_table(t, path); }, py::arg("path"))
      .def("__eq__", [](const cdb::RuleTable& a, const cdb::RuleTable& b) { return a == b; })
      .def("__repr__", [](const cdb::RuleTable& t) { return "<psfc.RuleTable " + t.name + ">"; });
  m.def(
      "load_table", [](const std::string& path) { return load_table(path); }, py::arg("path"),
      "A rule-table file, or a named table (\"sfcr\"), as psfc-eval's TABLE");
  m.def("sfcr", &cdb::sfcr, "SPEC §4.5: the single fuzzy context rules, the same in every bbc");
  m.def(
      "behaviour_parameters",
      [] {
        const auto names = cdb::BehaviourParams::parameter_names();
        const auto bounds = cdb::BehaviourParams::parameter_bounds();
        const auto defaults = cdb::BehaviourParams{}.to_vector();
        py::list out;
        for (std::size_t i = 0; i < names.size(); ++i) {
          py::dict d;
          d["name"] = names[i];
          d["default"] = defaults[i];
          d["lower"] = bounds[i].first;
          d["upper"] = bounds[i].second;
          out.append(d);
        }
        return out;
      },
      "The behaviours' tunable numbers, in their order (experiment \"behaviours\" patterns match these names): "
      "name, default and search box (lower, upper)");
  m.def(
      "rule_table_from_json", [](const py::dict& d) { return cdb::rule_table_from_json(to_json_value(d), "<dict>"); },
      py::arg("table"), "A rule table from the dict of its file");

  py::class_<cdb::Percept>(m, "Percept", "What the controller sees: 16 sonar ranges, the pose and the target")
      .def(py::init([](const std::vector<double>& sonar, double target_x, double target_y, double x, double y,
                       double heading) {
             return cdb::Percept{sonar_argument(sonar), x, y, heading, target_x, target_y};
           }),
           py::arg("sonar"), py::arg("target_x"), py::arg("target_y"), py::arg("x") = 0.0, py::arg("y") = 0.0,
           py::arg("heading") = 0.0, "Percept(sonar, target_x, target_y, x=0, y=0, heading=0): field frame [m, rad]")
      .def_static("from_goal", &percept_from_goal, py::arg("sonar"), py::arg("goal_distance"), py::arg("goal_angle"),
                  "robot at the origin facing +x, target at goal_distance [m] and goal_angle [rad, CCW]")
      .def_property_readonly("sonar", [](const cdb::Percept& p) { return std::vector<double>(p.sonar_m.begin(), p.sonar_m.end()); })
      .def_readonly("x", &cdb::Percept::x_m)
      .def_readonly("y", &cdb::Percept::y_m)
      .def_readonly("heading", &cdb::Percept::heading_rad)
      .def_readonly("target_x", &cdb::Percept::target_x_m)
      .def_readonly("target_y", &cdb::Percept::target_y_m)
      .def("inputs", [](const cdb::Percept& p) { return inputs_dict(cdb::context_inputs(p)); },
           "the context inputs (SPEC §2) as a dict");

  py::class_<cdb::Controller>(m, "Controller", "The CDB controller (SPEC §4) of a rule table")
      .def(py::init([](const py::handle& table) { return cdb::Controller(table_argument(table)); }), py::arg("table"))
      .def(
          "command",
          [](const cdb::Controller& c, const cdb::Percept& p) {
            const cdb::Command cmd = c.command(p);
            return py::make_tuple(cmd.v_mps, cmd.omega_radps);
          },
          py::arg("percept"), "(v [m/s], omega [rad/s]) for a psfc.Percept")
      .def(
          "command",
          [](const cdb::Controller& c, const std::vector<double>& sonar, double goal_distance, double goal_angle) {
            const cdb::Command cmd = c.command(percept_from_goal(sonar, goal_distance, goal_angle));
            return py::make_tuple(cmd.v_mps, cmd.omega_radps);
          },
          py::arg("sonar"), py::arg("goal_distance"), py::arg("goal_angle"),
          "(v, omega) for 16 sonar ranges [m] and the goal's distance [m] and bearing [rad, CCW]")
      .def(
          "step",
          [](const cdb::Controller& c, const cdb::Percept& p) {
            const cdb::StepTrace t = c.step(p);
            py::dict d;
            d["command"] = py::make_tuple(t.command.v_mps, t.command.omega_radps);
            d["inputs"] = inputs_dict(t.inputs);
            d["memberships"] = std::vector<double>(t.memberships.begin(), t.memberships.end());
            d["bbc"] = t.bbc;
            d["weights"] = std::vector<double>(t.weights.begin(), t.weights.end());
            d["zero_weight"] = t.zero_weight;
            return d;
          },
          py::arg("percept"), "the command with its diagnostics: inputs, memberships, bbc, weights (obs, lwall, rwall, goal)")
      .def_property_readonly("table", [](const cdb::Controller& c) { return c.rules(); });
}

}  // namespace psfc::python
