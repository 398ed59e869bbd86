# FindCalcium: locate Calcium 0.4 (Debian: <calcium/qqbar.h>, library calcium).
# Defines Calcium_FOUND and the imported target Calcium::Calcium.
find_package(Arb REQUIRED)
find_path(CALCIUM_INCLUDE_DIR NAMES calcium/qqbar.h)
find_library(CALCIUM_LIBRARY NAMES calcium)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Calcium REQUIRED_VARS CALCIUM_LIBRARY CALCIUM_INCLUDE_DIR)
if(Calcium_FOUND AND NOT TARGET Calcium::Calcium)
  add_library(Calcium::Calcium UNKNOWN IMPORTED)
  set_target_properties(Calcium::Calcium PROPERTIES
    IMPORTED_LOCATION "${CALCIUM_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${CALCIUM_INCLUDE_DIR}/calcium;${CALCIUM_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES Arb::Arb)
endif()
mark_as_advanced(CALCIUM_INCLUDE_DIR CALCIUM_LIBRARY)
