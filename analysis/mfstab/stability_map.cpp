#include "mfstab/stability_map.hpp"

#include "mfstab/input_checks.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

namespace mfstab {

GridRange GridRange::parse(const std::string& text, const std::string& name, bool stretch) {
  GridRange r;
  std::stringstream ss(text);
  std::string a, b, c;
  if (!std::getline(ss, a, ':') || !std::getline(ss, b, ':') || !std::getline(ss, c))
    throw InvalidInput(name + " = '" + text + "': expected lo:hi:n, e.g. 0.5:3:51");
  try {
    std::size_t pa, pb, pc;
    r.lo = std::stod(a, &pa);
    r.hi = std::stod(b, &pb);
    r.n = std::stoi(c, &pc);
    if (pa != a.size() || pb != b.size() || pc != c.size()) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw InvalidInput(name + " = '" + text + "': expected lo:hi:n with numbers, e.g. 0.5:3:51");
  }
  r.validate(name, stretch);
  return r;
}

void GridRange::validate(const std::string& name, bool stretch) const {
  for (const auto& [v, which] : {std::pair{lo, "lower"}, std::pair{hi, "upper"}}) {
    const bool ok = stretch ? (std::isfinite(v) && v > 0.0 && v <= max_stretch)
                            : (std::isfinite(v) && std::abs(v) <= max_stretch);
    if (!ok)
      throw InvalidInput(name + " " + which + " end " + num(v) +
                         (stretch ? ": stretches must be positive and finite, at most "
                                  : ": shears must be finite, |gamma| at most ") +
                         num(max_stretch));
  }
  if (n < 1 || n > 100000)
    throw InvalidInput(name + " with n = " + std::to_string(n) + " points: allowed 1 to 100000");
  if (n > 1 && !(hi > lo))
    throw InvalidInput(name + " = " + num(lo) + ":" + num(hi) + ": hi must exceed lo when n > 1");
}

MapAxes map_axes_from_string(const std::string& name) {
  return parse_enum<MapAxes>(name, "axes");
}

Mat<2> MapRequest::state(double a, double b) const {
  if (axes == MapAxes::stretches && rotation == 0.0) return plane_stretch(a, b);
  return axes == MapAxes::stretches ? plane_state(a, b, 0.0, rotation)
                                    : plane_state(a, fixed_lambda2, b, rotation);
}

std::string MapRequest::axis_name(int axis) const {
  if (axis == 0) return "lambda1";
  return axes == MapAxes::stretches ? "lambda2" : "gamma";
}

StateFunction in_plane(std::function<StateResult<3>(const Mat<3>&)> state, double lambda3) {
  return [state = std::move(state), lambda3](const Mat<2>& F2) {
    Mat<3> F = Mat<3>::Zero();
    F.topLeftCorner<2, 2>() = F2;
    F(2, 2) = lambda3;
    const StateResult<3> r = state(F);
    StateResult<2> out;
    out.verdict = r.verdict;
    out.min_omega2 = r.min_omega2;
    out.min_normalised = r.min_normalised;
    out.growth_rate = r.growth_rate;
    out.max_omega = r.max_omega;
    out.k_critical = r.k_critical.head<2>();
    out.polarisation = r.polarisation.head<2>();
    out.reason = r.reason;
    return out;
  };
}

void MapRequest::validate() const {
  lambda1.validate("lambda1");
  lambda2.validate(axis_name(1), axes == MapAxes::stretches);
  // the states of the tile, their CSV rows and the boundary search, before any is allocated
  const double states = double(lambda1.n) * double(lambda2.n);
  require_memory(states * (sizeof(StateResult<2>) + 200.0),
                 "the lambda1 x " + axis_name(1) + " grid of " + std::to_string(lambda1.n) + " x " +
                     std::to_string(lambda2.n) + " states");
  if (states > 2147483647.0)
    throw InvalidInput("a map of " + std::to_string(lambda1.n) + " x " + std::to_string(lambda2.n) +
                       " states: allowed up to 2^31 - 1 states");
  if (axes == MapAxes::stretch_shear) require_stretch(fixed_lambda2, "fixed lambda2");
  if (!std::isfinite(rotation))
    throw InvalidInput("rotation = " + num(rotation) + ": must be finite");
  require_stretch(lambda3, "lambda3");
  if (!(boundary_tolerance > 0.0 && boundary_tolerance <= 1.0))
    throw InvalidInput("boundary tolerance = " + num(boundary_tolerance) + ": allowed (0, 1]");
  if (threads < 0 || threads > 1024)
    throw InvalidInput("threads = " + std::to_string(threads) + ": allowed 0 (all) to 1024");
  if (tile_count < 1 || tile_count > lambda2.n || tile_index < 0 || tile_index >= tile_count)
    throw InvalidInput("tile " + std::to_string(tile_index) + "/" + std::to_string(tile_count) +
                       ": need 0 <= i < n <= " + std::to_string(lambda2.n) + " (the lambda2 rows)");
}

MapRequest square_request(double lo, double hi, int n, double boundary_tolerance, int threads) {
  MapRequest r;
  r.lambda1 = {lo, hi, n};
  r.lambda2 = {lo, hi, n};
  r.boundary_tolerance = boundary_tolerance;
  r.threads = threads;
  return r;
}

std::pair<int, int> MapRequest::tile_rows() const {
  const int n2 = lambda2.n;
  return {static_cast<int>(static_cast<long>(n2) * tile_index / tile_count),
          static_cast<int>(static_cast<long>(n2) * (tile_index + 1) / tile_count)};
}

int StabilityMap::count(Verdict v) const {
  const std::pair<int, int> rows = request.tile_rows(); // (a lambda cannot capture bindings)
  const int row0 = rows.first, row1 = rows.second;
  const long n1 = request.lambda1.n;
  return static_cast<int>(std::count_if(states.begin() + row0 * n1, states.begin() + row1 * n1,
                                        [&](const StateResult<2>& s) { return s.verdict == v; }));
}

void parallel_for(int n, int threads, const std::function<void(int)>& f) {
  int t =
      threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  t = std::max(1, std::min(t, n));
  if (t == 1) {
    for (int i = 0; i < n; ++i)
      f(i);
    return;
  }
  std::exception_ptr error;
  std::mutex m;
  std::vector<std::thread> pool;
  for (int w = 0; w < t; ++w)
    pool.emplace_back([&, w] {
      try {
        for (int i = w; i < n; i += t)
          f(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(m);
        if (!error) error = std::current_exception();
      }
    });
  for (auto& th : pool)
    th.join();
  if (error) std::rethrow_exception(error);
}

StabilityMap compute_map(const MapRequest& request, const StateFunction& state) {
  request.validate();
  StabilityMap map;
  map.request = request;
  const int n1 = request.lambda1.n, n2 = request.lambda2.n;
  const std::pair<int, int> rows = request.tile_rows(); // (a lambda cannot capture bindings)
  const int row0 = rows.first, row1 = rows.second;
  map.states.resize(static_cast<std::size_t>(n1) * n2);
  parallel_for(n1 * (row1 - row0), request.threads, [&](int k) {
    const int idx = row0 * n1 + k;
    map.states[idx] =
        state(request.state(request.lambda1.value(idx % n1), request.lambda2.value(idx / n1)));
  });
  if (request.locate_boundary && request.tile_count == 1) locate_boundary(map, state);
  return map;
}

void locate_boundary(StabilityMap& map, const StateFunction& state) {
  const MapRequest& request = map.request;
  const int n1 = request.lambda1.n, n2 = request.lambda2.n;
  map.boundary.clear();

  // Grid edges with a crossing: horizontal (i1, i2)-(i1+1, i2) id 2*(i2*n1+i1), vertical id +1.
  auto inside = [&](int i1, int i2) { return in_stable_domain(map.at(i1, i2).verdict); };
  std::vector<int> edges;
  for (int i2 = 0; i2 < n2; ++i2)
    for (int i1 = 0; i1 < n1; ++i1) {
      if (i1 + 1 < n1 && inside(i1, i2) != inside(i1 + 1, i2)) edges.push_back(2 * (i2 * n1 + i1));
      if (i2 + 1 < n2 && inside(i1, i2) != inside(i1, i2 + 1))
        edges.push_back(2 * (i2 * n1 + i1) + 1);
    }
  std::vector<Vec<2>> crossing(edges.size());
  parallel_for(static_cast<int>(edges.size()), request.threads, [&](int e) {
    const int node = edges[e] / 2, i1 = node % n1, i2 = node / n1;
    const bool vertical = edges[e] % 2;
    Vec<2> a(request.lambda1.value(i1), request.lambda2.value(i2));
    Vec<2> b = vertical ? Vec<2>(a(0), request.lambda2.value(i2 + 1))
                        : Vec<2>(request.lambda1.value(i1 + 1), a(1));
    const bool in_a = inside(i1, i2);
    while ((b - a).norm() > request.boundary_tolerance) {
      const Vec<2> m = 0.5 * (a + b);
      if (in_stable_domain(state(request.state(m(0), m(1))).verdict) == in_a)
        a = m;
      else
        b = m;
    }
    crossing[e] = 0.5 * (a + b);
  });
  std::map<int, Vec<2>> at_edge;
  for (std::size_t e = 0; e < edges.size(); ++e)
    at_edge[edges[e]] = crossing[e];

  // Marching squares: each cell's crossings in the order bottom, right, top, left.
  for (int i2 = 0; i2 + 1 < n2; ++i2)
    for (int i1 = 0; i1 + 1 < n1; ++i1) {
      const int ids[4] = {2 * (i2 * n1 + i1), 2 * (i2 * n1 + i1 + 1) + 1, 2 * ((i2 + 1) * n1 + i1),
                          2 * (i2 * n1 + i1) + 1};
      std::vector<Vec<2>> pts;
      for (int id : ids) {
        auto it = at_edge.find(id);
        if (it != at_edge.end()) pts.push_back(it->second);
      }
      if (pts.size() == 2) map.boundary.push_back({pts[0], pts[1]});
      if (pts.size() ==
          4) { // saddle: pair each crossing with its neighbour, keeping the inside corner
        const bool corner_in = inside(i1, i2);
        if (corner_in) {
          map.boundary.push_back({pts[0], pts[3]});
          map.boundary.push_back({pts[1], pts[2]});
        } else {
          map.boundary.push_back({pts[0], pts[1]});
          map.boundary.push_back({pts[2], pts[3]});
        }
      }
    }
}

std::pair<double, double> boundary_distance(const std::vector<BoundarySegment>& a,
                                            const std::vector<BoundarySegment>& b) {
  if (a.empty() || b.empty()) return {INFINITY, INFINITY};
  auto to_set = [](const Vec<2>& p, const std::vector<BoundarySegment>& set) {
    double best = INFINITY;
    for (const BoundarySegment& s : set) {
      const Vec<2> d = s.b - s.a;
      const double len2 = d.squaredNorm();
      const double t = len2 > 0.0 ? std::clamp((p - s.a).dot(d) / len2, 0.0, 1.0) : 0.0;
      best = std::min(best, (s.a + t * d - p).norm());
    }
    return best;
  };
  double sum_ab = 0.0, sum_ba = 0.0, worst = 0.0;
  for (const BoundarySegment& s : a)
    for (const Vec<2>& p : {s.a, s.b}) {
      const double d = to_set(p, b);
      sum_ab += d, worst = std::max(worst, d);
    }
  for (const BoundarySegment& s : b)
    for (const Vec<2>& p : {s.a, s.b}) {
      const double d = to_set(p, a);
      sum_ba += d, worst = std::max(worst, d);
    }
  return {0.5 * (sum_ab / (2.0 * a.size()) + sum_ba / (2.0 * b.size())), worst};
}

double misclassified_area(const StabilityMap& a, const StabilityMap& b) {
  const MapRequest& r = a.request;
  if (r.lambda1.n != b.request.lambda1.n || r.lambda2.n != b.request.lambda2.n ||
      r.lambda1.lo != b.request.lambda1.lo || r.lambda1.hi != b.request.lambda1.hi ||
      r.lambda2.lo != b.request.lambda2.lo || r.lambda2.hi != b.request.lambda2.hi)
    throw InvalidInput("misclassified area needs two maps on the same grid");
  const int n1 = r.lambda1.n, n2 = r.lambda2.n;
  const double d1 = n1 > 1 ? r.lambda1.step() : 1.0, d2 = n2 > 1 ? r.lambda2.step() : 1.0;
  double area = 0.0;
  for (int i2 = 0; i2 < n2; ++i2)
    for (int i1 = 0; i1 < n1; ++i1) {
      if (in_stable_domain(a.at(i1, i2).verdict) == in_stable_domain(b.at(i1, i2).verdict))
        continue;
      double w = 1.0;
      if (n1 > 1 && (i1 == 0 || i1 == n1 - 1)) w *= 0.5;
      if (n2 > 1 && (i2 == 0 || i2 == n2 - 1)) w *= 0.5;
      area += w * d1 * d2;
    }
  return area;
}

} // namespace mfstab
