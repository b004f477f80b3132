// Rollouts and evaluations: psfc.rollout (one controller on one field, optionally recorded as
// psfc-eval --trace's columns) and psfc.evaluate (psfc-eval's library calls: the same numbers
// as psfc-eval --json). The simulations run with the GIL released.
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "psfc/eval/batch.hpp"
#include "psfc/eval/fitness.hpp"
#include "psfc/eval/rollout.hpp"
#include "psfc/eval/trace.hpp"

namespace psfc::python {
namespace {

eval::Weights weights_argument(const std::array<double, 4>& w) {
  for (double c : w) {
    if (!std::isfinite(c) || c < 0.0)
      throw std::invalid_argument("weights: expected four finite numbers >= 0 (c1, c2, c3, c4 of eq. 5)");
  }
  return {w[0], w[1], w[2], w[3]};
}

eval::SonarNoise noise_argument(double std_m, std::uint64_t seed) {
  if (!std::isfinite(std_m) || std_m < 0.0) throw std::invalid_argument("noise_std: expected a finite number >= 0 [m]");
  eval::SonarNoise n;
  n.std_m = std_m;
  n.seed = seed;
  return n;
}

int reached_targets(const eval::RolloutOutcome& o) {
  int n = 0;
  for (int t = 0; t < o.target_count; ++t) n += o.targets[static_cast<std::size_t>(t)].reached ? 1 : 0;
  return n;
}

int collisions(const eval::RolloutOutcome& o) {
  int n = 0;
  for (int t = 0; t < o.target_count; ++t) n += o.targets[static_cast<std::size_t>(t)].collisions;
  return n;
}

py::list target_list(const eval::RolloutOutcome& o) {
  py::list out;
  for (int i = 0; i < o.target_count; ++i) {
    const auto& t = o.targets[static_cast<std::size_t>(i)];
    py::dict d;
    d["steps_used"] = t.steps_used;
    d["steps_allowed"] = t.steps_allowed;
    d["reached"] = t.reached;
    d["distance_left_m"] = t.distance_left_m;
    d["leg_length_m"] = t.leg_length_m;
    d["collisions"] = t.collisions;
    d["delta_wall_sq_m2s"] = t.delta_wall_sq_m2s;
    d["zero_weight_steps"] = t.zero_weight_steps;
    out.append(d);
  }
  return out;
}

struct RolloutResult {
  std::string field;
  eval::RolloutOutcome outcome;
  eval::FitnessTerms terms;
  bool recorded = false;
  std::vector<eval::TraceRow> rows;
};

py::object trace_array(const RolloutResult& r) {
  if (!r.recorded) return py::none();
  py::array_t<double> out({static_cast<py::ssize_t>(r.rows.size()), static_cast<py::ssize_t>(eval::kTraceColumnCount)});
  auto a = out.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i)
    for (py::ssize_t j = 0; j < a.shape(1); ++j) a(i, j) = r.rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  return out;
}

py::list column_names() {
  py::list out;
  for (const auto& c : eval::trace_columns()) out.append(py::str(std::string(c)));
  return out;
}

/// One field's score, as a row of psfc-eval --json's "fields".
struct FieldResult {
  std::string field, file;
  int targets = 0, reached_targets = 0, steps = 0;
  eval::FitnessTerms terms;
  bool reached = false;
};

struct EvaluationResult {
  std::array<double, 4> weights{};
  std::vector<FieldResult> fields;
  double total = 0.0;
};

py::dict field_dict(const FieldResult& f) {
  py::dict d;
  d["field"] = f.field;
  d["file"] = f.file;
  d["targets"] = f.targets;
  d["reached_targets"] = f.reached_targets;
  d["steps"] = f.steps;
  d["fitness"] = f.terms.total;
  d["time"] = f.terms.time;
  d["way"] = f.terms.way;
  d["coll"] = f.terms.coll;
  d["wall"] = f.terms.wall;
  d["reached"] = f.reached;
  return d;
}

}  // namespace

void bind_evaluate(py::module_& m) {
  py::class_<RolloutResult>(m, "Rollout", "One rollout's outcome (eq. 5 terms) and, when recorded, its trajectory")
      .def_readonly("field", &RolloutResult::field)
      .def_property_readonly("fitness", [](const RolloutResult& r) { return r.terms.total; })
      .def_property_readonly("time", [](const RolloutResult& r) { return r.terms.time; })
      .def_property_readonly("way", [](const RolloutResult& r) { return r.terms.way; })
      .def_property_readonly("coll", [](const RolloutResult& r) { return r.terms.coll; })
      .def_property_readonly("wall", [](const RolloutResult& r) { return r.terms.wall; })
      .def_property_readonly("reached", [](const RolloutResult& r) { return reached_targets(r.outcome) == r.outcome.target_count; },
                             "every target reached")
      .def_property_readonly("reached_targets", [](const RolloutResult& r) { return reached_targets(r.outcome); })
      .def_property_readonly("collisions", [](const RolloutResult& r) { return collisions(r.outcome); },
                             "contact episodes over all legs")
      .def_property_readonly("steps", [](const RolloutResult& r) { return r.outcome.steps; })
      .def_property_readonly("final_pose",
                             [](const RolloutResult& r) {
                               const auto& p = r.outcome.final_pose;
                               return py::make_tuple(p.x_m, p.y_m, p.heading_rad);
                             })
      .def_property_readonly("steps_per_bbc", [](const RolloutResult& r) { return r.outcome.steps_per_bbc; })
      .def_property_readonly("targets", [](const RolloutResult& r) { return target_list(r.outcome); },
                             "per leg: steps_used, steps_allowed, reached, distance_left_m, leg_length_m, "
                             "collisions, delta_wall_sq_m2s, zero_weight_steps")
      .def_property_readonly("trace", &trace_array,
                             "steps x 34 array in the columns of psfc-eval --trace (None unless recorded)")
      .def_property_readonly_static("columns", [](const py::object&) { return column_names(); })
      .def_property_readonly(
          "trajectory",
          [](const RolloutResult& r) -> py::object {
            if (!r.recorded) return py::none();
            py::dict out;
            const py::array_t<double> a = trace_array(r);
            const auto names = eval::trace_columns();
            for (std::size_t j = 0; j < names.size(); ++j) {
              out[py::str(std::string(names[j]))] = a[py::make_tuple(py::slice(py::none(), py::none(), py::none()), j)].attr("copy")();
            }
            return out;
          },
          "dict: column name -> 1-D array (None unless recorded)")
      .def("__repr__", [](const RolloutResult& r) {
        return "<psfc.Rollout " + r.field + ": fitness " + py::repr(py::float_(r.terms.total)).cast<std::string>() +
               ", " + std::to_string(reached_targets(r.outcome)) + "/" + std::to_string(r.outcome.target_count) +
               " targets, " + std::to_string(r.outcome.steps) + " steps>";
      });

  m.def(
      "rollout",
      [](const py::handle& field, const py::handle& table, bool record, const std::array<double, 4>& weights,
         double noise_std, std::uint64_t noise_seed) {
        const auto world = world_argument(field);
        const cdb::Controller controller(table_argument(table));
        const eval::Weights w = weights_argument(weights);
        eval::RolloutOptions options;
        options.noise = noise_argument(noise_std, noise_seed);
        RolloutResult r;
        r.field = world->field.name;
        r.recorded = record;
        {
          py::gil_scoped_release release;
          eval::Recording recording;
          r.outcome = eval::rollout(*world, controller, options, record ? &recording : nullptr);
          r.terms = eval::fitness(r.outcome, w);
          if (record) r.rows = eval::trace_rows(recording);
        }
        return r;
      },
      py::arg("field"), py::arg("table"), py::arg("record") = true, py::arg("weights") = std::array<double, 4>{1, 1, 1, 1},
      py::arg("noise_std") = 0.0, py::arg("noise_seed") = 1,
      "rollout(field, table, record=True, weights=(1, 1, 1, 1), noise_std=0, noise_seed=1) -> Rollout");

  py::class_<FieldResult>(m, "FieldScore", "One field's row of psfc-eval --json")
      .def_readonly("field", &FieldResult::field)
      .def_readonly("file", &FieldResult::file)
      .def_readonly("targets", &FieldResult::targets)
      .def_readonly("reached_targets", &FieldResult::reached_targets)
      .def_readonly("steps", &FieldResult::steps)
      .def_property_readonly("fitness", [](const FieldResult& f) { return f.terms.total; })
      .def_property_readonly("time", [](const FieldResult& f) { return f.terms.time; })
      .def_property_readonly("way", [](const FieldResult& f) { return f.terms.way; })
      .def_property_readonly("coll", [](const FieldResult& f) { return f.terms.coll; })
      .def_property_readonly("wall", [](const FieldResult& f) { return f.terms.wall; })
      .def_readonly("reached", &FieldResult::reached, "every target reached")
      .def("to_dict", &field_dict)
      .def("__repr__", [](const FieldResult& f) {
        return "<psfc.FieldScore " + f.field + ": " + py::repr(py::float_(f.terms.total)).cast<std::string>() + ">";
      });
  py::class_<EvaluationResult>(m, "Evaluation", "A table on fields: psfc-eval --json as an object")
      .def_readonly("total", &EvaluationResult::total)
      .def_readonly("fields", &EvaluationResult::fields)
      .def_property_readonly("weights", [](const EvaluationResult& e) { return py::make_tuple(e.weights[0], e.weights[1], e.weights[2], e.weights[3]); })
      .def("to_dict", [](const EvaluationResult& e) {
        py::dict d;
        py::dict w;
        w["c1"] = e.weights[0];
        w["c2"] = e.weights[1];
        w["c3"] = e.weights[2];
        w["c4"] = e.weights[3];
        d["weights"] = w;
        py::list fields;
        for (const auto& f : e.fields) fields.append(field_dict(f));
        d["fields"] = fields;
        d["total"] = e.total;
        return d;
      });

  m.def(
      "evaluate",
      [](const py::handle& table, const py::iterable& fields, const std::array<double, 4>& weights, int threads,
         double noise_std, std::uint64_t noise_seed) {
        if (threads < 0) throw std::invalid_argument("threads: expected 0 (all cores) or more, got " + std::to_string(threads));
        const cdb::Controller controller(table_argument(table));
        std::vector<std::shared_ptr<const eval::World>> worlds;
        std::vector<std::string> files;
        for (const auto& f : fields) {
          worlds.push_back(world_argument(f));
          files.push_back(py::isinstance<PyField>(f) ? worlds.back()->field.file : py::str(f).cast<std::string>());
        }
        if (worlds.empty()) throw std::invalid_argument("psfc.evaluate: no fields");
        EvaluationResult out;
        out.weights = weights;
        const eval::Weights w = weights_argument(weights);
        eval::BatchOptions options;
        options.threads = threads;
        options.rollout.noise = noise_argument(noise_std, noise_seed);
        std::vector<eval::FieldScore> scores;
        {
          py::gil_scoped_release release;
          scores = eval::evaluate_table(worlds, controller, w, options);
        }
        for (std::size_t i = 0; i < scores.size(); ++i) {
          const auto& s = scores[i];
          out.fields.push_back({s.field, files[i], s.outcome.target_count, reached_targets(s.outcome), s.outcome.steps,
                                s.terms, s.reached_all});
          out.total += s.terms.total;
        }
        return out;
      },
      py::arg("table"), py::arg("fields"), py::arg("weights") = std::array<double, 4>{1, 1, 1, 1},
      py::arg("threads") = 0, py::arg("noise_std") = 0.0, py::arg("noise_seed") = 1,
      "evaluate(table, fields, weights=(1, 1, 1, 1), threads=0) -> Evaluation: psfc-eval --json's numbers.\n"
      "table: a psfc.RuleTable, \"sfcr\" or a rule-table path; fields: psfc.Field objects or field paths.");
}

}  // namespace psfc::python
