# The Python module `mfstab` (pybind11, Debian's pybind11-dev, for Debian's /usr/bin/python3): the
# analysis, the solver, the diagnostics and the applications' scene kinds called from Python, NumPy
# arrays in and out. It links the libraries, never the CLI. Importable from the build tree
# (PYTHONPATH=build/python) and installed by `cmake --install` into P/lib/python3.X/dist-packages
# (Debian's Python; site-packages elsewhere).
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

pybind11_add_module(mfstab_python MODULE mfstab_module.cpp keyword_options.cpp state_calls.cpp
                    map_calls.cpp modes_call.cpp run_call.cpp)
set_target_properties(mfstab_python PROPERTIES OUTPUT_NAME mfstab LIBRARY_OUTPUT_DIRECTORY
                                               ${CMAKE_CURRENT_BINARY_DIR})
# the program's version.hpp (version and git revision), recorded in what run writes
add_dependencies(mfstab_python mfstab_version)
target_include_directories(mfstab_python PRIVATE ${PROJECT_BINARY_DIR}/cli)
target_link_libraries(mfstab_python PRIVATE mfstab::applications
                      nlohmann_json::nlohmann_json mfstab_warnings)

# The prefix-relative folder this Python searches under an install prefix. Debian's Python (default
# scheme posix_local) searches P/lib/python3.X/dist-packages for P = /usr/local, the default prefix,
# and not site-packages; other Pythons use their posix_prefix scheme (lib/python3.X/site-packages).
# For --prefix ~/.local (Python's user site, site-packages) set MFSTAB_PYTHON_INSTALL_DIR.
execute_process(
  COMMAND ${Python_EXECUTABLE} -c
          "import sysconfig; v = {'base': '', 'platbase': ''}; s = sysconfig.get_default_scheme(); p = sysconfig.get_path('platlib', s, vars=v) if s == 'posix_local' else sysconfig.get_path('platlib', 'posix_prefix', vars=v); print(p.lstrip('/').removeprefix('local/'))"
  OUTPUT_VARIABLE mfstab_python_site OUTPUT_STRIP_TRAILING_WHITESPACE)
set(MFSTAB_PYTHON_INSTALL_DIR ${mfstab_python_site} CACHE STRING
    "Where cmake --install puts the Python module, relative to the prefix")
install(TARGETS mfstab_python LIBRARY DESTINATION ${MFSTAB_PYTHON_INSTALL_DIR})

if(MFSTAB_BUILD_TESTS)
  # pytest from the build tree; the CLI beside it for the cross-checks (the same state, two paths)
  add_test(NAME python_module
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
  set_tests_properties(
    python_module
    PROPERTIES ENVIRONMENT
               "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};MFSTAB_CLI=$<TARGET_FILE:mfstab>;MFSTAB_SOURCE_DIR=${PROJECT_SOURCE_DIR};OPENBLAS_NUM_THREADS=1;MPLBACKEND=Agg"
               TIMEOUT 300)
  # the installed module: `cmake --install` into a temporary prefix, imported from its site folder
  add_test(NAME python_installed
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/python/test_installed.sh ${PROJECT_BINARY_DIR}
                   ${Python_EXECUTABLE} ${MFSTAB_PYTHON_INSTALL_DIR})
  set_tests_properties(python_installed PROPERTIES ENVIRONMENT "OPENBLAS_NUM_THREADS=1" TIMEOUT 180)
endif()
