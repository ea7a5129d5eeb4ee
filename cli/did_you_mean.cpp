#include "did_you_mean.hpp"

#include <algorithm>
#include <numeric>

namespace mfstab::cli {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  // one row of the (|a|+1) x (|b|+1) table at a time: row[j] = distance(a[0..i), b[0..j))
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0]; // distance(a[0..i-1), b[0..j-1))
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({above + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

namespace {
std::string without_dashes(const std::string& s) {
  return s.substr(std::min(s.find_first_not_of('-'), s.size()));
}
} // namespace

std::optional<std::string> nearest_name(const std::string& typed,
                                        const std::vector<std::string>& known) {
  const std::string t = without_dashes(typed);
  if (t.empty()) return std::nullopt;
  const std::size_t limit = std::min(std::max<std::size_t>(1, t.size() / 3), t.size() - 1);
  std::optional<std::string> best;
  std::size_t best_distance = limit + 1;
  for (const std::string& k : known) {
    const std::size_t d = edit_distance(t, without_dashes(k));
    if (d < best_distance) best = k, best_distance = d;
  }
  return best;
}

} // namespace mfstab::cli
