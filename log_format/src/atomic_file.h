// Publishing a finished file under its final name in one atomic step.
#pragma once

#include <string>

namespace grainlog::log {

// A temporary name beside `path` (same directory, so rename is atomic).
std::string temporaryPathFor(const std::string& path);

// Flushes `temporary` to disk, renames it to `path` and flushes the
// directory entry, so that after a crash either the old or the new file
// exists, never a partial one. Throws FormatError on failure.
void publishFile(const std::string& temporary, const std::string& path);

// Writes `size` bytes to a temporary beside `path`, every write checked,
// then publishFile. On any failure (a full disk) throws FormatError naming
// `path` and the cause, and leaves no temporary behind.
void publishBytes(const std::string& path, const char* data, size_t size);

}  // namespace grainlog::log
