// What every fuzz target treats as a finding. A loader may reject its input only with the
// documented error type, psfc::io::InputError (the checkpoint's swarm state included); any
// other exception escaping it is a bug (a tool would print a message without the file and
// JSON path, or exit with the wrong status), so it aborts and libFuzzer saves the input. Crashes,
// hangs (-timeout) and sanitizer reports are findings by themselves.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string_view>

#include "psfc/io/json_reader.hpp"

namespace psfc::fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

[[noreturn]] inline void finding(const char* what) {
  std::fprintf(stderr, "psfc fuzz finding: %s\n", what);
  std::abort();
}

/// Runs `body`; InputError is the expected rejection, everything else is a finding.
template <class Body>
int run_guarded(Body&& body) {
  try {
    body();
  } catch (const io::InputError&) {
    // The documented rejection: a message with the file and JSON path.
  } catch (const std::exception& error) {
    finding(error.what());
  } catch (...) {
    finding("a non-std exception");
  }
  return 0;
}

}  // namespace psfc::fuzz
