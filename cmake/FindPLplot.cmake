# FindPLplot: locate the PLplot 5 C library through pkg-config.
# Defines PLplot_FOUND and the imported target PLplot::PLplot.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PC_PLPLOT QUIET plplot)
find_path(PLPLOT_INCLUDE_DIR NAMES plplot.h HINTS ${PC_PLPLOT_INCLUDE_DIRS} PATH_SUFFIXES plplot)
find_library(PLPLOT_LIBRARY NAMES plplot plplotd HINTS ${PC_PLPLOT_LIBRARY_DIRS})
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(PLplot REQUIRED_VARS PLPLOT_LIBRARY PLPLOT_INCLUDE_DIR)
if(PLplot_FOUND AND NOT TARGET PLplot::PLplot)
  add_library(PLplot::PLplot UNKNOWN IMPORTED)
  set_target_properties(PLplot::PLplot PROPERTIES
    IMPORTED_LOCATION "${PLPLOT_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${PLPLOT_INCLUDE_DIR}")
endif()
mark_as_advanced(PLPLOT_INCLUDE_DIR PLPLOT_LIBRARY)
