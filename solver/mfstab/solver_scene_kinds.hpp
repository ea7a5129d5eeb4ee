// The solver's own scene kinds (scene_kind.hpp):
//   periodic_patch  dimension 1 or 2 (patch_scene.hpp); with `twin`, seeded from the dispersion
//                   prediction and checked against it (the twin check: diagnostics/, above the
//                   solver, hands it in), else seeded by a uniform shift along e1;
//   bar             dimension 1 (bar_scene.hpp);
//   plate           dimension 2, or 3 for a block (plate_scene.hpp).
// All three offer the preflight's initial states; the 2D patch and plate offer their modes.
#pragma once

#include "mfstab/patch_scene.hpp"
#include "mfstab/scene_kind.hpp"

namespace mfstab {

/// The twin check of a patch in each dimension (either may be empty: no check there).
struct PatchTwinMakers {
  PatchTwinMaker<1> one;
  PatchTwinMaker<2> two;
};

SceneKind periodic_patch_kind(PatchTwinMakers twin = {});
SceneKind bar_kind();
SceneKind plate_kind();

/// periodic_patch, bar, plate.
SceneKinds solver_scene_kinds(PatchTwinMakers twin = {});

} // namespace mfstab
