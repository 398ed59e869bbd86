cmake_minimum_required(VERSION 3.25)
project(foilx VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 17)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(FOILX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FOILX_FUZZ "Build the fuzz harnesses with libFuzzer (clang), with ASan + UBSan" OFF)
option(FOILX_TSAN "Build with ThreadSanitizer (tools/foilx-dev tsan; not with FOILX_SANITIZE)" OFF)
option(FOILX_WERROR "Treat warnings as errors" OFF)
option(BUILD_SHARED_LIBS "Build libfoilx as a shared library" ON)

find_package(FLINT REQUIRED)
find_package(Arb REQUIRED)
find_package(Calcium REQUIRED)
find_package(GSL 2.7 REQUIRED)
find_package(PLplot REQUIRED)
find_package(OpenMP COMPONENTS C)

add_compile_options(-Wall -Wextra)
add_compile_definitions(_XOPEN_SOURCE=700 FOILX_VERSION="${PROJECT_VERSION}")
if(FOILX_WERROR)
  add_compile_options(-Werror)
endif()
if(FOILX_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FOILX_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FOILX_TSAN)
  if(FOILX_SANITIZE)
    message(FATAL_ERROR "FOILX_TSAN and FOILX_SANITIZE cannot be combined")
  endif()
  # GCC 12 with -fsanitize=thread misreads the inlined mag_add/fmpq_div_fmpz of
  # Arb/FLINT as 16-byte accesses to 8-byte objects (false positives; clean in
  # Release and under ASan)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer -Wno-stringop-overflow -Wno-stringop-overread)
  add_link_options(-fsanitize=thread)
endif()

# The pipeline's modules, in order; each may include only the modules before it
# (notes/architecture.md; tests/check_includes.sh enforces it). Each directory is
# globbed so that adding a file needs no edit here.
#
# Targets (notes/api.md, "Build"):
#   foilx_core     static: every module but figures and cli (all names, for the command line)
#   foilx_figures_core  static: src/figures (the PLplot layer), without PLplot itself
#   foilx          static, internal: both, with PLplot (tests, benchmarks, other internal programs)
#   foilx_public   libfoilx.so: the same objects, exporting only the FOILX_API names
#   foilx_figures_public  libfoilx-figures.so: the public figures (PLplot)
#   foilx_cli      the command line: foilx_core + foilx_figures_core, PLplot loaded on first use
set(FOILX_MODULE_DIRS
  src/model src/output poly continuation src/dipole src/dynamics src/audit src/api)
set(FOILX_ALL_DIRS ${FOILX_MODULE_DIRS} src/figures)
set(FOILX_LIB_SOURCES "")
set(FOILX_BUILD_INCLUDES "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src/api>")
foreach(dir ${FOILX_ALL_DIRS})
  list(APPEND FOILX_BUILD_INCLUDES "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${dir}>")
endforeach()
foreach(dir ${FOILX_MODULE_DIRS})
  file(GLOB _c CONFIGURE_DEPENDS ${dir}/*.c)
  list(APPEND FOILX_LIB_SOURCES ${_c})
endforeach()
file(GLOB FOILX_FIG_SOURCES CONFIGURE_DEPENDS src/figures/*.c)
# the public figures (foilx_figures.h) are their own library's, not the command line's
set(FOILX_FIG_PUBLIC_SOURCES ${FOILX_FIG_SOURCES})
list(FILTER FOILX_FIG_PUBLIC_SOURCES INCLUDE REGEX "/fig_public[^/]*\\.c$")
list(FILTER FOILX_FIG_SOURCES EXCLUDE REGEX "/fig_public[^/]*\\.c$")
# installed: the public headers only (include/foilx/*.h)
file(GLOB FOILX_PUBLIC_HEADERS CONFIGURE_DEPENDS src/api/foilx/*.h)
set(FOILX_FIG_PUBLIC_HEADER "${CMAKE_CURRENT_SOURCE_DIR}/src/api/foilx/foilx_figures.h")
set(FOILX_CORE_PUBLIC_HEADERS ${FOILX_PUBLIC_HEADERS})
list(REMOVE_ITEM FOILX_CORE_PUBLIC_HEADERS "${FOILX_FIG_PUBLIC_HEADER}")

# What the modules link. Calcium, GSL and OpenMP are named apart: the command
# line links GSL statically and loads Calcium and OpenMP lazily (see below).
set(FOILX_BASE_LIBS Arb::Arb FLINT::FLINT m)
set(FOILX_CALCIUM_LIBS Calcium::Calcium)
set(FOILX_GSL_LIBS GSL::gsl GSL::gslcblas)
set(FOILX_OMP_LIBS "")
if(OpenMP_C_FOUND)
  set(FOILX_OMP_LIBS OpenMP::OpenMP_C)
endif()
set(FOILX_PRIVATE_LIBS ${FOILX_CALCIUM_LIBS} ${FOILX_GSL_LIBS} ${FOILX_OMP_LIBS})

# The symbolic system, derived at build time by the library's own code
# (poly/gen/gen_system.c) and compiled in as data (start-up, issue 13).
# The closed forms of the strip come from the elimination with a and k
# symbolic (poly/gen/gen_closed.c, poly_atlas_*), checked there.
add_executable(foilx_gen_system poly/gen/gen_system.c poly/gen/gen_closed.c poly/gen/no_embedded.c
  poly/poly_system.c poly/poly_system_embedded.c poly/poly_ratfunc.c src/model/params.c
  poly/poly_atlas_system.c poly/poly_atlas_elim.c src/output/output.c)
target_include_directories(foilx_gen_system PRIVATE poly poly/gen src/model src/output)
target_link_libraries(foilx_gen_system PRIVATE ${FOILX_BASE_LIBS})
set(FOILX_SYSTEM_DATA ${CMAKE_CURRENT_BINARY_DIR}/generated/poly_system_data.c)
add_custom_command(OUTPUT ${FOILX_SYSTEM_DATA}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
  COMMAND foilx_gen_system ${FOILX_SYSTEM_DATA}
  DEPENDS foilx_gen_system
  COMMENT "Deriving the symbolic system (poly/gen/gen_system.c)")
list(APPEND FOILX_LIB_SOURCES ${FOILX_SYSTEM_DATA})

# One compilation of the modules, position independent, every name hidden
# but the FOILX_API ones; the static and the shared libraries share it.
add_library(foilx_objs OBJECT ${FOILX_LIB_SOURCES})
set_target_properties(foilx_objs PROPERTIES POSITION_INDEPENDENT_CODE ON
  C_VISIBILITY_PRESET hidden)
target_include_directories(foilx_objs PUBLIC ${FOILX_BUILD_INCLUDES})
target_link_libraries(foilx_objs PUBLIC ${FOILX_BASE_LIBS} PRIVATE ${FOILX_PRIVATE_LIBS})

# the static core without Calcium, GSL and OpenMP in its interface (the
# command line chooses how to link them; foilx below has them)
add_library(foilx_core STATIC $<TARGET_OBJECTS:foilx_objs>)
target_include_directories(foilx_core PUBLIC ${FOILX_BUILD_INCLUDES})
target_link_libraries(foilx_core PUBLIC ${FOILX_BASE_LIBS})
target_include_directories(foilx_core PUBLIC ${GSL_INCLUDE_DIRS} ${CALCIUM_INCLUDE_DIR})

add_library(foilx_fig_objs OBJECT ${FOILX_FIG_SOURCES})
set_target_properties(foilx_fig_objs PROPERTIES POSITION_INDEPENDENT_CODE ON
  C_VISIBILITY_PRESET hidden)
target_link_libraries(foilx_fig_objs PUBLIC foilx_core PRIVATE ${FOILX_OMP_LIBS})
target_include_directories(foilx_fig_objs PUBLIC "${PLPLOT_INCLUDE_DIR}")
add_library(foilx_figures_core STATIC $<TARGET_OBJECTS:foilx_fig_objs>)
target_link_libraries(foilx_figures_core PUBLIC foilx_core)
target_include_directories(foilx_figures_core PUBLIC "${PLPLOT_INCLUDE_DIR}")

# The internal library of the tests and benchmarks: everything, PLplot linked.
add_library(foilx INTERFACE)
target_link_libraries(foilx INTERFACE foilx_figures_core foilx_core ${FOILX_PRIVATE_LIBS} PLplot::PLplot)

# libfoilx.so: the public interface only (tests/api/check_exports.sh).
add_library(foilx_public $<TARGET_OBJECTS:foilx_objs>)
set_target_properties(foilx_public PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0
  OUTPUT_NAME foilx)
target_include_directories(foilx_public PUBLIC ${FOILX_BUILD_INCLUDES}
  "$<INSTALL_INTERFACE:include>")
target_link_libraries(foilx_public PUBLIC ${FOILX_BASE_LIBS} PRIVATE ${FOILX_PRIVATE_LIBS})

# libfoilx-figures.so: the public figures; its own copy of the internals it
# needs (hidden: --exclude-libs), PLplot linked. The core library never is.
if(NOT FOILX_FIG_PUBLIC_SOURCES)
  message(FATAL_ERROR "no src/figures/fig_public*.c: the public figures library has no source")
endif()
add_library(foilx_figures_public ${FOILX_FIG_PUBLIC_SOURCES})
set_target_properties(foilx_figures_public PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0
  OUTPUT_NAME foilx-figures C_VISIBILITY_PRESET hidden)
target_include_directories(foilx_figures_public PUBLIC ${FOILX_BUILD_INCLUDES}
  "$<INSTALL_INTERFACE:include>")
target_link_libraries(foilx_figures_public PRIVATE foilx_figures_core foilx_core ${FOILX_PRIVATE_LIBS}
  PLplot::PLplot)
target_link_libraries(foilx_figures_public PUBLIC foilx_public)
target_link_options(foilx_figures_public PRIVATE "LINKER:--exclude-libs,ALL")

# The command line: a client of the library, never part of it. It links the
# static core and the figure layer. Start-up (issue 13, notes/api.md): the
# libraries that only some commands use are loaded on their first call
# (cmake/lazy_stubs.sh: a stub per exported function, dlopen on first use):
# PLplot (figures), MPI (mpirun), Calcium (closed forms of bifurcation
# values) and the OpenMP runtime (parallel loops); GSL, used by every
# integration, is linked statically (Debian ships libgsl.a), which saves the
# loader its 3000 relocations. FOILX_LAZY: x86-64 Linux only; elsewhere, or
# OFF, everything is linked as usual.
file(GLOB FOILX_CMD_SOURCES CONFIGURE_DEPENDS src/cli/*.c)
add_executable(foilx_cli ${FOILX_CMD_SOURCES})
set_target_properties(foilx_cli PROPERTIES OUTPUT_NAME foilx)
target_include_directories(foilx_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/cli)
target_link_libraries(foilx_cli PRIVATE foilx_figures_core foilx_core)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" AND CMAKE_SYSTEM_NAME STREQUAL "Linux")
  option(FOILX_LAZY "The command line loads PLplot, MPI, Calcium and OpenMP on first use" ON)
else()
  option(FOILX_LAZY "The command line loads PLplot, MPI, Calcium and OpenMP on first use" OFF)
endif()
set(FOILX_LAZY_PLPLOT ${FOILX_LAZY})

# foilx_lazy(TAG LIBRARY): the command line calls LIBRARY through stubs
function(foilx_lazy tag lib)
  set(_out ${CMAKE_CURRENT_BINARY_DIR}/lazy_${tag})
  add_custom_command(OUTPUT ${_out}.S ${_out}.c
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cmake/lazy_stubs.sh "${lib}" ${tag} ${_out}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/lazy_stubs.sh "${lib}"
    COMMENT "Stubs that load ${lib} on first use")
  target_sources(foilx_cli PRIVATE ${_out}.S ${_out}.c)
endfunction()

if(FOILX_LAZY)
  enable_language(ASM)
  target_compile_definitions(foilx_cli PRIVATE FOILX_LAZY FOILX_LAZY_PLPLOT)
  target_link_libraries(foilx_cli PRIVATE ${CMAKE_DL_LIBS})
  foilx_lazy(plplot "${PLPLOT_LIBRARY}")
  foilx_lazy(calcium "${CALCIUM_LIBRARY}")
  # the OpenMP runtime: compiled with -fopenmp, libgomp reached through stubs
  if(OpenMP_C_FOUND)
    target_compile_options(foilx_cli PRIVATE $<$<COMPILE_LANGUAGE:C>:${OpenMP_C_FLAGS}>)
    foreach(_l ${OpenMP_C_LIB_NAMES})
      if(_l STREQUAL "gomp")
        foilx_lazy(gomp "${OpenMP_gomp_LIBRARY}")
      endif()
    endforeach()
  endif()
  find_library(FOILX_GSL_STATIC NAMES libgsl.a)
  find_library(FOILX_GSLCBLAS_STATIC NAMES libgslcblas.a)
  if(FOILX_GSL_STATIC AND FOILX_GSLCBLAS_STATIC AND NOT FOILX_SANITIZE AND NOT FOILX_TSAN)
    target_link_libraries(foilx_cli PRIVATE ${FOILX_GSL_STATIC} ${FOILX_GSLCBLAS_STATIC})
  else()
    target_link_libraries(foilx_cli PRIVATE ${FOILX_GSL_LIBS})
  endif()
  # (a figure needs libplplot, which the loader finds by its SONAME)
else()
  target_link_libraries(foilx_cli PRIVATE PLplot::PLplot ${FOILX_PRIVATE_LIBS})
endif()

# MPI (foilx sweep under mpirun): only the command line links it, never libfoilx.
find_package(MPI COMPONENTS C QUIET)
if(MPI_C_FOUND)
  option(FOILX_MPI "Build foilx sweep with MPI (mpirun -np N foilx sweep ...)" ON)
else()
  option(FOILX_MPI "Build foilx sweep with MPI (mpirun -np N foilx sweep ...)" OFF)
  message(STATUS "MPI for C not found: foilx sweep runs on the local cores only (FOILX_MPI OFF)")
endif()
if(FOILX_MPI)
  if(NOT MPI_C_FOUND)
    message(FATAL_ERROR "FOILX_MPI=ON but no MPI for C was found (Debian: libopenmpi-dev)")
  endif()
  target_compile_definitions(foilx_cli PRIVATE FOILX_MPI)
  # Open MPI, lazily: the functions through stubs, the predefined handles
  # (data) through cmake/lazy_mpi.h; any other MPI is linked
  set(_libmpi "")
  foreach(_l ${MPI_C_LIBRARIES})
    if(_l MATCHES "/libmpi\\.so$")
      set(_libmpi ${_l})
    endif()
  endforeach()
  set(_ompi "")
  if(EXISTS "${MPI_C_HEADER_DIR}/mpi.h")
    file(STRINGS "${MPI_C_HEADER_DIR}/mpi.h" _ompi REGEX "define OMPI_PREDEFINED_GLOBAL")
  endif()
  if(FOILX_LAZY AND _libmpi AND _ompi)
    target_include_directories(foilx_cli PRIVATE ${MPI_C_INCLUDE_DIRS})
    target_compile_definitions(foilx_cli PRIVATE FOILX_LAZY_MPI ${MPI_C_COMPILE_DEFINITIONS})
    target_compile_options(foilx_cli PRIVATE
      "$<$<COMPILE_LANGUAGE:C>:SHELL:-include ${CMAKE_CURRENT_SOURCE_DIR}/cmake/lazy_mpi.h>")
    foilx_lazy(mpi "${_libmpi}")
    message(STATUS "FOILX_MPI: foilx sweep with MPI ${MPI_C_VERSION}, loaded on first use")
  else()
    target_link_libraries(foilx_cli PRIVATE MPI::MPI_C)
    message(STATUS "FOILX_MPI: foilx sweep with MPI ${MPI_C_VERSION}")
  endif()
endif()
find_package(Threads REQUIRED)
target_link_libraries(foilx_cli PRIVATE Threads::Threads)

# Benchmarks: one program per bench/b_*.c (not tests; run by hand, see notes/performance.md).
file(GLOB FOILX_BENCHES CONFIGURE_DEPENDS bench/b_*.c)
foreach(src ${FOILX_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE foilx)
endforeach()

include(GNUInstallDirs)
set_target_properties(foilx_cli PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS foilx_public foilx_figures_public foilx_cli
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${FOILX_PUBLIC_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/foilx)
configure_file(cmake/foilx.pc.in ${CMAKE_CURRENT_BINARY_DIR}/foilx.pc @ONLY)
configure_file(cmake/foilx-figures.pc.in ${CMAKE_CURRENT_BINARY_DIR}/foilx-figures.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/foilx.pc ${CMAKE_CURRENT_BINARY_DIR}/foilx-figures.pc
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

# Man pages and bash completion from the --help texts (man/); the Python
# bindings (python/, FOILX_PYTHON).
add_subdirectory(man)
add_subdirectory(python)
