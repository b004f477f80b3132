// Python values <-> nlohmann::json, so that keyword arguments reach the libraries' strict JSON
// readers (the same names, ranges and messages as in the toolkit's files).
#include <cmath>
#include <string>

#include "bindings.hpp"

namespace psfc::python {

nlohmann::json to_json_value(const py::handle& value) {
  if (value.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) {
    const auto v = value.cast<py::int_>();
    if (py::int_(0) > v) return value.cast<long long>();
    return value.cast<unsigned long long>();
  }
  if (py::isinstance<py::float_>(value)) {
    const double v = value.cast<double>();
    if (std::isnan(v)) return "nan";
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    return v;
  }
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::dict>(value)) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [k, v] : value.cast<py::dict>()) out[py::str(k).cast<std::string>()] = to_json_value(v);
    return out;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& v : value) out.push_back(to_json_value(v));
    return out;
  }
  // numpy arrays and scalars (and anything else with tolist(): its plain Python value).
  if (py::hasattr(value, "tolist")) return to_json_value(value.attr("tolist")());
  if (py::hasattr(value, "__fspath__")) return py::str(value.attr("__fspath__")()).cast<std::string>();
  throw py::type_error("cannot pass a " + py::str(py::type::of(value).attr("__name__")).cast<std::string>() +
                       " as an option value (expected a number, bool, str, list, dict or None)");
}

py::object from_json_value(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null: return py::none();
    case nlohmann::json::value_t::boolean: return py::bool_(value.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(value.get<long long>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(value.get<unsigned long long>());
    case nlohmann::json::value_t::number_float: return py::float_(value.get<double>());
    case nlohmann::json::value_t::string: return py::str(value.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list out;
      for (const auto& v : value) out.append(from_json_value(v));
      return out;
    }
    case nlohmann::json::value_t::object: {
      py::dict out;
      for (const auto& [k, v] : value.items()) out[py::str(k)] = from_json_value(v);
      return out;
    }
    default: return py::none();  // binary and discarded values do not occur in the toolkit's JSON
  }
}

}  // namespace psfc::python
