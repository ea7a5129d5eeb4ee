# The twin check: a periodic patch run by the solver against the dispersion analysis' prediction.
# The one place that depends on both analysis/ and solver/.
add_library(mfstab_twin mfstab/twin_check.cpp mfstab/audit.cpp mfstab/advisor.cpp
            mfstab/finite_body_problem.cpp)
add_library(mfstab::twin ALIAS mfstab_twin)
set_target_properties(mfstab_twin PROPERTIES EXPORT_NAME twin) # mfstab::twin when installed
target_include_directories(mfstab_twin PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(mfstab_twin PUBLIC mfstab::analysis mfstab::solver PRIVATE $<BUILD_INTERFACE:mfstab_warnings>)
