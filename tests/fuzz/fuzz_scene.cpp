// libFuzzer target: a scene file (TOML) through the parser and the readers every run uses. Bad
// input must end in InvalidInput (exit 2 in the program); anything else (another exception, a
// crash, a sanitizer report) is a finding.
#include "mfstab/input_checks.hpp"
#include "mfstab/run.hpp"
#include "mfstab/scene_settings.hpp"
#include "mfstab/solver_scene_kinds.hpp"

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mfstab;
  // models are refused above 200 MB (the program's --max-memory), so that an input asking for a
  // huge plate is answered in microseconds, as a user's would be with that budget
  static const bool budget = (set_memory_budget(2e8), true);
  (void)budget;
  try {
    Scene scene = Scene::from_string(std::string(reinterpret_cast<const char*>(data), size));
    // parse, read and check every key, build the model (with the model-size budget) and evaluate
    // its internal force once; the dry run's power iteration for the time step is left out, which
    // under the sanitizers took over 10 s for the shipped 3D block
    scene_initial_states(std::move(scene), solver_scene_kinds());
  } catch (const InvalidInput&) {
  } catch (const DegenerateDiscretisation&) { // a scene whose model breaks: reported, not a bug
  }
  return 0;
}
