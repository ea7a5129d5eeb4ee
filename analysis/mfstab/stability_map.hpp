// Stable-domain maps over two parameters of a plane-strain state (lambda3 = 1): the stretches
// (lambda1, lambda2), or a stretch against a superposed simple shear (lambda1, gamma) at fixed
// lambda2, either with the stretch axes rotated by theta against the lattice (plane_state).
//
// A map evaluates a state function (the discrete analysis or the exact material) on a regular grid,
// then locates the boundary of the stable domain: on every grid edge whose ends fall on different
// sides (inside = stable or neutral: no exponentially growing mode; outside = unstable or
// degenerate), the crossing is bisected until the bracket is shorter than `boundary_tolerance`;
// marching squares joins the crossings of each grid cell into segments. States are computed in
// parallel by a fixed number of threads, each result stored at its grid index, so the output is
// identical for any thread count.
#pragma once

#include "mfstab/stability.hpp"

#include <functional>
#include <string>
#include <vector>

namespace mfstab {

/// lo:hi:n, n >= 1 equally spaced values (n = 1: lo only).
struct GridRange {
  double lo = 1.0, hi = 1.0;
  int n = 1;
  double value(int i) const { return n == 1 ? lo : lo + (hi - lo) * i / (n - 1); }
  double step() const { return n == 1 ? 0.0 : (hi - lo) / (n - 1); }
  /// Parses "lo:hi:n"; throws InvalidInput naming the text and the rule. A stretch range must be
  /// positive; a shear range (stretch = false) may be negative.
  static GridRange parse(const std::string& text, const std::string& name, bool stretch = true);
  void validate(const std::string& name, bool stretch = true) const;
};

/// What the two axes of a map are.
enum class MapAxes {
  stretches,    // (lambda1, lambda2): F = plane_state(lambda1, lambda2, 0, theta)
  stretch_shear // (lambda1, gamma): F = plane_state(lambda1, fixed_lambda2, gamma, theta)
};
constexpr std::array<EnumName<MapAxes>, 2> names_of(MapAxes) {
  return {{{MapAxes::stretches, "lambda1:lambda2"}, {MapAxes::stretch_shear, "lambda1:gamma"}}};
}
/// parse_enum<MapAxes>(name, "axes"): kept for cli/map_job.cpp's sidecar reader (issue 27).
MapAxes map_axes_from_string(const std::string& name);

struct MapRequest {
  /// The first and second axis: lambda1, and lambda2 or gamma (by `axes`).
  GridRange lambda1{0.5, 3.0, 51}, lambda2{0.5, 3.0, 51};
  MapAxes axes = MapAxes::stretches;
  double fixed_lambda2 = 1.0; // lambda2 of a stretch_shear map
  double rotation = 0.0;      // theta, radians: the stretch axes against the lattice axes
  double lambda3 = 1.0;       // out-of-plane stretch of a 3D analysis (in_plane); 1 in 2D
  /// The deformation gradient at axis values (a, b).
  Mat<2> state(double a, double b) const;
  /// "lambda1", and "lambda2" or "gamma".
  std::string axis_name(int axis) const;
  double boundary_tolerance = 1e-3; // on lambda
  bool locate_boundary = true;
  int threads = 0;                    // 0: all hardware threads
  int tile_index = 0, tile_count = 1; // compute only the lambda2 rows of tile i of n (no boundary)
  void validate() const;
  /// The lambda2 rows [first, second) of this request's tile.
  std::pair<int, int> tile_rows() const;
};

/// The same lo:hi:n range on both axes.
MapRequest square_request(double lo, double hi, int n, double boundary_tolerance, int threads);

struct BoundarySegment {
  Vec<2> a, b; // end points in the map's axes, (lambda1, lambda2) or (lambda1, gamma)
};

struct StabilityMap {
  MapRequest request;
  std::vector<StateResult<2>> states; // index i2 * n1 + i1
  std::vector<BoundarySegment> boundary;
  const StateResult<2>& at(int i1, int i2) const { return states[i2 * request.lambda1.n + i1]; }
  int count(Verdict v) const; // over the rows of the map's tile
};

using StateFunction = std::function<StateResult<2>(const Mat<2>&)>;

/// A 3D analysis seen by a map over in-plane states: the map's F2 becomes F = [[F2, 0], [0,
/// lambda3]]; the result keeps its verdict and scalars and the in-plane components of k_critical
/// and of the polarisation (the full 3D vectors: mfstab point --dimension 3).
StateFunction in_plane(std::function<StateResult<3>(const Mat<3>&)> state, double lambda3);

/// Runs the map (the states of its tile; the boundary too for a whole map). `state` must be safe to
/// call from several threads at once.
StabilityMap compute_map(const MapRequest& request, const StateFunction& state);

/// Bisects and joins the boundary of a map whose states are all known (compute_map does this for a
/// whole map; a merge of tiles calls it once the tiles are joined).
void locate_boundary(StabilityMap& map, const StateFunction& state);

/// Area of the (lambda1, lambda2) plane where the two maps disagree on in_stable_domain, integrated
/// with trapezoidal node weights over the grid (the maps must share the grid).
double misclassified_area(const StabilityMap& a, const StabilityMap& b);

/// Distance between two boundaries (sets of segments) in the (lambda1, lambda2) plane: the mean
/// over the segment end points of each set of the distance to the other set, averaged over both
/// ways (first), and the largest such distance (second, a Hausdorff distance). Empty sets:
/// infinity.
std::pair<double, double> boundary_distance(const std::vector<BoundarySegment>& a,
                                            const std::vector<BoundarySegment>& b);

/// Runs f(i) for i in [0, n) on `threads` threads (0: hardware), indices interleaved.
void parallel_for(int n, int threads, const std::function<void(int)>& f);

} // namespace mfstab
