# FindArb: locate Arb 2.x (Debian: <arb.h> in the include root, library flint-arb).
# Defines Arb_FOUND, ARB_INCLUDE_DIR, ARB_LIBRARY and the imported target Arb::Arb
# (which links FLINT::FLINT).
find_package(FLINT REQUIRED)
find_path(ARB_INCLUDE_DIR NAMES arb.h PATH_SUFFIXES arb flint)
find_library(ARB_LIBRARY NAMES flint-arb arb)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(Arb REQUIRED_VARS ARB_LIBRARY ARB_INCLUDE_DIR)
if(Arb_FOUND AND NOT TARGET Arb::Arb)
  add_library(Arb::Arb UNKNOWN IMPORTED)
  set_target_properties(Arb::Arb PROPERTIES
    IMPORTED_LOCATION "${ARB_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${ARB_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES FLINT::FLINT)
endif()
mark_as_advanced(ARB_INCLUDE_DIR ARB_LIBRARY)
