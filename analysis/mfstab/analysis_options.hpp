// The one reader of each option set the analysis front ends share (mfstab point, map, exact, the
// MPI map, the Python module's point, map, exact and dispersion, a map's sidecar record): the
// analysis (StabilityOptions), a map's grid (MapRequest), one state's deformation gradient and
// the lattice dimension. Keys, defaults and allowed ranges are written here once; the command
// line's flag of a key is --key with '_' written '-' (option_source.hpp).
//
//   StabilityOptions o = read_stability_options(source); // --k-samples, k_samples=, sidecar
//   MapRequest grid = read_map_grid(source);              // --axes, --lambda1 lo:hi:n, ...
//   Mat<2> F = read_state<2>(source);                     // --F or --lambda1 --lambda2 ...
#pragma once

#include "mfstab/option_source.hpp"
#include "mfstab/stability.hpp"
#include "mfstab/stability_map.hpp"

namespace mfstab {

namespace option {
inline constexpr OptionName k_samples{"k_samples", "", "k_samples_per_half_axis",
                                      "Brillouin-zone samples per half axis"};
inline constexpr OptionName zero_tolerance{"zero_tolerance", "", "zero_tolerance",
                                           "zero-mode tolerance on Re(mu) / (mu0 V0 |k|^2)"};
inline constexpr OptionName imag_tolerance{"imag_tolerance", "", "imag_tolerance",
                                           "tolerance on |Im(mu)| / (mu0 V0 |k|^2)"};
inline constexpr OptionName no_refine{"no_refine", "", "", "skip the local refinement in k"};
inline constexpr OptionName general_path{
    "general_path", "", "",
    "use automatic differentiation and LAPACK also where closed forms exist"};
// recorded in sidecars only (the struct's fields themselves)
inline constexpr OptionName refine{"", "", "refine"};
inline constexpr OptionName refine_margin{"", "", "refine_margin"};
inline constexpr OptionName fast_path{"", "", "fast_path"};
inline constexpr OptionName use_symmetry{"", "", "use_symmetry"};

inline constexpr OptionName dimension{
    "dimension", "", "",
    "2 (plane strain lattices) | 3 (3D lattices: cubic with --arrangement centre, or tetrahedra; "
    "a state by --F with nine numbers or the stretches and --lambda3, a map at --lambda3)"};

// one state (the help is the command line's, where it names other options)
inline constexpr OptionName F{"F", "", "",
                              "the full deformation gradient row by row: F11,F12,F21,F22 (2D) or "
                              "nine numbers (3D); replaces the stretches, shear and rotation"};
inline constexpr OptionName lambda1{"lambda1", "", "", "stretch lambda1"};
inline constexpr OptionName lambda2{"lambda2", "", "", "stretch lambda2"};
inline constexpr OptionName lambda3{"lambda3", "", "", "out-of-plane stretch (--dimension 3)"};
inline constexpr OptionName shear{"shear", "", "",
                                  "simple shear gamma superposed on the stretch (F12)"};
inline constexpr OptionName rotation{
    "rotation", "", "", "angle of the stretch axes to the lattice axes, degrees (anticlockwise)"};

// a map's grid
inline constexpr OptionName axes{"axes", "", "",
                                 "lambda1:lambda2 (stretches) | lambda1:gamma (stretch against "
                                 "simple shear at fixed --lambda2)"};
inline constexpr OptionName lambda1_range{"lambda1", "", "", "stretch range lo:hi:n"};
inline constexpr OptionName lambda2_range{
    "lambda2", "", "", "stretch range lo:hi:n (one value with --axes lambda1:gamma, default 1)"};
inline constexpr OptionName gamma_range{"gamma", "", "",
                                        "shear range lo:hi:n (--axes lambda1:gamma)"};
inline constexpr OptionName map_lambda3{"lambda3", "", "",
                                        "out-of-plane stretch of a 3D map (--dimension 3)"};
inline constexpr OptionName boundary_tolerance{"boundary_tolerance", "", "",
                                               "bisection tolerance on lambda"};
inline constexpr OptionName threads{"threads", "", "", "worker threads, 0 = all cores"};
inline constexpr OptionName no_boundary{"no_boundary", "", "", "skip locating the boundary"};

// the dispersion branches along G-X-M-Y-G
inline constexpr OptionName points_per_leg{"points_per_leg", "", "", "samples per leg of the path"};
} // namespace option

/// k samples, the tolerances, refinement and the closed-form paths (validated).
StabilityOptions read_stability_options(const OptionSource& s);

/// The lattice dimension of point and map: 2 or 3.
int read_dimension(const OptionSource& s);

/// Whether a map locates its boundary (no_boundary: not).
bool read_locate_boundary(const OptionSource& s);

/// Samples per leg of the band path G-X-M-Y-G: 2 to 100000.
int read_points_per_leg(const OptionSource& s);

/// The grid of a map (validated; one tile, its boundary located): axes, lambda1, lambda2 or gamma
/// and the fixed lambda2, rotation (degrees), lambda3, boundary_tolerance, threads.
MapRequest read_map_grid(const OptionSource& s, int default_threads = 0);

/// One state's F: F (4 or, in 3D, 9 numbers row by row) or lambda1, lambda2, shear, rotation
/// (degrees) and, in 3D, lambda3 (1 in 2D: plane strain). Throws InvalidInput for det F <= 0.
template <int dim>
Mat<dim> read_state(const OptionSource& s);

} // namespace mfstab
