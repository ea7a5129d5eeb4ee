// The "did you mean" of the command line: edit distance and the nearest known name.
#include "did_you_mean.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

using mfstab::cli::edit_distance;
using mfstab::cli::nearest_name;

TEST_CASE("edit distance: known values and the metric's identities", "[cli]") {
  CHECK(edit_distance("kitten", "sitting") == 3); // two substitutions and one insertion
  CHECK(edit_distance("", "map") == 3);
  CHECK(edit_distance("map", "") == 3);
  CHECK(edit_distance("--kernal", "--kernel") == 1);
  CHECK(edit_distance("lambda", "lambda1") == 1);
  const std::vector<std::string> words{"", "a", "map", "mapp", "merge", "modes", "--set", "exact"};
  for (const std::string& a : words)
    for (const std::string& b : words) {
      INFO(a << " / " << b);
      CHECK((edit_distance(a, b) == 0) == (a == b));
      CHECK(edit_distance(a, b) == edit_distance(b, a));
      CHECK(edit_distance(a, b) <= std::max(a.size(), b.size()));
      for (const std::string& c : words)
        CHECK(edit_distance(a, c) <= edit_distance(a, b) + edit_distance(b, c));
    }
}

TEST_CASE("nearest name: a typo finds its name, an unrelated word finds none", "[cli]") {
  const std::vector<std::string> subcommands{"map",     "merge", "charts", "exact", "point",
                                             "figure1", "chain", "run",    "modes"};
  CHECK(nearest_name("mapp", subcommands) == "map");
  CHECK(nearest_name("exakt", subcommands) == "exact");
  CHECK(nearest_name("figure", subcommands) == "figure1");
  CHECK(nearest_name("mode", subcommands) == "modes");
  CHECK_FALSE(nearest_name("colour", subcommands).has_value());
  CHECK_FALSE(nearest_name("x", subcommands).has_value());
  CHECK_FALSE(nearest_name("", subcommands).has_value());
  const std::vector<std::string> options{"--kernel", "--lambda1", "--lambda2", "--output", "-h"};
  CHECK(nearest_name("--kernal", options) == "--kernel");
  CHECK(nearest_name("-kernel", options) == "--kernel");   // dashes are not counted
  CHECK(nearest_name("--lambda", options) == "--lambda1"); // a tie goes to the first
  CHECK(nearest_name("--ouptut", options) == "--output");  // a swap is two edits, 6 letters allow 2
  CHECK_FALSE(nearest_name("--frobnicate", options).has_value());
}
