include(Catch)
# One test program, its sources in folders mirroring the rooms: core (src/), analysis, solver,
# diagnostics, applications, cli. The cases tagged [slow] (4 to 22 s each: the 3D finite-body
# count, the coarse Taylor bar runs) carry the ctest label `slow`, as do the longer shell tests:
# `ctest` runs everything (a few minutes), `ctest -LE slow` the rest.
add_executable(mfstab_tests
  main.cpp
  core/test_weight_function.cpp
  core/test_material.cpp
  core/test_kernel.cpp
  core/test_neighbour_search.cpp
  core/test_finite_element_mapping.cpp
  core/test_internal_force.cpp
  core/test_option_combinations.cpp
  core/test_option_predictions.cpp
  core/test_force_paths.cpp
  core/test_tangent_paths.cpp
  core/test_gmsh_reader.cpp
  core/test_atoms.cpp
  core/test_cauchy_born.cpp
  core/test_j2_plasticity.cpp
  core/test_j2_tangent.cpp
  core/test_principal_log.cpp
  analysis/test_j2_states.cpp
  core/test_vtk_io.cpp
  core/test_stabilisation.cpp
  core/test_pair_penalty.cpp
  core/test_mirror_planes.cpp
  core/test_process.cpp
  core/test_line_fit.cpp
  core/test_gsl_numerics.cpp
  core/test_kernel_conventions.cpp
  analysis/test_dispersion.cpp
  analysis/test_pair_penalty_symbol.cpp
  analysis/test_dispersion_3d.cpp
  analysis/test_finite_body.cpp
  analysis/test_lattice_phonons.cpp
  analysis/test_advisor.cpp
  analysis/test_radial_fourier.cpp
  analysis/test_kernel_report.cpp
  solver/test_solver.cpp
  solver/test_pair_penalty_dynamics.cpp
  solver/test_input_checks.cpp
  diagnostics/test_twin_check.cpp
  diagnostics/test_plastic_twin.cpp
  diagnostics/test_audit.cpp
  diagnostics/test_j2_audit.cpp
  applications/test_lammps.cpp
  applications/test_bridging.cpp
  applications/test_taylor_bar.cpp
  applications/test_nanoplate.cpp
  applications/test_crack_rules.cpp
  core/test_ulsph_rates.cpp
  core/test_ulsph_scheme.cpp
  analysis/test_ulsph_analysis.cpp
  analysis/test_ulsph_pysph_reference.cpp
  analysis/test_ulsph_point.cpp
  analysis/test_critical_step.cpp
  diagnostics/test_ulsph_integrators.cpp
  diagnostics/test_ulsph_twin.cpp
  diagnostics/test_blow_up_step.cpp
  cli/test_did_you_mean.cpp
  cli/test_option_readers.cpp
  pysph/ulsph_harness.cpp)
target_include_directories(mfstab_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mfstab_tests PRIVATE mfstab::applications mfstab_cli Catch2::Catch2
                      mfstab_warnings)
target_compile_definitions(mfstab_tests PRIVATE MFSTAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Debian 12's OpenBLAS 0.3.21 crashes now and then in its AVX-512 zgemv kernel (inside
# LAPACKE_zheev) on this kind of virtual machine while its idle worker threads spin: 1 run in 25 of
# two concurrent `mfstab modes --lattice 10`, backtrace zgemv_n_SKYLAKEX <- zlatrd <- zhetrd; none
# in 80 with OPENBLAS_NUM_THREADS=1, which OpenBLAS reads when it loads. Every test runs so.
set(MFSTAB_TEST_ENVIRONMENT "OPENBLAS_NUM_THREADS=1")
catch_discover_tests(mfstab_tests TEST_SPEC "~[slow]" PROPERTIES ENVIRONMENT
                     "${MFSTAB_TEST_ENVIRONMENT}")
catch_discover_tests(mfstab_tests TEST_SPEC "[slow]" TEST_LIST mfstab_slow_tests PROPERTIES
                     ENVIRONMENT "${MFSTAB_TEST_ENVIRONMENT}" LABELS slow)

add_test(NAME cli_behaviour COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.sh $<TARGET_FILE:mfstab>)
# mfstab point --scheme pysph-elastic: help, the artificial stress's effect, dt against dt_crit.
add_test(NAME cli_scheme_point
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_scheme_point.sh $<TARGET_FILE:mfstab>)
# mfstab point's critical time step (the default path's 2 / omega_max, --dt's share) and the bad
# values of --dt, --set and dt-study.
add_test(NAME cli_point_time_step
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_point_time_step.sh $<TARGET_FILE:mfstab>)
# mfstab dt-study in full: within 3 %, and equal to its committed data (about a minute).
add_test(NAME cli_dt_study COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_dt_study.sh
                                   $<TARGET_FILE:mfstab> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli_dt_study PROPERTIES LABELS slow)
# mfstab point|map --scheme lammps-smd-tlsph|sphinxsys-tl: help, hg's zero modes, bad parameters.
add_test(NAME cli_scheme_presets
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_scheme_presets.sh $<TARGET_FILE:mfstab>)
# Usage errors: exit code 2, the unknown name named, with the nearest known one.
add_test(NAME cli_usage_errors
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_usage_errors.sh $<TARGET_FILE:mfstab>
                 $<TARGET_FILE:mfstab-mpi>)
# The installed tree: `cmake --install` of this build into a temporary prefix, then a project
# outside it built with find_package(mfstab) and with pkg-config (builds only the consumer).
add_test(NAME install_consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer/test_consumer.sh ${PROJECT_BINARY_DIR})
set_tests_properties(install_consumer PROPERTIES TIMEOUT 180)
# mfstab point --material j2: both verdicts, the J2 state's bad inputs (exit 2, no file).
add_test(NAME cli_j2_point COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_j2_point.sh $<TARGET_FILE:mfstab>)
set_tests_properties(cli_j2_point PROPERTIES TIMEOUT 120)
# A corpus of bad inputs (issue 15): exit 2, the value named, no file written.
add_test(NAME cli_bad_inputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_bad_inputs.sh $<TARGET_FILE:mfstab>)
set_tests_properties(cli_bad_inputs PROPERTIES TIMEOUT 120)
# The stability audit of a run, --preflight and --fail-on: exit codes 0 / 4 / 2, no output for bad input.
add_test(NAME cli_j2_audit COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_j2_audit.sh $<TARGET_FILE:mfstab>)
set_tests_properties(cli_j2_audit PROPERTIES TIMEOUT 300)
add_test(NAME cli_audit COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_audit.sh $<TARGET_FILE:mfstab>)
set_tests_properties(cli_audit PROPERTIES TIMEOUT 120)
# Every shell command of README.md, run in a temporary folder with build/cli on PATH.
add_test(NAME readme_commands
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_readme.sh ${PROJECT_SOURCE_DIR}/README.md
                 $<TARGET_FILE_DIR:mfstab>)
set_tests_properties(readme_commands PROPERTIES TIMEOUT 300)
# The main job's publishing: committed figures change only where a result changes.
add_test(NAME publish_figures
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_publish_figures.py
                 ${PROJECT_SOURCE_DIR})
add_test(NAME doc_numbers COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_numbers.py ${PROJECT_SOURCE_DIR} --mfstab $<TARGET_FILE:mfstab>)
# Pictures of any map (map --plot, compare --plot) and figure1's refusals.
add_test(NAME cli_pictures COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_pictures.sh $<TARGET_FILE:mfstab>)
set_tests_properties(cli_pictures PROPERTIES TIMEOUT 120)
# Outputs that explain themselves: column schemas with units, reasons, provenance, VTK files.
add_test(NAME cli_outputs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_outputs.sh $<TARGET_FILE:mfstab>)
set_tests_properties(cli_outputs PROPERTIES TIMEOUT 120)
# Progress bars on a terminal only; the nearest key for a --set typo.
add_test(NAME cli_progress COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_progress.sh $<TARGET_FILE:mfstab>)
set_tests_properties(cli_progress PROPERTIES TIMEOUT 120)
# mfstab report in headless Chromium: hover and click a state, the branch plot's numbers against
# mfstab point; the screenshot is left as build/tests/report_screenshot.png. Skipped (77) without
# chromium, node or playwright-core (scripts/install_dependencies.sh installs them).
add_test(NAME report_in_chromium
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report/test_report.sh $<TARGET_FILE:mfstab>
                 ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(report_in_chromium PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
# The run's and the audit's frames read by VTK itself (python3-vtk9); skipped (77) without it.
add_test(NAME vtk_files COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_vtk_files.sh $<TARGET_FILE:mfstab>)
set_tests_properties(vtk_files PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
# Programs started without a shell (LAMMPS, Gmsh): the injection case of issue 31, odd folder
# names, a missing, failing or killed program. Skipped (77) without lmp or gmsh.
add_test(NAME cli_processes
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_processes.sh $<TARGET_FILE:mfstab>)
set_tests_properties(cli_processes PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)
# The rate-form SPH against PySPH itself (issue 25): mfstab's predicted growth rates of the
# zone-boundary modes (ulsph_prediction, JSON) against PySPH's own runs of the periodic patch
# (tests/pysph/periodic_patch.py, three representative settings, compiled into this build folder's
# cache); skipped (77) without python3-pysph. With it, the harness's own self-check
# (check_harness.py: equilibrium, closed form = PySPH's Jacobian, run = EPEC rate, the ghost lag, bad
# input, SCHEME.md's table; 47 s warm at load 7). They share the compile cache, so never run at once.
add_executable(ulsph_prediction pysph/ulsph_prediction.cpp pysph/ulsph_harness.cpp)
target_link_libraries(ulsph_prediction PRIVATE mfstab::analysis nlohmann_json::nlohmann_json mfstab_warnings)
add_test(NAME pysph_ulsph_rates
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/pysph/compare_with_mfstab.py
                 --prediction $<TARGET_FILE:ulsph_prediction> --cache-dir ${CMAKE_CURRENT_BINARY_DIR}/pysph-cache)
add_test(NAME pysph_harness
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/pysph/check_harness.py
                 --cache-dir ${CMAKE_CURRENT_BINARY_DIR}/pysph-cache)
set_tests_properties(pysph_ulsph_rates pysph_harness PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900
                     RESOURCE_LOCK pysph_cache)
add_subdirectory(bench)
add_test(NAME clang_format COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh ${PROJECT_SOURCE_DIR})
add_test(NAME architecture COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_architecture.sh ${PROJECT_SOURCE_DIR})
# the longer shell tests (a minute or more each on 2 busy cores)
set_tests_properties(cli_behaviour cli_bad_inputs readme_commands install_consumer PROPERTIES
                     LABELS slow)
# every test of this folder added above (the Catch2 cases carry it through catch_discover_tests)
get_property(mfstab_folder_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${mfstab_folder_tests} PROPERTIES ENVIRONMENT "${MFSTAB_TEST_ENVIRONMENT}")
