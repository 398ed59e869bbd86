# The Python bindings (notes/python.md): the package foilx, a CPython C
# extension foilx/_foilx*.so (src/_foilx.c, the glue src/pyfx_glue.c) under a
# pure-Python layer (foilx/__init__.py). Built for Debian's /usr/bin/python3
# when it exists (not a pyenv python3 first on PATH): set Python3_EXECUTABLE
# to choose another.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy QUIET)
# ON when found; an OFF that was only "not found" is looked at again at the
# next configure (tools/foilx-dev test installs python3-dev, then configures).
if(Python3_Development.Module_FOUND AND Python3_NumPy_FOUND)
  if(NOT DEFINED FOILX_PYTHON OR _FOILX_PYTHON_NOT_FOUND)
    set(FOILX_PYTHON ON CACHE BOOL "Build the Python bindings (import foilx)" FORCE)
  endif()
  unset(_FOILX_PYTHON_NOT_FOUND CACHE)
else()
  if(NOT DEFINED FOILX_PYTHON)
    set(FOILX_PYTHON OFF CACHE BOOL "Build the Python bindings (import foilx)")
    set(_FOILX_PYTHON_NOT_FOUND ON CACHE INTERNAL "")
  endif()
  message(STATUS "Python bindings off: no Python 3 headers or numpy (Debian: python3-dev python3-numpy)")
endif()
set(FOILX_PYTHON "${FOILX_PYTHON}" CACHE BOOL "Build the Python bindings (import foilx)")   # the type of a -D without one
if(NOT FOILX_PYTHON)
  return()
endif()
if(NOT (Python3_Development.Module_FOUND AND Python3_NumPy_FOUND))
  message(FATAL_ERROR "FOILX_PYTHON=ON needs Python 3 headers and numpy (Debian: python3-dev python3-numpy)")
endif()
message(STATUS "FOILX_PYTHON: foilx for ${Python3_EXECUTABLE} ${Python3_VERSION}")

# The package in the build tree: build/python/foilx (PYTHONPATH=build/python).
set(FOILX_PY_BUILD_DIR ${CMAKE_CURRENT_BINARY_DIR})
Python3_add_library(foilx_python MODULE WITH_SOABI src/_foilx.c src/pyfx_glue.c)
# The glue is a client of the public API: it links libfoilx.so (which
# exports only the foilx_ names), so an internal name cannot even link.
# --as-needed: no NEEDED entry for what the extension does not call.
target_link_libraries(foilx_python PRIVATE foilx_public)
target_link_options(foilx_python PRIVATE "LINKER:--as-needed")
target_include_directories(foilx_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
set_target_properties(foilx_python PROPERTIES OUTPUT_NAME _foilx
  LIBRARY_OUTPUT_DIRECTORY ${FOILX_PY_BUILD_DIR}/foilx C_VISIBILITY_PRESET hidden)
file(GLOB _py CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/foilx/*.py)
foreach(f ${_py})
  get_filename_component(n ${f} NAME)
  configure_file(${f} ${FOILX_PY_BUILD_DIR}/foilx/${n} COPYONLY)
endforeach()

# Installed to PREFIX/lib/pythonX.Y/site-packages/foilx (the posix_prefix
# scheme of sysconfig; Debian's own python3 reads dist-packages, so set
# PYTHONPATH or FOILX_PYTHON_INSTALL_DIR).
set(FOILX_PYTHON_INSTALL_DIR
  "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
  CACHE STRING "Where the foilx package is installed, relative to the prefix")
file(RELATIVE_PATH _rel "/p/${FOILX_PYTHON_INSTALL_DIR}/foilx" "/p/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(foilx_python PROPERTIES INSTALL_RPATH "$ORIGIN/${_rel}")
install(TARGETS foilx_python LIBRARY DESTINATION ${FOILX_PYTHON_INSTALL_DIR}/foilx)
install(FILES ${_py} DESTINATION ${FOILX_PYTHON_INSTALL_DIR}/foilx)

# Under ASan + UBSan the uninstrumented interpreter needs the runtimes
# preloaded; its own allocations are not leaks of ours.
set(_py_env "PYTHONPATH=${FOILX_PY_BUILD_DIR}" "PYTHONDONTWRITEBYTECODE=1")
if(FOILX_SANITIZE)
  execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE _asan OUTPUT_STRIP_TRAILING_WHITESPACE)
  execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=libubsan.so OUTPUT_VARIABLE _ubsan OUTPUT_STRIP_TRAILING_WHITESPACE)
  list(APPEND _py_env "LD_PRELOAD=${_asan}:${_ubsan}" "ASAN_OPTIONS=detect_leaks=0"
    "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endif()
if(BUILD_TESTING)
  file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/python/test_*.py)
  foreach(t ${_tests})
    get_filename_component(name ${t} NAME_WE)
    add_test(NAME py_${name} COMMAND ${Python3_EXECUTABLE} ${t} $<TARGET_FILE:foilx_cli> ${CMAKE_SOURCE_DIR})
    set_tests_properties(py_${name} PROPERTIES TIMEOUT 600
      ENVIRONMENT "${_py_env}")
  endforeach()
  add_test(NAME installed_python COMMAND sh ${CMAKE_SOURCE_DIR}/tests/installed/python_check.sh
    ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${Python3_EXECUTABLE})
  list(REMOVE_AT _py_env 0)
  set_tests_properties(installed_python PROPERTIES TIMEOUT 600 ENVIRONMENT "${_py_env}")
endif()
