# Verification of what runs do: the twin check (a periodic patch run by the solver against the
# dispersion analysis' prediction), the stability audit of a run's states (after the run, in the
# run, and the preflight of a scene), and the finite bodies whose modes `mfstab modes` computes.
# Above both analysis/ and solver/; what it needs of a scene kind comes in as a list of kinds.
add_library(mfstab_diagnostics
  mfstab/twin_check.cpp
  mfstab/plastic_twin.cpp
  mfstab/state_auditor.cpp
  mfstab/j2_state_auditor.cpp
  mfstab/stabilisation_criterion.cpp
  mfstab/audit_cache.cpp
  mfstab/audit_frames.cpp
  mfstab/audit_keys.cpp
  mfstab/audit_reading.cpp
  mfstab/audit_report.cpp
  mfstab/audit.cpp
  mfstab/preflight.cpp
  mfstab/in_run_audit.cpp
  mfstab/finite_body_problem.cpp
  mfstab/modes_options.cpp
  mfstab/blow_up_step.cpp
  mfstab/blow_up_study.cpp)
add_library(mfstab::diagnostics ALIAS mfstab_diagnostics)
set_target_properties(mfstab_diagnostics PROPERTIES EXPORT_NAME diagnostics) # mfstab::diagnostics
target_include_directories(mfstab_diagnostics PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mfstab_diagnostics PUBLIC mfstab::analysis mfstab::solver
                      PRIVATE $<BUILD_INTERFACE:mfstab_warnings>)
