#include "state_json.hpp"

#include "psfc/io/input_error.hpp"

namespace psfc::pso::detail {

using nlohmann::json;

json vector_json(const Eigen::VectorXd& v) {
  json out = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(number_json(v(i)));
  return out;
}

void StateReader::fail(const std::string& path, const std::string& message) const {
  throw io::InputError(file_, pointer_ + path, message);
}

const json& StateReader::member(const json& object, const std::string& path, const char* key) const {
  if (!object.is_object()) fail(path, "expected an object");
  const auto it = object.find(key);
  if (it == object.end()) fail(path + "/" + key, "missing (expected a value here)");
  return *it;
}

double StateReader::number(const json& j, const std::string& path) const {
  if (j.is_number()) return j.get<double>();
  if (const auto special = non_finite_number(j)) return *special;
  fail(path, "expected a number (or \"inf\", \"-inf\", \"nan\")");
}

std::uint64_t StateReader::count(const json& j, const std::string& path) const {
  if (j.is_number_unsigned()) return j.get<std::uint64_t>();
  if (j.is_number_integer() && j.get<std::int64_t>() >= 0) return j.get<std::uint64_t>();
  fail(path, "expected a non-negative integer");
}

bool StateReader::boolean(const json& j, const std::string& path) const {
  if (!j.is_boolean()) fail(path, "expected true or false");
  return j.get<bool>();
}

const json& StateReader::array(const json& j, const std::string& path, std::size_t size) const {
  if (!j.is_array()) fail(path, "expected an array of " + std::to_string(size) + " values");
  if (j.size() != size)
    fail(path, "expected an array of " + std::to_string(size) + " values, found " + std::to_string(j.size()));
  return j;
}

void StateReader::expect_string(const json& j, const std::string& path, std::string_view expected) const {
  if (!j.is_string() || j.get_ref<const std::string&>() != expected)
    fail(path, "expected \"" + std::string(expected) + "\"");
}

std::size_t StateReader::particle(const json& j, const std::string& path, std::size_t size) const {
  const std::uint64_t i = count(j, path);
  if (i >= size) fail(path, "expected a particle index below " + std::to_string(size));
  return static_cast<std::size_t>(i);
}

void StateReader::vector(const json& j, const std::string& path, Eigen::VectorXd& out) const {
  array(j, path, static_cast<std::size_t>(out.size()));
  for (Eigen::Index i = 0; i < out.size(); ++i)
    out(i) = number(j[static_cast<std::size_t>(i)], path + "/" + std::to_string(i));
}

}  // namespace psfc::pso::detail
