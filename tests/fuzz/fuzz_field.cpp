// libFuzzer target: the field loader (io::parse_json_text + eval::field_from_json, what
// load_field does after reading the file). An accepted field must load again from its to_json.
// eval::make_world on accepted fields is fuzz_world.cpp: it builds the sonar sector table,
// which costs ~0.1 s per field under ASan and would starve the loader of executions here.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_guard.hpp"
#include "psfc/eval/field.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace psfc;
  return fuzz::run_guarded([&] {
    const nlohmann::json doc = io::parse_json_text(fuzz::as_text(data, size), "fuzz-field.json");
    const eval::Field field = eval::field_from_json(doc, "fuzz-field.json");
    try {
      (void)eval::field_from_json(eval::to_json(field), "round-trip");
    } catch (const io::InputError& error) {
      fuzz::finding((std::string("an accepted field does not load again: ") + error.what()).c_str());
    }
  });
}
