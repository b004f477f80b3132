// libFuzzer target: the experiment loader, run::load_experiment, on a file path as the tools call
// it. An experiment names its fields, stages and base table by paths relative to itself, so
// LLVMFuzzerInitialize copies the shipped experiments/ (with fields/) and the rule tables of
// results/ into a fresh temporary folder, and each input is written there as
// experiments/fuzz-input.json beside them. The folder is removed at exit.
// Besides loading, it calls what the tools call next on a loaded experiment (swarm_options per
// stage, evaluation_fields, evaluation_weights where defined): none may throw anything.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "fuzz_guard.hpp"
#include "psfc/run/experiment.hpp"

namespace fs = std::filesystem;

namespace {

fs::path g_root;   // the temporary copy of the repository's experiments/ and results/
fs::path g_input;  // where each input is written

void remove_root() {
  std::error_code ignored;
  if (!g_root.empty()) fs::remove_all(g_root, ignored);
}

void copy_json_files(const fs::path& from, const fs::path& to) {
  fs::create_directories(to);
  for (const fs::directory_entry& entry : fs::directory_iterator(from)) {
    if (entry.is_regular_file() && entry.path().extension() == ".json") {
      fs::copy_file(entry.path(), to / entry.path().filename());
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const fs::path source(PSFC_SOURCE_DIR);
  std::string pattern = (fs::temp_directory_path() / "psfc-fuzz-experiment-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) psfc::fuzz::finding("cannot create a temporary folder");
  g_root = pattern;
  std::atexit(remove_root);
  copy_json_files(source / "experiments", g_root / "experiments");
  copy_json_files(source / "experiments" / "fields", g_root / "experiments" / "fields");
  copy_json_files(source / "results", g_root / "results");
  g_input = g_root / "experiments" / "fuzz-input.json";
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace psfc;
  {
    std::ofstream out(g_input, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out) fuzz::finding("cannot write the input file");
  }
  return fuzz::run_guarded([&] {
    const run::Experiment e = run::load_experiment(g_input);
    for (const run::Stage& stage : e.stages) (void)run::swarm_options(stage, e.base_table);
    (void)run::evaluation_fields(e);
    if (!e.staged || e.evaluation) (void)run::evaluation_weights(e);
  });
}
