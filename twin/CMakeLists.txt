# The twin check: a periodic patch run by the solver against the dispersion analysis' prediction.
# The one place that depends on both analysis/ and solver/.
add_library(mfstab_twin mfstab/twin_check.cpp)
add_library(mfstab::twin ALIAS mfstab_twin)
target_include_directories(mfstab_twin PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mfstab_twin PUBLIC mfstab::analysis mfstab::solver PRIVATE mfstab_warnings)
