# One test program per t_*.c; FOILX_TEST_MULTIPLIER scales the random iterations.
# tests/MODULE/ mirrors the module folders of src/, poly/ and continuation/.
find_package(Threads REQUIRED)
file(GLOB FOILX_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/t_*.c)
foreach(src ${FOILX_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE foilx)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 600)
endforeach()
# t_threads starts pthreads of its own
target_link_libraries(t_threads PRIVATE Threads::Threads)
target_link_libraries(t_api_equilibria PRIVATE Threads::Threads)

# Command-line tests: shell scripts run against the built foilx.
file(GLOB FOILX_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_*.sh)
foreach(src ${FOILX_CLI_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_test(NAME ${name} COMMAND sh ${src} $<TARGET_FILE:foilx_cli> ${CMAKE_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES TIMEOUT 600)
endforeach()

# Fuzz harnesses (tests/fuzz/): without libFuzzer each is a test replaying its
# seed corpus and seeded mutations of it; with -DFOILX_FUZZ=ON and clang they
# are coverage-guided libFuzzer programs (sh tools/foilx-dev fuzz).
foreach(f rational solve)
  add_executable(fuzz_${f} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/fuzz_${f}.c)
  target_include_directories(fuzz_${f} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/poly)
  target_link_libraries(fuzz_${f} PRIVATE foilx)
  if(FOILX_FUZZ)
    target_compile_definitions(fuzz_${f} PRIVATE FOILX_LIBFUZZER)
    target_link_options(fuzz_${f} PRIVATE -fsanitize=fuzzer)
  else()
    file(GLOB _corpus CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus_${f}/*)
    add_test(NAME fuzz_${f} COMMAND fuzz_${f} ${_corpus})
    set_tests_properties(fuzz_${f} PROPERTIES TIMEOUT 900)
  endif()
endforeach()

if(FOILX_SANITIZE)
  get_property(_all_tests DIRECTORY PROPERTY TESTS)
  set_tests_properties(${_all_tests} PROPERTIES ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0;ASAN_OPTIONS=detect_leaks=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
  set(FOILX_CONSUMER_FLAGS "-fsanitize=address,undefined")
endif()

if(FOILX_TSAN)
  # races inside uninstrumented third-party code only (tests/tsan.supp says why)
  get_property(_all_tests DIRECTORY PROPERTY TESTS)
  set_tests_properties(${_all_tests} PROPERTIES ENVIRONMENT
    "TSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/tsan.supp:halt_on_error=1:exitcode=66")
  set(FOILX_CONSUMER_FLAGS "-fsanitize=thread")
endif()

# The installed package is usable: install into a scratch prefix and build a
# consumer through pkg-config.
add_test(NAME installed_pkgconfig
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/installed/check.sh ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/installed "${FOILX_CONSUMER_FLAGS}")
set_tests_properties(installed_pkgconfig PROPERTIES TIMEOUT 600)
if(FOILX_SANITIZE)
  # the figures program draws through PLplot/cairo: their caches as for t_fig
  set_tests_properties(installed_pkgconfig PROPERTIES ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
endif()
if(FOILX_TSAN)
  set_tests_properties(installed_pkgconfig PROPERTIES ENVIRONMENT
    "TSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/tsan.supp:halt_on_error=1:exitcode=66")
endif()

# libfoilx exports the public names only; PLplot is needed by the figures library only.
if(FOILX_LAZY)
  set(_lazy 1)
else()
  set(_lazy 0)
endif()
add_test(NAME api_exports COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/api/check_exports.sh
  $<TARGET_FILE:foilx_public> $<TARGET_FILE:foilx_figures_public> ${CMAKE_SOURCE_DIR} $<TARGET_FILE:foilx_cli> ${_lazy})

# The include rule of notes/architecture.md.
add_test(NAME include_rule COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/check_includes_test.sh ${CMAKE_SOURCE_DIR})
