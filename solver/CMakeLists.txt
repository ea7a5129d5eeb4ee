# Explicit dynamics on the same internal-force routine: integrator, right-hand side, scenes, output,
# and the scene kinds' registry with the solver's own kinds (periodic_patch, bar, plate).
# Depends on src/ only (never on analysis/): what a scene takes from the dispersion analysis comes
# in as plain data (PatchSeed, PatchTwin), composed above both in diagnostics/.
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
add_library(mfstab_solver
  mfstab/leapfrog.cpp
  mfstab/particle_system.cpp
  mfstab/time_step.cpp
  mfstab/time_step_choice.cpp
  mfstab/checkpoint.cpp
  mfstab/scene.cpp
  mfstab/scene_settings.cpp
  mfstab/scene_kind.cpp
  mfstab/observers.cpp
  mfstab/run_output.cpp
  mfstab/run_loop.cpp
  mfstab/loop_scene.cpp
  mfstab/patch_scene.cpp
  mfstab/plastic_flow.cpp
  mfstab/j2_scene_material.cpp
  mfstab/bar_scene.cpp
  mfstab/plate_scene.cpp
  mfstab/solver_scene_kinds.cpp
  mfstab/quasi_static.cpp
  mfstab/run.cpp
  mfstab/rate_integrators.cpp
  mfstab/ulsph_system.cpp)
add_library(mfstab::solver ALIAS mfstab_solver)
set_target_properties(mfstab_solver PROPERTIES EXPORT_NAME solver) # mfstab::solver when installed
target_include_directories(mfstab_solver PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mfstab_solver PUBLIC mfstab::core PkgConfig::TOMLPP
                      nlohmann_json::nlohmann_json PRIVATE mfstab_cholmod $<BUILD_INTERFACE:mfstab_warnings>)
