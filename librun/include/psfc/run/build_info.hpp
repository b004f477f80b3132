// What the toolkit says about itself in provenance and --version: its version and the git commit
// of the sources it was built from (asked at run time, so a rebuilt tree reports its own commit;
// "" for an installed copy whose sources are gone).
#pragma once

#include <string>

namespace psfc::run {

/// The project version, e.g. "0.1.0".
[[nodiscard]] std::string tool_version();

/// `git rev-parse HEAD` of the source tree the library was built from, with "-dirty" when
/// tracked files differ; "" when git or the repository is not there.
[[nodiscard]] std::string git_commit();

}  // namespace psfc::run
