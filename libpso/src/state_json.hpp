#pragma once
// The building blocks of the swarm state's JSON (Swarm::state_json, Swarm::from_state), shared
// by every part that writes and reads its own members. A fault is an io::InputError at the
// state's pointer in its file followed by the member's path ("ck.json: /swarm/velocities/3/7:
// expected a number ..."); the messages are those the checkpoint corpus expects
// (tests/bad-inputs/checkpoint/*.expect).

#include <cstddef>
#include <cstdint>
#include <string>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "json_number.hpp"

namespace psfc::pso::detail {

template <class Matrix>
nlohmann::json matrix_json(const Matrix& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index d = 0; d < m.cols(); ++d) row.push_back(number_json(m(i, d)));
    rows.push_back(std::move(row));
  }
  return rows;
}

nlohmann::json vector_json(const Eigen::VectorXd& v);

/// Reads a swarm state that sits at `pointer` in `file`; each getter names the path (inside the
/// state) of what it reads.
class StateReader {
 public:
  StateReader(const std::string& file, const std::string& pointer) : file_(file), pointer_(pointer) {}

  [[noreturn]] void fail(const std::string& path, const std::string& message) const;

  /// `object[key]`, which must exist; `path` is the object's.
  const nlohmann::json& member(const nlohmann::json& object, const std::string& path, const char* key) const;
  /// A number, or "inf", "-inf", "nan".
  double number(const nlohmann::json& j, const std::string& path) const;
  std::uint64_t count(const nlohmann::json& j, const std::string& path) const;
  bool boolean(const nlohmann::json& j, const std::string& path) const;
  /// An array of exactly `size` elements.
  const nlohmann::json& array(const nlohmann::json& j, const std::string& path, std::size_t size) const;
  void expect_string(const nlohmann::json& j, const std::string& path, std::string_view expected) const;
  /// A particle index below `size`.
  std::size_t particle(const nlohmann::json& j, const std::string& path, std::size_t size) const;

  /// Fills `out` (sized already) from an array of its size.
  void vector(const nlohmann::json& j, const std::string& path, Eigen::VectorXd& out) const;
  /// Fills `out` (sized already) from an array of rows of its size.
  template <class Matrix>
  void matrix(const nlohmann::json& j, const std::string& path, Matrix& out) const {
    array(j, path, static_cast<std::size_t>(out.rows()));
    for (Eigen::Index i = 0; i < out.rows(); ++i) {
      const std::string row_path = path + "/" + std::to_string(i);
      const nlohmann::json& row = array(j[static_cast<std::size_t>(i)], row_path, static_cast<std::size_t>(out.cols()));
      for (Eigen::Index d = 0; d < out.cols(); ++d)
        out(i, d) = number(row[static_cast<std::size_t>(d)], row_path + "/" + std::to_string(d));
    }
  }

 private:
  const std::string& file_;
  const std::string& pointer_;
};

}  // namespace psfc::pso::detail
