// The one reader of the options of `mfstab modes` and the Python module's modes(): the finite
// body (a mesh, a lattice or a scene, what is held, the stretch), its discretisation and
// material, and the eigensolver's options. The scene overrides (--set, set=) and the output
// folder are each front end's own.
//
//   const ModesRequest r = read_modes_request(source);
//   require_one_body(source, r.body);
//   const FiniteBody body = make_finite_body(r.body);
#pragma once

#include "mfstab/finite_body.hpp"
#include "mfstab/finite_body_problem.hpp"
#include "mfstab/option_source.hpp"

namespace mfstab {

namespace option {
inline constexpr OptionName mesh{"mesh", "", "",
                                 "Gmsh mesh (.msh, ASCII 2.2 or 4.1) of triangles: particles at "
                                 "the nodes, stress points by the finite-element mapping"};
inline constexpr OptionName scene{"scene", "", "",
                                  "instead of a mesh: a 2D scene file (periodic_patch, plate, or "
                                  "nanoplate: its equilibrium at the end of its load path); its "
                                  "prescribed unknowns are held; --set overrides its keys"};
inline constexpr OptionName lattice{"lattice", "", "",
                                    "instead of a mesh: a periodic lattice of n x n cells "
                                    "(--arrangement) under the stretch --lambda1, --lambda2"};
inline constexpr OptionName body_lambda1{
    "lambda1", "", "", "stretch lambda1 (lattice, or a mesh with --fix boundary)"};
inline constexpr OptionName body_lambda2{"lambda2", "", "", "stretch lambda2"};
inline constexpr OptionName fix{"fix", "", "",
                                "none (free body) | boundary (mesh boundary nodes held)"};
inline constexpr OptionName modes{"modes", "", "", "number of modes"};
inline constexpr OptionName solver{"solver", "", "", "auto | dense | arpack"};
} // namespace option

struct ModesRequest {
  FiniteBodyRequest body; // without the scene overrides
  ModesOptions modes;
};

/// Throws InvalidInput for bad values.
ModesRequest read_modes_request(const OptionSource& s);
/// Throws InvalidInput unless the request names exactly one of mesh, lattice and scene.
void require_one_body(const OptionSource& s, const FiniteBodyRequest& b);

} // namespace mfstab
