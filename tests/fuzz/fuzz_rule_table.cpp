// libFuzzer target: the rule-table loader (io::parse_json_text + cdb::rule_table_from_json, what
// load_rule_table does after reading the file). A table the loader accepts must also pass
// cdb::validate (the Controller's check), build a Controller, and survive a to_json round trip
// unchanged but for from_file: a table that loads once loads again, with the same rules.
#include <cstddef>
#include <cstdint>

#include "fuzz_guard.hpp"
#include "psfc/cdb/cdb.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace psfc;
  return fuzz::run_guarded([&] {
    const nlohmann::json doc = io::parse_json_text(fuzz::as_text(data, size), "fuzz-table.json");
    const cdb::RuleTable table = cdb::rule_table_from_json(doc, "fuzz-table.json");
    cdb::validate(table);  // std::invalid_argument here: the loader let a bad table through
    const cdb::Controller controller(table);
    (void)controller;
    cdb::RuleTable again;
    try {
      again = cdb::rule_table_from_json(cdb::to_json(table), "round-trip");
    } catch (const io::InputError& error) {
      fuzz::finding((std::string("an accepted table does not load again: ") + error.what()).c_str());
    }
    // to_json writes all eight bbcs (rule_table.hpp), so the reread table has every from_file
    // set; which bbcs came from the base is the one thing the round trip may change.
    again.from_file = table.from_file;
    if (!(again == table)) fuzz::finding("to_json round trip changed an accepted table");
  });
}
