// Outputs appear whole or not at all: a file is written to a temporary name beside it and
// renamed into place, so a reader (or a run killed half-way) never sees half a file.
//
//   psfc::io::write_file_atomically("results/bbc7.json", text);
#pragma once

#include <filesystem>
#include <string_view>

namespace psfc::io {

// Writes `contents` to a temporary file next to `path`, then renames it over `path`, so a
// reader never sees a half-written file. Throws std::runtime_error naming the path on failure.
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);

}  // namespace psfc::io
