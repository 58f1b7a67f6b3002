# Extra libraries for src/analysis: PLplot for the plots (issue 4), FFTW 3 for
# the spectral estimates' transforms (issue 15; Debian package libfftw3-dev).
# Debian 12 packages: libplplot-dev plplot-driver-cairo (the pngcairo driver;
# PLplot's own svg driver ships in libplplot17). pkg-config is used rather than
# plplotConfig.cmake because the latter insists on every binding's exports
# (Qt, wx, Tcl, Ada, ...) being present.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PHEAGLE_PLPLOT REQUIRED IMPORTED_TARGET plplot)
pkg_check_modules(PHEAGLE_FFTW REQUIRED IMPORTED_TARGET fftw3)

if(NOT TARGET pheagle_analysis_deps)
  add_library(pheagle_analysis_deps INTERFACE)
  target_link_libraries(pheagle_analysis_deps INTERFACE PkgConfig::PHEAGLE_PLPLOT
    PkgConfig::PHEAGLE_FFTW)
endif()
