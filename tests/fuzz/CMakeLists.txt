# Fuzz targets (clang's libFuzzer): configure with scripts/run_fuzzers.sh, which builds the whole
# project with -fsanitize=fuzzer-no-link,address,undefined and links these with -fsanitize=fuzzer.
foreach(target scene gmsh tile)
  add_executable(mfstab_fuzz_${target} fuzz_${target}.cpp)
  target_link_options(mfstab_fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(mfstab_fuzz_scene PRIVATE mfstab::solver)
target_link_libraries(mfstab_fuzz_gmsh PRIVATE mfstab::core)
target_link_libraries(mfstab_fuzz_tile PRIVATE mfstab_cli)
