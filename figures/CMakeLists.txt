# Plotting through gnuplot-iostream (Boost.Iostreams); used by the command-line program.
add_library(mfstab_figures plots.cpp bridging_plots.cpp nanoplate_plots.cpp)
add_library(mfstab::figures ALIAS mfstab_figures)
target_include_directories(mfstab_figures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mfstab_figures PRIVATE Boost::iostreams Boost::filesystem mfstab_warnings)
