# The command-line program: parses, validates, calls one library function, writes results. On
# top of every room (the applications and their studies, the diagnostics, analysis, solver, core).
add_custom_target(mfstab_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/version.hpp.in
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/version.hpp
          -DPROJECT_VERSION=${PROJECT_VERSION}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/write_version.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/version.hpp
  COMMENT "Recording the git revision")

add_library(mfstab_cli STATIC options.cpp output.cpp map_runs.cpp charts.cpp commands.cpp
  did_you_mean.cpp usage_error.cpp
  map_command.cpp merge_command.cpp charts_command.cpp exact_command.cpp point_command.cpp scheme_point.cpp scheme_presets.cpp point_j2.cpp
  figure1_command.cpp chain_command.cpp run_command.cpp modes_command.cpp audit_command.cpp
  advise_command.cpp paper_table_command.cpp lattice_map_command.cpp nanoplate_mm_command.cpp nanoplate_command.cpp
  bridging_command.cpp compare_command.cpp report_command.cpp report_page.cpp progress.cpp
  taylor_bar_command.cpp shipped_files.cpp
  kernel_command.cpp kernel_output.cpp
  dt_study_command.cpp point_time_step.cpp)
add_dependencies(mfstab_cli mfstab_version)
# the shipped scenes are found from any folder (shipped_files.hpp)
# the shipped scenes' installed folder relative to the installed program (shipped_files.cpp)
file(RELATIVE_PATH mfstab_bin_to_data /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_DATADIR}/mfstab)
target_compile_definitions(mfstab_cli PRIVATE MFSTAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                              MFSTAB_BIN_TO_DATA="${mfstab_bin_to_data}")
target_include_directories(mfstab_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(mfstab_cli PUBLIC mfstab::applications mfstab_studies mfstab::figures CLI11::CLI11
                      nlohmann_json::nlohmann_json PRIVATE mfstab_warnings)

add_executable(mfstab mfstab_main.cpp)
target_link_libraries(mfstab PRIVATE mfstab_cli mfstab_warnings)

# The map across MPI processes (Debian's OpenMPI).
find_package(MPI REQUIRED COMPONENTS CXX)
add_executable(mfstab-mpi mfstab_mpi_main.cpp)
target_link_libraries(mfstab-mpi PRIVATE mfstab_cli MPI::MPI_CXX mfstab_warnings)
