#include "mfstab/all_scene_kinds.hpp"

#include "mfstab/chain_kind.hpp"
#include "mfstab/nanoplate_kind.hpp"
#include "mfstab/taylor_bar_scene.hpp"
#include "mfstab/twin_check.hpp"

namespace mfstab {

SceneKinds all_scene_kinds() {
  return checked_solver_kinds() + SceneKinds({chain_kind(), taylor_bar_kind(), nanoplate_kind()});
}

} // namespace mfstab
