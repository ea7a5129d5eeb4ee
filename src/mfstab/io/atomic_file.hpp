// Atomic file output: write to a temporary name in the same folder, then rename, so that a reader
// (or an interrupted run) never leaves a half-written file behind.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace mfstab {

/// Throws std::runtime_error naming the path on failure; the temporary file is removed.
void write_file_atomically(const std::string& path, const std::string& content);

/// The files of one output, (path, content) each, all or none: each written to <path>.part first
/// (a failure removes the parts), then renamed; a failed rename removes the files renamed so far
/// and the other parts, so that no table is left without its companions. Throws
/// std::runtime_error naming the file (a folder where a file should go included).
void write_files_atomically(const std::vector<std::pair<std::string, std::string>>& files);

} // namespace mfstab
