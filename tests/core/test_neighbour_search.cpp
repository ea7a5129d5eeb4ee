// Cell-list neighbour search against brute force, with periodic images, and its input checks.
#include "mfstab/neighbour_search.hpp"

#include <catch2/catch.hpp>

#include <random>
#include <set>

using namespace mfstab;

TEST_CASE("cell lists find exactly the brute-force neighbours, periodic or not") {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (bool periodic : {false, true}) {
    PeriodicBox<2> box;
    box.cell << 3.0, 0.0, 0.0, 2.0;
    box.periodic = {periodic, periodic};
    std::vector<Vec<2>> pts(400);
    for (auto& p : pts)
      p = Vec<2>(3.0 * u(rng), 2.0 * u(rng));
    const double cutoff = 0.37;
    const NeighbourSearch<2> search(pts, box, cutoff);
    for (int trial = 0; trial < 50; ++trial) {
      const Vec<2> x(3.0 * u(rng), 2.0 * u(rng));
      std::set<int> found, expected;
      search.for_each_within(x, [&](int j, const Vec<2>& d, const Eigen::Vector2i& image) {
        found.insert(j);
        CHECK((pts[j] + box.cell * image.cast<double>() - x - d).norm() < 1e-14);
      });
      for (int j = 0; j < int(pts.size()); ++j)
        for (int a = -1; a <= 1; ++a)
          for (int b = -1; b <= 1; ++b) {
            if (!periodic && (a || b)) continue;
            if ((pts[j] + box.cell * Vec<2>(a, b) - x).norm() < cutoff) expected.insert(j);
          }
      CHECK(found == expected);
    }
  }
}

TEST_CASE("a periodic cell narrower than twice the cutoff is refused") {
  PeriodicBox<1> box;
  box.cell(0, 0) = 1.0;
  box.periodic = {true};
  std::vector<Vec<1>> pts = {Vec<1>(0.1), Vec<1>(0.6)};
  CHECK_THROWS_WITH(NeighbourSearch<1>(pts, box, 0.6),
                    Catch::Contains("at least twice the cutoff"));
  CHECK_THROWS_WITH(NeighbourSearch<1>(pts, box, -1.0), Catch::Contains("must be positive"));
}
