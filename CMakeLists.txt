cmake_minimum_required(VERSION 3.25)
project(mfstab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
include(GNUInstallDirs) # CMAKE_INSTALL_INCLUDEDIR etc., used by the libraries' INSTALL_INTERFACE
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MFSTAB_WERROR "Treat warnings as errors (developer option)" OFF)
option(MFSTAB_BUILD_TESTS "Build the Catch2 test suite" ON)
option(MFSTAB_FUZZ "Build the libFuzzer targets (clang; scripts/run_fuzzers.sh)" OFF)
option(MFSTAB_BUILD_PYTHON "Build the Python module (python/, pybind11)" ON)
if(MFSTAB_BUILD_PYTHON)
  # the static libraries are linked into the Python module, a shared object
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  # Debian's interpreter, the one pybind11-dev and python3-numpy belong to (not a pyenv shim)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
endif()
set(MFSTAB_SANITIZE "" CACHE STRING
    "Sanitizers for every target, e.g. address,undefined (scripts/run_sanitizers.sh); empty: none")
if(MFSTAB_SANITIZE)
  # global on purpose: every object and the link must agree on the sanitizer runtime
  add_compile_options(-fsanitize=${MFSTAB_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${MFSTAB_SANITIZE})
endif()

# --- dependencies: Debian 12 packages only (see scripts/install_dependencies.sh) -----------------
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(LAPACK REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LAPACKE REQUIRED IMPORTED_TARGET lapacke)
pkg_check_modules(ARPACK REQUIRED IMPORTED_TARGET arpack)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl) # behind src/mfstab/numerics/ only
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
add_library(mfstab_cholmod INTERFACE)
target_include_directories(mfstab_cholmod INTERFACE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(mfstab_cholmod INTERFACE ${CHOLMOD_LIBRARY})
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Boost REQUIRED COMPONENTS iostreams filesystem)
find_package(Threads REQUIRED)
find_package(OpenMP REQUIRED)

# Per-target warnings, no global flags.
add_library(mfstab_warnings INTERFACE)
target_compile_options(mfstab_warnings INTERFACE -Wall -Wextra -Wpedantic
                                                 $<$<BOOL:${MFSTAB_WERROR}>:-Werror>)

# the rooms, each using only those above it here (tests/check_architecture.sh keeps it so)
add_subdirectory(src)
add_subdirectory(analysis)
add_subdirectory(solver)
add_subdirectory(diagnostics)
add_subdirectory(figures)
add_subdirectory(applications)
add_subdirectory(cli)
# `cmake --install build [--prefix P]` puts both programs into P/bin (default /usr/local/bin, on
# PATH), the shipped scenes into P/share/mfstab, the libraries into P/lib, their headers into
# P/include/mfstab/, and two ways to link them:
# the CMake package (find_package(mfstab) -> mfstab::core, ::analysis, ::solver, ::diagnostics,
# ::applications) and
# pkg-config's mfstab.pc. tests/consumer/ builds a program outside this tree against both.
install(TARGETS mfstab mfstab-mpi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# the shipped scenes and the meshes they name, as in the source tree (a scene names its mesh
# relative to itself), found by the installed program (cli/shipped_files.cpp)
install(DIRECTORY solver/scenes solver/meshes DESTINATION ${CMAKE_INSTALL_DATADIR}/mfstab/solver)
# mfstab_cholmod rides along: the static analysis library needs it at the consumer's link.
set_target_properties(mfstab_cholmod PROPERTIES EXPORT_NAME cholmod)
install(TARGETS mfstab_core mfstab_analysis mfstab_solver mfstab_diagnostics mfstab_applications
                mfstab_cholmod
        EXPORT mfstabTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# one include folder, as in the source tree's rooms (src/mfstab/io/ keeps its io/); the
# applications' studies (tables and figures of the paper, drawn with gnuplot) are the program's,
# not installed
foreach(room src analysis solver diagnostics applications applications/taylor_bar
        applications/nanoplate applications/bridging)
  install(DIRECTORY ${room}/mfstab DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          FILES_MATCHING PATTERN "*.hpp" PATTERN "*_study*.hpp" EXCLUDE PATTERN "*_plots.hpp" EXCLUDE)
endforeach()
set(mfstab_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/mfstab)
install(EXPORT mfstabTargets NAMESPACE mfstab:: DESTINATION ${mfstab_cmake_dir})
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/mfstabConfig.cmake.in mfstabConfig.cmake
                              INSTALL_DESTINATION ${mfstab_cmake_dir})
# 0.x: a new minor version may break the interface
write_basic_package_version_file(mfstabConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/mfstabConfig.cmake ${PROJECT_BINARY_DIR}/mfstabConfigVersion.cmake
        DESTINATION ${mfstab_cmake_dir})
# mfstab.pc finds its prefix from its own folder (${pcfiledir}), so `--prefix P` at install time works
file(RELATIVE_PATH mfstab_pc_to_prefix /${CMAKE_INSTALL_LIBDIR}/pkgconfig /)
string(REGEX REPLACE "/$" "" mfstab_pc_to_prefix ${mfstab_pc_to_prefix}) # ../.. (lib/pkgconfig)
configure_file(cmake/mfstab.pc.in mfstab.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/mfstab.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

if(MFSTAB_BUILD_TESTS)
  find_package(Catch2 REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MFSTAB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(MFSTAB_BUILD_PYTHON)
  add_subdirectory(python) # after enable_testing(): its pytest suite is a ctest test
endif()
