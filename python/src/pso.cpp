// psfc.pso.minimize: libpso's Swarm on a Python batch fitness. The options are libpso's by
// name, read by its own JSON reader (options_json.hpp). The swarm runs with the GIL released;
// the fitness is called with the GIL held, once per iteration, with the whole batch.
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "psfc/pso/options_json.hpp"
#include "psfc/pso/pso.hpp"

namespace psfc::python {
namespace {

/// A cached integer problem bounded only by an evaluation budget or a target may never end
/// (a converged swarm finds no new point; libpso refuses such a run without an observer). The
/// module's observer ends it after this many iterations in a row without a new distinct point:
/// stop reason "converged".
constexpr std::size_t kConvergedIterations = 100;

struct MinimizeResult {
  Eigen::VectorXd best_position;
  double best_fitness = 0.0;
  std::size_t evaluations = 0;
  std::size_t cache_hits = 0;
  std::string stop_reason;
  std::vector<pso::IterationRecord> records;
};

pso::Problem make_problem(const std::vector<double>& lower, const std::vector<double>& upper,
                          const std::vector<bool>& integer) {
  if (lower.size() != upper.size() || lower.size() != integer.size()) {
    throw std::invalid_argument("psfc.pso.minimize: lower, upper and integer differ in length (" +
                                std::to_string(lower.size()) + ", " + std::to_string(upper.size()) + ", " +
                                std::to_string(integer.size()) + ")");
  }
  pso::Problem problem;
  for (std::size_t d = 0; d < lower.size(); ++d) {
    problem.variables.push_back(
        {lower[d], upper[d], integer[d] ? pso::VariableKind::integer : pso::VariableKind::continuous});
  }
  return problem;
}

pso::Options read_options(const py::kwargs& options) {
  return pso::options_from_json(to_json_value(options), "psfc.pso.minimize options", "");
}

bool bounded_without_observer(const pso::Problem& problem, const pso::Options& o) {
  const auto& s = o.stopping;
  const bool cached = o.cache && problem.all_integer();
  return s.max_iterations > 0 || s.stall_iterations > 0 || s.wall_time_s > 0.0 || (!cached && s.max_evaluations > 0);
}

/// Runs the swarm with the GIL released. The observer takes the GIL between iterations to let
/// Ctrl-C (and any other signal handler) raise; a Python exception ends the run and is re-raised.
MinimizeResult run_swarm(pso::Problem problem, pso::Options options) {
  const auto& s = options.stopping;
  if (s.max_iterations == 0 && s.max_evaluations == 0 && s.stall_iterations == 0 && s.wall_time_s <= 0.0 &&
      !(s.target_fitness > -std::numeric_limits<double>::infinity())) {
    throw std::invalid_argument(
        "psfc.pso.minimize: no stopping criterion: give max_iterations, max_evaluations, stall_iterations, "
        "wall_time_s or target_fitness");
  }
  const bool guard = !bounded_without_observer(problem, options);
  std::optional<py::error_already_set> error;
  bool converged = false;
  std::size_t last_evaluations = 0, without_new = 0;
  pso::Result result;
  {
    py::gil_scoped_release release;
    pso::Swarm swarm(std::move(problem), std::move(options));
    result = swarm.run([&](const pso::IterationRecord& r) {
      {
        py::gil_scoped_acquire acquire;
        if (PyErr_CheckSignals() != 0) {
          error.emplace();
          return false;
        }
      }
      without_new = r.evaluations == last_evaluations ? without_new + 1 : 0;
      last_evaluations = r.evaluations;
      if (guard && without_new >= kConvergedIterations) {
        converged = true;
        return false;
      }
      return true;
    });
  }
  if (error) throw std::move(*error);
  MinimizeResult out;
  out.best_position = result.best_position;
  out.best_fitness = result.best_fitness;
  out.evaluations = result.evaluations;
  out.cache_hits = result.cache_hits;
  out.stop_reason = converged ? "converged" : std::string(pso::to_string(result.stop_reason));
  out.records = std::move(result.records);
  return out;
}

MinimizeResult minimize(const std::vector<double>& lower, const std::vector<double>& upper,
                        const std::vector<bool>& integer, py::function fitness, const py::kwargs& kwargs) {
  pso::Problem problem = make_problem(lower, upper, integer);
  pso::Options options = read_options(kwargs);
  // A handle, not a py::function: the swarm copies and destroys its problem without the GIL,
  // and `fitness` outlives it.
  const py::handle callable = fitness;
  problem.fitness = [callable](const Eigen::Ref<const Eigen::MatrixXd>& x, Eigen::Ref<Eigen::VectorXd> f) {
    const auto rows = static_cast<py::ssize_t>(x.rows());
    const auto cols = static_cast<py::ssize_t>(x.cols());
    if (rows == 0) return;
    py::gil_scoped_acquire acquire;
    py::array_t<double> batch({rows, cols});
    auto b = batch.mutable_unchecked<2>();
    for (py::ssize_t i = 0; i < rows; ++i)
      for (py::ssize_t j = 0; j < cols; ++j) b(i, j) = x(i, j);
    py::object returned = callable(batch);
    auto values = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(returned);
    if (!values) {  // ensure() clears the conversion's error: say what was wrong here
      throw py::type_error("psfc.pso.minimize: the fitness must return numbers (a 1-D float array), got " +
                           py::repr(returned).cast<std::string>().substr(0, 80));
    }
    if (values.ndim() != 1 || values.shape(0) != rows) {
      throw py::value_error("psfc.pso.minimize: the fitness must return one value per row: a 1-D array of " +
                            std::to_string(rows) + " values for a batch of shape (" + std::to_string(rows) + ", " +
                            std::to_string(cols) + ")");
    }
    auto v = values.unchecked<1>();
    for (py::ssize_t i = 0; i < rows; ++i) f(i) = v(i);
  };
  return run_swarm(std::move(problem), std::move(options));
}

/// The same run on a C++ fitness (for tests and the overhead benchmark): "first" (x_0),
/// "abs" (Σ |x_d − target_d|) or "sphere" (Σ (x_d − target_d)²), summed in dimension order.
MinimizeResult minimize_builtin(const std::vector<double>& lower, const std::vector<double>& upper,
                                const std::vector<bool>& integer, const std::string& name,
                                const std::vector<double>& target, const py::kwargs& kwargs) {
  pso::Problem problem = make_problem(lower, upper, integer);
  pso::Options options = read_options(kwargs);
  if (name != "first" && target.size() != lower.size())
    throw std::invalid_argument("psfc.pso._minimize_builtin: target needs one value per dimension");
  if (name == "first") {
    problem.fitness = [](const Eigen::Ref<const Eigen::MatrixXd>& x, Eigen::Ref<Eigen::VectorXd> f) { f = x.col(0); };
  } else if (name == "abs" || name == "sphere") {
    const bool square = name == "sphere";
    problem.fitness = [target, square](const Eigen::Ref<const Eigen::MatrixXd>& x, Eigen::Ref<Eigen::VectorXd> f) {
      for (Eigen::Index i = 0; i < x.rows(); ++i) {
        double sum = 0.0;
        for (Eigen::Index d = 0; d < x.cols(); ++d) {
          const double e = x(i, d) - target[static_cast<std::size_t>(d)];
          sum += square ? e * e : std::abs(e);
        }
        f(i) = sum;
      }
    };
  } else {
    throw std::invalid_argument("psfc.pso._minimize_builtin: unknown function \"" + name + "\" (first, abs, sphere)");
  }
  return run_swarm(std::move(problem), std::move(options));
}

}  // namespace

py::dict record_dict(const pso::IterationRecord& r) {
  py::dict d;
  d["iteration"] = r.iteration;
  d["evaluations"] = r.evaluations;
  d["cache_hits"] = r.cache_hits;
  d["best"] = r.best;
  d["mean"] = r.mean;
  d["diversity"] = r.diversity;
  d["inertia"] = r.inertia;
  d["elapsed_s"] = r.elapsed_s;
  return d;
}

void bind_pso(py::module_& m) {
  py::module_ p = m.def_submodule("pso", "libpso: particle swarm optimisation of a batch fitness");
  py::class_<MinimizeResult>(p, "Result", "What psfc.pso.minimize found")
      .def_property_readonly("best_position", [](const MinimizeResult& r) { return r.best_position; },
                             "best point (problem units, integers exact), 1-D float64 array")
      .def_readonly("best_fitness", &MinimizeResult::best_fitness)
      .def_readonly("evaluations", &MinimizeResult::evaluations, "distinct fitness evaluations")
      .def_readonly("cache_hits", &MinimizeResult::cache_hits)
      .def_readonly("stop_reason", &MinimizeResult::stop_reason)
      .def_property_readonly("iterations", [](const MinimizeResult& r) { return r.records.size(); })
      .def_property_readonly(
          "records",
          [](const MinimizeResult& r) {
            py::list out;
            for (const auto& rec : r.records) out.append(record_dict(rec));
            return out;
          },
          "one dict per iteration: iteration, evaluations, cache_hits, best, mean, diversity, inertia, elapsed_s")
      .def("__repr__", [](const MinimizeResult& r) {
        return "<psfc.pso.Result best_fitness=" + py::repr(py::float_(r.best_fitness)).cast<std::string>() +
               " evaluations=" + std::to_string(r.evaluations) + " stop_reason=" + r.stop_reason + ">";
      });
  p.def("minimize", &minimize, py::arg("lower"), py::arg("upper"), py::arg("integer"), py::arg("fitness"),
        "minimize(lower, upper, integer, fitness, **options) -> Result\n\n"
        "fitness(x) gets a 2-D float64 array (one row per candidate, integer columns exact) once per\n"
        "iteration and returns one value per row. options: libpso's Options by name (swarm_size,\n"
        "velocity, topology, max_iterations, max_evaluations, seed, ...), checked as in its JSON files.");
  p.def("_minimize_builtin", &minimize_builtin, py::arg("lower"), py::arg("upper"), py::arg("integer"),
        py::arg("function"), py::arg("target") = std::vector<double>{},
        "minimize on a C++ fitness (\"first\", \"abs\", \"sphere\"), for tests and benchmarks");
  p.def("option_names", [] {
    py::list out;
    for (const auto& k : pso::option_keys()) out.append(py::str(std::string(k)));
    return out;
  });
  p.def("default_options", [] { return from_json_value(pso::to_json(pso::Options{})); },
        "libpso's default Options as a dict");
}

}  // namespace psfc::python
