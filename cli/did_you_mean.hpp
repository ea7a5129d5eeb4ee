// "Did you mean": the known name nearest to a mistyped one, by edit distance.
//
//   nearest_name("--kernal", {"--kernel", "--weight"})  ->  "--kernel"
//   nearest_name("--colour", {"--kernel", "--weight"})  ->  nullopt (nothing is close)
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace mfstab::cli {

/// Levenshtein distance: the fewest single-character insertions, deletions and substitutions that
/// turn a into b.
std::size_t edit_distance(const std::string& a, const std::string& b);

/// The known name nearest to `typed`, if close enough to be a typo of it: at most max(1, n/3) edits
/// and fewer than n, with n the length of `typed` after its leading dashes (which are ignored on
/// both sides, so "-kernel" finds "--kernel"). Ties go to the first in `known`.
std::optional<std::string> nearest_name(const std::string& typed,
                                        const std::vector<std::string>& known);

} // namespace mfstab::cli
