# Plotting through gnuplot-iostream (Boost.Iostreams); used by the command-line program and by the
# applications' studies (their own figures in applications/*/mfstab/*_plots.cpp).
add_library(mfstab_figures plots.cpp)
add_library(mfstab::figures ALIAS mfstab_figures)
target_include_directories(mfstab_figures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mfstab_figures PRIVATE Boost::iostreams Boost::filesystem mfstab_warnings)
