// Runs one fuzz target's LLVMFuzzerTestOneInput on files, without libFuzzer, so that ctest
// (Release and ASan + UBSan builds, GCC) puts the shipped files, the bad-input corpus and every
// past finding through the same loader checks the fuzzer makes.
//
//   replay-field FILE_OR_FOLDER...   (folders: their regular files but *.expect; missing: skipped)
//
// A finding aborts (fuzz_guard.hpp); the last "replaying" line names the input. Exits 1 when no
// input was found at all (a misconfigured test must not pass by doing nothing).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
extern "C" __attribute__((weak)) int LLVMFuzzerInitialize(int* argc, char*** argv);

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  if (LLVMFuzzerInitialize) LLVMFuzzerInitialize(&argc, &argv);
  std::vector<fs::path> inputs;
  for (int i = 1; i < argc; ++i) {
    const fs::path p(argv[i]);
    if (fs::is_directory(p)) {
      for (const fs::directory_entry& entry : fs::directory_iterator(p)) {
        if (entry.is_regular_file() && entry.path().extension() != ".expect") inputs.push_back(entry.path());
      }
    } else if (fs::is_regular_file(p)) {
      inputs.push_back(p);
    }
  }
  std::sort(inputs.begin(), inputs.end());
  for (const fs::path& p : inputs) {
    std::fprintf(stderr, "replaying %s\n", p.c_str());
    std::ifstream in(p, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  }
  std::printf("replayed %zu inputs, no finding\n", inputs.size());
  return inputs.empty() ? 1 : 0;
}
