// psfc.run_experiment: librun's StagedRun, as psfc-optimize drives it, from Python. The swarm
// runs with the GIL released; between iterations the observer takes it to call `progress` and
// to let Ctrl-C raise KeyboardInterrupt (the run is asked to stop and ends cleanly).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.hpp"
#include "psfc/run/experiment.hpp"
#include "psfc/run/staged_run.hpp"

namespace psfc::python {
namespace {

struct ExperimentResult {
  std::string name;
  std::string hash;
  bool done = false;
  cdb::RuleTable table;
  std::vector<nlohmann::json> stages;
  std::string log;
  std::size_t evaluations = 0;
  std::size_t cache_hits = 0;
  double elapsed_s = 0.0;
};

py::dict report_dict(const run::StepReport& r) {
  py::dict d = record_dict(r.record);
  d["stage"] = r.stage;
  d["stage_count"] = r.stage_count;
  d["bbcs"] = r.bbcs;
  d["stage_iterations"] = r.stage_iterations;
  d["stage_evaluations"] = r.stage_evaluations;
  d["iterations_done"] = r.iterations_done;
  d["iterations_total"] = r.iterations_total;
  d["stage_finished"] = r.stage_finished;
  return d;
}

ExperimentResult run_experiment(const std::filesystem::path& path, std::optional<std::uint64_t> seed,
                                const py::object& progress, std::optional<int> threads) {
  if (threads && *threads < 1) throw std::invalid_argument("threads: expected at least 1, got " + std::to_string(*threads));
  if (!progress.is_none() && !PyCallable_Check(progress.ptr())) throw py::type_error("progress: expected a callable or None");
  run::ExperimentOverrides overrides;
  overrides.seed = seed;
  overrides.threads = threads;
  std::optional<py::error_already_set> error;
  ExperimentResult out;
  {
    py::gil_scoped_release release;
    run::Experiment e = run::load_experiment(path, overrides);
    out.name = e.name;
    out.hash = e.hash;
    run::RunOptions options;
    options.tool = "psfc.run_experiment";
    run::StagedRun staged(std::move(e), options);
    out.done = staged.run([&](const run::StepReport& r) {
      py::gil_scoped_acquire acquire;
      try {
        if (!progress.is_none()) {
          py::object keep_going = progress(report_dict(r));
          if (!keep_going.is_none() && !py::bool_(keep_going)) return false;
        }
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      } catch (py::error_already_set& e) {
        error.emplace(std::move(e));
        staged.request_stop();
        return false;
      }
      return true;
    });
    out.table = out.done ? staged.result() : staged.table();
    for (const auto& s : staged.stages_done()) out.stages.push_back(run::to_json(s));
    out.log = staged.log();
    out.evaluations = staged.evaluations();
    out.cache_hits = staged.cache_hits();
    out.elapsed_s = staged.elapsed_s();
  }
  if (error) throw std::move(*error);
  return out;
}

}  // namespace

void bind_experiment(py::module_& m) {
  py::class_<ExperimentResult>(m, "ExperimentResult", "What psfc.run_experiment produced")
      .def_readonly("name", &ExperimentResult::name)
      .def_readonly("hash", &ExperimentResult::hash, "the experiment's content hash")
      .def_readonly("done", &ExperimentResult::done, "False when progress returned False")
      .def_readonly("table", &ExperimentResult::table, "the rule table (with provenance when done)")
      .def_property_readonly(
          "stages",
          [](const ExperimentResult& r) {
            py::list out;
            for (const auto& s : r.stages) out.append(from_json_value(s));
            return out;
          },
          "one summary dict per finished stage (the provenance's \"stages\" form)")
      .def_readonly("log", &ExperimentResult::log, "the per-iteration CSV psfc-optimize writes")
      .def_readonly("evaluations", &ExperimentResult::evaluations)
      .def_readonly("cache_hits", &ExperimentResult::cache_hits)
      .def_readonly("elapsed_s", &ExperimentResult::elapsed_s);
  m.def("run_experiment", &run_experiment, py::arg("path"), py::arg("seed") = py::none(),
        py::arg("progress") = py::none(), py::arg("threads") = py::none(),
        "run_experiment(path, seed=None, progress=None, threads=None) -> ExperimentResult\n\n"
        "Runs an experiment file as psfc-optimize does (seed: as --seed; threads: as --threads; the\n"
        "result does not depend on it). progress(report) is called after every iteration with a dict\n"
        "(stage, iteration, best, ...); returning False stops the run. Ctrl-C raises KeyboardInterrupt\n"
        "after the iteration in progress. Nothing is written: save the table with result.table.save().");
}

}  // namespace psfc::python
