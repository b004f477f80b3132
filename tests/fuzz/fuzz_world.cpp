// libFuzzer target: eval::make_world on every field the loader accepts (eval::field_from_json):
// the outer walls, wall and obstacle segments, the ray-cast grid and the sonar sector table
// that every rollout reads. Whatever geometry the loader lets through must build without a
// crash, a sanitizer report, an exception or an unbounded allocation (-rss_limit_mb).
#include <cstddef>
#include <cstdint>
#include <utility>

#include "fuzz_guard.hpp"
#include "psfc/eval/field.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace psfc;
  return fuzz::run_guarded([&] {
    const nlohmann::json doc = io::parse_json_text(fuzz::as_text(data, size), "fuzz-field.json");
    eval::Field field = eval::field_from_json(doc, "fuzz-field.json");
    const eval::World world = eval::make_world(std::move(field));
    (void)world;
  });
}
