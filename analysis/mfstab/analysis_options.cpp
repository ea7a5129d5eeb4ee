#include "mfstab/analysis_options.hpp"

#include "mfstab/input_checks.hpp"

#include <cmath>

namespace mfstab {

StabilityOptions read_stability_options(const OptionSource& s) {
  const StabilityOptions d; // the defaults
  const Interval tolerance{0.0, 1.0, true, true, {}};
  StabilityOptions o;
  o.k_samples = int(s.integer(option::k_samples, d.k_samples, 2, 4096));
  o.zero_tolerance = s.number(option::zero_tolerance, d.zero_tolerance, tolerance);
  o.imag_tolerance = s.number(option::imag_tolerance, d.imag_tolerance, tolerance);
  // the command line and Python name the switches away from the defaults; a sidecar records the
  // fields themselves
  o.refine = s.offers(option::refine) ? s.flag(option::refine, d.refine)
                                      : !s.flag(option::no_refine, !d.refine);
  o.fast_path = s.offers(option::fast_path) ? s.flag(option::fast_path, d.fast_path)
                                            : !s.flag(option::general_path, !d.fast_path);
  if (s.offers(option::refine_margin))
    o.refine_margin = s.number(option::refine_margin, d.refine_margin, Interval::any());
  if (s.offers(option::use_symmetry)) o.use_symmetry = s.flag(option::use_symmetry, d.use_symmetry);
  o.validate();
  return o;
}

int read_dimension(const OptionSource& s) {
  return int(s.integer(option::dimension, 2, 2, 3));
}

bool read_locate_boundary(const OptionSource& s) {
  return !s.flag(option::no_boundary, false);
}

int read_points_per_leg(const OptionSource& s) {
  return int(s.integer(option::points_per_leg, 60, 2, 100000));
}

namespace {

// The rotation (degrees as given, radians returned).
double rotation_radians(const OptionSource& s) {
  return s.number(option::rotation, 0.0, Interval::closed(-360.0, 360.0)) * M_PI / 180.0;
}

} // namespace

MapRequest read_map_grid(const OptionSource& s, int default_threads) {
  const MapRequest d;
  auto range = [&](const OptionName& o, const GridRange& fallback, bool stretch) {
    const std::string text =
        s.range(o, shortest_text(fallback.lo) + ":" + shortest_text(fallback.hi) + ":" +
                       std::to_string(fallback.n));
    return GridRange::parse(text, s.spelling(o), stretch);
  };
  MapRequest r;
  r.axes = s.choice(option::axes, d.axes);
  r.lambda1 = range(option::lambda1_range, d.lambda1, true);
  if (r.axes == MapAxes::stretches) r.lambda2 = range(option::lambda2_range, d.lambda2, true);
  const GridRange gamma = range(option::gamma_range, GridRange{-0.5, 0.5, 51}, false);
  if (r.axes == MapAxes::stretches) {
    if (s.given(option::gamma_range))
      throw InvalidInput(s.spelling(option::gamma_range) + " is the shear range of " +
                         s.spelling(option::axes) + " lambda1:gamma; the axes are lambda1:lambda2");
  } else {
    r.lambda2 = gamma;
    // lambda2 is held: one value, 1 unless given
    r.fixed_lambda2 = s.given(option::lambda2_range)
                          ? require_stretch(s.number(option::lambda2_range, 1.0, Interval::any()),
                                            s.spelling(option::lambda2_range))
                          : 1.0;
  }
  r.rotation = rotation_radians(s);
  r.lambda3 = require_stretch(s.number(option::map_lambda3, d.lambda3, Interval::any()),
                              s.spelling(option::map_lambda3));
  r.boundary_tolerance =
      s.number(option::boundary_tolerance, d.boundary_tolerance, Interval::closed(1e-15, 1.0));
  r.threads = int(s.integer(option::threads, default_threads, 0, 1024));
  r.validate();
  return r;
}

template <int dim>
Mat<dim> read_state(const OptionSource& s) {
  const double l1 = s.number(option::lambda1, 1.0, Interval::any());
  const double l2 = s.number(option::lambda2, 1.0, Interval::any());
  const double g = s.number(option::shear, 0.0, Interval::any());
  const double theta = rotation_radians(s);
  const double l3 = s.number(option::lambda3, 1.0, Interval::any());
  const std::optional<std::vector<double>> given_F = s.numbers(option::F);
  const std::string F_name = s.spelling(option::F);
  if (dim == 2 && l3 != 1.0)
    throw InvalidInput(s.spelling(option::lambda3) + " = " + num(l3) +
                       " with a 2D analysis: plane strain has lambda3 = 1 (use " +
                       s.spelling(option::dimension) + " 3)");
  Mat<dim> F = Mat<dim>::Identity();
  std::string F_given; // "--F = (1, 0, 0, 1)" for messages
  if (given_F) {
    const std::vector<double>& v = *given_F;
    F_given = F_name + " = " +
              format_point(Eigen::Map<const Eigen::VectorXd>(v.data(), Eigen::Index(v.size())));
    if (v.size() != std::size_t(dim * dim))
      throw InvalidInput(F_given + (dim == 2
                                        ? ": expected four numbers F11,F12,F21,F22 (2D)"
                                        : ": expected nine numbers F11,F12,F13,F21,...,F33 (3D)"));
    for (int i = 0; i < dim; ++i)
      for (int j = 0; j < dim; ++j)
        F(i, j) = require_shear(v[dim * i + j], F_name + " entry");
  } else {
    F.template topLeftCorner<2, 2>() =
        plane_state(require_stretch(l1, s.spelling(option::lambda1)),
                    require_stretch(l2, s.spelling(option::lambda2)),
                    require_shear(g, s.spelling(option::shear)), theta);
    if constexpr (dim == 3) F(2, 2) = require_stretch(l3, s.spelling(option::lambda3));
  }
  if (!(F.determinant() > 0.0))
    throw InvalidInput((given_F ? F_given : F_name) + ": det F = " + num(F.determinant()) +
                       ", must be positive");
  return F;
}

template Mat<2> read_state<2>(const OptionSource&);
template Mat<3> read_state<3>(const OptionSource&);

} // namespace mfstab
