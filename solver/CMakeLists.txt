# Explicit dynamics on the same internal-force routine: integrator, right-hand side, scenes, output.
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
add_library(mfstab_solver
  mfstab/leapfrog.cpp
  mfstab/particle_system.cpp
  mfstab/time_step.cpp
  mfstab/vtk_writer.cpp
  mfstab/checkpoint.cpp
  mfstab/scene.cpp
  mfstab/run.cpp)
add_library(mfstab::solver ALIAS mfstab_solver)
target_include_directories(mfstab_solver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mfstab_solver PUBLIC mfstab::core mfstab::analysis PkgConfig::TOMLPP
                      nlohmann_json::nlohmann_json PRIVATE mfstab_warnings)
