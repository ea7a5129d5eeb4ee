include(Catch)
add_executable(mfstab_tests
  main.cpp
  test_weight_function.cpp
  test_material.cpp
  test_kernel.cpp
  test_neighbour_search.cpp
  test_finite_element_mapping.cpp
  test_internal_force.cpp
  test_dispersion.cpp
  test_option_combinations.cpp
  test_dispersion_3d.cpp
  test_solver.cpp
  test_finite_body.cpp
  test_gmsh_reader.cpp
  test_input_checks.cpp)
target_link_libraries(mfstab_tests PRIVATE mfstab::analysis mfstab::solver mfstab::twin Catch2::Catch2 mfstab_warnings)
target_compile_definitions(mfstab_tests PRIVATE MFSTAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
catch_discover_tests(mfstab_tests)

add_test(NAME cli_behaviour COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.sh $<TARGET_FILE:mfstab>)
# A corpus of bad inputs (issue 15): exit 2, the value named, no file written.
add_test(NAME cli_bad_inputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_bad_inputs.sh $<TARGET_FILE:mfstab>)
set_tests_properties(cli_bad_inputs PROPERTIES TIMEOUT 120)
# Every shell command of README.md, run in a temporary folder with build/cli on PATH.
add_test(NAME readme_commands
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_readme.sh ${PROJECT_SOURCE_DIR}/README.md
                 $<TARGET_FILE_DIR:mfstab>)
set_tests_properties(readme_commands PROPERTIES TIMEOUT 300)
add_subdirectory(bench)
add_test(NAME clang_format COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh ${PROJECT_SOURCE_DIR})
add_test(NAME architecture COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_architecture.sh ${PROJECT_SOURCE_DIR})
