#include "psfc/run/field_source.hpp"

#include <exception>

#include <omp.h>

namespace psfc::run {
namespace {

std::string key_of(const FieldSource& s) {
  // Generated names are unique within an experiment: the reader refuses two sets whose fields
  // would share names.
  return s.generated ? "generated:" + s.generated->name : s.file.lexically_normal().string();
}

WorldPtr build(const FieldSource& s) {
  return std::make_shared<const eval::World>(s.generated ? eval::make_world(*s.generated) : eval::load_world(s.file));
}

}  // namespace

std::string FieldSource::label() const { return generated ? "generated:" + generated->name : file.generic_string(); }

std::string FieldSource::name() const { return generated ? generated->name : eval::load_field(file).name; }

WorldPtr WorldCache::get(const FieldSource& source) {
  const std::string key = key_of(source);
  auto it = worlds_.find(key);
  if (it == worlds_.end()) it = worlds_.emplace(key, build(source)).first;
  return it->second;
}

std::vector<WorldPtr> WorldCache::get(const std::vector<FieldSource>& sources) {
  // The new ones first, in parallel; the first error (in list order) is rethrown.
  std::vector<std::size_t> missing;
  std::map<std::string, std::size_t> first_of;
  for (std::size_t i = 0; i < sources.size(); ++i) {
    const std::string key = key_of(sources[i]);
    if (worlds_.count(key) == 0 && first_of.emplace(key, i).second) missing.push_back(i);
  }
  std::vector<WorldPtr> built(missing.size());
  std::vector<std::exception_ptr> errors(missing.size());
  const long long count = static_cast<long long>(missing.size());
#pragma omp parallel for schedule(dynamic, 1)
  for (long long k = 0; k < count; ++k) {
    try {
      built[static_cast<std::size_t>(k)] = build(sources[missing[static_cast<std::size_t>(k)]]);
    } catch (...) {
      errors[static_cast<std::size_t>(k)] = std::current_exception();
    }
  }
  for (std::size_t k = 0; k < missing.size(); ++k) {
    if (errors[k]) std::rethrow_exception(errors[k]);
    worlds_.emplace(key_of(sources[missing[k]]), built[k]);
  }
  std::vector<WorldPtr> out;
  out.reserve(sources.size());
  for (const auto& s : sources) out.push_back(worlds_.at(key_of(s)));
  return out;
}

}  // namespace psfc::run
