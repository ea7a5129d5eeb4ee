# Dispersion and stability analysis: D(k), verdicts, stable-domain maps (as jobs, with their files
# and tiles), finite-body modes, the discretisation advisor.
add_library(mfstab_analysis
  mfstab/dispersion.cpp
  mfstab/arpack_eigen.cpp
  mfstab/finite_body.cpp
  mfstab/eigenvalues.cpp
  mfstab/stability.cpp
  mfstab/j2_state_analysis.cpp
  mfstab/stability_map.cpp
  mfstab/map_csv.cpp
  mfstab/map_job.cpp
  mfstab/map_tiles.cpp
  mfstab/advisor.cpp
  mfstab/swegle.cpp
  mfstab/patch_prediction.cpp
  mfstab/band_path.cpp
  mfstab/mode_output.cpp
  mfstab/lattice_phonons.cpp
  mfstab/analysis_options.cpp
  mfstab/rate_jacobian.cpp
  mfstab/rate_stability.cpp
  mfstab/amplification.cpp
  mfstab/ulsph_analysis.cpp
  mfstab/ulsph_point.cpp
  mfstab/radial_fourier.cpp
  mfstab/kernel_report.cpp
  mfstab/critical_step.cpp
  mfstab/code_time_steps.cpp)
add_library(mfstab::analysis ALIAS mfstab_analysis)
set_target_properties(mfstab_analysis PROPERTIES EXPORT_NAME analysis) # mfstab::analysis when installed
target_include_directories(mfstab_analysis PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mfstab_analysis PUBLIC mfstab::core nlohmann_json::nlohmann_json
                      PRIVATE PkgConfig::LAPACKE PkgConfig::ARPACK mfstab_cholmod LAPACK::LAPACK Threads::Threads $<BUILD_INTERFACE:mfstab_warnings>)
