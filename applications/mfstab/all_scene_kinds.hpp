// Every scene kind mfstab runs, in the order its messages list them: the solver's (periodic_patch,
// twin-checked against the dispersion analysis; bar; plate: diagnostics/twin_check.hpp) and the
// applications' (chain: bridging/chain_kind.hpp; taylor_bar: taylor_bar/taylor_bar_scene.hpp;
// nanoplate: nanoplate/nanoplate_kind.hpp). The CLI and the Python module take their list from
// here, and hand it to what reads scenes below them (run_scene, the audit, the modes' bodies).
//
//   const RunResult r = run_scene(Scene::from_file("solver/scenes/chain_bridging.toml"), {},
//                                 all_scene_kinds());
#pragma once

#include "mfstab/scene_kind.hpp"

namespace mfstab {

SceneKinds all_scene_kinds();

} // namespace mfstab
