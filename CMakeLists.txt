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
set(FOILX_MODULE_DIRS
  src/model src/output poly continuation src/dipole src/dynamics src/audit src/figures)
set(FOILX_LIB_SOURCES "")
set(FOILX_PUBLIC_HEADERS "${CMAKE_CURRENT_SOURCE_DIR}/src/foilx.h")
set(FOILX_BUILD_INCLUDES "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/src>")
foreach(dir ${FOILX_MODULE_DIRS})
  file(GLOB _c CONFIGURE_DEPENDS ${dir}/*.c)
  file(GLOB _h CONFIGURE_DEPENDS ${dir}/*.h)
  list(APPEND FOILX_LIB_SOURCES ${_c})
  list(APPEND FOILX_PUBLIC_HEADERS ${_h})
  list(APPEND FOILX_BUILD_INCLUDES "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${dir}>")
endforeach()
list(FILTER FOILX_PUBLIC_HEADERS EXCLUDE REGEX "_internal\\.h$")

add_library(foilx ${FOILX_LIB_SOURCES})
set_target_properties(foilx PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 0
  OUTPUT_NAME foilx)
target_include_directories(foilx PUBLIC ${FOILX_BUILD_INCLUDES}
  "$<INSTALL_INTERFACE:include/foilx>")
target_link_libraries(foilx PUBLIC Calcium::Calcium Arb::Arb FLINT::FLINT GSL::gsl GSL::gslcblas
  PLplot::PLplot m)
if(OpenMP_C_FOUND)
  target_link_libraries(foilx PUBLIC OpenMP::OpenMP_C)
endif()

# The command line: a client of the library, never part of it.
file(GLOB FOILX_CMD_SOURCES CONFIGURE_DEPENDS src/cli/*.c)
add_executable(foilx_cli ${FOILX_CMD_SOURCES})
set_target_properties(foilx_cli PROPERTIES OUTPUT_NAME foilx)
target_include_directories(foilx_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/cli)
target_link_libraries(foilx_cli PRIVATE foilx)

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
  target_link_libraries(foilx_cli PRIVATE MPI::MPI_C)
  target_compile_definitions(foilx_cli PRIVATE FOILX_MPI)
  message(STATUS "FOILX_MPI: foilx sweep with MPI ${MPI_C_VERSION}")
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
install(TARGETS foilx foilx_cli
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES ${FOILX_PUBLIC_HEADERS} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/foilx)
configure_file(cmake/foilx.pc.in ${CMAKE_CURRENT_BINARY_DIR}/foilx.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/foilx.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

# Man pages and bash completion from the --help texts (man/); the Python
# bindings (python/, FOILX_PYTHON).
add_subdirectory(man)
add_subdirectory(python)
