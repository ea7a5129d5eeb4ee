# The paper's applications, one folder each: taylor_bar (section 4.1), nanoplate (section 4.2,
# with its LAMMPS reference), bridging (the 1D chains of example 4.2: full MD, bridging domain,
# handshake). Each holds its settings, scene builder, mesh or LAMMPS adapter and comparison with
# the paper (the library mfstab_applications, with the scene kinds of all_scene_kinds.hpp), and
# its study: the tables and figures of the paper that `mfstab taylor-bar`, `nanoplate`,
# `nanoplate-mm` and `bridging` write (mfstab_studies, drawn with gnuplot; not installed).
# Above diagnostics/, analysis/, solver/ and src/.
add_library(mfstab_applications
  mfstab/all_scene_kinds.cpp
  taylor_bar/mfstab/surface_points.cpp
  taylor_bar/mfstab/taylor_bar_mesh.cpp
  taylor_bar/mfstab/taylor_bar_observer.cpp
  taylor_bar/mfstab/taylor_bar_scene.cpp
  nanoplate/mfstab/atomic_plate.cpp
  nanoplate/mfstab/lammps_driver.cpp
  nanoplate/mfstab/nanoplate_scene.cpp
  nanoplate/mfstab/nanoplate_kind.cpp
  nanoplate/mfstab/nanoplate_comparison.cpp
  bridging/mfstab/atom_system.cpp
  bridging/mfstab/coupled_system.cpp
  bridging/mfstab/fe_chain.cpp
  bridging/mfstab/chain_settings.cpp
  bridging/mfstab/chain_coupling.cpp
  bridging/mfstab/chain_scene.cpp
  bridging/mfstab/chain_kind.cpp)
add_library(mfstab::applications ALIAS mfstab_applications)
set_target_properties(mfstab_applications PROPERTIES EXPORT_NAME applications) # mfstab::applications
target_include_directories(mfstab_applications PUBLIC
                           $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                           $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/taylor_bar>
                           $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/nanoplate>
                           $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/bridging>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mfstab_applications PUBLIC mfstab::diagnostics
                      PRIVATE $<BUILD_INTERFACE:mfstab_warnings>)

add_library(mfstab_studies STATIC
  taylor_bar/mfstab/taylor_bar_study.cpp
  taylor_bar/mfstab/taylor_bar_plots.cpp
  nanoplate/mfstab/nanoplate_study.cpp
  nanoplate/mfstab/nanoplate_records.cpp
  nanoplate/mfstab/nanoplate_mm_study.cpp
  nanoplate/mfstab/nanoplate_plots.cpp
  bridging/mfstab/bridging_study.cpp
  bridging/mfstab/bridging_plots.cpp)
target_link_libraries(mfstab_studies PUBLIC mfstab::applications PRIVATE mfstab::figures
                      mfstab_warnings)
