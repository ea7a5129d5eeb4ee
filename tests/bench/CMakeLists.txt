# Benchmarks: built with the project, run by hand (README), never part of ctest.
add_executable(mfstab_bench_dispersion bench_dispersion.cpp)
target_link_libraries(mfstab_bench_dispersion PRIVATE mfstab::analysis mfstab_warnings)
add_executable(mfstab_bench_solver bench_solver.cpp)
target_link_libraries(mfstab_bench_solver PRIVATE mfstab::solver mfstab_warnings)
add_executable(mfstab_bench_modes bench_modes.cpp)
target_link_libraries(mfstab_bench_modes PRIVATE mfstab::analysis mfstab_warnings)
add_executable(mfstab_bench_audit bench_audit.cpp)
target_link_libraries(mfstab_bench_audit PRIVATE mfstab::twin mfstab_warnings)
