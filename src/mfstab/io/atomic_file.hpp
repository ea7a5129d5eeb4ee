// Atomic file output: write to a temporary name in the same folder, then rename, so that a reader
// (or an interrupted run) never leaves a half-written file behind.
#pragma once

#include <string>

namespace mfstab {

/// Throws std::runtime_error naming the path on failure; the temporary file is removed.
void write_file_atomically(const std::string& path, const std::string& content);

} // namespace mfstab
