// psfc._psfc: the Python module's compiled part. Bad input of every kind (a fault in a file,
// an option out of range) is a ValueError carrying the library's message, which names the file
// and the JSON path.
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "bindings.hpp"
#include "psfc/io/input_error.hpp"

PYBIND11_MODULE(_psfc, m) {
  namespace py = pybind11;
  m.doc() = "PSFC toolkit: particle swarm optimisation, fuzzy behaviour coordination, robot simulator";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const psfc::io::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const std::invalid_argument& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const nlohmann::json::exception& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  psfc::python::bind_pso(m);
  psfc::python::bind_fields(m);
  psfc::python::bind_controller(m);
  psfc::python::bind_evaluate(m);
  psfc::python::bind_experiment(m);
}
