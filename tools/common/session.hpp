// The tools' view of their MPI place: psfc::mpi::Session when built with PSFC_MPI, else one
// process, so psfc-optimize and psfc-eval read the same either way (rank(), size(), active()).
#pragma once

#include <cstdio>
#include <cstdlib>

#if PSFC_HAVE_MPI
#include "psfc/mpi/session.hpp"
#endif

namespace psfc::tools {

#if PSFC_HAVE_MPI
using Session = mpi::Session;
#else
struct Session {  // without MPI: one process
  bool active() const noexcept { return false; }
  int rank() const noexcept { return 0; }
  int size() const noexcept { return 1; }
  [[noreturn]] void abandon(int status) {  // never called with one process; for the shared code paths
    std::fflush(nullptr);
    std::_Exit(status);
  }
};
#endif

}  // namespace psfc::tools
