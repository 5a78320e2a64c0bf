// Debian's HDF5 is the serial build, which is not thread-safe: every call
// into the library, from any thread of the process, holds this one lock
// (the snapshot worker writes while the step goes on, an analysis may read
// on several threads). Recursive, so that an entry point may call another.
#pragma once

#include <mutex>

namespace grainlog::log {

[[nodiscard]] std::unique_lock<std::recursive_mutex> lockHdf5();

}  // namespace grainlog::log
