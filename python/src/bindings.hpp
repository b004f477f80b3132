// The pieces of the Python module psfc._psfc, one file per concept. Each bind_* adds its
// classes and functions to the module; the helpers convert between Python and the libraries.
#pragma once

#include <memory>
#include <string>

#include <pybind11/pybind11.h>
#include <nlohmann/json.hpp>

#include "psfc/cdb/rule_table.hpp"
#include "psfc/eval/field.hpp"
#include "psfc/pso/record.hpp"

namespace psfc::python {

namespace py = pybind11;

/// A field as Python sees it: the field and its geometry, built once (eval::World).
struct PyField {
  std::shared_ptr<const eval::World> world;
};

/// Python value (dict, list, str, int, float, bool, None, numpy scalars and arrays) as JSON.
/// Non-finite floats become "inf", "-inf" and "nan", the toolkit's spelling of them in JSON.
[[nodiscard]] nlohmann::json to_json_value(const py::handle& value);
/// JSON as Python (dict, list, str, int, float, bool, None).
[[nodiscard]] py::object from_json_value(const nlohmann::json& value);

/// A rule table from a psfc.RuleTable, or a str naming a table ("sfcr") or a rule-table file.
[[nodiscard]] cdb::RuleTable table_argument(const py::handle& table);
/// A world from a psfc.Field or a path (str or os.PathLike) of a field file.
[[nodiscard]] std::shared_ptr<const eval::World> world_argument(const py::handle& field);

/// One iteration of a swarm as a dict: iteration, evaluations, cache_hits, best, mean, diversity,
/// inertia, elapsed_s (the keys of minimize's "records", and of run_experiment's progress).
[[nodiscard]] py::dict record_dict(const pso::IterationRecord& r);

void bind_pso(py::module_& m);
void bind_fields(py::module_& m);
void bind_controller(py::module_& m);
void bind_evaluate(py::module_& m);
void bind_experiment(py::module_& m);

}  // namespace psfc::python
