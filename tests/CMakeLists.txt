# One test program per t_*.c; FOILX_TEST_MULTIPLIER scales the random iterations.
file(GLOB FOILX_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/t_*.c)
foreach(src ${FOILX_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE foilx)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 600)
endforeach()

# Command-line tests: shell scripts run against the built foilx.
file(GLOB FOILX_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli_*.sh)
foreach(src ${FOILX_CLI_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_test(NAME ${name} COMMAND sh ${src} $<TARGET_FILE:foilx_cli> ${CMAKE_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES TIMEOUT 600)
endforeach()

# The installed package is usable: install into a scratch prefix and build a
# consumer through pkg-config.
add_test(NAME installed_pkgconfig
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/installed/check.sh ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/installed)
set_tests_properties(installed_pkgconfig PROPERTIES TIMEOUT 600)
